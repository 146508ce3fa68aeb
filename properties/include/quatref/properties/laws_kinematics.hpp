// quatref properties — kinematics (eqs. 24-27): the derivative against both
// matrix forms, discrete propagation at constant rate against the closed form
// over n steps, and propagation under coning motion (a time-varying rate with
// an analytic attitude) against its theoretical error and convergence order.
#pragma once

#include "check.hpp"
#include "generators.hpp"
#include "law.hpp"

#include <cmath>

namespace quatref::prop::laws {

template <class Ops>
struct kinematics : law_base<Ops> {
    using base = law_base<Ops>;
    using typename base::R;
    using typename base::W;
    using base::B;

    /// derivative(q, w) = 1/2 Omega(w) q (eq. 24, corrected: E8) = 1/2 Xi(q) [0, w]
    /// (eq. 25), both written out here from the document's matrices and formed
    /// exactly: within B_d u |q||w|/2 of each.
    static void derivative_matrix_forms(const Ops& ops) {
        const auto q = *gen::quaternion(-200, 200, 40).as("q");
        const auto w = *gen::vector(-200, 200).as("w");
        const quat<W> got = widen<W>(ops.derivative(lift<R>(q), lift<R>(w)));
        const quat<W> Q = lift<W>(q);
        const vec3<W> Wv = lift<W>(w);
        const W h(W(1) / W(2));
        // Omega(w) = [[0, -w^T], [w, -[w x]]] acting on (q0, q1, q2, q3).
        const quat<W> eq24{h * (-Wv.x * Q.x - Wv.y * Q.y - Wv.z * Q.z), h * (Wv.x * Q.w + Wv.z * Q.y - Wv.y * Q.z),
                           h * (Wv.y * Q.w - Wv.z * Q.x + Wv.x * Q.z), h * (Wv.z * Q.w + Wv.y * Q.x - Wv.x * Q.y)};
        // Xi(q) = [[q0, -v^T], [v, q0 I + [v x]]] acting on (0, w).
        const quat<W> eq25{h * (-Q.x * Wv.x - Q.y * Wv.y - Q.z * Wv.z), h * (Q.w * Wv.x + (Q.y * Wv.z - Q.z * Wv.y)),
                           h * (Q.w * Wv.y + (Q.z * Wv.x - Q.x * Wv.z)), h * (Q.w * Wv.z + (Q.x * Wv.y - Q.y * Wv.x))};
        const W u = ops.u(), s = ref::norm(Q) * ref::length(Wv) / W(2);
        const W tol = B("derivative") * u * s + ops.underflow() * s;
        require_within("derivative(q, w) against 1/2 Omega(w) q (eq. 24)", max_diff(got, eq24), tol, u, "B_d u |q||w|/2", show(got));
        require_within("derivative(q, w) against 1/2 Xi(q) [0, w] (eq. 25)", max_diff(got, eq25), tol, u, "B_d u |q||w|/2", show(got));
    }

    /// n steps at a constant rate equal the closed form q (.) exp([0, n dt w / 2]).
    /// Each step is within b = (B_pr + 2 |w| dt) u |q_k| per component (2-norm
    /// 2b), and the exact step is a norm-preserving right multiplication, so the
    /// errors add, each on an iterate of norm at most |q| (1 + 2 b u)^k: within
    /// 2 n b u |q| e^(2 n b u) <= 2 n b u |q| (1 + 4 n b u) — linear in n (the
    /// factor is at least 1 + 2^-30, the margin this law had in binary64 only).
    static void propagate_constant_rate(const Ops& ops) {
        const auto q = *gen::rotation().as("q");
        const auto w = *gen::angular_rate(-20, 3).as("w");
        const double dt = *gen::time_step(20).as("dt");
        const int n = *rc::gen::inRange(1, 201).as("n");
        quat<R> x = lift<R>(q);
        for (int k = 0; k < n; ++k) x = ops.propagate(x, lift<R>(w), R(dt));
        const vec3<W> ww = lift<W>(w);
        const quat<W> want = ref::hamilton(lift<W>(q), ref::from_rotation_vector(W(n) * W(dt) * ww));
        const W u = ops.u(), b = B("propagate") + W(2) * ref::length(ww) * W(dt);
        const W tol = W(2) * W(n) * b * u * ref::norm(lift<W>(q)) * (W(1) + max_w(ldexp(W(1), -30), W(4) * W(n) * b * u));
        require_within(std::to_string(n) + " steps of propagate against the closed form", max_diff(widen<W>(x), want), tol, u,
                       "2 n (B_pr + 2 |w| dt) u |q|", show(x));
    }

    /// Coning motion: q(t) = [cos(a/2), sin(a/2) cos(W t), sin(a/2) sin(W t), 0],
    /// body rate w(t) = 2 vec(q* (.) q') = W (-sin a sin Wt, sin a cos Wt, -2 sin^2(a/2)).
    /// The scheme q <- propagate(q, w(t_k + h/2), h) (rate at mid-step) has the
    /// local error exp(X) vs exp(h w_m / 2) with, by the Magnus expansion,
    /// X - h w_m / 2 = h^3 (w''/48 - w x w'/24) + O(h^5); a rotation error is twice
    /// that, and rotation errors add, so after T/h steps the angle error is at most
    /// T h^2 (|w''|/24 + |w x w'|/12), with |w''| = W^3 sin a and
    /// |w x w'| = W^3 sin a sqrt(4 sin^4(a/2) + sin^2 a) — leading order, with 25%
    /// for the O((W h)^2) relative remainder at W h <= 1/8 — plus rounding: each step
    /// within 2 b u (b = B_pr + 2|w|h), the rate rounded to the input format (v =
    /// 2^-53 relative, binary32 2^-24: |w| h v in angle), and the start rounded (8 v).
    /// The observed order log2(e(h)/e(h/2)) must be 2 +- 0.2 at h = 1/64, 1/128,
    /// 1/256 where truncation dominates rounding by 10^3 or more at all three (in
    /// binary64 always; in binary32 rarely, the case is then classified and only
    /// the bounds are checked).
    static void propagate_coning_convergence(const Ops& ops) {
        const double fa = *gen::fraction().as("fa"), fo = *gen::fraction().as("fo");
        const W alpha = W(1) / W(5) + W(fa), big_omega = W(1) + W(7) * W(fo);  // a in [0.2, 1.2), W in [1, 8) rad/s
        using std::cos;
        using std::sin;
        using std::sqrt;
        const W c = cos(alpha / W(2)), s = sin(alpha / W(2)), sa = sin(alpha);
        auto attitude = [&](const W& t) { return quat<W>{c, s * cos(big_omega * t), s * sin(big_omega * t), W(0)}; };
        auto rate = [&](const W& t) {
            return vec3<W>{-big_omega * sa * sin(big_omega * t), big_omega * sa * cos(big_omega * t), W(-2) * big_omega * s * s};
        };
        const W w3 = big_omega * big_omega * big_omega * sa;
        const W lead = w3 / W(24) + w3 * sqrt(W(4) * s * s * s * s + sa * sa) / W(12);
        const W u = ops.u(), wn = ref::length(rate(W(0)));
        const quat<W> exact_end = attitude(W(1));
        W err[3];
        bool truncation_dominates = true;
        for (int level = 0; level < 3; ++level) {
            const int n = 64 << level;
            const double h = 1.0 / n;
            const quat<W> q0 = attitude(W(0));
            quat<R> q = lift<R>(gen::to_input(quat_in{static_cast<double>(q0.w), static_cast<double>(q0.x), 0, 0}));
            for (int k = 0; k < n; ++k) {
                const vec3<W> wm = rate((W(k) + W(1) / W(2)) * W(h));
                const vec_in wd = gen::to_input(vec_in{static_cast<double>(wm.x), static_cast<double>(wm.y), static_cast<double>(wm.z)});
                q = ops.propagate(q, lift<R>(wd), R(h));
            }
            err[level] = rotation_angle_between(widen<W>(q), exact_end);
            const W b = B("propagate") + W(2) * wn * W(h);
            const W v_in(gen::input_u());
            const W rounding = W(n) * (W(4) * b * u + W(2) * wn * W(h) * v_in) + W(8) * v_in;
            const W truncation = W(5) / W(4) * lead * W(h) * W(h), bound = truncation + rounding;
            truncation_dominates = truncation_dominates && truncation >= W(1000) * rounding;
            require_within("coning, " + std::to_string(n) + " steps of 1/" + std::to_string(n) + " s: angle error against T h^2 (|w''|/24 + |w x w'|/12)",
                           err[level], bound, u, "1.25 T h^2 (...) + rounding", show(q));
        }
        RC_CLASSIFY(!truncation_dominates, "rounding comparable to truncation: order not checked");
        if (!truncation_dominates) return;
        for (int level = 0; level < 2; ++level) {
            using std::log2;
            const W p = log2(err[level] / err[level + 1]);
            require(abs_w(W(p - W(2))) <= W(1) / W(5),
                    "coning: observed order " + show_real(static_cast<double>(p)) + " between h = 1/" + std::to_string(64 << level) +
                        " and 1/" + std::to_string(128 << level) + " (errors " + show_real(static_cast<double>(err[level])) + ", " +
                        show_real(static_cast<double>(err[level + 1])) + " rad); the mid-step scheme's order is 2");
        }
    }

    static void add_to(std::vector<law<Ops>>& v) {
        const std::string g = "kinematics";
        v.push_back(make_law<Ops>("derivative_matrix_forms", g, {"derivative"}, 1, "derivative = 1/2 Omega(w) q = 1/2 Xi(q) [0, w]", derivative_matrix_forms));
        v.push_back(make_law<Ops>("propagate_constant_rate", g, {"propagate"}, 4, "n constant-rate steps = the closed form, error linear in n", propagate_constant_rate));
        v.push_back(make_law<Ops>("propagate_coning_convergence", g, {"propagate"}, 10, "coning: error within T h^2 (|w''|/24 + |w x w'|/12), order 2", propagate_coning_convergence));
    }
};

}  // namespace quatref::prop::laws

// quatref properties — rotation (eqs. 14-20 and beyond): the sandwich product
// against the matrix, composition in the convention's order, independence of
// |q|, axis-angle, exp/log and rotation-vector round trips, slerp.
//
// Facts the tolerances use (first order in u, each stated where used):
//  - rotations by unit quaternions p, q whose 4-vectors differ by c turn a v
//    differently by at most 2 (2 asin(c/2)) |v| <= pi c |v|, and by at most
//    2 c |v| to first order; normalising moves a quaternion by at most twice
//    its relative error;
//  - the rotation metric's angle bounds |R1 v - R2 v| by angle |v|.
#pragma once

#include "check.hpp"
#include "generators.hpp"
#include "law.hpp"

namespace quatref::prop::laws {

template <class Ops>
struct rotation : law_base<Ops> {
    using base = law_base<Ops>;
    using typename base::R;
    using typename base::W;
    using base::B, base::pi, base::sqrt_w, base::unit, base::unit_vec;

    /// rotate(q, v) = M(q) v (eqs. 18-20, in the convention's sense): rotate within
    /// B_r u |v| per component; each matrix entry within B_m u, so (M~ v)_i within
    /// B_m u (|v_1| + |v_2| + |v_3|) <= sqrt(3) B_m u |v| (M~ v formed exactly here).
    static void rotate_matches_matrix(const Ops& ops) {
        const auto q = *gen::rotation().as("q");
        const auto v = *gen::vector(-500, 500).as("v");
        const auto Q = lift<R>(q);
        const vec3<W> got = widen<W>(ops.rotate(Q, lift<R>(v)));
        const vec3<W> want = widen<W>(ops.to_matrix(Q)) * lift<W>(v);
        const W u = ops.u(), s = ref::length(lift<W>(v));
        const W tol = (B("rotate") + sqrt_w(W(3)) * B("to_matrix")) * u * s + ops.underflow() * s;
        require_within("rotate(q, v) against to_matrix(q) v", max_diff(got, want), tol, u, "(B_r + sqrt(3) B_m) u |v|",
                       show(got) + " vs " + show(want));
    }

    /// Composition (eq. 15 and its conventions): rotating by the product equals
    /// rotating twice, first by b for Hamilton/active and Shuster/passive, first
    /// by a for Hamilton/passive and Shuster/active. Left: the product within
    /// 2 B_p u of ab (2-norm), which turns v by at most 2 * 2 * 2 B_p u |v| = 8 B_p u |v|,
    /// plus rotate's B_r u |v|. Right: the inner rotate's error vector sqrt(3) B_r u |v|
    /// carried through, plus the outer B_r u |v|. Total (2 B_r + sqrt(3) B_r + 8 B_p + 1) u |v|
    /// (the 1 covers second-order terms).
    static void rotation_composition(const Ops& ops) {
        const auto a = *gen::rotation().as("a"), b = *gen::rotation().as("b");
        const auto v = *gen::vector(-500, 500).as("v");
        const auto A = lift<R>(a), Bq = lift<R>(b);
        const auto V = lift<R>(v);
        const auto c = ops.convention();
        const bool b_first = (c.product == "hamilton") == (c.sense == "active");
        const vec3<W> left = widen<W>(ops.rotate(ops.product(A, Bq), V));
        const vec3<W> right = widen<W>(b_first ? ops.rotate(A, ops.rotate(Bq, V)) : ops.rotate(Bq, ops.rotate(A, V)));
        const W u = ops.u(), s = ref::length(lift<W>(v)), br = B("rotate");
        const W tol = (W(2) * br + sqrt_w(W(3)) * br + W(8) * B("product") + W(1)) * u * s + ops.underflow() * s;
        require_within(std::string("rotate(a b, v) against rotating by ") + (b_first ? "b, then a" : "a, then b"),
                       max_diff(left, right), tol, u, "(2 B_r + sqrt(3) B_r + 8 B_p + 1) u |v|", show(left) + " vs " + show(right));
    }

    /// A non-unit q rotates as q/|q| (reference/CONVENTIONS.md): rotate(l q, v) =
    /// rotate(q, v) within 2 B_r u |v|, to_matrix(l q) = to_matrix(q) within 2 B_m u,
    /// plus the rounding of l q to the input format: each component within
    /// v = 2^-53 relative (binary32: 2^-24) moves the direction by 2 v and the rotation by 4 v.
    static void rotation_ignores_norm(const Ops& ops) {
        const auto q = *gen::rotation().as("q");
        const auto v = *gen::vector(-400, 400).as("v");
        const double f = *gen::fraction().as("f");
        const int e = *rc::gen::inRange(gen::range_bound(-400), gen::range_bound(400) + 1).as("e");
        const bool neg = *rc::gen::arbitrary<bool>().as("neg");
        const double l = std::ldexp((neg ? -1 : 1) * (1 + f), e);
        const quat_in lq = gen::to_input(quat_in{l * q.w, l * q.x, l * q.y, l * q.z});
        const auto Q = lift<R>(q), LQ = lift<R>(lq);
        const auto V = lift<R>(v);
        const W u = ops.u(), s = ref::length(lift<W>(v)), v_in(gen::input_u());
        if (ops.has("rotate")) {
            const vec3<W> a = widen<W>(ops.rotate(LQ, V)), b = widen<W>(ops.rotate(Q, V));
            require_within("rotate(l q, v) against rotate(q, v)", max_diff(a, b),
                           (W(2) * B("rotate") * u + W(4) * v_in) * s + ops.underflow() * s, u, "2 B_r u |v| + 4 v |v|",
                           show(a) + " vs " + show(b));
        }
        if (ops.has("to_matrix")) {
            const mat3<W> a = widen<W>(ops.to_matrix(LQ)), b = widen<W>(ops.to_matrix(Q));
            require_within("to_matrix(l q) against to_matrix(q)", max_diff(a, b),
                           W(2) * B("to_matrix") * u + W(4) * v_in + ops.underflow(), u, "2 B_m u + 4 v",
                           show(a) + " vs " + show(b));
        }
    }

    /// to_axis_angle(from_axis_angle(n, a)) is the same rotation, with the angle
    /// in [0, pi] and a unit axis. from_axis_angle within B_f u (rotation metric);
    /// to_axis_angle within B_t u per component: the angle turns the rotation by
    /// B_t u, the axis (2-norm sqrt(3) B_t u, twice that once normalised) by
    /// 2 sin(angle/2) * 2 sqrt(3) B_t u. Total (B_f + B_t + 4 sqrt(3) B_t sin(angle/2) + 1) u.
    static void axis_angle_round_trip(const Ops& ops) {
        const auto n = *gen::vector(-300, 300).as("n");
        const double f = *gen::fraction().as("f");
        const int kind = *rc::gen::inRange(0, 3).as("kind");
        // The angle: uniform in [-4 pi, 4 pi), or near 0 or pi (f is then small).
        const double angle = gen::to_input(kind == 0 ? 12.566370614359172 * (2 * f - 1) : kind == 1 ? std::ldexp(f, -20) : 3.141592653589793 - std::ldexp(f, -20));
        const auto q = ops.from_axis_angle(lift<R>(n), R(angle));
        const auto back = ops.to_axis_angle(q);
        const W u = ops.u(), bt = B("to_axis_angle");
        const W phi = widen<W>(back.angle);
        require(phi >= W(0) && phi <= pi() + bt * u, "to_axis_angle angle " + show_real(back.angle) + " outside [0, pi]");
        const vec3<W> m = widen<W>(back.axis);
        require_within("|axis| against 1", abs_w(W(ref::length(m) - W(1))), sqrt_w(W(3)) * bt * u, u, "sqrt(3) B_t u", show(back.axis));
        using std::cos;
        using std::sin;
        const W h = phi / W(2);
        const quat<W> from_back = quat<W>::from_parts(cos(h), sin(h) * unit_vec(m));
        const W ha = W(angle) / W(2);
        const quat<W> exact = quat<W>::from_parts(cos(ha), sin(ha) * unit_vec(lift<W>(n)));
        const W tol = (B("from_axis_angle") + bt + W(4) * sqrt_w(W(3)) * bt * abs_w(W(sin(h))) + W(1)) * u;
        require_within("the rotation of to_axis_angle(from_axis_angle(n, angle)) against that of (n, angle)",
                       rotation_angle_between(from_back, exact), tol, u, "(B_f + B_t + 4 sqrt(3) B_t sin(angle/2) + 1) u",
                       show(q) + " -> axis " + show(back.axis) + ", angle " + show_real(back.angle));
    }

    /// exp(log(q)) = q (any non-zero q). log within B_l u max(1, |log q|) per
    /// component (2-norm twice that); exp's derivative at x has norm e^(scalar x)
    /// = |q|; exp within (B_e + 3 |vec log q|) u |q| per component. Total
    /// (2 B_l max(1, |log q|) + B_e + 3 |vec log q| + 1) u |q|.
    static void exp_log_round_trip(const Ops& ops) {
        const auto q = *gen::quaternion(-300, 300, 40).as("q");
        const auto Q = lift<R>(q);
        const auto l = ops.log(Q);
        const quat<W> back = widen<W>(ops.exp(l)), lw = widen<W>(l), qw = lift<W>(q);
        const W u = ops.u(), nq = ref::norm(qw), L = max_w(W(1), W(ref::norm(lw))), th = ref::length(lw.vec());
        const W tol = (W(2) * B("log") * L + B("exp") + W(3) * th + W(1)) * u * nq + ops.underflow() * nq;
        require_within("exp(log(q)) against q", max_diff(back, qw), tol, u, "(2 B_l max(1, |log q|) + B_e + 3 |vec log q| + 1) u |q|",
                       "log " + show(l) + " -> " + show(back));
    }

    /// log(exp(x)) = x for |vec x| <= pi/2 (where log is the inverse): exp within
    /// (B_e + 3|v|) u |q| per component (2-norm twice that); log's derivative
    /// near q has norm at most (|v| / sin|v|) / |q| <= (pi/2) / |q|; log within
    /// B_l u max(1, |x|). Total (B_l max(1, |x|) + pi (B_e + 3 |v|) + 1) u.
    static void log_exp_round_trip(const Ops& ops) {
        const double fs = *gen::fraction().as("scalar fraction");
        const int es = *rc::gen::inRange(-30, 4).as("scalar exponent");
        const double s = gen::to_input(std::ldexp(fs * 2 - 1, es));
        const auto d = *gen::vector(-40, 0).as("d");  // |d| < 2
        const W dn = ref::length(lift<W>(d));
        const double k = dn > W(1.5) ? 1.5 / static_cast<double>(dn) : 1.0;  // |vec x| <= 1.5 < pi/2
        const quat_in x = gen::to_input(quat_in{s, d.x * k, d.y * k, d.z * k});
        const auto back = ops.log(ops.exp(lift<R>(x)));
        const quat<W> xw = lift<W>(x), bw = widen<W>(back);
        const W u = ops.u(), v = ref::length(xw.vec());
        const W tol = (B("log") * max_w(W(1), W(ref::norm(xw))) + pi() * (B("exp") + W(3) * v) + W(1)) * u;
        require_within("log(exp(x)) against x", max_diff(bw, xw), tol, u, "(B_l max(1, |x|) + pi (B_e + 3 |vec x|) + 1) u", show(back));
    }

    /// to_rotation_vector(from_rotation_vector(r)) = r for |r| < 2: from within
    /// (B_fr + 3|r|) u in angle, which moves the rotation vector by at most that
    /// times (|r|/2) / sin(|r|/2) <= 1.19; to within B_tr u per component.
    static void rotation_vector_round_trip(const Ops& ops) {
        const auto r = *gen::vector(-60, 0).as("r");
        const auto back = ops.to_rotation_vector(ops.from_rotation_vector(lift<R>(r)));
        const vec3<W> rw = lift<W>(r), bw = widen<W>(back);
        using std::sin;
        const W u = ops.u(), n = ref::length(rw), h = n / W(2), amp = h > W(0) ? h / sin(h) : W(1);
        const W tol = (B("to_rotation_vector") + amp * (B("from_rotation_vector") + W(3) * n) + W(1)) * u;
        require_within("to_rotation_vector(from_rotation_vector(r)) against r", max_diff(bw, rw), tol, u,
                       "(B_tr + (|r|/2)/sin(|r|/2) (B_fr + 3 |r|) + 1) u", show(back));
    }

    /// slerp(a, b, 0) = a and slerp(a, b, 1) = b as rotations (rotation metric, B_s + 11|t|).
    static void slerp_endpoints(const Ops& ops) {
        const auto a = *gen::rotation().as("a"), b = *gen::rotation().as("b");
        const auto A = lift<R>(a), Bq = lift<R>(b);
        const W u = ops.u(), bs = B("slerp");
        const quat<W> s0 = widen<W>(ops.slerp(A, Bq, R(0))), s1 = widen<W>(ops.slerp(A, Bq, R(1)));
        require_within("slerp(a, b, 0) against a", rotation_error(s0, unit(lift<W>(a))), bs * u, u, "B_s u", show(s0));
        require_within("slerp(a, b, 1) against b", rotation_error(s1, unit(lift<W>(b))), (bs + W(11)) * u, u, "(B_s + 11) u", show(s1));
    }

    /// Constant angular speed on the shorter arc: with theta the angle between
    /// the rotations of a and b (<= pi), slerp(a, b, t) is t theta from a and
    /// (1 - t) theta from b, each within its error (B_s + 11 t) u — a path that
    /// is not the shorter geodesic, or that ignores t for nearly equal inputs,
    /// misses one of them. b is random or a rotated by 2^-k (k in [20, 50]).
    static void slerp_constant_speed_on_shorter_arc(const Ops& ops) {
        const auto a = *gen::rotation().as("a");
        const int kind = *rc::gen::inRange(0, 2).as("kind");
        quat_in b = *gen::rotation().as("b");
        if (kind == 1) {
            const auto n = *gen::vector(-2, 0).as("n");
            const int k = *rc::gen::inRange(20, 51).as("k");
            const quat<W> aw = lift<W>(a), step = ref::from_rotation_vector(ldexp(W(1), -k) * unit_vec(lift<W>(n)));
            const quat<W> bw = ref::hamilton(aw, step);
            b = gen::to_input(quat_in{static_cast<double>(bw.w), static_cast<double>(bw.x), static_cast<double>(bw.y), static_cast<double>(bw.z)});
        }
        const double t = *gen::fraction().as("t");
        const quat<W> s = widen<W>(ops.slerp(lift<R>(a), lift<R>(b), R(t)));
        const quat<W> aw = unit(lift<W>(a)), bw = unit(lift<W>(b));
        const W u = ops.u(), theta = rotation_angle_between(aw, bw), tol = (B("slerp") + W(11) * W(t)) * u;
        require_within("angle(a, slerp(a, b, t)) against t theta", abs_w(W(rotation_angle_between(aw, s) - W(t) * theta)), tol, u,
                       "(B_s + 11 t) u", show(s));
        require_within("angle(slerp(a, b, t), b) against (1 - t) theta",
                       abs_w(W(rotation_angle_between(s, bw) - (W(1) - W(t)) * theta)), tol, u, "(B_s + 11 t) u", show(s));
    }

    /// slerp(a, -b, t) is the rotation of slerp(a, b, t) (the shorter arc does not
    /// depend on b's sign): 2 (B_s + 11 |t|) u. Where a and b are orthogonal as
    /// 4-vectors both arcs are equally short (the vectors' EitherArcAtOrthogonal):
    /// the sign of a.b decides, and an implementation computes it within a few u,
    /// so for |a.b| <= 2^13 v |a||b| either arc is accepted (the case is classified;
    /// v the input format's unit roundoff: 2^-40 in binary64).
    static void slerp_ignores_sign(const Ops& ops) {
        const auto a = *gen::rotation().as("a"), b = *gen::rotation().as("b");
        const double t = *gen::fraction().as("t");
        const bool ambiguous = abs_w(W(ref::dot4(unit(lift<W>(a)), unit(lift<W>(b))))) <= W(8192) * W(gen::input_u());
        RC_CLASSIFY(ambiguous, "orthogonal inputs: either arc");
        if (ambiguous) return;
        const auto A = lift<R>(a), Bq = lift<R>(b), NB = lift<R>(quat_in{-b.w, -b.x, -b.y, -b.z});
        const quat<W> s1 = widen<W>(ops.slerp(A, Bq, R(t))), s2 = widen<W>(ops.slerp(A, NB, R(t)));
        const W u = ops.u();
        require_within("slerp(a, -b, t) against slerp(a, b, t)", rotation_angle_between(s1, s2), W(2) * (B("slerp") + W(11) * W(t)) * u, u,
                       "2 (B_s + 11 t) u", show(s1) + " vs " + show(s2));
    }

    static void add_to(std::vector<law<Ops>>& v) {
        const std::string g = "rotation";
        v.push_back(make_law<Ops>("rotate_matches_matrix", g, {"rotate", "to_matrix"}, 1, "rotate(q, v) = to_matrix(q) v", rotate_matches_matrix));
        v.push_back(make_law<Ops>("rotation_composition", g, {"rotate", "product"}, 1, "rotating by a product = rotating twice, in the convention's order", rotation_composition));
        v.push_back(make_law<Ops>("rotation_ignores_norm", g, {"rotate"}, 1, "rotate and to_matrix of l q equal those of q (non-unit input)", rotation_ignores_norm));
        v.push_back(make_law<Ops>("axis_angle_round_trip", g, {"from_axis_angle", "to_axis_angle"}, 1, "to_axis_angle(from_axis_angle(n, a)) is the rotation (n, a), angle in [0, pi]", axis_angle_round_trip));
        v.push_back(make_law<Ops>("exp_log_round_trip", g, {"exp", "log"}, 1, "exp(log q) = q", exp_log_round_trip));
        v.push_back(make_law<Ops>("log_exp_round_trip", g, {"exp", "log"}, 1, "log(exp x) = x for |vec x| <= 1.5", log_exp_round_trip));
        v.push_back(make_law<Ops>("rotation_vector_round_trip", g, {"from_rotation_vector", "to_rotation_vector"}, 1, "to_rotation_vector(from_rotation_vector(r)) = r, |r| < 2", rotation_vector_round_trip));
        v.push_back(make_law<Ops>("slerp_endpoints", g, {"slerp"}, 1, "slerp(a, b, 0) = a, slerp(a, b, 1) = b", slerp_endpoints));
        v.push_back(make_law<Ops>("slerp_constant_speed_on_shorter_arc", g, {"slerp"}, 1, "slerp(a, b, t) is t theta from a and (1 - t) theta from b", slerp_constant_speed_on_shorter_arc));
        v.push_back(make_law<Ops>("slerp_ignores_sign", g, {"slerp"}, 1, "slerp(a, -b, t) = slerp(a, b, t) as rotations", slerp_ignores_sign));
    }
};

}  // namespace quatref::prop::laws

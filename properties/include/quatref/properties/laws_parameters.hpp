// quatref properties — the other attitude parameterizations
// (reference/CONVENTIONS.md sections 13-14): Euler angles in every sequence
// the implementation offers, Rodrigues and modified Rodrigues parameters.
//
// Facts the tolerances use (section 13):
//  * R_i(a + e) = R_i(a) R_i(e): an error e in one angle turns the rotation by
//    |e|, so angles within (e_a, e_b, e_c) make a rotation within
//    e_a + e_b + e_c of the exact one.
//  * Conversely, a rotation perturbed by d moves the angles by at most
//    2 d kappa (first order; kappa = 1/|cos b| Tait-Bryan, 1/|sin b| proper):
//    da = (R_ll dR_jl - R_jl dR_ll) / cos^2 b with |dR| <= d entrywise and
//    R_jl^2 + R_ll^2 = cos^2 b; b moves by at most d. The laws check angles
//    only where kappa <= 2^20, where the second-order terms (kappa^2 d^2 <=
//    2^40 (2^7 u)^2) are below 2^-40 u and are covered by a factor 1 + 2^-10.
//  * theta = 2 atan|g| (Gibbs) and theta = 4 atan|p| (MRP): a rotation error d
//    moves g by at most (1 + |g|^2) d / 2 and p by (1 + |p|^2) d / 4; an
//    error dg turns the rotation by at most 2 |dg| / (1 + |g|^2).
#pragma once

#include "check.hpp"
#include "generators.hpp"
#include "law.hpp"

#include <quatref/reference/euler.hpp>
#include <quatref/reference/parameters.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace quatref::prop::laws {

template <class Ops>
struct parameters : law_base<Ops> {
    using base = law_base<Ops>;
    using typename base::R;
    using typename base::W;
    using base::B, base::pi, base::sqrt_w;

    /// The sequences (by name) whose `prefix` operation the implementation has.
    static std::vector<std::string> offered(const Ops& ops, const char* prefix) {
        std::vector<std::string> r;
        for (const ref::euler_sequence& s : ref::all_euler_sequences())
            if (ops.has(prefix + ref::name_of(s))) r.push_back(ref::name_of(s));
        return r;
    }
    static W mod_2pi_diff(const W& a, const W& b) {
        using std::fmod;
        const W two_pi = W(2) * pi();
        const W r = fmod(abs_w(W(a - b)), two_pi);
        return min_w(r, W(two_pi - r));
    }
    /// The largest angle error, the first and third modulo 2 pi.
    static W angle_diff(const vec3<W>& a, const vec3<W>& b) {
        return max_w(max_w(mod_2pi_diff(a.x, b.x), abs_w(W(a.y - b.y))), mod_2pi_diff(a.z, b.z));
    }
    /// kappa of angles e in sequence s: 1/|cos b| or 1/|sin b| (infinite at lock).
    static W kappa(const ref::euler_sequence& s, const vec3<W>& e) {
        using std::cos;
        using std::sin;
        const W c = abs_w(s.proper() ? W(sin(e.y)) : W(cos(e.y)));
        return c == W(0) ? W(1) / W(0) : W(1) / c;
    }
    /// How far e lies outside the canonical ranges (closed).
    static W range_excess(const ref::euler_sequence& s, const vec3<W>& e) {
        const W p = pi();
        W x = max_w(max_w(W(0), W(abs_w(e.x) - p)), W(abs_w(e.z) - p));
        if (s.proper()) return max_w(max_w(x, W(-e.y)), W(e.y - p));
        return max_w(x, W(abs_w(e.y) - p / W(2)));
    }
    /// Angles drawn for s: a, c uniform in (-pi, pi); b uniform in its range,
    /// or within 2^-k (1 + f) of a gimbal lock (k in [1, 40]), or the double
    /// nearest the lock; all rounded to the input format.
    static vec_in angles_for(const ref::euler_sequence& s) {
        const double p = boost::math::constants::pi<double>();
        const double fa = *gen::fraction().as("fa"), fc = *gen::fraction().as("fc"), fb = *gen::fraction().as("fb");
        const int kind = *rc::gen::inRange(0, 3).as("b kind: uniform, near lock, at lock");
        const bool upper = *rc::gen::arbitrary<bool>().as("lock: upper (pi/2 or 0) or lower (-pi/2 or pi)");
        const int k = *rc::gen::inRange(1, 41).as("k");
        const double lock = s.proper() ? (upper ? 0 : p) : (upper ? p / 2 : -p / 2);
        const double inward = s.proper() ? (upper ? 1 : -1) : (upper ? -1 : 1);
        double b = s.proper() ? p * fb : p * (fb - 0.5);
        if (kind == 1) b = lock + inward * std::ldexp(1 + fb, -k);
        if (kind == 2) b = lock;
        return gen::to_input(vec_in{p * (2 * fa - 1), b, p * (2 * fc - 1)});
    }

    /// to_euler(from_euler(a)) makes the rotation of a within (B_f + B_t) u
    /// (each budget's rotation term; the input a is exact), lies in the
    /// canonical ranges within B_t u, and where kappa <= 2^20 equals a within
    /// kappa (2 B_f + B_t) u (1 + 2^-10): from_euler's rotation error moves the
    /// exact angles of its result by 2 kappa B_f u, to_euler's angle term is
    /// within kappa B_t u of those.
    static void euler_round_trip(const Ops& ops) {
        const auto seqs = offered(ops, "to_euler_");
        std::vector<std::string> both;
        for (const auto& n : seqs)
            if (ops.has("from_euler_" + n)) both.push_back(n);
        RC_PRE(!both.empty());
        const std::string name = *rc::gen::elementOf(both).as("sequence");
        const ref::euler_sequence s = ref::parse_euler_sequence(name);
        const vec_in a = angles_for(s);
        const vec3<W> aw = lift<W>(a);
        const vec3<W> e = widen<W>(ops.to_euler(name, ops.from_euler(name, lift<R>(a))));
        const W u = ops.u(), bf = B(("from_euler_" + name).c_str()), bt = B(("to_euler_" + name).c_str());
        const W rot = rotation_angle_between(ref::from_euler(s, e), ref::from_euler(s, aw));
        require_within("rotation of to_euler(from_euler(a)) against that of a", rot, (bf + bt) * u + ops.underflow(), u,
                       "(B_f + B_t) u", name + ": " + show(e));
        require_within("range excess of to_euler(from_euler(a))", range_excess(s, e), bt * u, u, "B_t u", name + ": " + show(e));
        const W kap = kappa(s, aw);
        if (kap <= W(1 << 20))
            require_within("to_euler(from_euler(a)) against a", angle_diff(e, aw),
                           kap * (W(2) * bf + bt) * u * (W(1) + W(1) / W(1024)), u, "kappa (2 B_f + B_t) u (1 + 2^-10)",
                           name + ": " + show(e));
    }

    /// Extrinsic (i, j, k) with (a, b, c) is intrinsic (k, j, i) with (c, b, a):
    /// the two from_euler make the same rotation within 2 B_f u; where kappa <=
    /// 2^20 the two to_euler of one q agree, reversed, within 2 kappa B_t u (1 +
    /// 2^-10) (each within kappa B_t u of q's exact angles, which are the same).
    static void euler_intrinsic_is_reversed_extrinsic(const Ops& ops) {
        std::vector<std::string> pairs;
        for (const ref::euler_sequence& s : ref::all_euler_sequences()) {
            if (!s.extrinsic) continue;
            const std::string e = ref::name_of(s), i = ref::name_of(s.reversed());
            if ((ops.has("from_euler_" + e) && ops.has("from_euler_" + i)) || (ops.has("to_euler_" + e) && ops.has("to_euler_" + i)))
                pairs.push_back(e);
        }
        RC_PRE(!pairs.empty());
        const std::string en = *rc::gen::elementOf(pairs).as("extrinsic sequence");
        const ref::euler_sequence es = ref::parse_euler_sequence(en), is = es.reversed();
        const std::string in = ref::name_of(is);
        const vec_in a = angles_for(es);
        const W u = ops.u();
        if (ops.has("from_euler_" + en) && ops.has("from_euler_" + in)) {
            const quat<W> qe = widen<W>(ops.from_euler(en, lift<R>(a)));
            const quat<W> qi = widen<W>(ops.from_euler(in, lift<R>(vec_in{a.z, a.y, a.x})));
            const W bf = max_w(B(("from_euler_" + en).c_str()), B(("from_euler_" + in).c_str()));
            require_within("from_euler(" + en + ", (a, b, c)) against from_euler(" + in + ", (c, b, a))",
                           rotation_angle_between(qe, qi), W(2) * bf * u + ops.underflow(), u, "2 B_f u", show(qe) + " vs " + show(qi));
        }
        if (ops.has("to_euler_" + en) && ops.has("to_euler_" + in)) {
            const quat_in q = *gen::rotation().as("q");
            const vec3<W> e = widen<W>(ops.to_euler(en, lift<R>(q)));
            const vec3<W> i = widen<W>(ops.to_euler(in, lift<R>(q)));
            const W kap = kappa(es, ref::to_euler(es, lift<W>(q)));
            const W bt = max_w(B(("to_euler_" + en).c_str()), B(("to_euler_" + in).c_str()));
            if (kap <= W(1 << 20))
                require_within("to_euler(" + en + ", q) against to_euler(" + in + ", q) reversed", angle_diff(e, {i.z, i.y, i.x}),
                               W(2) * kap * bt * u * (W(1) + W(1) / W(1024)), u, "2 kappa B_t u (1 + 2^-10)",
                               show(e) + " vs " + show(i));
        }
    }

    /// Continuity: turning q by d = 2^-k (k in [20, 40]) about any axis moves
    /// to_euler's angles by at most 2 kappa d (first order) plus both results'
    /// errors 2 kappa B_t u, modulo 2 pi for a and c (the wrap at pi is not a
    /// jump), checked where kappa <= 2^10 (so 2 kappa d <= 2^-9 and the second-
    /// order terms (2 kappa d)^2 stay below the factor 1 + 2^-8); an
    /// implementation that switches between the two solutions (a + pi, pi - b,
    /// c + pi) or leaves the ranges on some branch jumps by about pi.
    static void euler_continuity(const Ops& ops) {
        const auto seqs = offered(ops, "to_euler_");
        RC_PRE(!seqs.empty());
        const std::string name = *rc::gen::elementOf(seqs).as("sequence");
        const ref::euler_sequence s = ref::parse_euler_sequence(name);
        const quat_in q = *gen::uniform_unit_quaternion().as("q");
        const vec_in n = *gen::vector(0, 0).as("turn axis");
        const int k = *rc::gen::inRange(20, 41).as("turn 2^-k");
        // q2 = q (.) exp(d n / 2 |n|) in the wide type, rounded to the input format.
        const quat<W> qw = lift<W>(q);
        const vec3<W> nw = lift<W>(n);
        const W d = ldexp(W(1), -k);
        const quat<W> step = ref::exp(quat<W>::pure((d / (W(2) * ref::length(nw))) * nw));
        const quat<W> q2w = ref::hamilton(qw, step);
        const quat_in q2 = gen::to_input(quat_in{static_cast<double>(q2w.w), static_cast<double>(q2w.x),
                                                 static_cast<double>(q2w.y), static_cast<double>(q2w.z)});
        const W kap = kappa(s, ref::to_euler(s, qw));
        RC_PRE(kap <= W(1 << 10));
        const vec3<W> e1 = widen<W>(ops.to_euler(name, lift<R>(q))), e2 = widen<W>(ops.to_euler(name, lift<R>(q2)));
        const W u = ops.u(), bt = B(("to_euler_" + name).c_str());
        // d, plus q2's rounding to the input format (4 input_u as a rotation).
        const W moved = d + W(4) * W(gen::input_u());
        require_within("to_euler of q and of q turned by 2^-" + std::to_string(k), angle_diff(e1, e2),
                       W(2) * kap * (moved + bt * u) * (W(1) + W(1) / W(256)), u, "2 kappa (d + 4 v + B_t u) (1 + 2^-8)",
                       name + ": " + show(e1) + " vs " + show(e2));
    }

    /// quatref's documented rule (CONVENTIONS.md §13): at exact gimbal lock the
    /// third angle is exactly 0, b is the lock angle within B_t u, and the
    /// angles make q's rotation within B_t u. (A library may document another
    /// split: failing this law alone is a convention difference, not an error.)
    static void euler_gimbal_lock_third_angle_zero(const Ops& ops) {
        const auto seqs = offered(ops, "to_euler_");
        RC_PRE(!seqs.empty());
        const std::string name = *rc::gen::elementOf(seqs).as("sequence");
        const ref::euler_sequence seq = ref::parse_euler_sequence(name);
        const ref::euler_sequence s = seq.extrinsic ? seq.reversed() : seq;
        const quat_in base = *gen::quaternion(-200, 200, 0).as("free pair from (w, x)");
        const bool upper = *rc::gen::arbitrary<bool>().as("upper lock");
        // The exact lock of CONVENTIONS.md §13: Tait-Bryan q0 = +-qj, qi = +-ql';
        // proper qj = ql = 0 (b = 0) or q0 = qi = 0 (b = pi). Negation and
        // copying are exact, so the lock survives the input format.
        double c[4] = {0, 0, 0, 0};
        const double sg = s.parity();
        const double x = base.w, y = base.x;
        if (s.proper()) {
            if (upper) c[0] = x, c[s.i + 1] = y;
            else c[s.j + 1] = x, c[s.other() + 1] = sg * y;
        } else {
            const double kk = upper ? 1 : -1;
            c[0] = x, c[s.j + 1] = kk * x, c[s.i + 1] = y, c[s.other() + 1] = sg * kk * y;
        }
        RC_PRE(x != 0 || y != 0);
        const quat_in q{c[0], c[1], c[2], c[3]};
        const vec3<W> e = widen<W>(ops.to_euler(name, lift<R>(q)));
        const W u = ops.u(), bt = B(("to_euler_" + name).c_str());
        require(e.z == W(0), name + ": at gimbal lock the third angle must be 0 (CONVENTIONS.md section 13), got " + show(e));
        const W lock = s.proper() ? (upper ? W(0) : pi()) : (upper ? pi() / W(2) : -pi() / W(2));
        require_within("the middle angle at gimbal lock", abs_w(W(e.y - lock)), bt * u, u, "B_t u", name + ": " + show(e));
        require_within("rotation of the angles at gimbal lock against q's",
                       rotation_angle_between(ref::from_euler(seq, e), lift<W>(q)), bt * u + ops.underflow(), u, "B_t u",
                       name + ": " + show(e));
    }

    /// matrix_to_euler(to_matrix(q)) makes q's rotation: to_matrix within B_m u
    /// per entry (Frobenius 3 B_m u), which moves the nearest rotation by at most
    /// 2 ||dM||_F / (sigma_min + sigma_min') <= 3 B_m u (1 + 2^-40) in Frobenius
    /// norm (Li 1995), i.e. by (pi / (2 sqrt 2)) 3 B_m u < 3.34 B_m u in angle; the
    /// computed matrix is non-orthogonal by d = ||M^T M - I||_F, so matrix_to_euler
    /// is held to its budget B_me + d/u (vectors/README.md). A passive
    /// convention's matrix is transposed exactly first (matrix_to_euler takes R).
    static void euler_from_matrix_agrees(const Ops& ops) {
        const auto seqs = offered(ops, "matrix_to_euler_");
        RC_PRE(!seqs.empty());
        const std::string name = *rc::gen::elementOf(seqs).as("sequence");
        const ref::euler_sequence s = ref::parse_euler_sequence(name);
        const quat_in q = *gen::rotation().as("q");
        mat3<R> m = ops.to_matrix(lift<R>(q));
        if (ops.convention().sense == "passive") m = ref::transpose(m);
        const vec3<W> e = widen<W>(ops.matrix_to_euler(name, m));
        const W u = ops.u(), d = orthogonality_defect(widen<W>(m));
        const W tol = (B(("matrix_to_euler_" + name).c_str()) + W(334) / W(100) * B("to_matrix")) * u + d + ops.underflow();
        require_within("rotation of matrix_to_euler(to_matrix(q)) against q's", rotation_angle_between(ref::from_euler(s, e), lift<W>(q)),
                       tol, u, "(B_me + 3.34 B_m) u + d", name + ": " + show(e));
    }

    /// to_rodrigues(from_rodrigues(g)) = g: from_rodrigues's rotation error
    /// B_fr u moves the exact parameters by (1 + |g|^2) B_fr u / 2 (with the
    /// norm error, which g = v/q0 ignores); to_rodrigues adds B_tr u |g|.
    static void rodrigues_round_trip(const Ops& ops) {
        const vec_in g = *gen::vector(-20, 20).as("g");
        const vec3<W> gw = lift<W>(g);
        const vec3<W> back = widen<W>(ops.to_rodrigues(ops.from_rodrigues(lift<R>(g))));
        const W u = ops.u(), n = ref::length(gw);
        const W tol = ((W(1) + n * n) * B("from_rodrigues") / W(2) + B("to_rodrigues") * n) * u * (W(1) + W(1) / W(1024));
        require_within("to_rodrigues(from_rodrigues(g)) against g", max_diff(back, gw), tol, u,
                       "((1 + |g|^2) B_fr / 2 + B_tr |g|) u (1 + 2^-10)", show(back));
    }

    /// compose_rodrigues(g2, g1) is "first g1, then g2": its rotation is that of
    /// the product of from_rodrigues(g2) and from_rodrigues(g1) in the
    /// convention's order. compose within B_c u S per component (sqrt3 B_c u S
    /// in 2-norm) turns by 2 sqrt3 B_c u S / (1 + |g|^2);
    /// from_rodrigues B_fr u (three times), the product 2 B_p u in 2-norm, i.e.
    /// 4 B_p u of turn.
    static void rodrigues_composition_is_product(const Ops& ops) {
        const vec_in g1 = *gen::vector(-10, 10).as("g1"), g2 = *gen::vector(-10, 10).as("g2");
        const vec3<W> a = lift<W>(g1), b = lift<W>(g2);
        const W d = abs_w(W(W(1) - ref::dot(b, a)));
        RC_PRE(d >= W(1) / W(1 << 20));  // away from the composition's singularity (a half turn)
        const auto c = ops.convention();
        const bool hamilton_order = (c.product == "hamilton");
        const quat<R> q1 = ops.from_rodrigues(lift<R>(g1)), q2 = ops.from_rodrigues(lift<R>(g2));
        const quat<W> prod = widen<W>(hamilton_order ? ops.product(q2, q1) : ops.product(q1, q2));
        const vec3<W> g = widen<W>(ops.compose_rodrigues(lift<R>(g2), lift<R>(g1)));
        const quat<W> via = ref::from_rodrigues(g);
        const W u = ops.u(), n1 = ref::length(a), n2 = ref::length(b), ng = ref::length(g);
        const W S = (n1 + n2 + n1 * n2 + ng * (W(1) + n1 * n2)) / d;
        const W tol = (W(2) * sqrt_w(W(3)) * B("compose_rodrigues") * S / (W(1) + ng * ng) + W(2) * B("from_rodrigues") +
                       W(4) * B("product")) * u *
                      (W(1) + W(1) / W(1024));
        require_within("rotation of compose_rodrigues(g2, g1) against from_rodrigues(g2) . from_rodrigues(g1)",
                       rotation_angle_between(via, prod), tol + ops.underflow(), u, "(2 sqrt3 B_c S / (1 + |g|^2) + 2 B_fr + 4 B_p) u",
                       show(g) + " vs " + show(prod));
    }

    /// to_mrp(from_mrp(p)) for |p| <= 1 is p (or, within B_fm u of |p| = 1,
    /// its shadow): from_mrp's rotation error B_fm u moves p by (1 + |p|^2)
    /// B_fm u / 4 <= B_fm u / 2; to_mrp adds B_tm u.
    static void mrp_round_trip(const Ops& ops) {
        const vec_in dir = *gen::vector(-30, 0).as("p");
        const vec3<W> pw = lift<W>(dir);
        RC_PRE(ref::dot(pw, pw) <= W(1));
        const vec3<W> back = widen<W>(ops.to_mrp(ops.from_mrp(lift<R>(dir))));
        const W u = ops.u(), p2 = ref::dot(pw, pw);
        vec3<W> shadow = pw;
        if (p2 > W(0)) shadow = (W(-1) / p2) * pw;
        const W err = min_w(max_diff(back, pw), max_diff(back, shadow));
        require_within("to_mrp(from_mrp(p)) against p (or its shadow)", err,
                       (B("from_mrp") / W(2) + B("to_mrp")) * u * (W(1) + W(1) / W(1024)), u, "(B_fm / 2 + B_tm) u", show(back));
    }

    /// The shadow set p_s = -p/|p|^2 is the same rotation: from_mrp(p_s) and
    /// from_mrp(p) within 2 B_fm u plus p_s's own error (B_s ulps, at most
    /// 2 B_s u relative, which turns the rotation by at most 4 B_s u); and
    /// mrp_shadow is an involution: a relative error e of its input becomes at
    /// most 3e (|p|^2 moves by 2e), so 3 x 2 B_s u + 2 B_s u = 8 B_s u relative.
    static void mrp_shadow_identity(const Ops& ops) {
        const vec_in p = *gen::vector(-30, 30).as("p");
        const vec3<R> pr = lift<R>(p);
        const vec3<R> ps = ops.mrp_shadow(pr);
        const W u = ops.u(), bs = B("mrp_shadow");
        const quat<W> a = widen<W>(ops.from_mrp(ps)), b = widen<W>(ops.from_mrp(pr));
        require_within("rotation of from_mrp(mrp_shadow(p)) against from_mrp(p)", rotation_angle_between(a, b),
                       (W(2) * B("from_mrp") + W(4) * bs) * u + ops.underflow(), u, "(2 B_fm + 4 B_s) u", show(a) + " vs " + show(b));
        const vec3<W> back = widen<W>(ops.mrp_shadow(ps)), pw = lift<W>(p);
        require_within("mrp_shadow(mrp_shadow(p)) against p", max_diff(back, pw),
                       W(8) * bs * u * ref::length(pw) * (W(1) + W(1) / W(1024)) + ops.underflow() * ref::length(pw), u,
                       "8 B_s u |p| (1 + 2^-10)", show(back));
    }

    /// The rates are the time derivatives of the parameters' definitions
    /// (CONVENTIONS.md §14: g = v/q0, p = v/(1 + q0)) along the kinematics
    /// q' = 1/2 q (.) [0, w] (§9), taken here by the quotient rule in the wide
    /// type from q = from_mrp(x) or from_rodrigues(x) (exact to the wide type's
    /// precision): independent of §14's rate formulas. The wide type's own
    /// rounding (a few units of 2^-190 relative for subjects, 2^-390 for the
    /// reference at 2^-201) is below 2^-30 u scale: tolerance (B + 2^-30) u scale.
    template <bool Modified>
    static void rate_is_derivative(const Ops& ops) {
        const vec_in x = *gen::vector(-20, 6).as(Modified ? "p" : "g");
        const vec_in w = *gen::angular_rate(-20, 4).as("w");
        const vec3<W> xw = lift<W>(x), ww = lift<W>(w);
        const quat<W> q = Modified ? ref::from_mrp(xw) : ref::from_rodrigues(xw);
        const quat<W> qd = ref::scale(W(1) / W(2), ref::hamilton(q, quat<W>::pure(ww)));
        // d/dt (v / d(q0)) = v' / d - v d' / d^2 with d = q0 (Gibbs) or 1 + q0 (MRP), d' = q0'.
        const W d = Modified ? W(1) + q.w : q.w;
        const vec3<W> want = (W(1) / d) * qd.vec() - (qd.w / (d * d)) * q.vec();
        const vec3<W> got =
            widen<W>(Modified ? ops.mrp_rate(lift<R>(x), lift<R>(w)) : ops.rodrigues_rate(lift<R>(x), lift<R>(w)));
        const W u = ops.u(), n = ref::length(xw);
        const W scale = (W(1) + n) * (W(1) + n) * ref::length(ww) / (Modified ? W(4) : W(2));
        const char* op = Modified ? "mrp_rate" : "rodrigues_rate";
        require_within(std::string(op) + " against the derivative of the parameters along q' = 1/2 q (.) [0, w]",
                       max_diff(got, want), (B(op) + ldexp(W(1), -30)) * u * scale + ops.underflow() * scale, u,
                       std::string("(B + 2^-30) u scale, scale = (1 + |x|)^2 |w| / ") + (Modified ? "4" : "2"),
                       show(got) + " vs " + show(want));
    }

    static void add_to(std::vector<law<Ops>>& v) {
        const std::string e = "euler", p = "parameters";
        v.push_back(make_law<Ops>("euler_round_trip", e, {"to_euler_*", "from_euler_*"}, 1,
                                  "to_euler(from_euler(a)) = a (rotation, ranges, angles where kappa <= 2^20), every sequence offered",
                                  euler_round_trip));
        v.push_back(make_law<Ops>("euler_intrinsic_is_reversed_extrinsic", e, {"to_euler_*"}, 1,
                                  "extrinsic (i, j, k) with (a, b, c) = intrinsic (k, j, i) with (c, b, a)",
                                  euler_intrinsic_is_reversed_extrinsic));
        v.push_back(make_law<Ops>("euler_continuity", e, {"to_euler_*"}, 2,
                                  "a small turn moves the angles by at most 2 kappa d (modulo 2 pi): no jumps inside the ranges",
                                  euler_continuity));
        v.push_back(make_law<Ops>("euler_gimbal_lock_third_angle_zero", e, {"to_euler_*"}, 1,
                                  "at exact gimbal lock the third angle is 0 (quatref's documented rule; a convention)",
                                  euler_gimbal_lock_third_angle_zero));
        v.push_back(make_law<Ops>("euler_from_matrix_agrees", e, {"matrix_to_euler_*", "to_matrix"}, 1,
                                  "matrix_to_euler(to_matrix(q)) makes q's rotation", euler_from_matrix_agrees));
        v.push_back(make_law<Ops>("rodrigues_round_trip", p, {"to_rodrigues", "from_rodrigues"}, 1,
                                  "to_rodrigues(from_rodrigues(g)) = g", rodrigues_round_trip));
        v.push_back(make_law<Ops>("rodrigues_composition_is_product", p, {"compose_rodrigues", "from_rodrigues", "product"}, 1,
                                  "compose_rodrigues(g2, g1) turns as the product of the two rotations", rodrigues_composition_is_product));
        v.push_back(make_law<Ops>("mrp_round_trip", p, {"to_mrp", "from_mrp"}, 1, "to_mrp(from_mrp(p)) = p for |p| <= 1",
                                  mrp_round_trip));
        v.push_back(make_law<Ops>("mrp_shadow_identity", p, {"mrp_shadow", "from_mrp"}, 1,
                                  "the shadow set is the same rotation, and shadowing twice is the identity", mrp_shadow_identity));
        v.push_back(make_law<Ops>("rodrigues_rate_is_derivative", p, {"rodrigues_rate"}, 2,
                                  "rodrigues_rate = d/dt of v/q0 along q' = 1/2 q (.) [0, w]", rate_is_derivative<false>));
        v.push_back(make_law<Ops>("mrp_rate_is_derivative", p, {"mrp_rate"}, 2,
                                  "mrp_rate = d/dt of v/(1 + q0) along q' = 1/2 q (.) [0, w]", rate_is_derivative<true>));
    }
};

}  // namespace quatref::prop::laws

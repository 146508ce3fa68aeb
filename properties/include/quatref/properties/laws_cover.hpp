// quatref properties — the double cover (q and -q are one rotation), matrix
// round trips, Shepperd's method (eqs. 21-22) at its branch boundaries and
// under perturbation, and the error quaternion (eq. 23).
//
// Matrix facts the tolerances use: for a matrix M with d = ||M^T M - I||_F,
// its nearest rotation U has ||M - U||_2 <= d (M = U P, ||P - I|| <=
// ||P^2 - I|| / (1 + sigma_min)); for rotations U, R at angle delta,
// ||U - R||_F = 2 sqrt(2) sin(delta/2), so delta <= (pi / (2 sqrt 2)) ||U - R||_F;
// the polar factor moves by ||U(M) - U(M')||_F <= 2 ||M - M'||_F /
// (sigma_min(M) + sigma_min(M')) (R.-C. Li, 1995); entries of a rotation
// differ by at most the angle between the rotations.
#pragma once

#include "check.hpp"
#include "generators.hpp"
#include "law.hpp"

namespace quatref::prop::laws {

template <class Ops>
struct cover : law_base<Ops> {
    using base = law_base<Ops>;
    using typename base::R;
    using typename base::W;
    using base::B, base::pi, base::sqrt_w;
    static quat<R> neg(const quat_in& q) { return lift<R>(quat_in{-q.w, -q.x, -q.y, -q.z}); }
    /// The quaternion whose matrix in the convention's sense is R(q) (the generators'
    /// matrices are active): q itself, or q* for a passive A = R^T.
    static quat<W> of_active_matrix(const Ops& ops, const quat_in& q) {
        const quat<W> u = ref::normalize(lift<W>(q));
        return ops.convention().sense == "passive" ? ref::conjugate(u) : u;
    }

    /// to_matrix(-q) = to_matrix(q): 2 B_m u per entry (any non-zero q).
    static void double_cover_matrix(const Ops& ops) {
        const auto q = *rc::gen::oneOf(gen::rotation(), gen::quaternion(-400, 400, 40)).as("q");
        const mat3<W> a = widen<W>(ops.to_matrix(lift<R>(q))), b = widen<W>(ops.to_matrix(neg(q)));
        const W u = ops.u();
        require_within("to_matrix(-q) against to_matrix(q)", max_diff(a, b), W(2) * B("to_matrix") * u + ops.underflow(), u, "2 B_m u",
                       show(a) + " vs " + show(b));
    }

    /// rotate(-q, v) = rotate(q, v): 2 B_r u |v|.
    static void double_cover_rotate(const Ops& ops) {
        const auto q = *rc::gen::oneOf(gen::rotation(), gen::quaternion(-400, 400, 40)).as("q");
        const auto v = *gen::vector(-400, 400).as("v");
        const vec3<W> a = widen<W>(ops.rotate(lift<R>(q), lift<R>(v))), b = widen<W>(ops.rotate(neg(q), lift<R>(v)));
        const W u = ops.u(), s = ref::length(lift<W>(v));
        require_within("rotate(-q, v) against rotate(q, v)", max_diff(a, b), W(2) * B("rotate") * u * s + ops.underflow() * s, u,
                       "2 B_r u |v|", show(a) + " vs " + show(b));
    }

    /// error_quaternion(-q, qd) and error_quaternion(q, -qd) are -error_quaternion(q, qd):
    /// the same rotation, 2 B_e u |q|/|qd| per component up to sign.
    static void double_cover_error_quaternion(const Ops& ops) {
        const auto q = *gen::quaternion(-200, 200, 40).as("q"), qd = *gen::quaternion(-200, 200, 40).as("qd");
        const quat<W> e = widen<W>(ops.error_quaternion(lift<R>(q), lift<R>(qd)));
        const quat<W> e1 = widen<W>(ops.error_quaternion(neg(q), lift<R>(qd)));
        const quat<W> e2 = widen<W>(ops.error_quaternion(lift<R>(q), neg(qd)));
        const W u = ops.u(), s = ref::norm(lift<W>(q)) / ref::norm(lift<W>(qd));
        const W tol = W(2) * B("error_quaternion") * u * s + ops.underflow() * s;
        require_within("error_quaternion(-q, qd) against -error_quaternion(q, qd)", max_diff_up_to_sign(e1, e), tol, u, "2 B_e u |q|/|qd|",
                       show(e1) + " vs " + show(e));
        require_within("error_quaternion(q, -qd) against -error_quaternion(q, qd)", max_diff_up_to_sign(e2, e), tol, u, "2 B_e u |q|/|qd|",
                       show(e2) + " vs " + show(e));
    }

    /// to_matrix(from_matrix(M)) = M for a rounded rotation M (d = ||M^T M - I||_F):
    /// from_matrix within (B_f u + d) in angle of the nearest rotation U, which is
    /// within d of M per entry; to_matrix within B_m u: (B_f + B_m + 1) u + 2 d.
    static void matrix_round_trip(const Ops& ops) {
        const auto c = *rc::gen::oneOf(gen::shepperd_boundary_matrix(),
                                       rc::gen::map(gen::uniform_unit_quaternion(), [](quat_in q) {
                                           gen::matrix_case r;
                                           using Wg = ref::bin_real_t<60>;
                                           const auto m = ref::active_matrix(ref::normalize(lift<Wg>(q)));
                                           for (int i = 0; i < 3; ++i)
                                               for (int j = 0; j < 3; ++j) r.m.m[i][j] = static_cast<double>(m.m[i][j]);
                                           r.m = gen::to_input(r.m);
                                           r.q = q;
                                           return r;
                                       })).as("matrix");
        const mat3<W> m = lift<W>(c.m);
        const auto q = ops.from_matrix(lift<R>(c.m));
        const mat3<W> back = widen<W>(ops.to_matrix(q));
        const W u = ops.u(), d = orthogonality_defect(m);
        require_within("to_matrix(from_matrix(M)) against M", max_diff(back, m),
                       (B("from_matrix") + B("to_matrix") + W(1)) * u + W(2) * d, u, "(B_f + B_m + 1) u + 2 d", show(q) + " -> " + show(back));
    }

    /// from_matrix(to_matrix(q)) = +-q/|q| (rotation metric): to_matrix's entries
    /// within B_m u, so ||M - R||_F <= p = 3 B_m u, the nearest rotation within
    /// 2p / (2 - p) of R (Li), (pi / (2 sqrt 2)) 2p / (2 - p) in angle, from_matrix
    /// within B_f u + d: (B_f + 1) u + (pi / (2 sqrt 2)) 2p / (2 - p) + d, about
    /// (B_f + 3.34 B_m + 1) u + d.
    static void quaternion_round_trip(const Ops& ops) {
        const auto q = *rc::gen::oneOf(gen::rotation(), gen::quaternion(-400, 400, 40)).as("q");
        const auto m = ops.to_matrix(lift<R>(q));
        const quat<W> back = widen<W>(ops.from_matrix(m));
        const W u = ops.u(), d = orthogonality_defect(widen<W>(m));
        const W p = W(3) * B("to_matrix") * u, nearest = pi() / (W(2) * sqrt_w(W(2))) * W(2) * p / (W(2) - p);
        const quat<W> want = ref::normalize(lift<W>(q));
        require_within("from_matrix(to_matrix(q)) against +-q/|q|", rotation_error(back, want), (B("from_matrix") + W(1)) * u + nearest + d,
                       u, "(B_f + 3.34 B_m + 1) u + d", show(m) + " -> " + show(back));
    }

    /// At Shepperd's branch boundaries (two of |w|, |x|, |y|, |z| tied or k ulps
    /// apart as the largest), from_matrix(fl(R(q))) is unit and q's rotation:
    /// the matrix was rounded to the input format, ||fl(R) - R||_F <= 3 v (v = 2^-53;
    /// binary32: 2^-24, through double: (1 + 2^-30) of it), so its nearest rotation
    /// is within (pi/(2 sqrt 2)) 3 v (1 + 2^-29) <= 3.34 v of R in angle (this is the
    /// input's rounding, not the implementation's u); with the budget:
    /// (B_f + 1) u + 3.34 v + d.
    static void shepperd_boundaries(const Ops& ops) {
        const auto c = *gen::shepperd_boundary_matrix().as("c");
        RC_CLASSIFY(c.branch == 0, "tie with w");
        const quat<W> got = widen<W>(ops.from_matrix(lift<R>(c.m)));
        const W u = ops.u(), d = orthogonality_defect(lift<W>(c.m));
        require_within("from_matrix at a Shepperd boundary against q", rotation_error(got, of_active_matrix(ops, c.q)),
                       (B("from_matrix") + W(1)) * u + W(334) / W(100) * W(gen::input_u()) + d, u, "(B_f + 1) u + 3.34 v + d", show(got));
    }

    /// For M = R + E (||E||_F <= p, from 2^-52 to 3 * 2^-6) the error of
    /// from_matrix(M) against R's quaternion grows no faster than the perturbation,
    /// on every pivot branch: the nearest rotation is within 2p / (2 - p) of R
    /// (Li), i.e. (pi / (2 sqrt 2)) 2p / (2 - p) in angle; with the budget,
    /// B_f u + d + (pi / (2 sqrt 2)) 2p / (2 - p).
    static void shepperd_perturbed(const Ops& ops) {
        const auto c = *gen::perturbed_matrix().as("c");
        RC_CLASSIFY(c.branch == 0, "pivot w");
        const quat<W> got = widen<W>(ops.from_matrix(lift<R>(c.m)));
        const W u = ops.u(), d = orthogonality_defect(lift<W>(c.m)), p(c.perturbation);
        const W tol = B("from_matrix") * u + d + pi() / (W(2) * sqrt_w(W(2))) * W(2) * p / (W(2) - p);
        require_within("from_matrix(R + E) against R's quaternion (pivot " + std::to_string(c.branch) + ")",
                       rotation_error(got, of_active_matrix(ops, c.q)), tol, u, "B_f u + d + (pi/(2 sqrt 2)) 2p/(2 - p)", show(got));
    }

    /// error_quaternion(q, q) = error_quaternion(q, -q) = +-1: B_e u per component (scale |q|/|q| = 1).
    static void error_quaternion_identity(const Ops& ops) {
        const auto q = *gen::quaternion(-400, 400, 40).as("q");
        const quat<W> e = widen<W>(ops.error_quaternion(lift<R>(q), lift<R>(q)));
        const quat<W> f = widen<W>(ops.error_quaternion(lift<R>(q), neg(q)));
        const W u = ops.u(), tol = B("error_quaternion") * u + ops.underflow();
        require_within("error_quaternion(q, q) against +-1", max_diff_up_to_sign(e, quat<W>::identity()), tol, u, "B_e u", show(e));
        require_within("error_quaternion(q, -q) against +-1", max_diff_up_to_sign(f, quat<W>::identity()), tol, u, "B_e u", show(f));
    }

    /// The rotation angle of error_quaternion(q, qd) is the angle between q and qd:
    /// its components within B_e u |e| (2-norm 2 B_e u |e|, normalised twice that),
    /// which turns the rotation by at most pi * 4 B_e u: (4 pi B_e + 1) u.
    static void error_quaternion_angle(const Ops& ops) {
        const auto q = *gen::rotation().as("q"), qd = *gen::rotation().as("qd");
        const quat<W> e = widen<W>(ops.error_quaternion(lift<R>(q), lift<R>(qd)));
        const W u = ops.u();
        const W got = rotation_angle_between(quat<W>::identity(), e);
        const W want = rotation_angle_between(lift<W>(q), lift<W>(qd));
        require_within("angle of error_quaternion(q, qd) against the angle between q and qd", abs_w(W(got - want)),
                       (W(4) * pi() * B("error_quaternion") + W(1)) * u, u, "(4 pi B_e + 1) u", show(e));
    }

    static void add_to(std::vector<law<Ops>>& v) {
        v.push_back(make_law<Ops>("double_cover_matrix", "double_cover", {"to_matrix"}, 1, "to_matrix(-q) = to_matrix(q)", double_cover_matrix));
        v.push_back(make_law<Ops>("double_cover_rotate", "double_cover", {"rotate"}, 1, "rotate(-q, v) = rotate(q, v)", double_cover_rotate));
        v.push_back(make_law<Ops>("double_cover_error_quaternion", "double_cover", {"error_quaternion"}, 1, "error_quaternion(-q, qd) = -error_quaternion(q, qd)", double_cover_error_quaternion));
        v.push_back(make_law<Ops>("matrix_round_trip", "double_cover", {"to_matrix", "from_matrix"}, 1, "to_matrix(from_matrix(M)) = M", matrix_round_trip));
        v.push_back(make_law<Ops>("quaternion_round_trip", "double_cover", {"to_matrix", "from_matrix"}, 1, "from_matrix(to_matrix(q)) = +-q/|q|", quaternion_round_trip));
        v.push_back(make_law<Ops>("shepperd_boundaries", "shepperd", {"from_matrix"}, 1, "from_matrix at pivot ties is unit and right", shepperd_boundaries));
        v.push_back(make_law<Ops>("shepperd_perturbed", "shepperd", {"from_matrix"}, 1, "from_matrix(R + E): error grows no faster than ||E||", shepperd_perturbed));
        v.push_back(make_law<Ops>("error_quaternion_identity", "error_quaternion", {"error_quaternion"}, 1, "error_quaternion(q, +-q) = +-1", error_quaternion_identity));
        v.push_back(make_law<Ops>("error_quaternion_angle", "error_quaternion", {"error_quaternion"}, 1, "the angle of error_quaternion(q, qd) is the angle between q and qd", error_quaternion_angle));
    }
};

}  // namespace quatref::prop::laws

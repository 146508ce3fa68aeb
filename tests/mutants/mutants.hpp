// quatref mutants — deliberately broken adapters that the conformance gate
// (golden vectors + properties) must reject; tests/mutation_test.cpp runs
// both on each and says which caught it.
//
// Each mutant is a kindr-style static adapter derived from the adapter of
// quatref::fast (tools/subjects/fast_adapter.hpp): every operation but one is
// fast's, and that one is plain double code with ONE realistic bug — the kind
// people write (a sign typo, a transposed matrix, a missing limit, a formula
// copied from the design document's misprints in reference/ERRATA.md). A
// static member of the derived struct hides the base's, which is all
// static_subject<A> sees. Each mutant claims the convention it states with
// convention() (inherited: Hamilton, active, scalar-first).
#pragma once

#include <fast_adapter.hpp>
#include <quatref/vectors/subject.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace quatref::prop::mutants {

struct mutant {
    std::string name;    ///< unique; says what is broken
    std::string bug;     ///< the bug in one sentence
    std::string origin;  ///< where such code comes from (erratum number for the document's misprints)
    std::function<std::unique_ptr<vec::subject>()> make;
    /// Non-empty for a mutant the gate is known to miss: why (the test then
    /// checks that it still survives, so that a fixed gate is noticed).
    std::string known_survivor = {};
};

/// Every mutant, in the order of issue 5's list of bug classes.
const std::vector<mutant>& mutants();

namespace adapters {

using vec::axis_angle_d;
using vec::mat3_d;
using vec::quat_d;
using vec::vec3_d;
using base = vec::fast_subject::fast_adapter;
namespace f = quatref::fast;
namespace fs = vec::fast_subject;

/// Plain helpers for the broken operations (no scaling: the bugs are elsewhere).
inline double sq4(const quat_d& q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }
inline quat_d div(const quat_d& q, double s) { return {q.w / s, q.x / s, q.y / s, q.z / s}; }
inline quat_d canon(const quat_d& q) { return fs::out(f::detail::canonical(fs::in(q))); }

/// Shepperd's method on the nearest rotation R (fast::nearest_rotation also
/// refuses reflections, singular and non-finite matrices), with a selectable
/// pivot rule and pair formula, then normalised. The correct method takes the
/// largest of 4 q_i^2 and the sums R_ij + R_ji for the pairs (eq. 22 corrected).
enum class pivot { largest, smallest, trace_only };
inline quat_d shepperd(const mat3_d& m, pivot rule, bool printed_eq22) {
    const f::mat3 r = f::nearest_rotation(fs::in(m));
    // The document's eqs. 21-22 are written for the passive A = R^T.
    const auto A = [&](int i, int j) { return r.m[j][i]; };
    const double tr = A(0, 0) + A(1, 1) + A(2, 2);
    const double d[4] = {1 + tr, 1 - tr + 2 * A(0, 0), 1 - tr + 2 * A(1, 1), 1 - tr + 2 * A(2, 2)};
    int p = 0;
    if (rule != pivot::trace_only)
        for (int i = 1; i < 4; ++i)
            if (rule == pivot::largest ? d[i] > d[p] : d[i] < d[p]) p = i;
    const double qp = std::sqrt(d[p]) / 2, k = 4 * qp;
    const double f01 = A(1, 2) - A(2, 1), f02 = A(2, 0) - A(0, 2), f03 = A(0, 1) - A(1, 0);
    // Eq. 22 as printed (erratum E7): rows 4-6 repeat the differences of rows 1-3.
    const double f23 = printed_eq22 ? f01 : A(1, 2) + A(2, 1);
    const double f31 = printed_eq22 ? f02 : A(2, 0) + A(0, 2);
    const double f12 = printed_eq22 ? f03 : A(0, 1) + A(1, 0);
    quat_d q;
    switch (p) {
        case 0: q = {qp, f01 / k, f02 / k, f03 / k}; break;
        case 1: q = {f01 / k, qp, f12 / k, f31 / k}; break;
        case 2: q = {f02 / k, f12 / k, qp, f23 / k}; break;
        default: q = {f03 / k, f31 / k, f23 / k, qp}; break;
    }
    return canon(div(q, std::sqrt(sq4(q))));
}

// ---- 1, 2, 3: the product ----------------------------------------------------
struct product_sign_typo : base {
    static constexpr const char* name = "product-z-sign-typo";
    /// z = aw bz + ax by - ay bx + az bw, with the - written +.
    static quat_d product(const quat_d& a, const quat_d& b) {
        const quat_d r = base::product(a, b);
        return {r.w, r.x, r.y, (a.w * b.z + a.z * b.w) + (a.x * b.y + a.y * b.x)};
    }
};
struct product_swapped_xy : base {
    static constexpr const char* name = "product-x-y-swapped";
    static quat_d product(const quat_d& a, const quat_d& b) {
        const quat_d r = base::product(a, b);
        return {r.w, r.y, r.x, r.z};
    }
};
struct rotate_swapped_xy : base {
    static constexpr const char* name = "rotate-x-y-swapped";
    static vec3_d rotate(const quat_d& q, const vec3_d& v) {
        const vec3_d r = base::rotate(q, v);
        return {r.y, r.x, r.z};
    }
};
struct shuster_as_hamilton : base {
    static constexpr const char* name = "product-shuster-declared-hamilton";
    /// eq. 6, a (x) b = b (.) a, under a Hamilton label.
    static quat_d product(const quat_d& a, const quat_d& b) { return base::product(b, a); }
};

// ---- 4, 5, 6: matrices -------------------------------------------------------
struct to_matrix_transposed : base {
    static constexpr const char* name = "to_matrix-transposed-passive";
    static mat3_d to_matrix(const quat_d& q) {
        mat3_d m = base::to_matrix(q), t;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) t.m[i][j] = m.m[j][i];
        return t;
    }
};
struct to_matrix_assumes_unit : base {
    static constexpr const char* name = "to_matrix-no-division-by-norm";
    /// (w^2 - |v|^2) I + 2 w [v x] + 2 v v^T without the 1/|q|^2: right only for unit q.
    static mat3_d to_matrix(const quat_d& q) {
        const double w = q.w, x = q.x, y = q.y, z = q.z, d = w * w - (x * x + y * y + z * z);
        return {{{d + 2 * x * x, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                 {2 * (x * y + w * z), d + 2 * y * y, 2 * (y * z - w * x)},
                 {2 * (x * z - w * y), 2 * (y * z + w * x), d + 2 * z * z}}};
    }
};
struct from_matrix_trace_only : base {
    static constexpr const char* name = "from_matrix-trace-only-branch";
    static quat_d from_matrix(const mat3_d& m) { return shepperd(m, pivot::trace_only, false); }
};
struct from_matrix_smallest_pivot : base {
    static constexpr const char* name = "from_matrix-smallest-pivot";
    static quat_d from_matrix(const mat3_d& m) { return shepperd(m, pivot::smallest, false); }
};
struct from_matrix_printed_eq22 : base {
    static constexpr const char* name = "from_matrix-errata-E7-eq22-differences";
    static quat_d from_matrix(const mat3_d& m) { return shepperd(m, pivot::largest, true); }
};
struct from_matrix_guarded_trace : base {
    static constexpr const char* name = "from_matrix-trace-branch-unless-1+tr-below-1e-6";
    /// The trace branch whenever 1 + tr > 1e-6, the largest pivot only below: a
    /// guard against the division by zero, not against the loss of accuracy.
    static quat_d from_matrix(const mat3_d& m) {
        const double tr = m.m[0][0] + m.m[1][1] + m.m[2][2];
        return shepperd(m, 1 + tr > 1e-6 ? pivot::trace_only : pivot::largest, false);
    }
};
struct to_matrix_printed_eq19 : base {
    static constexpr const char* name = "to_matrix-errata-E5-eq19-as-printed";
    /// Eq. 19 exactly as printed (passive, and entries (2,1), (3,2) wrong), of q/|q|.
    static mat3_d to_matrix(const quat_d& in) {
        const quat_d q = base::normalize(in);
        const double q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z;
        return {{{q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 + q0 * q3), 2 * (q1 * q3 - q0 * q2)},
                 {2 * (q1 * q2 - q3 * q2), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * (q2 * q3 + q0 * q1)},
                 {2 * (q1 * q3 + q0 * q2), 2 * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3}}};
    }
};

// ---- 7, 9: kinematics --------------------------------------------------------
struct propagate_no_limit : base {
    static constexpr const char* name = "propagate-no-zero-rate-limit";
    /// sin(|w| dt/2) / |w| computed as written: 0/0 at w = 0.
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt) {
        if (!std::isfinite(dt) || !f::detail::finite(fs::in(w)) || !f::detail::finite(fs::in(q)))
            throw std::domain_error("propagate: non-finite input");
        const double n = f::detail::length(fs::in(w)), h = n * dt / 2, s = std::sin(h) / n;
        return base::product(q, {std::cos(h), s * w.x, s * w.y, s * w.z});
    }
};
struct propagate_printed_eq26 : base {
    static constexpr const char* name = "propagate-errata-E9-eq26-as-printed";
    /// q_{k+1} = Omega-bar q_k with the printed blocks [[c I, -psi], [-psi^T, c]]
    /// (psi read as the vector sin(|w| dt/2) w/|w|), applied to (x, y, z, w)
    /// as the printed scalar-last layout says.
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt) {
        if (!std::isfinite(dt) || !f::detail::finite(fs::in(w)) || !f::detail::finite(fs::in(q)))
            throw std::domain_error("propagate: non-finite input");
        const double h = f::detail::length(fs::in(w)) * dt / 2, c = std::cos(h), s = dt / 2 * f::detail::sinc(h);
        const double px = s * w.x, py = s * w.y, pz = s * w.z;
        return {-(px * q.x + py * q.y + pz * q.z) + c * q.w, c * q.x - px * q.w, c * q.y - py * q.w, c * q.z - pz * q.w};
    }
};
struct propagate_euler : base {
    static constexpr const char* name = "propagate-first-order-euler";
    /// q + dt q' = q (.) [1, w dt/2]: the first-order step instead of the exponential.
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt) {
        if (!std::isfinite(dt) || !f::detail::finite(fs::in(w)) || !f::detail::finite(fs::in(q)))
            throw std::domain_error("propagate: non-finite input");
        return base::product(q, {1, w.x * dt / 2, w.y * dt / 2, w.z * dt / 2});
    }
};
struct propagate_small_angle : base {
    static constexpr const char* name = "propagate-small-angle-cos-sin";
    /// cos h ~ 1 - h^2/2 and sin h ~ h for the step (h = |w| dt/2), as embedded
    /// code does "for small steps": third-order error per step.
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt) {
        if (!std::isfinite(dt) || !f::detail::finite(fs::in(w)) || !f::detail::finite(fs::in(q)))
            throw std::domain_error("propagate: non-finite input");
        const double h = f::detail::length(fs::in(w)) * dt / 2;
        return base::product(q, {1 - h * h / 2, w.x * dt / 2, w.y * dt / 2, w.z * dt / 2});
    }
};
struct derivative_printed_eq24 : base {
    static constexpr const char* name = "derivative-errata-E8-omega-row3";
    /// 1/2 Omega(w) q with eq. 24's printed row 3 (w3, -w3, 0, w1) instead of (w2, -w3, 0, w1).
    static quat_d derivative(const quat_d& q, const vec3_d& w) {
        return {(-w.x * q.x - w.y * q.y - w.z * q.z) / 2, (w.x * q.w + w.z * q.y - w.y * q.z) / 2,
                (w.z * q.w - w.z * q.x + w.x * q.z) / 2, (w.z * q.w + w.y * q.x - w.x * q.y) / 2};
    }
};
struct derivative_no_half : base {
    static constexpr const char* name = "derivative-missing-one-half";
    static quat_d derivative(const quat_d& q, const vec3_d& w) { return base::product(q, {0, w.x, w.y, w.z}); }
};

// ---- 8: normalisation --------------------------------------------------------
struct normalize_tiny_unchanged : base {
    static constexpr const char* name = "normalize-returns-tiny-q-unchanged";
    /// A divide-by-zero guard set far too high: |q| < 1e-6 is returned as is.
    static quat_d normalize(const quat_d& q) {
        const double n = base::norm(q);
        if (n > 0 && n < 1e-6) return q;
        return base::normalize(q);
    }
};
struct normalize_nearly_unit_unchanged : base {
    static constexpr const char* name = "normalize-skips-nearly-unit-q";
    /// "Already normalised" shortcut with a loose test: ||q|^2 - 1| < 1e-6 is returned as is.
    static quat_d normalize(const quat_d& q) {
        if (std::fabs(sq4(q) - 1) < 1e-6) return q;
        return base::normalize(q);
    }
};

// ---- 10, 17: inverse and norm ------------------------------------------------
struct inverse_is_conjugate : base {
    static constexpr const char* name = "inverse-returns-conjugate";
    static quat_d inverse(const quat_d& q) {
        if (sq4(q) == 0 || !f::detail::finite(fs::in(q))) throw std::domain_error("inverse: no inverse");
        return base::conjugate(q);
    }
};
struct norm_overflows : base {
    static constexpr const char* name = "norm-unscaled-sum-of-squares";
    static double norm(const quat_d& q) { return std::sqrt(sq4(q)); }
};

// ---- 11, 12: slerp -----------------------------------------------------------
struct slerp_nearly_equal_returns_a : base {
    static constexpr const char* name = "slerp-ignores-t-when-nearly-equal";
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) {
        const quat_d p = base::normalize(a), r = base::normalize(b);
        if (std::fabs(p.w * r.w + p.x * r.x + p.y * r.y + p.z * r.z) > 1 - 1e-6) return p;
        return base::slerp(a, b, t);
    }
};
struct slerp_long_arc : base {
    static constexpr const char* name = "slerp-no-shorter-arc";
    /// fast::slerp without the sign flip for a.b < 0.
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) {
        if (!std::isfinite(t)) throw std::domain_error("slerp: t is not finite");
        const quat_d p = base::normalize(a), r = base::normalize(b);
        const quat_d d = base::product(base::conjugate(p), r);
        const double vn = f::detail::length({d.x, d.y, d.z});
        if (vn == 0) return p;
        const double th = t * std::atan2(vn, d.w), s = std::sin(th) / vn;
        return base::product(p, {std::cos(th), s * d.x, s * d.y, s * d.z});
    }
};

struct slerp_nlerp_when_close : base {
    static constexpr const char* name = "slerp-nlerp-when-dot-above-0.9995";
    /// For a.b > 0.9995 (after the sign flip) the normalised lerp of a and b, as
    /// in the well-known slerp listing with DOT_THRESHOLD = 0.9995; fast's slerp
    /// otherwise. The lerp is not constant-speed: up to 1e-6 rad off at the threshold.
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) {
        if (!std::isfinite(t)) throw std::domain_error("slerp: t is not finite");
        const quat_d p = base::normalize(a);
        quat_d r = base::normalize(b);
        double dot = p.w * r.w + p.x * r.x + p.y * r.y + p.z * r.z;
        if (dot < 0) r = {-r.w, -r.x, -r.y, -r.z}, dot = -dot;
        if (dot <= 0.9995) return base::slerp(a, b, t);
        const quat_d l = {p.w + t * (r.w - p.w), p.x + t * (r.x - p.x), p.y + t * (r.y - p.y), p.z + t * (r.z - p.z)};
        return div(l, std::sqrt(sq4(l)));
    }
};

// ---- 13, 19, 20: axis-angle and rotation vectors ------------------------------
struct to_axis_angle_acos : base {
    static constexpr const char* name = "to_axis_angle-two-acos-w";
    static axis_angle_d to_axis_angle(const quat_d& q) {
        const axis_angle_d r = base::to_axis_angle(q);  // the axis and the refusals
        return {r.axis, 2 * std::acos(base::normalize(canon(q)).w)};
    }
};
struct from_axis_angle_unit_axis : base {
    static constexpr const char* name = "from_axis_angle-assumes-unit-axis";
    static quat_d from_axis_angle(const vec3_d& n, double angle) {
        if (!f::detail::finite(fs::in(n)) || !std::isfinite(angle) || (n.x == 0 && n.y == 0 && n.z == 0))
            throw std::domain_error("from_axis_angle: bad input");
        const double s = std::sin(angle / 2);
        return {std::cos(angle / 2), s * n.x, s * n.y, s * n.z};
    }
};
struct to_rotation_vector_any_sign : base {
    static constexpr const char* name = "to_rotation_vector-no-canonical-sign";
    /// 2 vec(log(q/|q|)) without choosing w >= 0 first: |r| up to 2 pi.
    static vec3_d to_rotation_vector(const quat_d& q) {
        const quat_d n = base::normalize(q), l = base::log(n);
        return {2 * l.x, 2 * l.y, 2 * l.z};
    }
};

// ---- 14, 21: the rotation operator ---------------------------------------------
struct rotate_passive : base {
    static constexpr const char* name = "rotate-passive-claims-active";
    static vec3_d rotate(const quat_d& q, const vec3_d& v) { return fs::out(f::rotate_passive(fs::in(q), fs::in(v))); }
};
struct rotate_conjugate_sandwich : base {
    static constexpr const char* name = "rotate-errata-E10-q-v-qconj";
    /// vec(q (.) [0, v] (.) q*): the sandwich with q* instead of q^-1, a rotation only for unit q.
    static vec3_d rotate(const quat_d& q, const vec3_d& v) {
        if (sq4(q) == 0 || !f::detail::finite(fs::in(q)) || !f::detail::finite(fs::in(v)))
            throw std::domain_error("rotate: bad input");
        const quat_d r = base::product(base::product(q, {0, v.x, v.y, v.z}), base::conjugate(q));
        return {r.x, r.y, r.z};
    }
};

// ---- 15, 18, 22: error quaternion, exp, angle between --------------------------
struct error_quaternion_reversed : base {
    static constexpr const char* name = "error_quaternion-reversed-order";
    /// qd^-1 (.) q instead of q (.) qd^-1.
    static quat_d error_quaternion(const quat_d& q, const quat_d& qd) {
        if (!f::detail::finite(fs::in(q))) throw std::domain_error("error_quaternion: non-finite q");
        return base::product(base::inverse(qd), q);
    }
};
struct exp_no_limit : base {
    static constexpr const char* name = "exp-no-small-angle-limit";
    /// e^w [cos|v|, sin|v| v/|v|] as written: 0/0 at v = 0.
    static quat_d exp(const quat_d& a) {
        if (!f::detail::finite(fs::in(a))) throw std::domain_error("exp: non-finite input");
        const double n = f::detail::length({a.x, a.y, a.z}), e = std::exp(a.w), s = e * std::sin(n) / n;
        return {e * std::cos(n), s * a.x, s * a.y, s * a.z};
    }
};
struct exp_small_angle_threshold : base {
    static constexpr const char* name = "exp-sinc-one-below-1e-4";
    /// sin|v|/|v| taken as 1 for |v| < 1e-4: a limit guard whose threshold is far
    /// too large for a zeroth-order approximation (relative error |v|^2/6 = 1.7e-9).
    static quat_d exp(const quat_d& a) {
        if (!f::detail::finite(fs::in(a))) throw std::domain_error("exp: non-finite input");
        const double n = f::detail::length({a.x, a.y, a.z}), e = std::exp(a.w);
        const double s = e * (n < 1e-4 ? 1 : std::sin(n) / n);
        return {e * std::cos(n), s * a.x, s * a.y, s * a.z};
    }
};
struct angle_between_unfolded : base {
    static constexpr const char* name = "angle_between-double-cover-not-folded";
    /// 2 atan2(|vec d|, d.w) without |d.w|: q and -q come out 2 pi - angle apart.
    static double angle_between(const quat_d& a, const quat_d& b) {
        const quat_d d = base::product(base::conjugate(base::normalize(a)), base::normalize(b));
        return 2 * std::atan2(f::detail::length({d.x, d.y, d.z}), d.w);
    }
};

// ---- issue 8: Euler angles and the Rodrigues-type parameters ----------------
/// The middle angle from asin of the matrix entry (clamped to [-1, 1] so that
/// asin(1.0000001) is no NaN), the others from fast: the textbook way, which
/// loses half the digits of b near gimbal lock.
struct to_euler_asin_middle_angle : base {
    static constexpr const char* name = "to_euler-asin-middle-angle";
    static vec3_d to_euler(const std::string& seq, const quat_d& q) {
        vec3_d e = base::to_euler(seq, q);
        const f::euler_sequence s = f::euler_sequence_from_name(seq);
        const f::euler_sequence in = s.extrinsic ? f::euler_sequence{s.k, s.j, s.i, false} : s;
        if (in.i == in.k) return e;  // proper Euler: b from acos would be the same bug; Tait-Bryan shows it
        const double c[4] = {q.w, q.x, q.y, q.z};
        const int l = 3 - in.i - in.j;
        const double sg = (in.j - in.i + 3) % 3 == 1 ? 1 : -1;
        const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
        const double sb = 2 * (c[0] * c[in.j + 1] + c[in.i + 1] * sg * c[l + 1]) / n2;
        e.y = std::asin(std::fmin(1.0, std::fmax(-1.0, sb)));
        return e;
    }
};
/// An extrinsic sequence read as the intrinsic one of the same letters: the
/// classic confusion of R_x R_y R_z with R_z R_y R_x.
struct to_euler_extrinsic_as_intrinsic : base {
    static constexpr const char* name = "to_euler-extrinsic-read-as-intrinsic";
    static vec3_d to_euler(const std::string& seq, const quat_d& q) {
        std::string s = seq;
        if (s.rfind("extrinsic_", 0) == 0) s.replace(0, 9, "intrinsic");
        return base::to_euler(s, q);
    }
};
/// The passive (Schaub-Junkins) Gibbs rate used with active quaternions:
/// 1/2 (I - [g x] + g g^T) w, the cross-product sign flipped.
struct rodrigues_rate_passive_sign : base {
    static constexpr const char* name = "rodrigues_rate-passive-cross-sign";
    static vec3_d rodrigues_rate(const vec3_d& g, const vec3_d& w) {
        const double d = g.x * w.x + g.y * w.y + g.z * w.z;
        const vec3_d c = {g.y * w.z - g.z * w.y, g.z * w.x - g.x * w.z, g.x * w.y - g.y * w.x};
        return {0.5 * (w.x - c.x + d * g.x), 0.5 * (w.y - c.y + d * g.y), 0.5 * (w.z - c.z + d * g.z)};
    }
};
/// p = v / (|q| + q0) without the canonical sign: for q0 < 0 the result is
/// the shadow set, |p| > 1 (the MRP switch forgotten).
struct to_mrp_no_shadow_switch : base {
    static constexpr const char* name = "to_mrp-no-shadow-switch";
    static vec3_d to_mrp(const quat_d& q) {
        const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
        return {q.x / (n + q.w), q.y / (n + q.w), q.z / (n + q.w)};
    }
};

}  // namespace adapters
}  // namespace quatref::prop::mutants

// quatref::fast — every operation of the reference in double precision,
// accurate at every edge: norms scaled by a power of two (no overflow from
// 1e154 up, no underflow from 1e-154 down, subnormal components included),
// angles from atan2 (never acos), small-angle limits through sin(x)/x written
// out, Shepperd's method with the largest pivot after projecting onto the
// nearest rotation, slerp on the shorter arc that honours t for nearly equal
// inputs. Conventions: reference/CONVENTIONS.md (Hamilton product, active
// rotation v' = q v q^-1, scalar-first). Independent of reference/: shared
// conventions, no shared code. Equation numbers are the design document's.
#pragma once

#include "accurate.hpp"
#include "product_kernels.hpp"
#include "types.hpp"

#include <cmath>
#include <limits>

namespace quatref::fast {

namespace detail {

inline bool finite(const quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
inline bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

[[noreturn]] inline void refuse(const char* op, const char* why) { throw invalid_input(std::string(op) + ": " + why); }

inline void require_finite(const quat& q, const char* op) {
    if (!finite(q)) refuse(op, "quaternion has a NaN or infinite component");
}
inline void require_finite(const vec3& v, const char* op) {
    if (!finite(v)) refuse(op, "vector has a NaN or infinite component");
}
inline void require_finite(double s, const char* op) {
    if (!std::isfinite(s)) refuse(op, "scalar is NaN or infinite");
}
/// Refuses non-finite input and the zero quaternion.
inline void require_direction(const quat& q, const char* op) {
    require_finite(q, op);
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) refuse(op, "the zero quaternion");
}

/// The exponent k with max |q_i| in [2^k, 2^(k+1)); q must be finite and non-zero.
inline int scale_exponent(double a, double b, double c, double d) {
    const double m = std::fmax(std::fmax(std::fabs(a), std::fabs(b)), std::fmax(std::fabs(c), std::fabs(d)));
    return std::ilogb(m);
}

/// q 2^-k with max |component| in [1, 2): exact (a power-of-two scaling), except
/// that components more than 2^1022 below the largest may flush towards zero,
/// where they cannot matter.
struct scaled_quat {
    quat s;
    int k;
};
/// The scaling itself, for a finite non-zero q (the caller has checked).
inline scaled_quat scaled_unchecked(const quat& q) {
    const int k = scale_exponent(q.w, q.x, q.y, q.z);
    return {{std::ldexp(q.w, -k), std::ldexp(q.x, -k), std::ldexp(q.y, -k), std::ldexp(q.z, -k)}, k};
}
inline scaled_quat scaled(const quat& q, const char* op) {
    require_direction(q, op);
    return scaled_unchecked(q);
}

/// |s|^2 as (w^2 + x^2) + (y^2 + z^2): two roundings fewer on the longest path
/// than left to right (relative error gamma_3 instead of gamma_4).
inline double sum_sq(const quat& s) { return (s.w * s.w + s.x * s.x) + (s.y * s.y + s.z * s.z); }

/// The fast path's range for a sum of squares: no square can have overflowed,
/// and any square that underflowed is negligible against the sum. NaN and
/// infinity fail the test, and so does 0: those take the careful path, which
/// refuses them.
inline bool safe_sum_of_squares(double n2) { return n2 >= 0x1p-900 && n2 <= 0x1p900; }

/// q / |q| for a finite non-zero q: directly when the squares are safe, else
/// via the scaled quaternion (same error bound: the scaling is exact).
inline quat unit(const quat& q, const char* op) {
    const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (safe_sum_of_squares(n2)) return divide(q, std::sqrt(n2));
    const quat s = scaled(q, op).s;
    return divide(s, std::sqrt(sum_sq(s)));
}

/// As unit(), with one division and four multiplications (one more rounding
/// per component, u): for the operations whose budget has the room (rotate,
/// slerp, angle_between), not for normalize's 4-ulp budget.
inline quat unit_by_reciprocal(const quat& q, const char* op) {
    const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (safe_sum_of_squares(n2)) {
        const double r = 1 / std::sqrt(n2);
        return {q.w * r, q.x * r, q.y * r, q.z * r};
    }
    return unit(q, op);
}

/// |v|^2 in the plain order (for the fast paths).
inline double sum_sq(const vec3& v) { return v.x * v.x + v.y * v.y + v.z * v.z; }

/// |v| without overflow or underflow (v finite). In the safe range the
/// unscaled sum is the scaled one times an exact power of two (no square
/// under- or overflows that matters): the same value, without ilogb/ldexp.
inline double length(const vec3& v) {
    const double s2 = sum_sq(v);
    if (safe_sum_of_squares(s2)) return std::sqrt(s2);
    const double m = std::fmax(std::fmax(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z));
    if (m == 0) return 0;
    const int k = std::ilogb(m);
    const double x = std::ldexp(v.x, -k), y = std::ldexp(v.y, -k), z = std::ldexp(v.z, -k);
    return std::ldexp(std::sqrt(x * x + y * y + z * z), k);
}

/// sin(x)/x, with its limit 1 at 0 (|x| < 2^-26: 1 - x^2/6 is exact to rounding).
inline double sinc(double x) {
    if (std::fabs(x) < 0x1p-26) return 1 - x * x / 6;
    return std::sin(x) / x;
}

/// The unit axis of q's vector part and the angle atan2(|v|, w) in [0, pi],
/// for a finite q. The vector is scaled on its own (its components may be
/// 2^1000 below w's) and the angle's two arguments by their common exponent,
/// so neither the squares nor the quotient under- or overflow.
struct polar_form {
    vec3 axis;     ///< (1, 0, 0) when v = 0
    double angle;  ///< atan2(|v|, w)
};
inline polar_form polar(const quat& q) {
    // Fast path: |v|^2 in the safe range, so |v| and v/|v| need no scaling, and
    // atan2 takes any ratio of finite arguments.
    const double s2 = sum_sq(vec3{q.x, q.y, q.z});
    if (safe_sum_of_squares(s2)) {
        const double vn = std::sqrt(s2);
        return {{q.x / vn, q.y / vn, q.z / vn}, std::atan2(vn, q.w)};
    }
    const double mv = std::fmax(std::fmax(std::fabs(q.x), std::fabs(q.y)), std::fabs(q.z));
    if (mv == 0) return {{1, 0, 0}, std::atan2(0.0, q.w)};
    const int kv = std::ilogb(mv);
    const vec3 s = {std::ldexp(q.x, -kv), std::ldexp(q.y, -kv), std::ldexp(q.z, -kv)};
    const double vn = std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
    const int k = std::ilogb(std::fmax(mv, std::fabs(q.w)));
    return {{s.x / vn, s.y / vn, s.z / vn}, std::atan2(std::ldexp(vn, kv - k), std::ldexp(q.w, -k))};
}

inline quat canonical(const quat& q) {
    const double first = q.w != 0 ? q.w : q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
    return first < 0 ? quat{-q.w, -q.x, -q.y, -q.z} : q;
}

inline double det(const mat3& a) {
    const auto& m = a.m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

}  // namespace detail

// ---- eq. 4, 8: the linear operations (no domain) ---------------------------
inline quat add(const quat& a, const quat& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
inline quat subtract(const quat& a, const quat& b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
inline quat scale(double s, const quat& a) { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
inline quat conjugate(const quat& a) { return {a.w, -a.x, -a.y, -a.z}; }

// ---- eqs. 5, 6: products ------------------------------------------------------
/// Hamilton product a (.) b, eq. 5 (product_kernels.hpp: SSE2 or AVX by the
/// caller's target flags, bitwise equal to the generic form).
inline quat product(const quat& a, const quat& b) { return detail::product_simd(a, b); }
/// Shuster product a (x) b = b (.) a, eq. 6.
inline quat shuster_product(const quat& a, const quat& b) { return product(b, a); }

// ---- eqs. 9-11: norms and inverse ---------------------------------------------
/// |q|^2 (eq. 11): the sum of squares, scaled so that no square overflows or
/// underflows before the (single) final scaling.
inline double squared_norm(const quat& q) {
    if (!detail::finite(q)) return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;  // NaN/inf propagate
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return 0;
    const auto [s, k] = detail::scaled_unchecked(q);
    return std::ldexp(detail::sum_sq(s), 2 * k);
}
/// |q| (eq. 10), without overflow or underflow.
inline double norm(const quat& q) {
    if (!detail::finite(q)) return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return 0;
    const auto [s, k] = detail::scaled_unchecked(q);
    return std::ldexp(std::sqrt(detail::sum_sq(s)), k);
}
/// q / |q|; the zero quaternion and non-finite input are refused.
inline quat normalize(const quat& q) { return detail::unit(q, "normalize"); }
/// q* / |q|^2 (eq. 9); zero and non-finite refused.
inline quat inverse(const quat& q) {
    const auto [s, k] = detail::scaled(q, "inverse");
    const double n2 = detail::sum_sq(s);
    // q^-1 = s* / (|s|^2 2^k): divide first (no overflow), then one power-of-two scaling.
    return {std::ldexp(s.w / n2, -k), std::ldexp(-s.x / n2, -k), std::ldexp(-s.y / n2, -k), std::ldexp(-s.z / n2, -k)};
}

// ---- eq. 14: axis-angle ---------------------------------------------------------
/// [cos(a/2), sin(a/2) n/|n|] (eq. 14); any non-zero finite axis.
inline quat from_axis_angle(const vec3& axis, double angle) {
    detail::require_finite(axis, "from_axis_angle");
    detail::require_finite(angle, "from_axis_angle");
    if (axis.x == 0 && axis.y == 0 && axis.z == 0) detail::refuse("from_axis_angle", "zero axis");
    const double m = std::fmax(std::fmax(std::fabs(axis.x), std::fabs(axis.y)), std::fabs(axis.z));
    const int k = std::ilogb(m);
    const vec3 a = {std::ldexp(axis.x, -k), std::ldexp(axis.y, -k), std::ldexp(axis.z, -k)};
    const double len = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    const double h = angle / 2, s = std::sin(h) / len;
    return {std::cos(h), s * a.x, s * a.y, s * a.z};
}
/// Angle in [0, pi] as 2 atan2(|v|, |w|); axis of the canonical sign; (1, 0, 0) at angle 0.
inline axis_angle to_axis_angle(const quat& q) {
    detail::require_direction(q, "to_axis_angle");
    const detail::polar_form p = detail::polar(detail::canonical(q));
    return {p.axis, 2 * p.angle};
}

// ---- eqs. 17-20: rotation operator and matrices -------------------------------
namespace detail {
/// vec(q (.) [0, v] (.) q^-1) for a q with |q|^2 in the safe range and a v
/// whose products neither overflow nor lose digits to underflow: exactly the
/// reference's evaluation order (rotation.hpp `rotate`: Hamilton products
/// [a0 b0 - va.vb, (a0 vb + b0 va) + va x vb], inverse by four divisions), for
/// which vectors/proofs/rotate.g proves at most 14.68 u |v| per component.
/// One division per component of q^-1 and no square root.
inline vec3 rotate_sandwich(const quat& q, const vec3& v) {
    const double n2 = ((q.w * q.w + q.x * q.x) + q.y * q.y) + q.z * q.z;
    const quat qi = divide({q.w, -q.x, -q.y, -q.z}, n2);
    // t = q (.) [0, v]: its w is 0 - u.v (w 0 and the added 0 u are exact).
    const quat t = {-((q.x * v.x + q.y * v.y) + q.z * v.z), q.w * v.x + (q.y * v.z - q.z * v.y),
                    q.w * v.y + (q.z * v.x - q.x * v.z), q.w * v.z + (q.x * v.y - q.y * v.x)};
    // vec(t (.) qi).
    return {(t.w * qi.x + qi.w * t.x) + (t.y * qi.z - t.z * qi.y), (t.w * qi.y + qi.w * t.y) + (t.z * qi.x - t.x * qi.z),
            (t.w * qi.z + qi.w * t.z) + (t.x * qi.y - t.y * qi.x)};
}
}  // namespace detail

/// q v q^-1 (eq. 18) for any non-zero q, as the reference computes it
/// (detail::rotate_sandwich, proven within the 15 u budget); q and v are
/// scaled by powers of two (exactly: the rotation does not depend on |q|, and
/// is linear in v) when their squares or products would leave the safe range.
namespace detail {
/// rotate() outside the fast range: scaled q and v, refusals (src/fast.cpp:
/// compiled once, out of the callers' hot loops).
vec3 rotate_careful(const quat& q, const vec3& v);
}  // namespace detail
inline vec3 rotate(const quat& q, const vec3& v) {
    const double q2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    // |v| in [2^-900, 2^900]: no product underflows to lose digits, none overflows.
    // NaN and infinity fail both tests and are refused by the careful path.
    const double av = std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z);
    if (detail::safe_sum_of_squares(q2) && av >= 0x1p-900 && av <= 0x1p900) [[likely]]
        return detail::rotate_sandwich(q, v);
    return detail::rotate_careful(q, v);
}
/// The passive rotation q^-1 v q = A(q) v.
inline vec3 rotate_passive(const quat& q, const vec3& v) { return rotate(conjugate(q), v); }

/// The active matrix R(q/|q|) = ((w^2 - |v|^2) I + 2 w [v x] + 2 v v^T) / |q|^2
/// (eq. 20 with the active sign), from the scaled quaternion, in exactly the
/// evaluation order the Gappa proofs cover (vectors/proofs/to_matrix_*.g:
/// D = w^2 - ((x^2 + y^2) + z^2), diagonal D + 2 v_i^2, off-diagonal
/// 2 (v_i v_j +- w v_k), all times 1/|q|^2): at most 11.05 u per diagonal and
/// 8.04 u per off-diagonal entry, with one division.
inline mat3 to_matrix(const quat& q) {
    const double q2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    // In the safe range no square over- or underflows (one that does is below
    // 2^-1022 against |q|^2 >= 2^-900: negligible); elsewhere scale exactly.
    const quat s = detail::safe_sum_of_squares(q2) ? q : detail::scaled(q, "to_matrix").s;
    const double w = s.w, x = s.x, y = s.y, z = s.z;
    const double ww = w * w, xx = x * x, yy = y * y, zz = z * z;
    const double n2 = ((ww + xx) + yy) + zz;
    const double d = ww - ((xx + yy) + zz);
    const double r = 1 / n2;
    mat3 m;
    m.m[0][0] = r * (d + 2 * xx);
    m.m[0][1] = r * (2 * (x * y - w * z));
    m.m[0][2] = r * (2 * (x * z + w * y));
    m.m[1][0] = r * (2 * (x * y + w * z));
    m.m[1][1] = r * (d + 2 * yy);
    m.m[1][2] = r * (2 * (y * z - w * x));
    m.m[2][0] = r * (2 * (x * z - w * y));
    m.m[2][1] = r * (2 * (y * z + w * x));
    m.m[2][2] = r * (d + 2 * zz);
    return m;
}
/// The passive (attitude) matrix A = R^T, eq. 19 (corrected).
inline mat3 to_matrix_passive(const quat& q) { return to_matrix(conjugate(q)); }

// ---- eqs. 21-22: matrix to quaternion ----------------------------------------
/// The unit quaternion (canonical sign) of the rotation nearest to the active
/// matrix m: m is projected onto the rotations (polar decomposition by
/// Newton's iteration with determinant scaling) unless it already is one to
/// rounding, then Shepperd's method with the largest of the four pivots.
/// det m < 0 (a reflection) and det m = 0 are refused.
mat3 nearest_rotation(const mat3& m);
quat from_matrix(const mat3& m);
quat from_matrix_passive(const mat3& a);

// ---- eq. 23: error quaternion ---------------------------------------------------
/// q (.) qd^-1 (eq. 23 read with the Hamilton product).
inline quat error_quaternion(const quat& q, const quat& q_desired) {
    detail::require_finite(q, "error_quaternion");
    try {
        return product(q, inverse(q_desired));
    } catch (const invalid_input& e) {
        throw invalid_input(std::string("error_quaternion: ") + e.what());
    }
}

// ---- eqs. 24-27: kinematics -------------------------------------------------------
/// q' = 1/2 q (.) [0, w] (eqs. 24, 25).
inline quat derivative(const quat& q, const vec3& w) {
    const quat d = product(q, quat{0, w.x, w.y, w.z});
    return {d.w / 2, d.x / 2, d.y / 2, d.z / 2};
}
/// q (.) [cos(|w| dt/2), sin(|w| dt/2) w/|w|] (eqs. 26-27, corrected), with the
/// limit at w = 0 and no cancellation for tiny rates: sin(h)/|w| = dt/2 sinc(h).
inline quat propagate(const quat& q, const vec3& w, double dt) {
    detail::require_finite(q, "propagate");
    detail::require_finite(w, "propagate");
    detail::require_finite(dt, "propagate");
    const double h = detail::length(w) * dt / 2;
    const double f = dt / 2 * detail::sinc(h);
    return product(q, quat{std::cos(h), f * w.x, f * w.y, f * w.z});
}

// ---- beyond the document: exp, log, rotation vectors, slerp, angles -----------
/// e^w [cos|v|, sin|v| v/|v|].
inline quat exp(const quat& a) {
    detail::require_finite(a, "exp");
    const double vn = detail::length({a.x, a.y, a.z});
    const double e = std::exp(a.w);
    if (std::isinf(e)) [[unlikely]] {
        // e^w beyond DBL_MAX (w > 709.78) while e^w cos|v| and e^w sin|v| v_i/|v|
        // may be finite: e^(w/2) twice (w/2 is exact), one rounding more per
        // component (u) and e^(w/2)'s error twice (2 x 2u) instead of e^w's 2u:
        // 3u more, within the 16 + 3|v| u budget's room (found by a level-2 run).
        const double h = std::exp(a.w / 2), g = h * detail::sinc(vn);
        return {(h * std::cos(vn)) * h, (g * a.x) * h, (g * a.y) * h, (g * a.z) * h};
    }
    const double f = e * detail::sinc(vn);
    return {e * std::cos(vn), f * a.x, f * a.y, f * a.z};
}
/// [ln|q|, atan2(|v|, w) v/|v|]; zero and non-finite refused.
inline quat log(const quat& q) {
    const auto [s, k] = detail::scaled(q, "log");
    const double n2 = detail::sum_sq(s);
    // Near |q| = 1 (|k| <= 1 keeps the squares in range): ln|q| = log1p(|q|^2 - 1)/2,
    // where |q|^2 - 1 is exact when |q|^2 is in [1/2, 2] (Sterbenz). Elsewhere
    // ln|q| = ln|s| + k ln 2, which has no cancellation there.
    double ln_q;
    if (k >= -1 && k <= 1) {
        const double n2q = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
        ln_q = std::log1p(n2q - 1) / 2;
    } else {
        ln_q = std::log(n2) / 2 + k * 0.693147180559945309417232121458176568;
    }
    // The vector part atan2(|v|, w) v/|v|; for a negative real q, pi (1, 0, 0).
    const detail::polar_form p = detail::polar(q);
    return {ln_q, p.angle * p.axis.x, p.angle * p.axis.y, p.angle * p.axis.z};
}
/// exp([0, r/2]).
inline quat from_rotation_vector(const vec3& r) {
    detail::require_finite(r, "from_rotation_vector");
    const double h = detail::length(r) / 2, f = detail::sinc(h) / 2;
    return {std::cos(h), f * r.x, f * r.y, f * r.z};
}
/// 2 vec(log(canonical(q/|q|))): |r| in [0, pi].
inline vec3 to_rotation_vector(const quat& q) {
    detail::require_direction(q, "to_rotation_vector");
    const detail::polar_form p = detail::polar(detail::canonical(q));
    const double a = 2 * p.angle;
    return {a * p.axis.x, a * p.axis.y, a * p.axis.z};
}
/// The shorter arc from a to b, a (.) (a^-1 (.) b)^t, any real t; inputs normalised.
inline quat slerp(const quat& a, const quat& b, double t) {
    detail::require_finite(t, "slerp");
    const quat p = detail::unit_by_reciprocal(a, "slerp");
    quat r = detail::unit_by_reciprocal(b, "slerp");
    if (p.w * r.w + p.x * r.x + p.y * r.y + p.z * r.z < 0) r = {-r.w, -r.x, -r.y, -r.z};
    const quat d = product(conjugate(p), r);
    const double vn = detail::length({d.x, d.y, d.z});  // scaled: inputs 1e-170 apart still count
    if (vn == 0) return p;
    const double half = std::atan2(vn, d.w), th = t * half;
    const double f = std::sin(th) / vn;
    return product(p, quat{std::cos(th), f * d.x, f * d.y, f * d.z});
}
/// The angle in [0, pi] of a^-1 (.) b, double cover folded: 2 atan2(|vec d|,
/// |d.w|) with d = a* (.) b, which does not depend on |a| or |b| (no
/// normalisation, so no rounding of its own), d from the accurate product
/// (accurate.hpp: correctly rounded components); an input outside the safe
/// range is first scaled by a power of two (exact).
inline double angle_between(const quat& a, const quat& b) {
    const auto in_range = [](const quat& q, const char* op) {
        detail::require_direction(q, op);
        return detail::safe_sum_of_squares(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z)
                   ? q
                   : detail::scaled_unchecked(q).s;
    };
    const quat d = product_accurate(conjugate(in_range(a, "angle_between")), in_range(b, "angle_between"));
    return 2 * std::atan2(detail::length({d.x, d.y, d.z}), std::fabs(d.w));
}

// ---- the rotation between two directions (CONVENTIONS.md section 15) ----------
namespace detail {
/// v 2^-k with max |v_i| in [1, 2), for a finite non-zero v: exact, except that
/// components more than 2^1022 below the largest may round (towards zero).
struct scaled_vec3 {
    vec3 s;
    int k;
};
inline scaled_vec3 scaled_direction(const vec3& v) {
    const int k = scale_exponent(v.x, v.y, v.z, 0);
    return {{std::ldexp(v.x, -k), std::ldexp(v.y, -k), std::ldexp(v.z, -k)}, k};
}
/// The half turn taking s to -s (section 15): about s x e_k, e_k the basis
/// vector of s's component of smallest magnitude (the first of ties), with the
/// canonical sign. The components of s x e_k are those of s (exact);
/// |s x e_k|^2 >= 2/3 |s|^2 >= 2/3 for a scaled s, so unit() is exact but for
/// its own roundings: within 2u in rotation angle, | |q| - 1 | within 4u.
inline quat half_turn_perpendicular_to(const vec3& s) {
    const double x = std::fabs(s.x), y = std::fabs(s.y), z = std::fabs(s.z);
    const vec3 n = x <= y && x <= z ? vec3{0, s.z, -s.y} : y <= z ? vec3{-s.z, 0, s.x} : vec3{s.y, -s.x, 0};
    return canonical(unit({0, n.x, n.y, n.z}, "from_two_vectors"));
}
}  // namespace detail

/// The unit quaternion, w >= 0, of the shortest-arc rotation taking the
/// direction of a to that of b: R(q) a/|a| = b/|b| (CONVENTIONS.md section 15).
/// Parallel: the identity; antiparallel: the half turn about a x e_k (e_k the
/// basis vector of a's component of smallest magnitude, first of ties),
/// canonical sign. Refuses NaN, infinity and a zero a or b.
///
/// Evaluation: a and b scaled by powers of two (max |component| in [1, 2);
/// only directions matter); [-s.t, s x t] = [0, s] (.) [0, t] from the
/// correctly rounded product (accurate.hpp), so the cross product's
/// components carry one rounding each, relative, even where they cancel;
/// X = [|s||t| + s.t, s x t], its scalar part as |s x t|^2 / (|s||t| - s.t)
/// when s.t < 0 (Lagrange's identity: no cancellation), then X / |X|.
///
/// Bound (rotation metric, vectors/README.md; first order in u = 2^-53), with
/// theta the angle between a and b, psi = atan2(W, |v|) the direction of X in
/// its (w, |v|) plane (2 psi = pi - theta), and the relative error r of W/|v|
/// moving psi by r sin(theta)/2:
///  - v_i within u relative (correct rounding): |v| within u, v's direction
///    within u (weighted by cos psi = sin(theta/2) in the 4-D angle);
///  - |s||t| = sqrt(|s|^2 |t|^2) within 4.5u (gamma_3 twice, the product,
///    halved by the root, and the root's u); s.t within u of itself;
///  - s.t >= 0: W = |s||t| + s.t within (4.5u|s||t| + u s.t)/W + u <= 5.5u,
///    so W/|v| within 6.5u; s.t < 0: |v|^2 (computed) within 3u of |v~|^2,
///    |s||t| - s.t within 4.5u + u = 5.5u, the division u: W/|v| within
///    u + 3u + 5.5u + u = 10.5u;
///  - the 4-D angle of X~ from X is at most sqrt((r sin(theta)/2)^2 +
///    (u sin(theta/2))^2): at most 3.33u (theta <= pi/2) and 5.30u (theta >
///    pi/2, the maximum of 27.56 sin^2 + sin^2(theta/2) near theta = pi/2);
///  - unit(): one division per component, u more; the rotation angle is twice
///    the 4-D angle: at most 2 (5.30 + 1) u = 12.6u; | |q| - 1 | <= 4u.
/// So 12.6u at every angle, down to one ulp from antiparallel: the problem's
/// conditioning, 1/sin(phi/2) (phi the angle between -a and b), acts on input
/// perturbations only, and the inputs are taken as exact. Underflow (products
/// of scaled components below 2^-968: components more than 2^484 below their
/// vector's largest, or the scaling of components more than 2^1022 below it)
/// perturbs the scaled inputs' directions by 2^-1074 each, v and s.t by
/// 1.25 2^-1073 per component and the rest by 2^-1072 against |X| >= 2
/// sin(phi/2): a rotation of at most 13.2 2^-1073 rad / sin(phi/2) (the factor
/// pi/2 of 2 arcsin(x) <= pi x included, so that it holds where the term is not
/// small), below 2^-1068 rad: the full bound is 12.6u + 2^-1015 u / sin(phi/2).
/// Exactly antiparallel inputs (phi = 0) give the half turn within 4u when the
/// scaling is exact.
inline quat from_two_vectors(const vec3& a, const vec3& b) {
    constexpr const char* op = "from_two_vectors";
    detail::require_finite(a, op);
    detail::require_finite(b, op);
    if (a.x == 0 && a.y == 0 && a.z == 0) detail::refuse(op, "a is the zero vector (it has no direction)");
    if (b.x == 0 && b.y == 0 && b.z == 0) detail::refuse(op, "b is the zero vector (it has no direction)");
    const vec3 s = detail::scaled_direction(a).s, t = detail::scaled_direction(b).s;
    const quat p = product_accurate({0, s.x, s.y, s.z}, {0, t.x, t.y, t.z});  // [-s.t, s x t]
    const double d = -p.w;
    if (p.x == 0 && p.y == 0 && p.z == 0) return d > 0 ? quat{1, 0, 0, 0} : detail::half_turn_perpendicular_to(s);
    const double n = std::sqrt(detail::sum_sq(s) * detail::sum_sq(t));  // |s||t| in [1, 12]
    if (d >= 0) return detail::unit({n + d, p.x, p.y, p.z}, op);       // W >= 1: |X|^2 in range
    // s x t scaled to max |v_i| in [1, 2) (it may be as small as 2^-1074); W 2^-k
    // = |v|^2 2^k / (n - d) <= |v| 2^-k, as W <= |v|^2 / n <= |v|.
    const auto [v, k] = detail::scaled_direction({p.x, p.y, p.z});
    return detail::unit({std::ldexp(detail::sum_sq(v) / (n - d), k), v.x, v.y, v.z}, op);
}

/// The library's version.
const char* version();

}  // namespace quatref::fast

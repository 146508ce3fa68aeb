// quatref::fast — Euler angles (all 12 sequences, intrinsic and extrinsic),
// Rodrigues parameters (the Gibbs vector) and modified Rodrigues parameters,
// with their kinematics, in double precision. Specification:
// reference/CONVENTIONS.md sections 13 (Euler angles) and 14 (Rodrigues and
// MRP), in the conventions of sections 3 (active rotation), 7 (canonical sign)
// and 9 (body-rate kinematics), Hamilton product, scalar first. Independent of
// reference/: shared conventions, no shared code.
//
// How it stays accurate (the same devices as operations.hpp):
// - to_euler is the quaternion-direct method of section 13: every angle is an
//   atan2 of exact-up-to-one-rounding sums of the (power-of-two scaled)
//   components, so gimbal lock is detected exactly (a pair of sums that are
//   both zero: section 13's zero hypot) and the angles are as accurate as
//   the input allows, at gimbal lock too; no acos/asin, no matrix.
// - Norms and dot products whose squares could overflow or underflow are
//   taken on operands scaled by powers of two (exact).
// - 1 - |p|^2 (MRP, near |p| = 1) and 1 - g2.g1 (Rodrigues composition) are
//   evaluated with error-free transformations (TwoProduct, TwoSum): relative
//   error about u even where the plain formula cancels.
#pragma once

#include "operations.hpp"
#include "types.hpp"

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

namespace quatref::fast {

/// An Euler sequence (section 13): axes i, j, k (0 = x, 1 = y, 2 = z) with
/// i != j and j != k; k == i is a proper Euler sequence, otherwise Tait-Bryan.
/// Intrinsic: R = R_i(a) R_j(b) R_k(c); extrinsic: R = R_k(c) R_j(b) R_i(a).
struct euler_sequence {
    int i, j, k;
    bool extrinsic;
};

namespace detail {

/// M, the double nearest pi/4, and the rest pi/4 - M (to 2^-107 relative).
/// M's significand ends in three zero bits, so its multiples k M, |k| <= 8,
/// are exact: M_PI = 4 M, M_PI/2 = 2 M, and 2 pi = 8 M + 8 (pi/4 - M) as a
/// double-double.
constexpr double kQuarterPi = 0x1.921fb54442d18p-1, kQuarterPiLo = 0x1.1a62633145c07p-55;
constexpr double kPi = 4 * kQuarterPi, kHalfPi = 2 * kQuarterPi;
constexpr double kTwoPiHi = 8 * kQuarterPi, kTwoPiLo = 8 * kQuarterPiLo;

inline bool valid_sequence(const euler_sequence& s) {
    const auto axis = [](int a) { return a >= 0 && a <= 2; };
    return axis(s.i) && axis(s.j) && axis(s.k) && s.i != s.j && s.j != s.k;
}
inline void require_sequence(const euler_sequence& s, const char* op) {
    if (!valid_sequence(s)) refuse(op, "invalid Euler sequence (axes must be 0, 1 or 2 with i != j and j != k)");
}

/// The low part of an atan2 result t: k (pi/4 - M) when t is k M, the double
/// nearest k pi/4 (|k| <= 4), else 0. atan2 returns those doubles exactly for
/// arguments on the axes and diagonals (the exact inputs of the cube group's
/// rotations); taking them as the multiples of pi/4 they stand for keeps the
/// angles' sums and wraps exact multiples of pi/2 there. (Elsewhere the value
/// is within atan2's error of t, and k (pi/4 - M) is below 1.1 u more.)
inline double quarter_pi_lo(double t) {
    const double a = std::fabs(t);
    const double k = a == kQuarterPi ? 1 : a == 2 * kQuarterPi ? 2 : a == 3 * kQuarterPi ? 3 : a == 4 * kQuarterPi ? 4 : 0;
    return std::copysign(k * kQuarterPiLo, t);
}

/// (x + xl) + (y + yl) (x, y in [-pi, pi]; xl, yl their low parts) wrapped into
/// (-pi, pi] (section 13's canonical range) with one rounding: TwoSum makes
/// x + y = s + t exactly; s - 2 pi_hi is exact (Sterbenz: pi_hi <= s <= 2 (2
/// pi_hi)), and t's additions err by about u |t| (2^-104 here), so the result
/// is the sum (- 2 pi) to half an ulp (at most 2u for |result| in [2, pi]).
/// The last line clamps after rounding: a result that rounded to -M_PI (or
/// beyond M_PI) is the angle M_PI, within half an ulp of pi. (Never pi + tiny.)
inline double wrap_sum(double x, double xl, double y, double yl) {
    double s = x + y;
    const double z = s - x;
    double t = ((x - (s - z)) + (y - z)) + (xl + yl);
    if (s > kPi)
        s -= kTwoPiHi, t -= kTwoPiLo;
    else if (s <= -kPi)
        s += kTwoPiHi, t += kTwoPiLo;
    const double r = s + t;
    return r <= -kPi || r > kPi ? kPi : r;
}

/// p (.) [c, s e_k] (Hamilton product with the quaternion of a rotation about
/// axis k): with (k, m, n) a cyclic permutation of (x, y, z), e_m x e_k = -e_n
/// and e_n x e_k = e_m, so every component is a sum of two products (two
/// roundings and one: the same as eq. 5 with its zero terms left out, which
/// would add exact zeros).
inline void times_axis(double p[4], int k, double c, double s) {  // inlined with a constant k
    const int m = (k + 1) % 3, n = (k + 2) % 3;
    const double p0 = p[0], pk = p[1 + k], pm = p[1 + m], pn = p[1 + n];
    p[0] = p0 * c - pk * s;
    p[1 + k] = pk * c + p0 * s;
    p[1 + m] = pm * c + pn * s;
    p[1 + n] = pn * c - pm * s;
}

/// q_i(a) (.) q_j(b) (.) q_k(c) (section 13, intrinsic), axes known at compile time.
template <int I, int J, int K>
quat from_euler_axes(double a, double b, double c) {
    double p[4] = {std::cos(a / 2), 0, 0, 0};
    p[1 + I] = std::sin(a / 2);
    times_axis(p, J, std::cos(b / 2), std::sin(b / 2));
    times_axis(p, K, std::cos(c / 2), std::sin(c / 2));
    return {p[0], p[1], p[2], p[3]};
}

/// The angles (first, b, third) of intrinsic (i, j, k) for a finite q whose
/// components are in the safe range (scaled if needed): section 13's
/// quaternion-direct inverse. At gimbal lock the undetermined angle is 0: the
/// third one if `third_zero`, else the first one (for extrinsic sequences,
/// whose last rotation is the intrinsic sequence's first).
inline vec3 intrinsic_angles(int i, int j, int k, const quat& q, bool third_zero) {
    const double comp[4] = {q.w, q.x, q.y, q.z};
    const int l = 3 - i - j;
    // Parity s = +1 when (i, j, l) is cyclic, i.e. j = i + 1 (mod 3).
    const double s = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;
    const double q0 = q.w, qi = comp[1 + i], qj = comp[1 + j], ql = s * comp[1 + l];  // ql' = s ql, exact
    double sigma, delta, b;
    bool sigma_only, delta_only;  // gimbal lock: only sigma (or only delta) is determined
    double sign_c;                // c = sign_c (sigma - delta): s (Tait-Bryan) or 1 (proper)
    if (k == i) {
        // Proper Euler (i, j, i): q0 = cos(b/2) cos(sigma), qi = cos(b/2) sin(sigma),
        // qj = sin(b/2) cos(delta), ql' = sin(b/2) sin(delta).
        // h1 = sqrt(qj^2 + ql'^2), h0 = sqrt(q0^2 + qi^2): 2u relative each (the
        // squares and their sum u each, halved by the root, and the root's u), as
        // hypot's 1 ulp, and cheaper; no square overflows in the safe
        // range, and one that underflows is below 2^-1022 against |q|^2 >= 2^-900.
        const double h1 = std::sqrt(qj * qj + ql * ql), h0 = std::sqrt(q0 * q0 + qi * qi);
        b = 2 * std::atan2(h1, h0);
        b = b < 0 ? 0 : b > kPi ? kPi : b;  // [0, pi] after rounding
        // Gimbal lock exactly (not through the roots, whose squares may underflow).
        sigma_only = qj == 0 && ql == 0;  // b = 0
        delta_only = q0 == 0 && qi == 0;  // b = pi
        sigma = std::atan2(qi, q0);
        delta = std::atan2(ql, qj);
        sign_c = 1;
    } else {
        // Tait-Bryan (i, j, l): with beta = b/2 + pi/4,
        // q0 + qj = sqrt2 sin(beta) cos(sigma), qi + ql' = sqrt2 sin(beta) sin(sigma),
        // q0 - qj = sqrt2 cos(beta) cos(delta), qi - ql' = sqrt2 cos(beta) sin(delta).
        // Each sum is one rounding (relative error u, exact when it cancels).
        const double p0 = q0 + qj, pi_ = qi + ql, m0 = q0 - qj, mi = qi - ql;
        // S = sqrt2 |q| sin(beta), C = sqrt2 |q| cos(beta), 2u relative each (as h0, h1 above).
        const double S = std::sqrt(p0 * p0 + pi_ * pi_), C = std::sqrt(m0 * m0 + mi * mi);
        // b/2 = beta - pi/4 = atan2(S - C, S + C) (tan(beta - pi/4) = (tan beta - 1)/(tan beta + 1)):
        // no subtraction of a rounded pi/4, b = 0 exactly when S = C, and +-M_PI/2
        // exactly at gimbal lock (atan2(S, S) = M_PI/4).
        b = 2 * std::atan2(S - C, S + C);
        b = b < -kHalfPi ? -kHalfPi : b > kHalfPi ? kHalfPi : b;
        // Gimbal lock exactly: a sum is 0 only when its operands cancel exactly.
        sigma_only = m0 == 0 && mi == 0;  // C = 0, b = +pi/2
        delta_only = p0 == 0 && pi_ == 0; // S = 0, b = -pi/2
        sigma = std::atan2(pi_, p0);
        delta = std::atan2(mi, m0);
        sign_c = s;
    }
    // a = sigma + delta, c = sign_c (sigma - delta) (section 13), each wrapped into
    // (-pi, pi] with one rounding (wrap_sum; the sign goes in before the wrap, so
    // that c = M_PI stays M_PI).
    const double sl = quarter_pi_lo(sigma), dl = quarter_pi_lo(delta);
    if (sigma_only || delta_only) {
        // Gimbal lock: only t = sigma (or delta) is determined; the zero angle fixes the other.
        const double t = sigma_only ? sigma : delta, tl = sigma_only ? sl : dl;
        // c = 0: delta = sigma (or sigma = delta), so a = 2 t.
        if (third_zero) return {wrap_sum(t, tl, t, tl), b, 0.0};
        // a = 0: delta = -sigma, c = sign_c 2 sigma (or sigma = -delta, c = -sign_c 2 delta).
        const double f = sigma_only ? sign_c : -sign_c;
        return {0.0, b, wrap_sum(f * t, f * tl, f * t, f * tl)};
    }
    return {wrap_sum(sigma, sl, delta, dl), b, wrap_sum(sign_c * sigma, sign_c * sl, -sign_c * delta, -sign_c * dl)};
}

// ---- error-free transformations (for 1 - |p|^2 and 1 - g2.g1) ---------------
/// a b = p + e exactly (|a b| in [2^-969, 2^995] or zero). With FMA in the
/// target, e = fma(a, b, -p); otherwise Dekker's product with Veltkamp's split
/// (|a|, |b| <= 2^995), since std::fma is a library call on baseline x86-64.
inline void two_product(double a, double b, double& p, double& e) {
    p = a * b;
#if defined(__FMA__)
    e = std::fma(a, b, -p);
#else
    constexpr double split = 134217729.0;  // 2^27 + 1
    const double ca = split * a, ah = ca - (ca - a), al = a - ah;
    const double cb = split * b, bh = cb - (cb - b), bl = b - bh;
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
}
/// Ogita, Rump and Oishi's Sum2/Dot2 accumulator: the result is within
/// u |sum| + gamma_(n-1)^2 sum |terms| of the exact sum of its n terms (n <= 8
/// here: at most 64 u^2 of the terms' magnitudes beyond a correct rounding).
struct compensated_sum {
    double s = 0, c = 0;
    void add(double x) {
        const double t = s + x, z = t - s;
        c += (s - (t - z)) + (x - z);  // TwoSum's exact error
        s = t;
    }
    void add_product(double a, double b) {
        double p, e;
        two_product(a, b, p, e);
        add(p);
        c += e;
    }
    double value() const { return s + c; }
};

/// 1 - |p|^2 to about u relative even near |p| = 1 (compensated), for |p_i| <= 2^300.
inline double one_minus_squared_norm(const vec3& p) {
    compensated_sum acc;
    acc.add(1);
    acc.add_product(-p.x, p.x);
    acc.add_product(-p.y, p.y);
    acc.add_product(-p.z, p.z);
    return acc.value();
}

/// max |v_i| for a finite v (plain comparisons: std::fmax is a library call on baseline x86-64).
inline double max_abs(const vec3& v) {
    const double x = std::fabs(v.x), y = std::fabs(v.y), z = std::fabs(v.z);
    const double m = x > y ? x : y;
    return m > z ? m : z;
}
inline vec3 ldexp(const vec3& v, int k) { return {std::ldexp(v.x, k), std::ldexp(v.y, k), std::ldexp(v.z, k)}; }
inline vec3 cross(const vec3& a, const vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double dot(const vec3& a, const vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// A double with an exponent of its own, m 2^e (m = 0 or |m| in [1/2, 1)):
/// for the rare operands whose products or sums would leave the doubles'
/// range. Each operation rounds once, as the double operation would, but
/// never overflows or underflows; only the final to_double() may (and then
/// the exact result is beyond the doubles, or subnormal).
struct wide {
    double m;
    int e;
};
inline wide make_wide(double v, int e = 0) {
    int k;
    const double m = std::frexp(v, &k);
    return {m, m == 0 ? 0 : e + k};
}
inline wide mul(wide a, wide b) { return make_wide(a.m * b.m, a.e + b.e); }  // |a.m b.m| >= 1/4: no underflow
inline wide div(wide a, wide b) { return make_wide(a.m / b.m, a.e - b.e); }
inline wide add(wide a, wide b) {
    if (a.m == 0) return b;
    if (b.m == 0) return a;
    if (a.e < b.e) std::swap(a, b);
    // b more than 2^60 below a is below half an ulp of a: a + b rounds to a, as in double.
    if (a.e - b.e > 60) return a;
    return make_wide(a.m + std::ldexp(b.m, b.e - a.e), a.e);  // b.m 2^(b.e - a.e) >= 2^-61: normal
}
inline wide neg(wide a) { return {-a.m, a.e}; }
inline double to_double(wide a) { return std::ldexp(a.m, a.e); }

/// The rates of section 14 outside the fast range: f (m w + B (x x w + x (x.w)))
/// (Rodrigues: m = 1, B = 1, f = 1/2; MRP: m = 1 - |p|^2, B = 2, f = 1/4),
/// the fast path's expression evaluated in `wide` arithmetic: the same
/// operations in the same order, so the same rounding errors, without
/// overflow or underflow of any intermediate (f is a power of two: exact).
inline vec3 rate_wide(const vec3& x, const vec3& w, wide m, double B, int f_exp) {
    const wide x0 = make_wide(x.x), x1 = make_wide(x.y), x2 = make_wide(x.z);
    const wide w0 = make_wide(w.x), w1 = make_wide(w.y), w2 = make_wide(w.z);
    const wide d = add(add(mul(x0, w0), mul(x1, w1)), mul(x2, w2));
    const wide c0 = add(mul(x1, w2), neg(mul(x2, w1)));
    const wide c1 = add(mul(x2, w0), neg(mul(x0, w2)));
    const wide c2 = add(mul(x0, w1), neg(mul(x1, w0)));
    const wide b = make_wide(B);
    const auto comp = [&](wide wi, wide ci, wide xi) {
        const wide r = add(mul(m, wi), mul(b, add(ci, mul(xi, d))));
        return to_double({r.m, r.e + f_exp});
    };
    return {comp(w0, c0, x0), comp(w1, c1, x1), comp(w2, c2, x2)};
}

}  // namespace detail

// ---- section 13: Euler angles ----------------------------------------------------

/// "intrinsic_zyx", "extrinsic_xyx", ...: anything else is refused.
inline euler_sequence euler_sequence_from_name(std::string_view name) {
    const auto bad = [&]() -> euler_sequence {
        throw invalid_input("euler_sequence_from_name: unknown Euler sequence '" + std::string(name) +
                            "' (expected intrinsic_ or extrinsic_ followed by three of x, y, z, no axis "
                            "repeated next to itself, e.g. intrinsic_zyx, extrinsic_zxz)");
    };
    euler_sequence s{};
    constexpr std::string_view in = "intrinsic_", ex = "extrinsic_";
    if (name.size() != in.size() + 3) return bad();
    if (name.substr(0, in.size()) == in)
        s.extrinsic = false;
    else if (name.substr(0, ex.size()) == ex)
        s.extrinsic = true;
    else
        return bad();
    int axes[3];
    for (int n = 0; n < 3; ++n) {
        const char ch = name[in.size() + n];
        if (ch < 'x' || ch > 'z') return bad();
        axes[n] = ch - 'x';
    }
    s.i = axes[0], s.j = axes[1], s.k = axes[2];
    if (!detail::valid_sequence(s)) return bad();
    return s;
}

/// The name of a sequence, e.g. "intrinsic_zyx"; an invalid one is refused.
inline std::string euler_sequence_name(const euler_sequence& s) {
    detail::require_sequence(s, "euler_sequence_name");
    std::string n = s.extrinsic ? "extrinsic_" : "intrinsic_";
    n += static_cast<char>('x' + s.i);
    n += static_cast<char>('x' + s.j);
    n += static_cast<char>('x' + s.k);
    return n;
}

/// The 24 sequences: intrinsic then extrinsic, each in the order
/// xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz.
inline const std::array<euler_sequence, 24>& all_euler_sequences() {
    static const std::array<euler_sequence, 24> all = [] {
        constexpr int axes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                     {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
        std::array<euler_sequence, 24> a{};
        for (int e = 0; e < 2; ++e)
            for (int n = 0; n < 12; ++n) a[12 * e + n] = {axes[n][0], axes[n][1], axes[n][2], e == 1};
        return a;
    }();
    return all;
}

/// The unit quaternion of the angles (a, b, c) (section 13): intrinsic
/// q_i(a) (.) q_j(b) (.) q_k(c); extrinsic q_k(c) (.) q_j(b) (.) q_i(a), i.e.
/// intrinsic (k, j, i) with (c, b, a). Half angles are exact; each factor's
/// cos and sin are libm's (glibc: within 1 ulp, about half an ulp in
/// practice), and each product component is one product or a sum of two
/// (detail::times_axis). A priori 13.7u in rotation angle for half-ulp sin and
/// cos (tests/fast_parameterizations_test.cpp derives it); measured under 4u,
/// against the vectors' 10u.
inline quat from_euler(const euler_sequence& seq, const vec3& angles) {
    detail::require_sequence(seq, "from_euler");
    detail::require_finite(angles, "from_euler");
    int i = seq.i, j = seq.j, k = seq.k;
    double a = angles.x, b = angles.y, c = angles.z;
    if (seq.extrinsic) std::swap(i, k), std::swap(a, c);
    // The axes as template arguments (one of 12 instantiations): the component
    // indices are then constants and the quaternion stays in registers.
    switch (9 * i + 3 * j + k) {
        case 5: return detail::from_euler_axes<0, 1, 2>(a, b, c);
        case 7: return detail::from_euler_axes<0, 2, 1>(a, b, c);
        case 11: return detail::from_euler_axes<1, 0, 2>(a, b, c);
        case 15: return detail::from_euler_axes<1, 2, 0>(a, b, c);
        case 19: return detail::from_euler_axes<2, 0, 1>(a, b, c);
        case 21: return detail::from_euler_axes<2, 1, 0>(a, b, c);
        case 3: return detail::from_euler_axes<0, 1, 0>(a, b, c);
        case 6: return detail::from_euler_axes<0, 2, 0>(a, b, c);
        case 10: return detail::from_euler_axes<1, 0, 1>(a, b, c);
        case 16: return detail::from_euler_axes<1, 2, 1>(a, b, c);
        case 20: return detail::from_euler_axes<2, 0, 2>(a, b, c);
        default: return detail::from_euler_axes<2, 1, 2>(a, b, c);  // 23
    }
}

/// The angles (a, b, c) of the rotation of q/|q| for any finite non-zero q,
/// in the canonical ranges of section 13: a, c in (-pi, pi] (as doubles:
/// (-M_PI, M_PI]), b in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper). At
/// gimbal lock the third angle c is 0 (for extrinsic sequences too: the last
/// rotation applied) and a carries the whole turn. Quaternion-direct
/// (section 13); q is first scaled by a power of two when its squares leave
/// the safe range, so that no sum overflows and no component is subnormal
/// where it matters.
inline vec3 to_euler(const euler_sequence& seq, const quat& q) {
    detail::require_sequence(seq, "to_euler");
    const double q2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    // NaN, infinity and zero fail the test; scaled() refuses them.
    const quat s = detail::safe_sum_of_squares(q2) ? q : detail::scaled(q, "to_euler").s;
    if (!seq.extrinsic) return detail::intrinsic_angles(seq.i, seq.j, seq.k, s, true);
    // Extrinsic (i, j, k) with (a, b, c) = intrinsic (k, j, i) with (c, b, a);
    // its last rotation, c, is the intrinsic sequence's first: zero at lock.
    const vec3 r = detail::intrinsic_angles(seq.k, seq.j, seq.i, s, false);
    return {r.z, r.y, r.x};
}

// ---- section 14: Rodrigues parameters (Gibbs vector) -----------------------------

/// g = v / q0 = tan(psi/2) n (section 14), the same for q and -q and for any
/// scale of q: each component is one correctly rounded division (0.5 ulp).
/// Refuses NaN, infinity, the zero quaternion and q0 = 0 (the half turns,
/// where g is infinite). A g beyond the doubles (|v| / |q0| > DBL_MAX)
/// overflows to infinity, as the division does.
inline vec3 to_rodrigues(const quat& q) {
    detail::require_direction(q, "to_rodrigues");
    if (q.w == 0) detail::refuse("to_rodrigues", "scalar part is 0: a half turn, whose Rodrigues parameters are infinite");
    return {q.x / q.w, q.y / q.w, q.z / q.w};
}

/// q = [1, g] / sqrt(1 + |g|^2) (section 14): unit, scalar part > 0. For
/// |g|^2 beyond 2^900, [t, g'] / sqrt(t^2 + |g'|^2) with g' = g 2^-k, t = 2^-k
/// (the same quaternion, nothing overflows; t^2 may underflow only where it
/// is below the rounding of |g'|^2). Within 4u per component (|g|^2 3u, the
/// sum, the root and the division u each).
inline quat from_rodrigues(const vec3& g) {
    detail::require_finite(g, "from_rodrigues");
    const double g2 = detail::sum_sq(g);
    if (g2 <= 0x1p900) {
        // Squares that underflow are below 2^-1022 against the 1: negligible.
        const double r = std::sqrt(1 + g2);
        return {1 / r, g.x / r, g.y / r, g.z / r};
    }
    const int k = std::ilogb(detail::max_abs(g));  // >= 449: t = 2^-k is a normal double
    const double t = std::ldexp(1.0, -k);
    const vec3 gs = detail::ldexp(g, -k);
    const double r = std::sqrt(t * t + detail::sum_sq(gs));
    return {t / r, gs.x / r, gs.y / r, gs.z / r};
}

/// "First g1, then g2" (section 14): (g1 + g2 + g2 x g1) / (1 - g2.g1), the
/// vector and scalar parts of [1, g2] (.) [1, g1] divided by the scalar part.
/// Numerator components and denominator are compensated sums of products
/// (TwoProduct, TwoSum: within about u of the exact value, even where they
/// cancel), so each component is within about 2 u of the exact result, the
/// singularity's neighbourhood included. Operands beyond 2^300 take the same
/// formula in `wide` arithmetic (plain roundings, no overflow or underflow).
/// Refuses NaN, infinity and 1 - g2.g1 = 0 (the composition is a half turn).
inline vec3 compose_rodrigues(const vec3& g2_then, const vec3& g1_first) {
    detail::require_finite(g2_then, "compose_rodrigues");
    detail::require_finite(g1_first, "compose_rodrigues");
    const vec3 &a = g2_then, &b = g1_first;
    const auto singular = [] { detail::refuse("compose_rodrigues", "1 - g2.g1 is 0: the composition is a half turn"); };
    if (detail::sum_sq(a) <= 0x1p600 && detail::sum_sq(b) <= 0x1p600) {
        // Every product below 2^600 in magnitude (Dekker's split needs <= 2^995);
        // products below 2^-969 have an inexact error term, but are then below
        // the rounding of the 1 or of the sum they are in.
        detail::compensated_sum den, nx, ny, nz;
        den.add(1);
        den.add_product(-a.x, b.x), den.add_product(-a.y, b.y), den.add_product(-a.z, b.z);
        nx.add(b.x), nx.add(a.x), nx.add_product(a.y, b.z), nx.add_product(-a.z, b.y);
        ny.add(b.y), ny.add(a.y), ny.add_product(a.z, b.x), ny.add_product(-a.x, b.z);
        nz.add(b.z), nz.add(a.z), nz.add_product(a.x, b.y), nz.add_product(-a.y, b.x);
        const double d = den.value();
        if (d == 0) singular();
        return {nx.value() / d, ny.value() / d, nz.value() / d};
    }
    using detail::wide, detail::make_wide, detail::add, detail::mul, detail::neg;
    const wide a0 = make_wide(a.x), a1 = make_wide(a.y), a2 = make_wide(a.z);
    const wide b0 = make_wide(b.x), b1 = make_wide(b.y), b2 = make_wide(b.z);
    const wide d = add(make_wide(1), neg(add(add(mul(a0, b0), mul(a1, b1)), mul(a2, b2))));
    if (d.m == 0) singular();
    const auto comp = [&](wide bi, wide ai, wide p, wide q) {
        return detail::to_double(detail::div(add(add(bi, ai), add(p, neg(q))), d));
    };
    return {comp(b0, a0, mul(a1, b2), mul(a2, b1)), comp(b1, a1, mul(a2, b0), mul(a0, b2)),
            comp(b2, a2, mul(a0, b1), mul(a1, b0))};
}

/// g' = 1/2 (I + [g x] + g g^T) w = 1/2 (w + (g x w + g (g.w))) (section 14),
/// body rate w. Refuses NaN and infinity. Operands outside [2^-300, 2^300] in
/// norm take the same expression in detail::wide arithmetic: no spurious
/// overflow or underflow.
inline vec3 rodrigues_rate(const vec3& g, const vec3& w) {
    detail::require_finite(g, "rodrigues_rate");
    detail::require_finite(w, "rodrigues_rate");
    const double g2 = detail::sum_sq(g), w2 = detail::sum_sq(w);
    const auto in_range = [](double n2) { return n2 == 0 || (n2 >= 0x1p-600 && n2 <= 0x1p600); };
    if (in_range(g2) && in_range(w2)) {
        const vec3 c = detail::cross(g, w);
        const double d = detail::dot(g, w);
        return {(w.x + (c.x + g.x * d)) / 2, (w.y + (c.y + g.y * d)) / 2, (w.z + (c.z + g.z * d)) / 2};
    }
    if (detail::max_abs(w) == 0) return {0, 0, 0};
    if (detail::max_abs(g) == 0) return {w.x / 2, w.y / 2, w.z / 2};
    return detail::rate_wide(g, w, detail::make_wide(1), 1.0, -1);
}

// ---- section 14: modified Rodrigues parameters ------------------------------------

/// p = v / (|q| + |q0|) with v of the canonical sign of q (section 7), so
/// |p| <= 1; at q0 = 0 (|p| = 1) the first non-zero component of v is
/// positive. No cancellation (|q| + |q0| adds two non-negative numbers):
/// within 4.5u per component. q is scaled by a power of two when its squares
/// leave the safe range. Refuses NaN, infinity and the zero quaternion.
inline vec3 to_mrp(const quat& q) {
    const double q2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    // The canonical sign of q itself: scaling by a power of two can flush a
    // tiny q0 (2^-551 beside 2^994) to 0 and flip the sign the canonical rule picks.
    const quat c = detail::canonical(q);
    const quat s = detail::safe_sum_of_squares(q2) ? c : detail::scaled(c, "to_mrp").s;
    const double d = std::sqrt(detail::sum_sq(s)) + s.w;  // s.w >= 0
    return {s.x / d, s.y / d, s.z / d};
}

/// q = [1 - |p|^2, 2 p] / (1 + |p|^2) (section 14), for any p (a shadow set
/// too): unit. Near |p| = 1 (|p|^2 in [1/4, 4]) 1 - |p|^2 is compensated
/// (about u relative where the plain difference cancels) and 1 + |p|^2 is
/// taken as 2 - (1 - |p|^2); for |p|^2 beyond 2^900, [t^2 - |p'|^2, 2 t p'] /
/// (t^2 + |p'|^2) with p' = p 2^-k, t = 2^-k (degree 2 homogeneous: the same
/// quaternion, nothing overflows). Tiny p: |p|^2 underflows below the 1.
inline quat from_mrp(const vec3& p) {
    detail::require_finite(p, "from_mrp");
    const double p2 = detail::sum_sq(p);
    if (p2 <= 0x1p900) {
        double m, d;  // 1 - |p|^2, 1 + |p|^2
        if (p2 >= 0.25 && p2 <= 4) {
            m = detail::one_minus_squared_norm(p);
            d = 2 - m;
        } else {
            m = 1 - p2, d = 1 + p2;
        }
        return {m / d, 2 * p.x / d, 2 * p.y / d, 2 * p.z / d};
    }
    const int k = std::ilogb(detail::max_abs(p));  // >= 449
    const double t = std::ldexp(1.0, -k);
    const vec3 ps = detail::ldexp(p, -k);
    const double n2 = detail::sum_sq(ps), t2 = t * t;  // t2 <= 2^-898: below n2's rounding
    const double d = t2 + n2, tt = 2 * t;
    return {(t2 - n2) / d, tt * ps.x / d, tt * ps.y / d, tt * ps.z / d};
}

/// The shadow set -p / |p|^2 (section 14): the MRP of -q, the same rotation.
/// Refuses p = 0 (the identity's shadow is at infinity), NaN and infinity.
/// Outside the safe range, p = p' 2^k: -p / |p|^2 = -(p' / |p'|^2) 2^-k (one
/// power-of-two scaling; a result beyond the doubles overflows to infinity,
/// as it must).
inline vec3 mrp_shadow(const vec3& p) {
    detail::require_finite(p, "mrp_shadow");
    const double p2 = detail::sum_sq(p);
    if (detail::safe_sum_of_squares(p2)) return {-p.x / p2, -p.y / p2, -p.z / p2};
    const double m = detail::max_abs(p);
    if (m == 0) detail::refuse("mrp_shadow", "p = 0: the identity's shadow set is at infinity");
    const int k = std::ilogb(m);
    const vec3 ps = detail::ldexp(p, -k);
    const double n2 = detail::sum_sq(ps);
    return detail::ldexp(vec3{-ps.x / n2, -ps.y / n2, -ps.z / n2}, -k);
}

/// p' = 1/4 ((1 - |p|^2) I + 2 [p x] + 2 p p^T) w = 1/4 ((1 - |p|^2) w +
/// 2 (p x w + p (p.w))) (section 14), body rate w; 1 - |p|^2 compensated
/// (accurate near |p| = 1). Refuses NaN and infinity. Operands outside
/// [2^-300, 2^300] in norm take the same expression in detail::wide
/// arithmetic: no spurious overflow or underflow.
inline vec3 mrp_rate(const vec3& p, const vec3& w) {
    detail::require_finite(p, "mrp_rate");
    detail::require_finite(w, "mrp_rate");
    const double p2 = detail::sum_sq(p), w2 = detail::sum_sq(w);
    const auto in_range = [](double n2) { return n2 == 0 || (n2 >= 0x1p-600 && n2 <= 0x1p600); };
    if (in_range(p2) && in_range(w2)) {
        const double m = detail::one_minus_squared_norm(p);
        const vec3 c = detail::cross(p, w);
        const double d = detail::dot(p, w);
        return {(m * w.x + 2 * (c.x + p.x * d)) / 4, (m * w.y + 2 * (c.y + p.y * d)) / 4,
                (m * w.z + 2 * (c.z + p.z * d)) / 4};
    }
    if (detail::max_abs(w) == 0) return {0, 0, 0};
    if (detail::max_abs(p) == 0) return {w.x / 4, w.y / 4, w.z / 4};
    // 1 - |p|^2: compensated while the squares are in range, else in wide arithmetic.
    using detail::make_wide, detail::mul;
    const detail::wide x0 = make_wide(p.x), x1 = make_wide(p.y), x2 = make_wide(p.z);
    const detail::wide m =
        p2 <= 0x1p600 ? make_wide(detail::one_minus_squared_norm(p))
                      : detail::add(make_wide(1), detail::neg(detail::add(detail::add(mul(x0, x0), mul(x1, x1)), mul(x2, x2))));
    return detail::rate_wide(p, w, m, 2.0, -2);
}

}  // namespace quatref::fast

// quatref reference — Euler angles, all 12 sequences, intrinsic and extrinsic
// (reference/CONVENTIONS.md section 13: definitions, canonical ranges, the
// gimbal-lock rule and the derivation of every formula below).
//
// from_euler is the definition (a product of three axis quaternions); to_euler
// is the quaternion-direct inverse of section 13 (atan2 of exact sums, so that
// gimbal lock is detected exactly); the matrix routes are independent second
// routes that the verification suite compares with the first.
#pragma once

#include "matrix_to_quaternion.hpp"

#include <array>
#include <string>

namespace quatref::ref {

/// Three axes (0 = x, 1 = y, 2 = z), i != j, j != k, and how they are read.
struct euler_sequence {
    int i = 2, j = 1, k = 0;
    bool extrinsic = false;
    friend bool operator==(const euler_sequence&, const euler_sequence&) = default;
    bool proper() const { return i == k; }  ///< proper Euler (i, j, i), else Tait-Bryan
    /// The axis that is neither i nor j.
    int other() const { return 3 - i - j; }
    /// +1 when (i, j, other) is a cyclic permutation of (x, y, z), else -1.
    int parity() const { return (j - i + 3) % 3 == 1 ? 1 : -1; }
    /// The same rotation read the other way: extrinsic (i, j, k) = intrinsic (k, j, i).
    euler_sequence reversed() const { return {k, j, i, !extrinsic}; }
};

namespace detail {
inline const char* axis_letters = "xyz";
}

/// "intrinsic_zyx", "extrinsic_xyx", ...
inline std::string name_of(const euler_sequence& s) {
    std::string n = s.extrinsic ? "extrinsic_" : "intrinsic_";
    for (int a : {s.i, s.j, s.k}) n += detail::axis_letters[a];
    return n;
}

/// The 24 sequences: intrinsic, then extrinsic, each Tait-Bryan
/// (xyz xzy yxz yzx zxy zyx) then proper Euler (xyx xzx yxy yzy zxz zyz).
inline const std::array<euler_sequence, 24>& all_euler_sequences() {
    static const std::array<euler_sequence, 24> all = [] {
        std::array<euler_sequence, 24> a{};
        std::size_t n = 0;
        for (bool ext : {false, true}) {
            for (const char* t : {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"})
                a[n++] = {t[0] - 'x', t[1] - 'x', t[2] - 'x', ext};
        }
        return a;
    }();
    return all;
}

/// Parses name_of's form; throws std::invalid_argument for anything else.
inline euler_sequence parse_euler_sequence(const std::string& name) {
    for (const euler_sequence& s : all_euler_sequences())
        if (name_of(s) == name) return s;
    throw std::invalid_argument("unknown Euler sequence '" + name + "' (want e.g. intrinsic_zyx, extrinsic_xyx)");
}

namespace detail {
template <class T>
const T& axis_of(const vec3<T>& v, int a) {
    return a == 0 ? v.x : (a == 1 ? v.y : v.z);
}
template <class T>
T& axis_of(vec3<T>& v, int a) {
    return const_cast<T&>(axis_of(static_cast<const vec3<T>&>(v), a));
}
/// The quaternion q_axis(angle) = [cos(angle/2), sin(angle/2) e_axis] (eq. 14).
template <class T>
quat<T> axis_quaternion(int axis, const T& angle) {
    using std::cos;
    using std::sin;
    vec3<T> v{};
    axis_of(v, axis) = sin(angle / T(2));
    return quat<T>::from_parts(cos(angle / T(2)), v);
}
/// The active elementary matrix R_axis(angle), written out (not from a quaternion).
template <class T>
mat3<T> axis_matrix(int axis, const T& angle) {
    using std::cos;
    using std::sin;
    const T c = cos(angle), s = sin(angle);
    mat3<T> r = identity3<T>();
    const int p = (axis + 1) % 3, n = (axis + 2) % 3;  // R e_p = c e_p + s e_n
    r(p, p) = c, r(n, n) = c, r(n, p) = s, r(p, n) = -s;
    return r;
}
/// x wrapped into (-pi, pi], for x in (-3 pi, 3 pi].
template <class T>
T wrap_angle(T x) {
    const T two_pi = T(2) * pi<T>();
    if (x > pi<T>()) x -= two_pi;
    else if (x <= -pi<T>()) x += two_pi;
    return x;
}
template <class T>
T hypot_of(const T& a, const T& b) {
    return sqrt_of(a * a + b * b);
}

}  // namespace detail

/// Gimbal lock as a decision made by the caller. `detect` (the default) finds
/// it from q, exactly when q's components are exact (atan2 pairs of sums of
/// two inputs vanish only when those sums are exactly 0). A caller whose q is
/// itself rounded (the quaternion of a nearest rotation) decides exactly
/// elsewhere and says which pair of section 13 is lost: `delta_lost` (Tait-Bryan
/// b = +pi/2, proper b = 0), `sigma_lost` (Tait-Bryan b = -pi/2, proper b = pi),
/// or `none`. The pairs are those of the intrinsic sequence computed (for an
/// extrinsic sequence, the reversed intrinsic one).
enum class euler_lock { detect, none, sigma_lost, delta_lost };

namespace detail {
/// The angles of intrinsic (i, j, k) for q (section 13, quaternion-direct).
/// At gimbal lock the angle zeroed is the third (zero_first = false) or the
/// first (zero_first = true, for an extrinsic sequence read reversed).
template <class T>
vec3<T> intrinsic_angles(const euler_sequence& s, const quat<T>& q, bool zero_first,
                         euler_lock lock = euler_lock::detect) {
    using std::atan2;
    const vec3<T> v = q.vec();
    const T q0 = q.w, qi = axis_of(v, s.i), qj = axis_of(v, s.j);
    const T ql = T(s.parity()) * axis_of(v, s.other());
    // (cos, sin) pairs of sigma and delta, each scaled by a non-negative factor
    // (the factor is the (cos, sin) pair of b/2, or of beta = b/2 + pi/4).
    T sig_c, sig_s, del_c, del_s;
    if (s.proper()) sig_c = q0, sig_s = qi, del_c = qj, del_s = ql;
    else sig_c = q0 + qj, sig_s = qi + ql, del_c = q0 - qj, del_s = qi - ql;
    const T sig_r = hypot_of(sig_c, sig_s), del_r = hypot_of(del_c, del_s);
    const bool sigma_lost = lock == euler_lock::detect ? sig_r == T(0) : lock == euler_lock::sigma_lost;
    const bool delta_lost = lock == euler_lock::detect ? del_r == T(0) : lock == euler_lock::delta_lost;
    // Proper: b = 2 atan2(sin(b/2), cos(b/2)). Tait-Bryan: b = 2 beta - pi/2
    // would cancel near b = 0 (and give 1e-60 instead of an exact 0); instead
    // with |q| = 1, sin b = -cos(2 beta) = (sig_r^2 - del_r^2)/2 = 2 (q0 qj + qi ql')
    // and cos b = sin(2 beta) = sig_r del_r (both scale as |q|^2, which atan2
    // ignores), so b = atan2(2 (q0 qj + qi ql'), sig_r del_r).
    T b = s.proper() ? T(2) * atan2(del_r, sig_r) : atan2(T(2) * (q0 * qj + qi * ql), sig_r * del_r);
    // At a decided lock the lost radius is 0 exactly, so b is what the formula
    // gives there: Tait-Bryan +-pi/2, proper 0 or pi.
    if (delta_lost) b = s.proper() ? T(0) : pi<T>() / T(2);
    if (sigma_lost) b = s.proper() ? pi<T>() : -pi<T>() / T(2);
    const T sigma = sigma_lost ? T(0) : atan2(sig_s, sig_c);
    const T delta = delta_lost ? T(0) : atan2(del_s, del_c);
    // a = sigma + delta, c' = sigma - delta (c = s c' for Tait-Bryan, c = c' proper).
    T a, c1;
    if (delta_lost) {         // only a + c' = 2 sigma is determined
        a = zero_first ? T(0) : T(2) * sigma;
        c1 = zero_first ? T(2) * sigma : T(0);
    } else if (sigma_lost) {  // only a - c' = 2 delta is determined
        a = zero_first ? T(0) : T(2) * delta;
        c1 = zero_first ? T(-2) * delta : T(0);
    } else {
        a = sigma + delta;
        c1 = sigma - delta;
    }
    const T c = s.proper() ? c1 : T(s.parity()) * c1;
    return {wrap_angle(a), b, wrap_angle(c)};
}
}  // namespace detail

// ---- angles -> rotation (the definition) -----------------------------------
/// intrinsic: q_i(a) (.) q_j(b) (.) q_k(c); extrinsic: q_k(c) (.) q_j(b) (.) q_i(a).
/// Any finite angles (no range is required of the input).
template <class T>
quat<T> from_euler(const euler_sequence& s, const vec3<T>& angles) {
    detail::require_finite(angles, "from_euler");
    const quat<T> qa = detail::axis_quaternion(s.i, angles.x);
    const quat<T> qb = detail::axis_quaternion(s.j, angles.y);
    const quat<T> qc = detail::axis_quaternion(s.k, angles.z);
    return s.extrinsic ? hamilton(hamilton(qc, qb), qa) : hamilton(hamilton(qa, qb), qc);
}

/// The same rotation as a product of elementary matrices (second route).
template <class T>
mat3<T> active_matrix_from_euler(const euler_sequence& s, const vec3<T>& angles) {
    detail::require_finite(angles, "active_matrix_from_euler");
    const mat3<T> ra = detail::axis_matrix(s.i, angles.x);
    const mat3<T> rb = detail::axis_matrix(s.j, angles.y);
    const mat3<T> rc = detail::axis_matrix(s.k, angles.z);
    return s.extrinsic ? rc * rb * ra : ra * rb * rc;
}

// ---- rotation -> angles ------------------------------------------------------
/// The angles (a, b, c) of the rotation of q/|q| in the canonical ranges:
/// a, c in (-pi, pi]; b in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper).
/// At gimbal lock the third angle is 0. q = 0 and non-finite q are refused.
template <class T>
vec3<T> to_euler(const euler_sequence& s, const quat<T>& q, euler_lock lock = euler_lock::detect) {
    detail::require_nonzero(q, "to_euler");
    if (!s.extrinsic) return detail::intrinsic_angles(s, q, false, lock);
    const vec3<T> r = detail::intrinsic_angles(s.reversed(), q, true, lock);
    return {r.z, r.y, r.x};
}

/// The angles of the rotation nearest to M (section 11), for any matrix the
/// reference accepts as a rotation (reflections and singular matrices refused).
template <class T>
vec3<T> euler_from_active_matrix(const euler_sequence& s, const mat3<T>& m) {
    return detail::named("euler_from_active_matrix", [&] { return to_euler(s, quaternion_from_active_matrix(m)); });
}

/// Second route, for verification away from gimbal lock only: the angles read
/// off the entries of an exactly orthogonal R (section 13, "Angles from a
/// matrix"). At gimbal lock the split it returns is arbitrary.
template <class T>
vec3<T> euler_from_matrix_entries(const euler_sequence& s, const mat3<T>& r) {
    if (s.extrinsic) {
        const vec3<T> v = euler_from_matrix_entries(s.reversed(), r);
        return {v.z, v.y, v.x};
    }
    using std::atan2;
    const int i = s.i, j = s.j, l = s.other();
    const T sg = T(s.parity());
    if (s.proper())
        return {atan2(r(j, i), -sg * r(l, i)), atan2(detail::hypot_of(r(i, j), r(i, l)), r(i, i)),
                atan2(r(i, j), sg * r(i, l))};
    return {atan2(-sg * r(j, l), r(l, l)), atan2(sg * r(i, l), detail::hypot_of(r(i, i), r(i, j))),
            atan2(-sg * r(i, j), r(i, i))};
}

/// Gimbal lock, exactly: only a + c or a - c is determined by the rotation.
template <class T>
bool at_gimbal_lock(const euler_sequence& s, const quat<T>& q) {
    detail::require_nonzero(q, "at_gimbal_lock");
    const euler_sequence in = s.extrinsic ? s.reversed() : s;
    const vec3<T> v = q.vec();
    const T q0 = q.w, qi = detail::axis_of(v, in.i), qj = detail::axis_of(v, in.j);
    const T ql = T(in.parity()) * detail::axis_of(v, in.other());
    if (in.proper()) return (q0 == T(0) && qi == T(0)) || (qj == T(0) && ql == T(0));
    return (q0 + qj == T(0) && qi + ql == T(0)) || (q0 - qj == T(0) && qi - ql == T(0));
}

}  // namespace quatref::ref

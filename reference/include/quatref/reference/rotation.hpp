// quatref reference — quaternions as rotations, sections 3.1-3.4.
//
// Convention (CONVENTIONS.md): Hamilton product, active rotation
// v' = q (.) v (.) q*, q = [cos(psi/2), sin(psi/2) n] rotates by +psi about n
// (right-handed). Non-unit, non-zero q stands for the rotation of q/|q|.
#pragma once

#include "algebra.hpp"

namespace quatref::ref {

namespace detail {
template <class T>
void require_nonzero(const quat<T>& q, const char* op) {
    require_finite(q, op);
    if (is_zero(q))
        throw invalid_input(invalid_input::kind::zero_quaternion,
                            std::string(op) + ": the zero quaternion is not a rotation");
}
/// The sign (+1 or -1) that makes the first non-zero of (w, x, y, z) positive.
template <class T>
int canonical_sign(const quat<T>& q) {
    for (std::size_t i = 0; i < 4; ++i) {
        if (component(q, i) > T(0)) return 1;
        if (component(q, i) < T(0)) return -1;
    }
    return 1;
}
}  // namespace detail

// ---- section 3.4: double cover ---------------------------------------------
/// The canonical representative of {q, -q}: w > 0, or w = 0 and the first
/// non-zero of (x, y, z) positive. Does not normalise.
template <class T>
quat<T> canonical(const quat<T>& q) {
    detail::require_nonzero(q, "canonical");
    return detail::canonical_sign(q) > 0 ? q : negate(q);
}

/// True when q and p are the same rotation: p = c q for some real c != 0
/// (for unit quaternions, p = q or p = -q). Exact test, no tolerance.
template <class T>
bool same_rotation(const quat<T>& q, const quat<T>& p) {
    detail::require_nonzero(q, "same_rotation");
    detail::require_nonzero(p, "same_rotation");
    // Parallel 4-vectors: every 2x2 minor q_i p_j - q_j p_i vanishes, and the
    // direction sign does not matter (double cover).
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i + 1; j < 4; ++j)
            if (component(q, i) * component(p, j) != component(q, j) * component(p, i)) return false;
    return true;
}

// ---- eq. 14: axis-angle ------------------------------------------------------
/// q = [cos(psi/2), sin(psi/2) n], eq. 14, with n = axis/|axis| (any non-zero
/// axis is accepted and normalised; a zero axis is invalid_input).
template <class T>
quat<T> from_axis_angle(const vec3<T>& axis, const T& angle) {
    detail::require_finite(axis, "from_axis_angle");
    detail::require_finite(angle, "from_axis_angle");
    const T len = length(axis);
    if (len == T(0))
        throw invalid_input(invalid_input::kind::zero_axis, "from_axis_angle: zero axis");
    using std::cos;
    using std::sin;
    const T half = angle / T(2);
    const T s = sin(half) / len;
    return quat<T>::from_parts(cos(half), s * axis);
}

template <class T>
struct axis_angle {
    vec3<T> axis;  ///< unit axis
    T angle;       ///< in [0, pi]
};

/// Inverse of eq. 14 for the rotation of q/|q|. Angle in [0, pi] from
/// 2 atan2(|v|, |w|) (no acos: it is accurate at every angle). Axis: the
/// direction of v for the canonical sign of q. At angle 0 the axis is
/// arbitrary and defined as (1, 0, 0); at angle pi (w = 0) both n and -n are
/// right and the one whose first non-zero component is positive is returned.
template <class T>
axis_angle<T> to_axis_angle(const quat<T>& q) {
    detail::require_nonzero(q, "to_axis_angle");
    const quat<T> c = canonical(q);
    const vec3<T> v = c.vec();
    const T vlen = length(v);
    if (vlen == T(0)) return {{T(1), T(0), T(0)}, T(0)};
    using std::atan2;
    return {{v.x / vlen, v.y / vlen, v.z / vlen}, T(2) * atan2(vlen, c.w)};
}

// ---- eqs. 12, 13, 15: composition ------------------------------------------
/// The rotation "q_first, then q_then": q = q_then (.) q_first (eq. 15 and
/// the summary after it: q = q2 (.) q1).
template <class T>
quat<T> compose(const quat<T>& q_then, const quat<T>& q_first) {
    return hamilton(q_then, q_first);
}

/// Rodrigues' composition formula, eq. 13 (corrected, ERRATA.md E3): the
/// half-angle parameters [cos(gamma/2), sin(gamma/2) n] of Q(alpha l) Q(beta m),
/// rotation about m by beta followed by rotation about l by alpha (eq. 12).
/// l and m must be unit vectors. Written from eq. 13, independently of eq. 5.
template <class T>
quat<T> rodrigues_compose(const T& alpha, const vec3<T>& l, const T& beta, const vec3<T>& m) {
    using std::cos;
    using std::sin;
    const T ca = cos(alpha / T(2)), sa = sin(alpha / T(2));
    const T cb = cos(beta / T(2)), sb = sin(beta / T(2));
    const T c = ca * cb - sa * sb * dot(l, m);
    const vec3<T> s = (sa * cb) * l + (ca * sb) * m + (sa * sb) * cross(l, m);
    return quat<T>::from_parts(c, s);
}

// ---- eqs. 17, 18: rotation operator -----------------------------------------
/// b = q (.) [0, a] (.) q^-1: eq. 18 with q^-1 in place of q* so that a non-unit
/// q rotates (by q/|q|) instead of also scaling by |q|^2. For unit q it is
/// exactly eq. 18.
template <class T>
vec3<T> rotate(const quat<T>& q, const vec3<T>& a) {
    detail::require_nonzero(q, "rotate");
    detail::require_finite(a, "rotate");
    return hamilton(hamilton(q, quat<T>::pure(a)), inverse(q)).vec();
}

/// The literal sandwich q (.) [0, a] (.) q* of eq. 18: a rotation scaled by
/// |q|^2 when q is not unit. For auditing libraries that do exactly this.
template <class T>
vec3<T> sandwich(const quat<T>& q, const vec3<T>& a) {
    return hamilton(hamilton(q, quat<T>::pure(a)), conjugate(q)).vec();
}

/// The passive (frame) rotation: the coordinates of a in the frame rotated by
/// q, q^-1 (.) [0, a] (.) q = A(q) a with A the attitude matrix of eq. 19.
template <class T>
vec3<T> rotate_passive(const quat<T>& q, const vec3<T>& a) {
    return detail::named("rotate_passive", [&] { return rotate(inverse(q), a); });
}

// ---- eqs. 19, 20: rotation matrices ------------------------------------------
/// Active rotation matrix R(q): R a = rotate(q, a). Eq. 20 with the sign of the
/// skew term flipped, divided by |q|^2:
///   R = ((q0^2 - |v|^2) I + 2 q0 [v x] + 2 v v^T) / |q|^2.
template <class T>
mat3<T> active_matrix(const quat<T>& q) {
    detail::require_nonzero(q, "active_matrix");
    const vec3<T> v = q.vec();
    const T n2 = squared_norm(q);
    const mat3<T> r = (q.w * q.w - dot(v, v)) * identity3<T>() + (T(2) * q.w) * skew(v) +
                      T(2) * outer(v, v);
    return (T(1) / n2) * r;
}

/// Passive (attitude) matrix A(q) = R(q)^T: eq. 19 as corrected in ERRATA.md
/// (E5) and eq. 20, divided by |q|^2. Written entry by entry from eq. 19 so that
/// A = R^T is a checked relation.
template <class T>
mat3<T> passive_matrix(const quat<T>& q) {
    detail::require_nonzero(q, "passive_matrix");
    const T &q0 = q.w, &q1 = q.x, &q2 = q.y, &q3 = q.z;
    const T n2 = squared_norm(q);
    mat3<T> a;
    a.m = {{{q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, T(2) * (q1 * q2 + q0 * q3), T(2) * (q1 * q3 - q0 * q2)},
            {T(2) * (q1 * q2 - q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, T(2) * (q2 * q3 + q0 * q1)},
            {T(2) * (q1 * q3 + q0 * q2), T(2) * (q2 * q3 - q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3}}};
    return (T(1) / n2) * a;
}

}  // namespace quatref::ref

// quatref reference — beyond the design document: exp and log, rotation
// vectors, slerp and the angle between rotations (every audited library has
// them). Conventions as in rotation.hpp.
#pragma once

#include "rotation.hpp"

namespace quatref::ref {

/// exp(q) = e^w [cos|v|, sin|v| v/|v|] (the power series of q), exp([w, 0]) = [e^w, 0].
template <class T>
quat<T> exp(const quat<T>& q) {
    detail::require_finite(q, "exp");
    using std::cos;
    using std::exp;
    using std::sin;
    const T ew = exp(q.w);
    const vec3<T> v = q.vec();
    const T vn = length(v);
    if (vn == T(0)) return {ew, T(0), T(0), T(0)};
    return quat<T>::from_parts(ew * cos(vn), (ew * sin(vn) / vn) * v);
}

/// The principal logarithm: log(q) = [ln|q|, atan2(|v|, w) v/|v|], so that
/// exp(log(q)) = q and the vector part has length in [0, pi]. For a negative
/// real q (v = 0, w < 0) every [ln|q|, pi n] is a logarithm; the one with
/// n = (1, 0, 0) is returned. log(0) is invalid_input.
template <class T>
quat<T> log(const quat<T>& q) {
    detail::require_nonzero(q, "log");
    using std::atan2;
    using std::log;
    const T n = norm(q);
    const vec3<T> v = q.vec();
    const T vn = length(v);
    if (vn == T(0)) {
        if (q.w > T(0)) return {log(n), T(0), T(0), T(0)};
        return {log(n), pi<T>(), T(0), T(0)};
    }
    return quat<T>::from_parts(log(n), (atan2(vn, q.w) / vn) * v);
}

/// Rotation vector r = angle * axis -> unit quaternion exp([0, r/2]).
template <class T>
quat<T> from_rotation_vector(const vec3<T>& r) {
    return exp(quat<T>::pure((T(1) / T(2)) * r));
}

/// Unit quaternion (any non-zero q, read as q/|q|) -> rotation vector with
/// |r| in [0, pi]: 2 vec(log(canonical(q/|q|))). At angle pi both r and -r are
/// right; the one from the canonical sign (rotation.hpp) is returned.
template <class T>
vec3<T> to_rotation_vector(const quat<T>& q) {
    return detail::named("to_rotation_vector", [&] { return T(2) * log(canonical(normalize(q))).vec(); });
}

/// The angle in [0, pi] of the rotation taking p to q: 2 atan2(|v|, |w|) of
/// p^-1 (.) q, double cover folded.
template <class T>
T angle_between(const quat<T>& p, const quat<T>& q) {
    detail::require_nonzero(p, "angle_between");
    detail::require_nonzero(q, "angle_between");
    const quat<T> d = hamilton(conjugate(normalize(p)), normalize(q));
    using std::atan2;
    return T(2) * atan2(length(d.vec()), detail::abs_of(d.w));
}

/// q^t for unit q: exp(t log q).
template <class T>
quat<T> power(const quat<T>& q, const T& t) {
    detail::require_finite(t, "power");
    return detail::named("power", [&] { return exp(scale(t, log(q))); });
}

/// Which arc slerp takes: `shorter` decides from the sign of a . b as
/// computed; a caller that has decided that sign exactly (the vector
/// generator, from the inputs in rationals) says `as_given` (a . b >= 0: b as
/// it is) or `negated` (-b), so that a rounded 0 cannot flip the arc.
enum class slerp_arc { shorter, as_given, negated };

/// Spherical linear interpolation along the shorter arc:
/// slerp(q0, q1, t) = q0 (.) (q0^-1 (.) q1')^t, q1' = +-q1 with q0.q1' >= 0.
/// Inputs are normalised; t outside [0, 1] extrapolates along the same great
/// circle. When q0.q1 = 0 both arcs are equally short and q1 itself is used
/// (either answer is acceptable there).
template <class T>
quat<T> slerp(const quat<T>& q0, const quat<T>& q1, const T& t, slerp_arc arc = slerp_arc::shorter) {
    return detail::named("slerp", [&] {
        const quat<T> a = normalize(q0);
        quat<T> b = normalize(q1);
        if (arc == slerp_arc::negated || (arc == slerp_arc::shorter && dot4(a, b) < T(0))) b = negate(b);
        return hamilton(a, power(hamilton(conjugate(a), b), t));
    });
}

}  // namespace quatref::ref

// quatref reference — Rodrigues parameters (Gibbs vector) and modified
// Rodrigues parameters, with their composition, shadow set and kinematics
// (reference/CONVENTIONS.md section 14: definitions and derivations). The
// rotation vector is to_rotation_vector / from_rotation_vector (exp_log.hpp):
// one definition.
#pragma once

#include "rotation.hpp"

namespace quatref::ref {

namespace detail {
[[noreturn]] inline void parameter_singularity(const char* op, const char* why) {
    throw invalid_input(invalid_input::kind::parameter_singularity, std::string(op) + ": " + why);
}
}  // namespace detail

// ---- Rodrigues parameters (Gibbs vector) -------------------------------------
/// g = v / q0 = tan(psi/2) n, the same for q and -q (and any c q, c != 0).
/// A half turn (q0 = 0) has none: parameter_singularity.
template <class T>
vec3<T> to_rodrigues(const quat<T>& q) {
    detail::require_nonzero(q, "to_rodrigues");
    if (q.w == T(0)) detail::parameter_singularity("to_rodrigues", "a rotation by pi (q0 = 0) has no Rodrigues parameters");
    return (T(1) / q.w) * q.vec();
}

/// q = [1, g] / sqrt(1 + |g|^2): unit, scalar part positive.
template <class T>
quat<T> from_rodrigues(const vec3<T>& g) {
    detail::require_finite(g, "from_rodrigues");
    const T r = T(1) / detail::sqrt_of(T(1) + dot(g, g));
    return quat<T>::from_parts(r, r * g);
}

/// "First g1, then g2": the parameters of q2 (.) q1, i.e. q2 (.) q1 divided
/// by q2_0 q1_0: (g1 + g2 + g2 x g1) / (1 - g2 . g1). A result turning by pi
/// (g2 . g1 = 1) is parameter_singularity.
template <class T>
vec3<T> compose_rodrigues(const vec3<T>& g2_then, const vec3<T>& g1_first) {
    detail::require_finite(g2_then, "compose_rodrigues");
    detail::require_finite(g1_first, "compose_rodrigues");
    const T d = T(1) - dot(g2_then, g1_first);
    if (d == T(0)) detail::parameter_singularity("compose_rodrigues", "the composition turns by pi (g2 . g1 = 1)");
    return (T(1) / d) * (g1_first + g2_then + cross(g2_then, g1_first));
}

/// g' = 1/2 (I + [g x] + g g^T) w for q' = 1/2 q (.) [0, w] (body rate).
template <class T>
vec3<T> rodrigues_rate(const vec3<T>& g, const vec3<T>& w) {
    detail::require_finite(g, "rodrigues_rate");
    detail::require_finite(w, "rodrigues_rate");
    return (T(1) / T(2)) * (w + cross(g, w) + dot(g, w) * g);
}

// ---- modified Rodrigues parameters -------------------------------------------
/// p = v / (1 + q0) for the canonical unit quaternion (q0 >= 0), so |p| <= 1:
/// sign(q) v / (|q| + |q0|) without normalising first.
template <class T>
vec3<T> to_mrp(const quat<T>& q) {
    detail::require_nonzero(q, "to_mrp");
    const quat<T> c = canonical(q);
    return (T(1) / (norm(c) + c.w)) * c.vec();
}

/// q = [1 - |p|^2, 2 p] / (1 + |p|^2) for any p (a shadow set too).
template <class T>
quat<T> from_mrp(const vec3<T>& p) {
    detail::require_finite(p, "from_mrp");
    const T p2 = dot(p, p);
    const T r = T(1) / (T(1) + p2);
    return quat<T>::from_parts(r * (T(1) - p2), (T(2) * r) * p);
}

/// The shadow set -p / |p|^2: the MRP of -q, the same rotation. The identity
/// (p = 0) has its shadow at infinity: parameter_singularity.
template <class T>
vec3<T> mrp_shadow(const vec3<T>& p) {
    detail::require_finite(p, "mrp_shadow");
    const T p2 = dot(p, p);
    if (p2 == T(0)) detail::parameter_singularity("mrp_shadow", "the identity (p = 0) has no shadow set");
    return (T(-1) / p2) * p;
}

/// p' = 1/4 ((1 - |p|^2) I + 2 [p x] + 2 p p^T) w (body rate; also for a shadow set).
template <class T>
vec3<T> mrp_rate(const vec3<T>& p, const vec3<T>& w) {
    detail::require_finite(p, "mrp_rate");
    detail::require_finite(w, "mrp_rate");
    return (T(1) / T(4)) * ((T(1) - dot(p, p)) * w + T(2) * cross(p, w) + (T(2) * dot(p, w)) * p);
}

}  // namespace quatref::ref

// quatref reference — quaternion kinematics, section 4.
//
// Body-frame angular rate w, Hamilton convention: q maps body to reference
// frame (active), and  q' = 1/2 q (.) [0, w].
#pragma once

#include "algebra.hpp"

namespace quatref::ref {

/// Omega(w) of eq. 24 (corrected, ERRATA.md E8): q' = 1/2 Omega(w) q.
/// It is the right-multiplication matrix of the pure quaternion [0, w].
template <class T>
mat4<T> omega_matrix(const vec3<T>& w) {
    mat4<T> m;
    m.m = {{{T(0), -w.x, -w.y, -w.z},
            {w.x, T(0), w.z, -w.y},
            {w.y, -w.z, T(0), w.x},
            {w.z, w.y, -w.x, T(0)}}};
    return m;
}

/// The quaternion matrix of eq. 25: q' = 1/2 Xi(q) [0, w]; Xi(q) = L(q), the
/// left-multiplication matrix of the Hamilton product.
template <class T>
mat4<T> xi_matrix(const quat<T>& q) {
    return left_matrix(q);
}

/// q' = 1/2 Omega(w) q, eq. 24.
template <class T>
quat<T> derivative_eq24(const quat<T>& q, const vec3<T>& w) {
    return scale(T(1) / T(2), omega_matrix(w) * q);
}

/// q' = 1/2 Xi(q) [0, w], eq. 25.
template <class T>
quat<T> derivative_eq25(const quat<T>& q, const vec3<T>& w) {
    return scale(T(1) / T(2), xi_matrix(q) * quat<T>::pure(w));
}

/// The discrete transition matrix Omega-bar of eqs. 26-27, corrected and in the
/// document's scalar-first storage (ERRATA.md E9), for rate w held over dt:
///   Omega-bar = [[ c, -psi^T ], [ psi, c I - [psi x] ]],
///   c = cos(|w| dt / 2),  psi = sin(|w| dt / 2) w / |w|,
/// with the limit psi = 0, c = 1 at w = 0. It equals R([c, psi]), the right
/// multiplication by exp([0, w dt / 2]), so it is orthogonal and exact for a
/// constant rate.
template <class T>
mat4<T> transition_matrix(const vec3<T>& w, const T& dt) {
    detail::require_finite(w, "transition_matrix");
    detail::require_finite(dt, "transition_matrix");
    const T wn = length(w);
    T c(1);
    vec3<T> psi{T(0), T(0), T(0)};
    if (wn != T(0)) {  // at w = 0 the limit above; the quotient below is exact in the limit
        using std::cos;
        using std::sin;
        const T half = wn * dt / T(2);
        c = cos(half);
        psi = (sin(half) / wn) * w;
    }
    mat4<T> m;
    m.m = {{{c, -psi.x, -psi.y, -psi.z},
            {psi.x, c, psi.z, -psi.y},
            {psi.y, -psi.z, c, psi.x},
            {psi.z, psi.y, -psi.x, c}}};
    return m;
}

/// q_{k+1} = Omega-bar(w_k) q_k, eq. 26.
template <class T>
quat<T> propagate(const quat<T>& q, const vec3<T>& w, const T& dt) {
    detail::require_finite(q, "propagate");
    return detail::named("propagate", [&] { return transition_matrix(w, dt) * q; });
}

}  // namespace quatref::ref

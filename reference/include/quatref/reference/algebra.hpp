// quatref reference — quaternion algebra, section 2 of the design document.
#pragma once

#include "linalg.hpp"

#include <string>

namespace quatref::ref {

template <class T>
bool all_finite(const quat<T>& q) {
    return detail::is_finite(q.w) && detail::is_finite(q.x) && detail::is_finite(q.y) &&
           detail::is_finite(q.z);
}

namespace detail {
template <class T>
void require_finite(const quat<T>& q, const char* op) {
    if (!all_finite(q))
        throw invalid_input(invalid_input::kind::non_finite,
                            std::string(op) + ": quaternion has a NaN or infinite component");
}
template <class T>
void require_finite(const vec3<T>& v, const char* op) {
    if (!all_finite(v))
        throw invalid_input(invalid_input::kind::non_finite,
                            std::string(op) + ": vector has a NaN or infinite component");
}
template <class T>
void require_finite(const T& s, const char* op) {
    if (!is_finite(s))
        throw invalid_input(invalid_input::kind::non_finite,
                            std::string(op) + ": scalar is NaN or infinite");
}
template <class T>
bool is_zero(const quat<T>& q) {
    return q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0);
}
}  // namespace detail

// ---- eq. 4: addition, subtraction, scalar multiplication -----------------
template <class T>
quat<T> add(const quat<T>& a, const quat<T>& b) {  // eq. 4
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
quat<T> subtract(const quat<T>& a, const quat<T>& b) {  // eq. 4
    return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
quat<T> scale(const T& lambda, const quat<T>& a) {  // eq. 4
    return {lambda * a.w, lambda * a.x, lambda * a.y, lambda * a.z};
}
template <class T>
quat<T> negate(const quat<T>& a) {
    return {-a.w, -a.x, -a.y, -a.z};
}

// ---- eqs. 5, 6: the two products -----------------------------------------
/// Hamilton product a (.) b, eq. 5:
///   [a0 b0 - va.vb,  a0 vb + b0 va + va x vb].
/// Agrees with i^2 = j^2 = k^2 = ijk = -1, ij = k (eq. 2).
template <class T>
quat<T> hamilton(const quat<T>& a, const quat<T>& b) {
    const vec3<T> va = a.vec(), vb = b.vec();
    return quat<T>::from_parts(a.w * b.w - dot(va, vb), a.w * vb + b.w * va + cross(va, vb));
}

/// Shuster (Markley-Crassidis) product a (x) b, eq. 6:
///   [a0 b0 - va.vb,  a0 vb + b0 va - va x vb].
/// Written from eq. 6 itself, not as hamilton(b, a), so that the identity
/// a (x) b = b (.) a (CONVENTIONS.md) is a checked theorem, not a definition.
template <class T>
quat<T> shuster(const quat<T>& a, const quat<T>& b) {
    const vec3<T> va = a.vec(), vb = b.vec();
    return quat<T>::from_parts(a.w * b.w - dot(va, vb), a.w * vb + b.w * va - cross(va, vb));
}

// ---- eq. 8: conjugate ------------------------------------------------------
template <class T>
quat<T> conjugate(const quat<T>& q) {  // eq. 8
    return {q.w, -q.x, -q.y, -q.z};
}

// ---- eqs. 10, 11: norm -----------------------------------------------------
/// |q|^2 = q0^2 + |v|^2, the scalar part of q (.) q* (eq. 11, corrected: see
/// ERRATA.md E4). Named so that it cannot be mistaken for the norm itself.
template <class T>
T squared_norm(const quat<T>& q) {
    return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

/// |q| = sqrt(s^2 + v^2), eq. 10.
template <class T>
T norm(const quat<T>& q) {
    return detail::sqrt_of(squared_norm(q));
}

// ---- eq. 9: inverse --------------------------------------------------------
/// q^-1 = q* / |q|^2, eq. 9. A zero quaternion has no inverse: invalid_input.
template <class T>
quat<T> inverse(const quat<T>& q) {
    detail::require_finite(q, "inverse");
    if (detail::is_zero(q))
        throw invalid_input(invalid_input::kind::zero_quaternion, "inverse: zero quaternion has no inverse");
    const T n2 = squared_norm(q);
    const quat<T> c = conjugate(q);
    return {c.w / n2, c.x / n2, c.y / n2, c.z / n2};
}

/// q / |q|. A zero quaternion has no direction: invalid_input.
template <class T>
quat<T> normalize(const quat<T>& q) {
    detail::require_finite(q, "normalize");
    if (detail::is_zero(q))
        throw invalid_input(invalid_input::kind::zero_quaternion, "normalize: zero quaternion");
    const T n = norm(q);
    return {q.w / n, q.x / n, q.y / n, q.z / n};
}

/// Euclidean inner product of the 4-vectors (not a quaternion product).
template <class T>
T dot4(const quat<T>& a, const quat<T>& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// ---- the 4x4 matrices of the products --------------------------------------
/// L(q): hamilton(q, p) = L(q) p  (p as a column (p0, p1, p2, p3)).
/// This is the matrix of eq. 25.
template <class T>
mat4<T> left_matrix(const quat<T>& q) {
    mat4<T> m;
    m.m = {{{q.w, -q.x, -q.y, -q.z},
            {q.x, q.w, -q.z, q.y},
            {q.y, q.z, q.w, -q.x},
            {q.z, -q.y, q.x, q.w}}};
    return m;
}

/// R(q): hamilton(p, q) = R(q) p. With q = [0, w] this is the matrix of eq. 24.
template <class T>
mat4<T> right_matrix(const quat<T>& q) {
    mat4<T> m;
    m.m = {{{q.w, -q.x, -q.y, -q.z},
            {q.x, q.w, q.z, -q.y},
            {q.y, -q.z, q.w, q.x},
            {q.z, q.y, -q.x, q.w}}};
    return m;
}

template <class T>
quat<T> operator*(const mat4<T>& a, const quat<T>& q) {
    quat<T> r;
    for (std::size_t i = 0; i < 4; ++i) {
        T s(0);
        for (std::size_t k = 0; k < 4; ++k) s += a.m[i][k] * component(q, k);
        component(r, i) = s;
    }
    return r;
}

}  // namespace quatref::ref

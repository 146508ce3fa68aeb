// quatref reference — the small amount of 3-vector and matrix algebra the
// rotation formulas need, written out element by element.
#pragma once

#include "scalar.hpp"
#include "types.hpp"

namespace quatref::ref {

template <class T> vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> vec3<T> operator-(const vec3<T>& a) { return {-a.x, -a.y, -a.z}; }
template <class T> vec3<T> operator*(const T& s, const vec3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }

template <class T> T dot(const vec3<T>& a, const vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

template <class T>
vec3<T> cross(const vec3<T>& a, const vec3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class T> T length(const vec3<T>& a) { return detail::sqrt_of(dot(a, a)); }

template <class T>
mat3<T> identity3() {
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = T(i == j ? 1 : 0);
    return r;
}

/// The cross-product matrix [v x] of section 3.3: [v x] a = v x a.
template <class T>
mat3<T> skew(const vec3<T>& v) {
    mat3<T> s;
    s.m = {{{T(0), -v.z, v.y}, {v.z, T(0), -v.x}, {-v.y, v.x, T(0)}}};
    return s;
}

template <class T>
mat3<T> outer(const vec3<T>& a, const vec3<T>& b) {
    const T av[3] = {a.x, a.y, a.z}, bv[3] = {b.x, b.y, b.z};
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = av[i] * bv[j];
    return r;
}

template <class T>
mat3<T> operator+(const mat3<T>& a, const mat3<T>& b) {
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] + b.m[i][j];
    return r;
}
template <class T>
mat3<T> operator-(const mat3<T>& a, const mat3<T>& b) {
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] - b.m[i][j];
    return r;
}
template <class T>
mat3<T> operator*(const T& s, const mat3<T>& a) {
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = s * a.m[i][j];
    return r;
}
template <class T>
mat3<T> operator*(const mat3<T>& a, const mat3<T>& b) {
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            T s(0);
            for (int k = 0; k < 3; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}
template <class T>
vec3<T> operator*(const mat3<T>& a, const vec3<T>& v) {
    return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
            a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
            a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
template <class T>
mat3<T> transpose(const mat3<T>& a) {
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
    return r;
}
template <class T>
T trace(const mat3<T>& a) { return a.m[0][0] + a.m[1][1] + a.m[2][2]; }

template <class T>
T determinant(const mat3<T>& a) {
    const auto& m = a.m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/// Inverse by the adjugate; the caller guarantees det != 0.
template <class T>
mat3<T> inverse(const mat3<T>& a) {
    const auto& m = a.m;
    const T d = determinant(a);
    mat3<T> r;
    r.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / d;
    r.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / d;
    r.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / d;
    r.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / d;
    r.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / d;
    r.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / d;
    r.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / d;
    r.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / d;
    r.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / d;
    return r;
}

/// Frobenius norm squared.
template <class T>
T frobenius_squared(const mat3<T>& a) {
    T s(0);
    for (const auto& row : a.m)
        for (const auto& e : row) s += e * e;
    return s;
}

template <class T>
mat4<T> operator*(const mat4<T>& a, const mat4<T>& b) {
    mat4<T> r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            T s(0);
            for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

template <class T>
bool all_finite(const vec3<T>& v) {
    return detail::is_finite(v.x) && detail::is_finite(v.y) && detail::is_finite(v.z);
}
template <class T>
bool all_finite(const mat3<T>& a) {
    for (const auto& row : a.m)
        for (const auto& e : row)
            if (!detail::is_finite(e)) return false;
    return true;
}

}  // namespace quatref::ref

// quatref reference — value types. Storage is scalar-first (w, x, y, z) as in
// eq. 3 of the design document: q = [q0, v], v = [q1, q2, q3]. Matrices are
// stored row-major, m[r][c], with the document's 1-based Q_rc at m[r-1][c-1].
#pragma once

#include <array>
#include <cstddef>

namespace quatref::ref {

template <class T>
struct vec3 {
    T x{}, y{}, z{};
    friend bool operator==(const vec3&, const vec3&) = default;
};

/// Quaternion q = w + x i + y j + z k, eq. 3: w = q0 (scalar part), (x, y, z) = v.
template <class T>
struct quat {
    T w{}, x{}, y{}, z{};
    vec3<T> vec() const { return {x, y, z}; }
    static quat from_parts(const T& s, const vec3<T>& v) { return {s, v.x, v.y, v.z}; }
    static quat identity() { return {T(1), T(0), T(0), T(0)}; }
    /// The pure quaternion [0, v] of eq. 17.
    static quat pure(const vec3<T>& v) { return {T(0), v.x, v.y, v.z}; }
    friend bool operator==(const quat&, const quat&) = default;
};

template <class T>
struct mat3 {
    std::array<std::array<T, 3>, 3> m{};
    T& operator()(std::size_t r, std::size_t c) { return m[r][c]; }
    const T& operator()(std::size_t r, std::size_t c) const { return m[r][c]; }
    friend bool operator==(const mat3&, const mat3&) = default;
};

template <class T>
struct mat4 {
    std::array<std::array<T, 4>, 4> m{};
    T& operator()(std::size_t r, std::size_t c) { return m[r][c]; }
    const T& operator()(std::size_t r, std::size_t c) const { return m[r][c]; }
    friend bool operator==(const mat4&, const mat4&) = default;
};

/// Component access by index in scalar-first order (0 = w).
template <class T>
const T& component(const quat<T>& q, std::size_t i) {
    switch (i) {
        case 0: return q.w;
        case 1: return q.x;
        case 2: return q.y;
        default: return q.z;
    }
}
template <class T>
T& component(quat<T>& q, std::size_t i) {
    return const_cast<T&>(component(static_cast<const quat<T>&>(q), i));
}

}  // namespace quatref::ref

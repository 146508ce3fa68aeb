// quatref reference — value types. Storage is scalar-first (w, x, y, z) as in
// eq. 3 of the design document: q = [q0, v], v = [q1, q2, q3]. Matrices are
// stored row-major, m[r][c], with the document's 1-based Q_rc at m[r-1][c-1].
#pragma once

#include <array>
#include <limits>
#include <cstddef>
#include <ios>
#include <ostream>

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

/// Printing (for test failure messages): every component in scientific
/// notation with the stream's precision, or all significant digits when the
/// stream's precision is the default 6.
namespace detail {
template <class T>
void put_scalar(std::ostream& os, const T& x) {
    const auto old = os.precision();
    if (old == 6) os.precision(std::numeric_limits<T>::max_digits10 ? std::numeric_limits<T>::max_digits10 : 40);
    os << x;
    os.precision(old);
}
}  // namespace detail

template <class T>
std::ostream& operator<<(std::ostream& os, const vec3<T>& v) {
    os << '(';
    detail::put_scalar(os, v.x), os << ", ", detail::put_scalar(os, v.y), os << ", ", detail::put_scalar(os, v.z);
    return os << ')';
}
template <class T>
std::ostream& operator<<(std::ostream& os, const quat<T>& q) {
    os << "[w=";
    detail::put_scalar(os, q.w), os << ", x=", detail::put_scalar(os, q.x), os << ", y=", detail::put_scalar(os, q.y),
        os << ", z=", detail::put_scalar(os, q.z);
    return os << ']';
}
template <class T>
std::ostream& operator<<(std::ostream& os, const mat3<T>& m) {
    os << '[';
    for (int i = 0; i < 3; ++i) {
        os << (i ? "; " : "");
        for (int j = 0; j < 3; ++j) os << (j ? ", " : ""), detail::put_scalar(os, m.m[i][j]);
    }
    return os << ']';
}

}  // namespace quatref::ref

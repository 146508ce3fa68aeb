// quatref reference — the other conventions real libraries use, expressed
// exactly in terms of the default one (CONVENTIONS.md derives each relation;
// tests/reference_conventions_test.cpp checks them).
#pragma once

#include "matrix_to_quaternion.hpp"

#include <array>

namespace quatref::ref {

enum class product_rule { hamilton, shuster };        ///< eq. 5 or eq. 6
enum class storage_order { scalar_first, scalar_last };  ///< (w,x,y,z) or (x,y,z,w)
enum class rotation_sense { active, passive };        ///< v' = R v or v' = A v = R^T v

/// A library's full convention; the default is quatref's own.
struct convention {
    product_rule product = product_rule::hamilton;
    storage_order storage = storage_order::scalar_first;
    rotation_sense sense = rotation_sense::active;
    friend bool operator==(const convention&, const convention&) = default;
};

/// Hamilton/active/scalar-first: quatref, Eigen, Boost, glm, Ceres, ROS tf2.
inline constexpr convention hamilton_convention{};
/// Shuster/passive/scalar-last: Markley-Crassidis "JPL" attitude quaternion.
inline constexpr convention jpl_convention{product_rule::shuster, storage_order::scalar_last,
                                           rotation_sense::passive};

template <class T>
std::array<T, 4> to_storage(storage_order s, const quat<T>& q) {
    if (s == storage_order::scalar_last) return {q.x, q.y, q.z, q.w};
    return {q.w, q.x, q.y, q.z};
}
template <class T>
quat<T> from_storage(storage_order s, const std::array<T, 4>& a) {
    if (s == storage_order::scalar_last) return {a[3], a[0], a[1], a[2]};
    return {a[0], a[1], a[2], a[3]};
}

template <class T>
quat<T> product(product_rule r, const quat<T>& a, const quat<T>& b) {
    return r == product_rule::hamilton ? hamilton(a, b) : shuster(a, b);
}

/// The matrix a library of sense s builds from q: R(q) or A(q) = R(q)^T.
template <class T>
mat3<T> matrix(rotation_sense s, const quat<T>& q) {
    return s == rotation_sense::active ? active_matrix(q) : passive_matrix(q);
}

template <class T>
vec3<T> rotate(rotation_sense s, const quat<T>& q, const vec3<T>& v) {
    return s == rotation_sense::active ? rotate(q, v) : rotate_passive(q, v);
}

template <class T>
quat<T> quaternion_from_matrix(rotation_sense s, const mat3<T>& m) {
    return s == rotation_sense::active ? quaternion_from_active_matrix(m) : quaternion_from_passive_matrix(m);
}

/// The composition "first p, then q" in a convention whose product is r and
/// whose matrices multiply as M(first then second) = M(second) M(first)
/// (active) or A(first then second) = A(second) A(first) (passive, attitude):
///   Hamilton/active:  q (.) p  (R(q (.) p) = R(q) R(p))
///   Shuster/passive:  q (x) p  (A(q (x) p) = A(q) A(p))
///   Hamilton/passive: p (.) q  (A(p (.) q) = A(q) A(p))
///   Shuster/active:   p (x) q  (R(p (x) q) = R(q) R(p))
template <class T>
quat<T> compose(const convention& c, const quat<T>& q_then, const quat<T>& p_first) {
    const bool natural = (c.product == product_rule::hamilton) == (c.sense == rotation_sense::active);
    return natural ? product(c.product, q_then, p_first) : product(c.product, p_first, q_then);
}

}  // namespace quatref::ref

// quatref::fast <-> Eigen 3.4. Include only where Eigen is available.
//
// Zero-copy where the layouts agree: vec3 is three contiguous doubles, as is
// Eigen::Vector3d; mat3 is nine row-major doubles, as is
// Eigen::Matrix<double, 3, 3, Eigen::RowMajor>. Eigen::Quaterniond stores
// (x, y, z, w) — the scalar last — so quaternions are converted by value
// (four moves), never reinterpreted.
#pragma once

#include "types.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <type_traits>

namespace quatref::fast {

static_assert(std::is_standard_layout_v<vec3> && sizeof(vec3) == 3 * sizeof(double));
static_assert(std::is_standard_layout_v<mat3> && sizeof(mat3) == 9 * sizeof(double));

using eigen_mat3_rowmajor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

/// Views (no copy) of our storage as Eigen objects, and back.
inline Eigen::Map<Eigen::Vector3d> as_eigen(vec3& v) { return Eigen::Map<Eigen::Vector3d>(&v.x); }
inline Eigen::Map<const Eigen::Vector3d> as_eigen(const vec3& v) { return Eigen::Map<const Eigen::Vector3d>(&v.x); }
inline Eigen::Map<eigen_mat3_rowmajor> as_eigen(mat3& m) { return Eigen::Map<eigen_mat3_rowmajor>(&m.m[0][0]); }
inline Eigen::Map<const eigen_mat3_rowmajor> as_eigen(const mat3& m) {
    return Eigen::Map<const eigen_mat3_rowmajor>(&m.m[0][0]);
}
/// A span of n vec3 as a 3 x n column-major Eigen matrix (each vector a column), no copy.
inline Eigen::Map<Eigen::Matrix3Xd> as_eigen(vec3* v, Eigen::Index n) {
    return Eigen::Map<Eigen::Matrix3Xd>(&v->x, 3, n);
}

/// Quaternions: by value (Eigen's storage order differs from ours).
inline Eigen::Quaterniond to_eigen(const quat& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
inline quat from_eigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline vec3 from_eigen(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline mat3 from_eigen(const Eigen::Matrix3d& m) {
    mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = m(i, j);
    return r;
}

}  // namespace quatref::fast

// The built-in subject "eigen": Eigen 3.4's Eigen::Quaterniond, called as its
// users call it, through a static adapter that translates only argument
// layout: Quaterniond(w, x, y, z) and .w() .x() .y() .z() (Eigen stores
// x, y, z, w; our canonical order is w, x, y, z), and matrices element by
// element, M(i, j) = m[i][j] (Eigen's Matrix3d is column-major in memory,
// ours row-major; the indices mean the same). Results are never corrected.
//
// Convention: Hamilton product, active rotation (q * v = q v q^-1), which is
// what tests/fast_eigen_test.cpp checks of Eigen.
//
// The operations are those Eigen has a direct function for:
//   add, subtract, scale    coeffs() + coeffs(), s * coeffs() (Quaternion has
//                           no arithmetic of its own; its coefficients are a Vector4d)
//   product                 a * b
//   conjugate, inverse      q.conjugate(), q.inverse()
//   norm, squared_norm      q.norm(), q.squaredNorm()
//   normalize               q.normalized()
//   from_axis_angle         Quaterniond(AngleAxisd(angle, axis))
//   to_axis_angle           AngleAxisd(q): .axis(), .angle()
//   rotate                  q * v (_transformVector)
//   to_matrix, from_matrix  q.toRotationMatrix(), Quaterniond(Matrix3d)
//   slerp                   a.slerp(t, b)
//   angle_between           a.angularDistance(b)
//   from_two_vectors        Quaterniond::FromTwoVectors(a, b) (any lengths, documented)
//   to_euler_intrinsic_ijk  q.toRotationMatrix().eulerAngles(i, j, k), the 12
//                           intrinsic sequences (Geometry/EulerAngles.h: "mat ==
//                           AngleAxis(ea[0], i) * AngleAxis(ea[1], j) * AngleAxis(ea[2], k)",
//                           "ranges [0:pi]x[-pi:pi]x[-pi:pi]": not quatref's ranges)
//   from_euler_intrinsic_ijk Quaterniond(AngleAxisd(a, e_i) * AngleAxisd(b, e_j) *
//                           AngleAxisd(c, e_k)), the product eulerAngles documents
//                           (the extrinsic sequences are the same products reversed:
//                           not a function of Eigen's, left out)
// Left out (Eigen has none): error_quaternion, derivative, propagate, exp,
// log, from_rotation_vector, to_rotation_vector. Eigen never throws: inputs
// the vectors call invalid get an answer, which the checker counts as failures.
#include "builtin_adapters.hpp"
#include "library_subject.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace quatref::vec {

namespace {

Eigen::Quaterniond in(const quat_d& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
Eigen::Vector3d in(const vec3_d& v) { return Eigen::Vector3d(v.x, v.y, v.z); }
Eigen::Matrix3d in(const mat3_d& m) {
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m.m[i][j];
    return r;
}
quat_d out(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
quat_d out(const Eigen::Vector4d& coeffs) { return {coeffs.w(), coeffs.x(), coeffs.y(), coeffs.z()}; }  // x, y, z, w
vec3_d out(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
mat3_d out(const Eigen::Matrix3d& m) {
    mat3_d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = m(i, j);
    return r;
}

struct eigen_adapter {
    static constexpr const char* name = "eigen";
    static std::string version() {
        return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
               std::to_string(EIGEN_MINOR_VERSION) + " Quaterniond";
    }
    static convention_spec convention() { return {"hamilton", "scalar_first", "active"}; }

    static quat_d add(const quat_d& a, const quat_d& b) { return out(Eigen::Vector4d(in(a).coeffs() + in(b).coeffs())); }
    static quat_d subtract(const quat_d& a, const quat_d& b) {
        return out(Eigen::Vector4d(in(a).coeffs() - in(b).coeffs()));
    }
    static quat_d scale(double s, const quat_d& a) { return out(Eigen::Vector4d(s * in(a).coeffs())); }
    static quat_d product(const quat_d& a, const quat_d& b) { return out(in(a) * in(b)); }
    static quat_d conjugate(const quat_d& a) { return out(in(a).conjugate()); }
    static quat_d inverse(const quat_d& a) { return out(in(a).inverse()); }
    static double norm(const quat_d& a) { return in(a).norm(); }
    static double squared_norm(const quat_d& a) { return in(a).squaredNorm(); }
    static quat_d normalize(const quat_d& a) { return out(in(a).normalized()); }
    static quat_d from_axis_angle(const vec3_d& axis, double angle) {
        return out(Eigen::Quaterniond(Eigen::AngleAxisd(angle, in(axis))));
    }
    static axis_angle_d to_axis_angle(const quat_d& q) {
        const Eigen::AngleAxisd aa(in(q));
        return {out(Eigen::Vector3d(aa.axis())), aa.angle()};
    }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) { return out(Eigen::Vector3d(in(q) * in(v))); }
    static mat3_d to_matrix(const quat_d& q) { return out(Eigen::Matrix3d(in(q).toRotationMatrix())); }
    static quat_d from_matrix(const mat3_d& m) { return out(Eigen::Quaterniond(in(m))); }
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) { return out(in(a).slerp(t, in(b))); }
    static double angle_between(const quat_d& a, const quat_d& b) { return in(a).angularDistance(in(b)); }
    // Quaterniond::FromTwoVectors(a, b) (setFromTwoVectors: "the two input vectors do
    // not have to be normalized, and do not need to have the same norm"; it
    // normalises them itself, and near antiparallel takes the axis from an SVD).
    static quat_d from_two_vectors(const vec3_d& a, const vec3_d& b) { return out(Eigen::Quaterniond::FromTwoVectors(in(a), in(b))); }

    static bool supports_to_euler(const std::string& seq) { return parse_euler_axes(seq).intrinsic; }
    static bool supports_from_euler(const std::string& seq) { return parse_euler_axes(seq).intrinsic; }
    static vec3_d to_euler(const std::string& seq, const quat_d& q) {
        const euler_axes e = parse_euler_axes(seq);
        return out(Eigen::Vector3d(in(q).toRotationMatrix().eulerAngles(e.i, e.j, e.k)));
    }
    static quat_d from_euler(const std::string& seq, const vec3_d& a) {
        const euler_axes e = parse_euler_axes(seq);
        const auto unit = [](int axis) { return Eigen::Vector3d(Eigen::Vector3d::Unit(axis)); };
        return out(Eigen::Quaterniond(Eigen::AngleAxisd(a.x, unit(e.i)) * Eigen::AngleAxisd(a.y, unit(e.j)) *
                                      Eigen::AngleAxisd(a.z, unit(e.k))));
    }
};

}  // namespace

std::unique_ptr<subject> make_eigen_subject() { return make_library_subject<eigen_adapter>(); }

}  // namespace quatref::vec

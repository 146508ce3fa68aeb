// The built-in subject "tf2": ROS tf2's LinearMath (tf2/LinearMath/Quaternion.h,
// Matrix3x3.h; header-only for these; libtf2-dev 0.7.6, a fork of Bullet 2's
// LinearMath with tf2Scalar = double), called as its users call it, through a
// static adapter that translates only argument layout: tf2::Quaternion(x, y, z,
// w) and .x() .y() .z() .w() (tf2 stores x, y, z, w; our canonical order is w,
// x, y, z), tf2::Vector3(x, y, z), and tf2::Matrix3x3(xx, xy, xz, yx, ...) /
// M[r][c], row by row like ours. Results are never corrected. tf2 has no
// version macro: the version is the Debian package's (QUATREF_TF2_VERSION, set
// by tools/CMakeLists.txt from dpkg-query).
//
// Convention: Hamilton product, active rotation (tf2::quatRotate(q, v) =
// q v q^-1, Matrix3x3(q) its matrix, setRotation(axis, angle) right-handed by
// +angle); scalar last (the order of tf2's constructor and storage).
//
// The operations are those tf2 has a direct function for:
//   add, subtract, scale    a + b, a - b, a * s
//   product                 a * b
//   squared_norm, norm      q.length2(), q.length()
//   normalize               q.normalized() (q / length(); no check for zero)
//   inverse                 q.inverse(), documented "the inverse of this quaternion"; it is
//                           (-x, -y, -z, w), the conjugate: the inverse of a UNIT
//                           quaternion only. Mapped as documented (tf2 has no conjugate).
//   from_axis_angle         tf2::Quaternion(axis, angle) (setRotation: divides by |axis|)
//   to_axis_angle           q.getAxis(), q.getAngle() (2 acos(w), clamped, in [0, 2 pi];
//                           getAngleShortestPath is the [0, pi] variant; getAxis returns
//                           (1, 0, 0) when 1 - w^2 < 10 TF2SIMD_EPSILON)
//   rotate                  tf2::quatRotate(q, v) (q * v * q.inverse(): a rotation for unit q)
//   to_matrix, from_matrix  Matrix3x3(q) (divides by length2), Matrix3x3::getRotation(q)
//   slerp                   tf2::slerp(a, b, t) (shorter arc; returns a unchanged when the
//                           angle is exactly 0)
//   angle_between           a.angleShortestPath(b) (a.angle(b) is the half angle)
//   from_two_vectors        tf2::shortestArcQuatNormalize2(a, b) (normalises, then
//                           shortestArcQuat: "make sure v0,v1 are normalized")
//   Euler angles (Matrix3x3.h, Quaternion.h; the sequences below are what the code
//   computes, derived from its formulas, and what the audit's fingerprint probes):
//   to_euler_extrinsic_xyz  Matrix3x3(q).getRPY(roll, pitch, yaw) ("roll pitch and yaw
//                           about fixed axes XYZ"): (roll, pitch, yaw)
//   to_euler_intrinsic_zyx  Matrix3x3(q).getEulerYPR(yaw, pitch, roll) (documented
//                           "euler angles around YXZ" with "yaw around Z, pitch around Y,
//                           roll around X": the parameters and its round-trip partner
//                           setEulerYPR say ZYX, which is what it computes; getRPY calls it)
//   from_euler_extrinsic_xyz Quaternion::setRPY(roll, pitch, yaw) ("fixed axis RPY")
//   from_euler_intrinsic_zyx Matrix3x3::setEulerYPR(yaw, pitch, roll), then getRotation
//   from_euler_intrinsic_yxz Quaternion::setEuler(yaw, pitch, roll) (yaw about Y, pitch
//                           about X, roll about Z: q_y(yaw) q_x(pitch) q_z(roll))
// Left out (tf2 has none): conjugate, exp, log, from_rotation_vector,
// to_rotation_vector, error_quaternion, derivative, propagate. tf2 never
// throws; its tf2Assert checks are compiled out unless DEBUG or _DEBUG is
// defined, so inputs the vectors call invalid get an answer, which the
// checker counts as failures.
#include "builtin_adapters.hpp"
#include "library_subject.hpp"

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Vector3.h>

#include <string>

#ifndef QUATREF_TF2_VERSION
#define QUATREF_TF2_VERSION "unknown"
#endif

namespace quatref::vec {

namespace {

tf2::Quaternion in(const quat_d& q) { return tf2::Quaternion(q.x, q.y, q.z, q.w); }
tf2::Vector3 in(const vec3_d& v) { return tf2::Vector3(v.x, v.y, v.z); }
tf2::Matrix3x3 in(const mat3_d& m) {
    return tf2::Matrix3x3(m.m[0][0], m.m[0][1], m.m[0][2], m.m[1][0], m.m[1][1], m.m[1][2], m.m[2][0], m.m[2][1],
                          m.m[2][2]);
}
quat_d out(const tf2::Quaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }
vec3_d out(const tf2::Vector3& v) { return {v.x(), v.y(), v.z()}; }
mat3_d out(const tf2::Matrix3x3& m) {
    mat3_d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = m[i][j];
    return r;
}

struct tf2_adapter {
    static constexpr const char* name = "tf2";
    static std::string version() { return std::string("tf2 ") + QUATREF_TF2_VERSION + " (Debian libtf2-dev) LinearMath"; }
    static convention_spec convention() { return {"hamilton", "scalar_last", "active"}; }

    static quat_d add(const quat_d& a, const quat_d& b) { return out(in(a) + in(b)); }
    static quat_d subtract(const quat_d& a, const quat_d& b) { return out(in(a) - in(b)); }
    static quat_d scale(double s, const quat_d& a) { return out(in(a) * s); }
    static quat_d product(const quat_d& a, const quat_d& b) { return out(in(a) * in(b)); }
    static double squared_norm(const quat_d& a) { return in(a).length2(); }
    static double norm(const quat_d& a) { return in(a).length(); }
    static quat_d normalize(const quat_d& a) { return out(in(a).normalized()); }
    static quat_d inverse(const quat_d& a) { return out(in(a).inverse()); }
    static quat_d from_axis_angle(const vec3_d& axis, double angle) { return out(tf2::Quaternion(in(axis), angle)); }
    static axis_angle_d to_axis_angle(const quat_d& q) {
        const tf2::Quaternion t = in(q);
        return {out(t.getAxis()), t.getAngle()};
    }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) { return out(tf2::quatRotate(in(q), in(v))); }
    static mat3_d to_matrix(const quat_d& q) { return out(tf2::Matrix3x3(in(q))); }
    static quat_d from_matrix(const mat3_d& m) {
        tf2::Quaternion q;
        in(m).getRotation(q);
        return out(q);
    }
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) { return out(tf2::slerp(in(a), in(b), t)); }
    static double angle_between(const quat_d& a, const quat_d& b) { return in(a).angleShortestPath(in(b)); }
    // tf2::shortestArcQuatNormalize2(v0, v1): tf2's own normalising entry to
    // shortestArcQuat ("make sure v0,v1 are normalized").
    static quat_d from_two_vectors(const vec3_d& a, const vec3_d& b) {
        tf2::Vector3 v0 = in(a), v1 = in(b);
        return out(tf2::shortestArcQuatNormalize2(v0, v1));
    }

    static bool supports_to_euler(const std::string& s) { return s == "extrinsic_xyz" || s == "intrinsic_zyx"; }
    static bool supports_from_euler(const std::string& s) {
        return s == "extrinsic_xyz" || s == "intrinsic_zyx" || s == "intrinsic_yxz";
    }
    static vec3_d to_euler(const std::string& seq, const quat_d& q) {
        double a, b, c;
        if (seq == "extrinsic_xyz") tf2::Matrix3x3(in(q)).getRPY(a, b, c);
        else tf2::Matrix3x3(in(q)).getEulerYPR(a, b, c);
        return {a, b, c};
    }
    static quat_d from_euler(const std::string& seq, const vec3_d& e) {
        tf2::Quaternion q;
        if (seq == "extrinsic_xyz") q.setRPY(e.x, e.y, e.z);
        else if (seq == "intrinsic_yxz") q.setEuler(e.x, e.y, e.z);
        else {
            tf2::Matrix3x3 m;
            m.setEulerYPR(e.x, e.y, e.z);
            m.getRotation(q);
        }
        return out(q);
    }
};

}  // namespace

std::unique_ptr<subject> make_tf2_subject() { return make_library_subject<tf2_adapter>(); }

}  // namespace quatref::vec

// The built-in subject "kdl": orocos KDL 1.5's KDL::Rotation (kdl/frames.hpp,
// liborocos-kdl), called as its users call it, through a static adapter that
// translates only argument layout: KDL has no quaternion type; quaternions
// enter and leave as four doubles through Rotation::Quaternion(x, y, z, w) and
// GetQuaternion(x, y, z, w) (scalar last: the adapter reorders to our w, x, y,
// z), matrices through Rotation(Xx, Yx, Zx, Xy, Yy, Zy, Xz, Yz, Zz), which is
// row by row (the columns are the rotated unit vectors X, Y, Z), and
// R(i, j) = m[i][j]. Results are never corrected.
//
// Convention: KDL documents no quaternion product (it has none); its
// Rotation acts actively (R * v gives v's coordinates after the rotation,
// Rot(axis, angle) turns right-handed by +angle), and Quaternion(x, y, z, w)
// is the Hamilton active matrix. Declared hamilton / active, scalar last (the
// order of KDL's quaternion API).
//
// The operations are those KDL has a direct function for:
//   to_matrix             Rotation::Quaternion(x, y, z, w) ("the norm of (x, y, z, w) should
//                         be equal to 1": KDL does not normalise)
//   from_matrix           Rotation(...).GetQuaternion(x, y, z, w)
//   rotate                Rotation::Quaternion(x, y, z, w) * Vector
//   from_axis_angle       Rotation::Rot(axis, angle).GetQuaternion(...) (Rot normalises the
//                         axis and returns the identity for a too-short one; Rot2, which
//                         wants a unit axis, is not used)
//   to_axis_angle         Rotation::Quaternion(...).GetRotAngle(axis) (angle in [0, pi])
//   to_rotation_vector    Rotation::Quaternion(...).GetRot()
// Left out (KDL has none): the quaternion algebra (add, subtract, scale,
// conjugate, product, norms, normalize, inverse: composing Rotations and
// reading back GetQuaternion is not a quaternion product: it canonicalises the
// sign and drops the norm), from_rotation_vector, exp, log, error_quaternion,
// derivative, propagate, slerp, angle_between. KDL never throws: inputs the
// vectors call invalid get an answer, which the checker counts as failures.
#include "builtin_adapters.hpp"
#include "library_subject.hpp"

#include <kdl/config.h>
#include <kdl/frames.hpp>

#include <string>

namespace quatref::vec {

namespace {

KDL::Rotation in(const quat_d& q) { return KDL::Rotation::Quaternion(q.x, q.y, q.z, q.w); }
KDL::Vector in(const vec3_d& v) { return KDL::Vector(v.x, v.y, v.z); }
KDL::Rotation in(const mat3_d& m) {
    return KDL::Rotation(m.m[0][0], m.m[0][1], m.m[0][2], m.m[1][0], m.m[1][1], m.m[1][2], m.m[2][0], m.m[2][1],
                         m.m[2][2]);
}
quat_d out(const KDL::Rotation& r) {
    quat_d q;
    r.GetQuaternion(q.x, q.y, q.z, q.w);
    return q;
}
vec3_d out(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }

struct kdl_adapter {
    static constexpr const char* name = "kdl";
    static std::string version() { return std::string("orocos KDL ") + KDL_VERSION_STRING + " Rotation"; }
    static convention_spec convention() { return {"hamilton", "scalar_last", "active"}; }

    static mat3_d to_matrix(const quat_d& q) {
        const KDL::Rotation r = in(q);
        mat3_d m;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m.m[i][j] = r(i, j);
        return m;
    }
    static quat_d from_matrix(const mat3_d& m) { return out(in(m)); }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) { return out(in(q) * in(v)); }
    static quat_d from_axis_angle(const vec3_d& axis, double angle) { return out(KDL::Rotation::Rot(in(axis), angle)); }
    static axis_angle_d to_axis_angle(const quat_d& q) {
        KDL::Vector axis;
        const double angle = in(q).GetRotAngle(axis);
        return {out(axis), angle};
    }
    static vec3_d to_rotation_vector(const quat_d& q) { return out(in(q).GetRot()); }

    // Euler angles (frames.hpp): RPY/GetRPY "first rotate around X with roll, then
    // around the old Y with pitch, then around old Z with yaw" (extrinsic xyz;
    // ranges [-pi, pi] x [-pi/2, pi/2] x [-pi, pi], "the solution where roll == 0"
    // at pitch = +-pi/2); EulerZYX/GetEulerZYX "around Z, then the new Y, then the
    // new X" (intrinsic zyx, inline calls of RPY/GetRPY with the angles reversed;
    // "gamma == 0" at lock); EulerZYZ/GetEulerZYZ (intrinsic zyz, alpha, gamma in
    // (-pi, pi], beta in [0, pi], "gamma is chosen to be zero" at lock).
    static bool supports_to_euler(const std::string& s) {
        return s == "extrinsic_xyz" || s == "intrinsic_zyx" || s == "intrinsic_zyz";
    }
    static bool supports_from_euler(const std::string& s) { return supports_to_euler(s); }
    static vec3_d to_euler(const std::string& seq, const quat_d& q) {
        double a, b, c;
        if (seq == "extrinsic_xyz") in(q).GetRPY(a, b, c);
        else if (seq == "intrinsic_zyx") in(q).GetEulerZYX(a, b, c);
        else in(q).GetEulerZYZ(a, b, c);
        return {a, b, c};
    }
    static quat_d from_euler(const std::string& seq, const vec3_d& e) {
        if (seq == "extrinsic_xyz") return out(KDL::Rotation::RPY(e.x, e.y, e.z));
        if (seq == "intrinsic_zyx") return out(KDL::Rotation::EulerZYX(e.x, e.y, e.z));
        return out(KDL::Rotation::EulerZYZ(e.x, e.y, e.z));
    }
};

}  // namespace

std::unique_ptr<subject> make_kdl_subject() { return make_library_subject<kdl_adapter>(); }

}  // namespace quatref::vec

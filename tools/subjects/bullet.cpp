// The built-in subject "bullet": Bullet 3.24's LinearMath btQuaternion and
// btMatrix3x3 (header-only for these), compiled with BT_USE_DOUBLE_PRECISION
// (btScalar = double; the definition Debian's LinearMath-float64 library and
// BulletConfig-float64.cmake use), called as its users call them, through a
// static adapter that translates only argument layout: btQuaternion(x, y, z, w)
// and .x() .y() .z() .w() (Bullet stores x, y, z, w; our canonical order is
// w, x, y, z), btVector3(x, y, z), and btMatrix3x3(xx, xy, xz, yx, yy, yz, zx,
// zy, zz) / M[r][c], which are row by row like ours. Results are never
// corrected.
//
// The same source is compiled a second time by bullet_float.cpp as the
// subject "bullet-float": Debian's default build, btScalar = float. That
// adapter converts the double inputs to float (static_cast, round to nearest)
// and the float results back to double (exactly); it is expected to fail
// double budgets. Two definitions of btQuaternion (float and double) in one
// program would violate the one-definition rule (their inline members, e.g.
// btQuaternion::length2() const, mangle the same), so each compilation puts
// Bullet's LinearMath headers in a namespace of its own
// (quatref_bullet_double, quatref_bullet_float); the code is unchanged.
//
// Convention: Hamilton product (operator* multiplies out i j = k), active
// rotation (quatRotate(q, v) = q v q^-1, btMatrix3x3(q) its matrix, the axis-
// angle constructor turns right-handed by +angle); scalar last (the order of
// Bullet's constructor and storage).
//
// The operations are those LinearMath has a direct function for:
//   add, subtract, scale    a + b, a - b, a * s
//   product                 a * b
//   squared_norm, norm      q.length2(), q.length()
//   normalize               q.normalized() (q / length(); no check for zero)
//   inverse                 q.inverse(), documented as "the inverse of this quaternion"; it
//                           is (-x, -y, -z, w), the conjugate: the inverse of a UNIT
//                           quaternion only. Mapped as documented (to inverse, not to
//                           conjugate: Bullet has no function of that name).
//   from_axis_angle         btQuaternion(axis, angle) (setRotation: divides by |axis|)
//   to_axis_angle           q.getAxis(), q.getAngle() (angle 2 acos(w) in [0, 2 pi], for a
//                           unit q; getAngleShortestPath is the [0, pi] variant, but
//                           getAxis belongs with getAngle; getAxis returns (1, 0, 0) when
//                           1 - w^2 < 10 SIMD_EPSILON)
//   rotate                  quatRotate(q, v) (q * v * q.inverse(): a rotation for unit q only)
//   to_matrix, from_matrix  btMatrix3x3(q) (divides by length2), btMatrix3x3::getRotation(q)
//   slerp                   slerp(a, b, t) (takes the shorter arc; returns a unchanged when
//                           |a.b|/(|a||b|) >= 1 - SIMD_EPSILON)
//   from_two_vectors        shortestArcQuatNormalize2(a, b) (normalises, then shortestArcQuat,
//                           which documents "make sure v0,v1 are normalized")
//   angle_between           a.angleShortestPath(b) (a.angle(b) is the HALF angle, per its
//                           documentation, and is not used)
//   Euler angles, each sequence the one the library's documentation names (the
//   audit's fingerprint probes what each function really computes):
//   to_euler_intrinsic_zyx  btMatrix3x3(q).getEulerZYX(yaw, pitch, roll) ("euler angles
//                           around ZYX"; |R20| >= 1 taken as gimbal lock, yaw = 0 there)
//   to_euler_extrinsic_xyz  btQuaternion::getEulerZYX(yawZ, pitchY, rollX), quaternion
//                           direct: (rollX, pitchY, yawZ); |sarg| >= 0.99999 taken as lock
//   to_euler_intrinsic_yxz  btMatrix3x3(q).getEulerYPR(yaw, pitch, roll), documented
//                           "euler angles around YXZ, roundtrip with setEulerYPR", yaw about
//                           Y, pitch about X, roll about Z (its formulas are ZYX's)
//   from_euler_intrinsic_zyx btMatrix3x3::setEulerZYX(eulerX, eulerY, eulerZ) ("applied in
//                           ZYX order"), then getRotation: angles (eulerZ, eulerY, eulerX)
//   from_euler_extrinsic_xyz btQuaternion::setEulerZYX(yawZ, pitchY, rollX): (rollX, pitchY, yawZ)
//   from_euler_intrinsic_yxz btQuaternion::setEuler(yaw, pitch, roll) (yaw about Y, pitch
//                           about X, roll about Z)
// Left out (Bullet has none): conjugate, exp, log, from_rotation_vector,
// to_rotation_vector, error_quaternion, derivative, propagate. Bullet never
// throws; its btAssert checks (zero axis, zero slerp magnitude) are compiled
// out unless BT_DEBUG is defined (Debian's build and ours do not), so inputs
// the vectors call invalid get an answer, which the checker counts as
// failures.
#include "builtin_adapters.hpp"
#include "library_subject.hpp"

// What Bullet's LinearMath headers include, included first at global scope so
// that only Bullet's own declarations land in the namespace below.
#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <string>

#ifdef QUATREF_BULLET_FLOAT
#ifdef BT_USE_DOUBLE_PRECISION
#error "bullet-float must be compiled without BT_USE_DOUBLE_PRECISION"
#endif
#define QUATREF_BULLET_NS quatref_bullet_float
#define QUATREF_BULLET_NAME "bullet-float"
#define QUATREF_BULLET_FACTORY make_bullet_float_subject
#define QUATREF_BULLET_PRECISION "binary32"
#else
#ifndef BT_USE_DOUBLE_PRECISION
#error "bullet must be compiled with BT_USE_DOUBLE_PRECISION (tools/CMakeLists.txt)"
#endif
#define QUATREF_BULLET_PRECISION "binary64"
#define QUATREF_BULLET_NS quatref_bullet_double
#define QUATREF_BULLET_NAME "bullet"
#define QUATREF_BULLET_FACTORY make_bullet_subject
#endif

namespace QUATREF_BULLET_NS {
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btScalar.h>
#include <LinearMath/btVector3.h>
}  // namespace QUATREF_BULLET_NS

namespace quatref::vec {

namespace {

namespace bt = QUATREF_BULLET_NS;
using bt::btScalar;

btScalar s_in(double s) { return static_cast<btScalar>(s); }
bt::btQuaternion in(const quat_d& q) { return bt::btQuaternion(s_in(q.x), s_in(q.y), s_in(q.z), s_in(q.w)); }
bt::btVector3 in(const vec3_d& v) { return bt::btVector3(s_in(v.x), s_in(v.y), s_in(v.z)); }
bt::btMatrix3x3 in(const mat3_d& m) {
    return bt::btMatrix3x3(s_in(m.m[0][0]), s_in(m.m[0][1]), s_in(m.m[0][2]), s_in(m.m[1][0]), s_in(m.m[1][1]),
                           s_in(m.m[1][2]), s_in(m.m[2][0]), s_in(m.m[2][1]), s_in(m.m[2][2]));
}
double out(btScalar s) { return static_cast<double>(s); }
quat_d out(const bt::btQuaternion& q) { return {out(q.w()), out(q.x()), out(q.y()), out(q.z())}; }
vec3_d out(const bt::btVector3& v) { return {out(v.x()), out(v.y()), out(v.z())}; }
mat3_d out(const bt::btMatrix3x3& m) {
    mat3_d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = out(m[i][j]);
    return r;
}

struct bullet_adapter {
    static constexpr const char* name = QUATREF_BULLET_NAME;
    static std::string version() {
        return "Bullet " + std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100) +
               " LinearMath btQuaternion, btScalar = " + (sizeof(btScalar) == sizeof(double) ? "double" : "float");
    }
    static convention_spec convention() { return {"hamilton", "scalar_last", "active", QUATREF_BULLET_PRECISION}; }

    static quat_d add(const quat_d& a, const quat_d& b) { return out(in(a) + in(b)); }
    static quat_d subtract(const quat_d& a, const quat_d& b) { return out(in(a) - in(b)); }
    static quat_d scale(double s, const quat_d& a) { return out(in(a) * s_in(s)); }
    static quat_d product(const quat_d& a, const quat_d& b) { return out(in(a) * in(b)); }
    static double squared_norm(const quat_d& a) { return out(in(a).length2()); }
    static double norm(const quat_d& a) { return out(in(a).length()); }
    static quat_d normalize(const quat_d& a) { return out(in(a).normalized()); }
    static quat_d inverse(const quat_d& a) { return out(in(a).inverse()); }
    static quat_d from_axis_angle(const vec3_d& axis, double angle) {
        return out(bt::btQuaternion(in(axis), s_in(angle)));
    }
    static axis_angle_d to_axis_angle(const quat_d& q) {
        const bt::btQuaternion b = in(q);
        return {out(b.getAxis()), out(b.getAngle())};
    }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) { return out(bt::quatRotate(in(q), in(v))); }
    static mat3_d to_matrix(const quat_d& q) { return out(bt::btMatrix3x3(in(q))); }
    static quat_d from_matrix(const mat3_d& m) {
        bt::btQuaternion q;
        in(m).getRotation(q);
        return out(q);
    }
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) { return out(bt::slerp(in(a), in(b), s_in(t))); }
    // shortestArcQuatNormalize2(v0, v1): Bullet's own normalising entry to
    // shortestArcQuat ("make sure v0,v1 are normalized", Game Programming Gems 2.10).
    static quat_d from_two_vectors(const vec3_d& a, const vec3_d& b) {
        bt::btVector3 v0 = in(a), v1 = in(b);
        return out(bt::shortestArcQuatNormalize2(v0, v1));
    }
    static double angle_between(const quat_d& a, const quat_d& b) { return out(in(a).angleShortestPath(in(b))); }

    // Euler angles: see the header for which function is which sequence.
    static bool supports_to_euler(const std::string& s) {
        return s == "intrinsic_zyx" || s == "extrinsic_xyz" || s == "intrinsic_yxz";
    }
    static bool supports_from_euler(const std::string& s) { return supports_to_euler(s); }
    static vec3_d to_euler(const std::string& seq, const quat_d& q) {
        btScalar a, b, c;
        if (seq == "intrinsic_zyx") bt::btMatrix3x3(in(q)).getEulerZYX(a, b, c);         // yaw, pitch, roll
        else if (seq == "intrinsic_yxz") bt::btMatrix3x3(in(q)).getEulerYPR(a, b, c);    // as documented: Y, X, Z
        else {
            in(q).getEulerZYX(c, b, a);  // btQuaternion's: (yawZ, pitchY, rollX) = (c, b, a) of extrinsic xyz
        }
        return {out(a), out(b), out(c)};
    }
    static quat_d from_euler(const std::string& seq, const vec3_d& e) {
        bt::btQuaternion q;
        if (seq == "intrinsic_yxz") q.setEuler(s_in(e.x), s_in(e.y), s_in(e.z));
        else if (seq == "extrinsic_xyz") q.setEulerZYX(s_in(e.z), s_in(e.y), s_in(e.x));
        else {
            bt::btMatrix3x3 m;
            m.setEulerZYX(s_in(e.z), s_in(e.y), s_in(e.x));  // (eulerX, eulerY, eulerZ): R_z R_y R_x
            m.getRotation(q);
        }
        return out(q);
    }
};

}  // namespace

std::unique_ptr<subject> QUATREF_BULLET_FACTORY() { return make_library_subject<bullet_adapter>(); }

}  // namespace quatref::vec

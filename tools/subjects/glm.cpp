// The built-in subject "glm": glm 0.9.9's glm::dquat, called as its users call
// it, through a static adapter that translates only argument layout:
// glm::dquat(w, x, y, z) and .w .x .y .z (glm stores x, y, z, w; our
// canonical order is w, x, y, z), and matrices element by element, M[c][r] =
// m[r][c] (glm's dmat3 is indexed column first, ours row first). Results are
// never corrected.
//
// Convention: Hamilton product, active rotation (q * v = q v q^-1).
//
// The operations are those glm has a direct function for:
//   add, subtract, scale    a + b, a - b, s * a
//   product                 a * b
//   conjugate, inverse      glm::conjugate, glm::inverse
//   norm, squared_norm      glm::length(q), glm::dot(q, q)
//   normalize               glm::normalize
//   from_axis_angle         glm::angleAxis(angle, axis)
//   to_axis_angle           glm::axis(q), glm::angle(q) (glm's angle is in [0, 2 pi):
//                           for w < 0 it is not the vectors' canonical [0, pi] form)
//   rotate                  q * v
//   to_matrix, from_matrix  glm::mat3_cast, glm::quat_cast
//   exp, log                glm::exp, glm::log
//   slerp                   glm::slerp(a, b, t) (the shorter-path one)
//   from_two_vectors        glm::rotation(normalize(a), normalize(b)) (gtx: unit inputs documented)
//   to_euler_extrinsic_xyz  glm::eulerAngles(q) = (pitch(q), yaw(q), roll(q)), the
//                           angles about x, y, z (gtc/quaternion.inl: pitch =
//                           atan2(2(yz + wx), w^2 - x^2 - y^2 + z^2), yaw =
//                           asin(clamp(-2(xz - wy), -1, 1)), roll = atan2(2(xy + wz), ...)):
//                           R = R_z(roll) R_y(yaw) R_x(pitch), i.e. extrinsic xyz;
//                           glm documents no range and no sequence
//   from_euler_extrinsic_xyz the constructor quat(vec3(pitch, yaw, roll))
//                           (detail/type_quat.inl: q_z(roll) q_y(yaw) q_x(pitch), the
//                           same sequence)
// Left out (glm has none): error_quaternion, derivative, propagate,
// from_rotation_vector, to_rotation_vector, angle_between. glm never throws:
// inputs the vectors call invalid get an answer, which the checker counts as
// failures.
#include "builtin_adapters.hpp"
#include "library_subject.hpp"

#ifndef GLM_ENABLE_EXPERIMENTAL
#define GLM_ENABLE_EXPERIMENTAL  // glm::rotation is in gtx
#endif
#include <glm/ext/quaternion_common.hpp>
#include <glm/ext/quaternion_double.hpp>
#include <glm/ext/quaternion_exponential.hpp>
#include <glm/ext/quaternion_geometric.hpp>
#include <glm/ext/quaternion_trigonometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <string>

// Compiled twice: here for glm::dquat ("glm"), and by glm_float.cpp with
// QUATREF_GLM_FLOAT for glm's default glm::quat of float ("glm-float"):
// inputs converted to float, float results back to double (exactly).
#ifdef QUATREF_GLM_FLOAT
#define QUATREF_GLM_QUAT glm::quat
#define QUATREF_GLM_VEC3 glm::vec3
#define QUATREF_GLM_MAT3 glm::mat3
#define QUATREF_GLM_SCALAR float
#define QUATREF_GLM_NAME "glm-float"
#define QUATREF_GLM_TYPE " quat (float)"
#define QUATREF_GLM_PRECISION "binary32"
#define QUATREF_GLM_FACTORY make_glm_float_subject
#else
#define QUATREF_GLM_QUAT glm::dquat
#define QUATREF_GLM_VEC3 glm::dvec3
#define QUATREF_GLM_MAT3 glm::dmat3
#define QUATREF_GLM_SCALAR double
#define QUATREF_GLM_NAME "glm"
#define QUATREF_GLM_TYPE " dquat"
#define QUATREF_GLM_PRECISION "binary64"
#define QUATREF_GLM_FACTORY make_glm_subject
#endif

namespace quatref::vec {

namespace {

using S = QUATREF_GLM_SCALAR;
using Q = QUATREF_GLM_QUAT;
using V = QUATREF_GLM_VEC3;
using M = QUATREF_GLM_MAT3;

Q in(const quat_d& q) { return Q(static_cast<S>(q.w), static_cast<S>(q.x), static_cast<S>(q.y), static_cast<S>(q.z)); }
V in(const vec3_d& v) { return V(static_cast<S>(v.x), static_cast<S>(v.y), static_cast<S>(v.z)); }
M in(const mat3_d& m) {
    M r;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) r[col][row] = static_cast<S>(m.m[row][col]);
    return r;
}
quat_d out(const Q& q) { return {q.w, q.x, q.y, q.z}; }
vec3_d out(const V& v) { return {v.x, v.y, v.z}; }
mat3_d out(const M& m) {
    mat3_d r;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) r.m[row][col] = m[col][row];
    return r;
}

struct glm_adapter {
    static constexpr const char* name = QUATREF_GLM_NAME;
    static std::string version() {
        return "glm " + std::to_string(GLM_VERSION_MAJOR) + "." + std::to_string(GLM_VERSION_MINOR) + "." +
               std::to_string(GLM_VERSION_PATCH) + "." + std::to_string(GLM_VERSION_REVISION) + QUATREF_GLM_TYPE;
    }
    static convention_spec convention() { return {"hamilton", "scalar_first", "active", QUATREF_GLM_PRECISION}; }

    static quat_d add(const quat_d& a, const quat_d& b) { return out(in(a) + in(b)); }
    static quat_d subtract(const quat_d& a, const quat_d& b) { return out(in(a) - in(b)); }
    static quat_d scale(double s, const quat_d& a) { return out(static_cast<S>(s) * in(a)); }
    static quat_d product(const quat_d& a, const quat_d& b) { return out(in(a) * in(b)); }
    static quat_d conjugate(const quat_d& a) { return out(glm::conjugate(in(a))); }
    static quat_d inverse(const quat_d& a) { return out(glm::inverse(in(a))); }
    static double norm(const quat_d& a) { return glm::length(in(a)); }
    static double squared_norm(const quat_d& a) { return glm::dot(in(a), in(a)); }
    static quat_d normalize(const quat_d& a) { return out(glm::normalize(in(a))); }
    static quat_d from_axis_angle(const vec3_d& axis, double angle) { return out(glm::angleAxis(static_cast<S>(angle), in(axis))); }
    static axis_angle_d to_axis_angle(const quat_d& q) { return {out(glm::axis(in(q))), glm::angle(in(q))}; }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) { return out(in(q) * in(v)); }
    static mat3_d to_matrix(const quat_d& q) { return out(glm::mat3_cast(in(q))); }
    static quat_d from_matrix(const mat3_d& m) { return out(glm::quat_cast(in(m))); }
    static quat_d exp(const quat_d& a) { return out(glm::exp(in(a))); }
    static quat_d log(const quat_d& a) { return out(glm::log(in(a))); }
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) { return out(glm::slerp(in(a), in(b), static_cast<S>(t))); }
    // glm::rotation(orig, dest) (gtx/quaternion.hpp: "orig vector, needs to be
    // normalized", "dest vector, needs to be normalized"): the documented
    // contract is met with glm's own glm::normalize, nothing else is corrected.
    static quat_d from_two_vectors(const vec3_d& a, const vec3_d& b) {
        return out(glm::rotation(glm::normalize(in(a)), glm::normalize(in(b))));
    }

    static bool supports_to_euler(const std::string& seq) { return seq == "extrinsic_xyz"; }
    static bool supports_from_euler(const std::string& seq) { return seq == "extrinsic_xyz"; }
    static vec3_d to_euler(const std::string&, const quat_d& q) { return out(glm::eulerAngles(in(q))); }
    static quat_d from_euler(const std::string&, const vec3_d& a) { return out(Q(in(a))); }
};

}  // namespace

std::unique_ptr<subject> QUATREF_GLM_FACTORY() { return make_library_subject<glm_adapter>(); }

}  // namespace quatref::vec

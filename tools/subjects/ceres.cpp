// The built-in subject "ceres": Ceres Solver 2.1's ceres/rotation.h (header-only
// templates), instantiated at T = double and called as its users call it,
// through a static adapter that translates only argument layout: Ceres'
// quaternions are double[4] laid out (w, x, y, z) (our canonical order), its
// vectors double[3]; matrices are passed through Ceres' own MatrixAdapter
// (RowMajorAdapter3x3, for our row-major m[r][c]): RotationMatrixToQuaternion(
// const T* R) alone reads a raw array as COLUMN-major, which is why the adapter
// calls the MatrixAdapter overload instead. Results are never corrected.
//
// Convention: Hamilton product ("i*j = k", rotation.h's header comment),
// scalar first, active: QuaternionToRotation's comment fixes [1 a b c] ->
// I + 2 [(a, b, c) x] for small a, b, c, and R(q1 * q2) = R(q1) R(q2);
// QuaternionRotatePoint computes R(q) * pt.
//
// The operations are those rotation.h has a function for:
//   product                 QuaternionProduct(z, w, zw)
//   rotate                  QuaternionRotatePoint(q, pt, result): the one documented for
//                           general q ("you do not need to assume that q has unit norm";
//                           it divides by |q|). UnitQuaternionRotatePoint, the other one,
//                           assumes |q| = 1 and is not used (for |q|^2 = 2 it does not
//                           even give a scaled rotation).
//   to_matrix               QuaternionToRotation(q, RowMajorAdapter3x3(R)) (divides by |q|^2;
//                           QuaternionToScaledRotation, without the division, is not used)
//   from_matrix             RotationMatrixToQuaternion(RowMajorAdapter3x3(R), q)
//                           (Shoemake's method: trace >= 0 branch, else largest diagonal)
//   from_rotation_vector    AngleAxisToQuaternion(angle_axis, q): Ceres' "angle-axis" is
//   to_rotation_vector      the rotation vector (direction = axis, norm = angle);
//                           QuaternionToAngleAxis(q, angle_axis), which documents that q
//                           "must be a unit quaternion - it is not normalized first"
// Left out (Ceres has none): add, subtract, scale, conjugate, norms, normalize,
// inverse, from_axis_angle and to_axis_angle with a separate angle, exp, log,
// error_quaternion, derivative, propagate, slerp, angle_between. Ceres never
// throws: inputs the vectors call invalid get an answer, which the checker
// counts as failures. (Its only checks, DCHECK_NE on aliased output pointers,
// cannot fire here.)
#include "builtin_adapters.hpp"
#include "library_subject.hpp"

#include <ceres/rotation.h>
#include <ceres/version.h>

#include <string>

namespace quatref::vec {

namespace {

struct ceres_adapter {
    static constexpr const char* name = "ceres";
    static std::string version() { return std::string("Ceres Solver ") + CERES_VERSION_STRING + " rotation.h (double)"; }
    static convention_spec convention() { return {"hamilton", "scalar_first", "active"}; }

    static quat_d product(const quat_d& a, const quat_d& b) {
        const double z[4] = {a.w, a.x, a.y, a.z}, w[4] = {b.w, b.x, b.y, b.z};
        double zw[4];
        ceres::QuaternionProduct(z, w, zw);
        return {zw[0], zw[1], zw[2], zw[3]};
    }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) {
        const double qq[4] = {q.w, q.x, q.y, q.z}, pt[3] = {v.x, v.y, v.z};
        double r[3];
        ceres::QuaternionRotatePoint(qq, pt, r);
        return {r[0], r[1], r[2]};
    }
    static mat3_d to_matrix(const quat_d& q) {
        const double qq[4] = {q.w, q.x, q.y, q.z};
        mat3_d m;
        ceres::QuaternionToRotation(qq, ceres::RowMajorAdapter3x3(&m.m[0][0]));
        return m;
    }
    static quat_d from_matrix(const mat3_d& m) {
        double q[4];
        ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(&m.m[0][0]), q);
        return {q[0], q[1], q[2], q[3]};
    }
    static quat_d from_rotation_vector(const vec3_d& r) {
        const double aa[3] = {r.x, r.y, r.z};
        double q[4];
        ceres::AngleAxisToQuaternion(aa, q);
        return {q[0], q[1], q[2], q[3]};
    }
    static vec3_d to_rotation_vector(const quat_d& q) {
        const double qq[4] = {q.w, q.x, q.y, q.z};
        double aa[3];
        ceres::QuaternionToAngleAxis(qq, aa);
        return {aa[0], aa[1], aa[2]};
    }
    // EulerAnglesToRotationMatrix (rotation.h: "{pitch, roll, yaw} ... rotations
    // around the {x, y, z} axes ... applied in that same order, so the total
    // rotation R is Rz * Ry * Rx", in DEGREES): extrinsic xyz, then Ceres' own
    // RotationMatrixToQuaternion. The adapter converts radians to degrees (one
    // rounding per angle; Ceres multiplies back by pi/180): that is the layout
    // translation a user of it does. Ceres 2.1 has no inverse function.
    static bool supports_from_euler(const std::string& s) { return s == "extrinsic_xyz"; }
    static quat_d from_euler(const std::string&, const vec3_d& e) {
        constexpr double kDeg = 180 / 3.14159265358979323846;
        const double euler[3] = {e.x * kDeg, e.y * kDeg, e.z * kDeg};
        double R[9], q[4];
        ceres::EulerAnglesToRotationMatrix(euler, ceres::RowMajorAdapter3x3(R));
        ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(static_cast<const double*>(R)), q);
        return {q[0], q[1], q[2], q[3]};
    }
};

}  // namespace

std::unique_ptr<subject> make_ceres_subject() { return make_library_subject<ceres_adapter>(); }

}  // namespace quatref::vec

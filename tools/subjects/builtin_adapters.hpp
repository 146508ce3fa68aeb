// quatref vectors — the static adapters of the built-in subjects (subject.hpp),
// exposed so that tests can call them directly as well as through
// make_builtin_subject(). Definitions: reference_double.cpp, naive.cpp; the
// factories of the others in their own files.
#pragma once

#include <quatref/vectors/subject.hpp>

#include <memory>
#include <string>

namespace quatref::vec {

/// The reference (quatref::ref) instantiated at T = double ("reference-double")
/// or T = float ("reference-float", declared binary32: the reference's formulas
/// in float, for the binary32 vectors and the laws' binary32 inputs). Every
/// operation of the catalogue; invalid input throws quatref::ref::invalid_input.
/// The operations of CONVENTIONS.md sections 13-14, declared alike by the
/// built-in adapters that define them (sequence: "intrinsic_zyx", ...).
#define QUATREF_PARAMETER_OPERATIONS                                                  \
    static quat_d from_euler(const std::string& sequence, const vec3_d& angles);       \
    static vec3_d to_euler(const std::string& sequence, const quat_d& q);              \
    static vec3_d matrix_to_euler(const std::string& sequence, const mat3_d& m);       \
    static vec3_d to_rodrigues(const quat_d& q);                                       \
    static quat_d from_rodrigues(const vec3_d& g);                                     \
    static vec3_d compose_rodrigues(const vec3_d& g2, const vec3_d& g1);               \
    static vec3_d rodrigues_rate(const vec3_d& g, const vec3_d& w);                    \
    static vec3_d to_mrp(const quat_d& q);                                             \
    static quat_d from_mrp(const vec3_d& p);                                           \
    static vec3_d mrp_shadow(const vec3_d& p);                                         \
    static vec3_d mrp_rate(const vec3_d& p, const vec3_d& w);

template <class T>
struct reference_adapter {
    static constexpr const char* name = sizeof(T) == sizeof(float) ? "reference-float" : "reference-double";
    static std::string version();
    static convention_spec convention();

    static quat_d add(const quat_d& a, const quat_d& b);
    static quat_d subtract(const quat_d& a, const quat_d& b);
    static quat_d scale(double s, const quat_d& a);
    static quat_d conjugate(const quat_d& a);
    static quat_d product(const quat_d& a, const quat_d& b);
    static double squared_norm(const quat_d& a);
    static double norm(const quat_d& a);
    static quat_d normalize(const quat_d& a);
    static quat_d inverse(const quat_d& a);
    static quat_d from_axis_angle(const vec3_d& axis, double angle);
    static axis_angle_d to_axis_angle(const quat_d& q);
    static vec3_d rotate(const quat_d& q, const vec3_d& v);
    static mat3_d to_matrix(const quat_d& q);
    static quat_d from_matrix(const mat3_d& m);
    static quat_d error_quaternion(const quat_d& q, const quat_d& q_desired);
    static quat_d derivative(const quat_d& q, const vec3_d& w);
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt);
    static quat_d exp(const quat_d& a);
    static quat_d log(const quat_d& a);
    static quat_d from_rotation_vector(const vec3_d& r);
    static vec3_d to_rotation_vector(const quat_d& q);
    static quat_d slerp(const quat_d& a, const quat_d& b, double t);
    static double angle_between(const quat_d& a, const quat_d& b);
    static quat_d from_two_vectors(const vec3_d& a, const vec3_d& b);  // CONVENTIONS.md section 15
    QUATREF_PARAMETER_OPERATIONS  // CONVENTIONS.md sections 13-14
};
using reference_double_adapter = reference_adapter<double>;
using reference_float_adapter = reference_adapter<float>;

/// Textbook formulas in plain double with no robustness measures (naive.cpp
/// lists which formula breaks where). Never throws: bad input gives NaN, inf
/// or a wrong finite answer.
struct naive_adapter {
    static constexpr const char* name = "naive";
    static std::string version();
    static convention_spec convention();

    static quat_d add(const quat_d& a, const quat_d& b);
    static quat_d subtract(const quat_d& a, const quat_d& b);
    static quat_d scale(double s, const quat_d& a);
    static quat_d conjugate(const quat_d& a);
    static quat_d product(const quat_d& a, const quat_d& b);
    static double squared_norm(const quat_d& a);
    static double norm(const quat_d& a);
    static quat_d normalize(const quat_d& a);
    static quat_d inverse(const quat_d& a);
    static quat_d from_axis_angle(const vec3_d& axis, double angle);
    static axis_angle_d to_axis_angle(const quat_d& q);
    static vec3_d rotate(const quat_d& q, const vec3_d& v);
    static mat3_d to_matrix(const quat_d& q);
    static quat_d from_matrix(const mat3_d& m);
    static quat_d error_quaternion(const quat_d& q, const quat_d& q_desired);
    static quat_d derivative(const quat_d& q, const vec3_d& w);
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt);
    static quat_d exp(const quat_d& a);
    static quat_d log(const quat_d& a);
    static quat_d from_rotation_vector(const vec3_d& r);
    static vec3_d to_rotation_vector(const quat_d& q);
    static quat_d slerp(const quat_d& a, const quat_d& b, double t);
    static double angle_between(const quat_d& a, const quat_d& b);
    static quat_d from_two_vectors(const vec3_d& a, const vec3_d& b);  // CONVENTIONS.md section 15
    QUATREF_PARAMETER_OPERATIONS
};

/// Registration: one factory per built-in subject (used by builtin.cpp).
std::unique_ptr<subject> make_reference_double_subject();
std::unique_ptr<subject> make_reference_float_subject();
std::unique_ptr<subject> make_naive_subject();
/// quatref::fast (impl/), in fast.cpp.
std::unique_ptr<subject> make_fast_subject();
/// quatref::fast with product_accurate as its product, in fast_accurate.cpp.
std::unique_ptr<subject> make_fast_accurate_subject();
/// quatref::fast's batch API (n = 1) where it has the operation, in fast_batch.cpp.
std::unique_ptr<subject> make_fast_batch_subject();
/// The batch kernels make_fast_batch_subject() uses ("portable", "avx2", "avx512"):
/// their results differ, so each has its own baseline (impl/baselines/).
std::string fast_batch_isa();
/// The subject, or its mutant when QUATREF_MUTANT=NAME:MUTATION names it
/// (mutants.cpp; throws std::invalid_argument for an unknown mutation).
std::unique_ptr<subject> apply_mutant(const std::string& name, std::unique_ptr<subject> s);
#ifdef QUATREF_SUBJECT_EIGEN
/// Eigen 3.4's Quaterniond, in eigen.cpp (built only where Eigen 3.4 is found).
std::unique_ptr<subject> make_eigen_subject();
#endif
#ifdef QUATREF_SUBJECT_GLM
/// glm 0.9.9's dquat, in glm.cpp (built only where glm is found).
std::unique_ptr<subject> make_glm_subject();
/// glm 0.9.9's default quat (float), glm.cpp compiled again by glm_float.cpp.
std::unique_ptr<subject> make_glm_float_subject();
#endif
#ifdef QUATREF_SUBJECT_BOOST_MATH
/// Boost.Math's quaternion<double>, in boost_math.cpp (built only where its header is found).
std::unique_ptr<subject> make_boost_math_subject();
#endif
#ifdef QUATREF_SUBJECT_CERES
/// Ceres Solver's ceres/rotation.h at double, in ceres.cpp (built only where Ceres is found).
std::unique_ptr<subject> make_ceres_subject();
#endif
#ifdef QUATREF_SUBJECT_KDL
/// orocos KDL's Rotation, in kdl.cpp (built only where orocos_kdl is found).
std::unique_ptr<subject> make_kdl_subject();
#endif
#ifdef QUATREF_SUBJECT_BULLET
/// Bullet's LinearMath btQuaternion with btScalar = double, in bullet.cpp (built only where Bullet is found).
std::unique_ptr<subject> make_bullet_subject();
/// The same with btScalar = float (Debian's default build), in bullet_float.cpp.
std::unique_ptr<subject> make_bullet_float_subject();
#endif
#ifdef QUATREF_SUBJECT_TF2
/// tf2's LinearMath Quaternion, in tf2.cpp (built only where tf2's headers are found).
std::unique_ptr<subject> make_tf2_subject();
#endif

}  // namespace quatref::vec

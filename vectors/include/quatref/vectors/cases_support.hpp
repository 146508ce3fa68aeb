// quatref vectors — internal to the case builders (vectors/src/cases*.cpp):
// the helpers they share (cases_support.cpp: deterministic doubles, rotations
// computed in MPFR and rounded once, the classes of quaternion inputs), the
// per-group builder, and one builder per operation family, the functions
// build_cases() dispatches to by operation_info::family. Not installed.
#pragma once

#include "cases.hpp"

#include <quatref/reference/scalar.hpp>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace quatref::vec::cases_detail {

using mp = quatref::ref::mpfr_real;
using Q = std::vector<double>;  // (w, x, y, z)
using V = std::vector<double>;  // (x, y, z)
inline const double inf = std::numeric_limits<double>::infinity();
inline const double nan_ = std::numeric_limits<double>::quiet_NaN();

double rd(const mp& x);  ///< correctly rounded (mpfr_get_d, nearest)
Q unit_random(double_source& s);  ///< uniform on S^3 (Marsaglia), rounded once
V unit_axis(double_source& s);
/// [cos(a/2), sin(a/2) n] for a unit axis n, with the half-angle trig in MPFR.
Q rotation(const V& n, const mp& angle);
Q scaled(const Q& q, int k);
V random_vec(double_source& s);
Q random_quat(double_source& s);
double random_subnormal(double_source& s);
std::vector<double> matrix_of(const Q& q, bool passive);
double trace9(const std::vector<double>& m);

class builder {
public:
    builder(const operation_info& op, const convention_spec& conv, std::uint64_t seed)
        : op_(op), conv_(conv), src_(seed) {}

    void add(values in, std::vector<std::string> flags, std::string comment, std::string ambiguity = "") {
        out_.push_back({op_.name, conv_, std::move(in), std::move(flags), std::move(comment), std::move(ambiguity)});
    }
    double_source& src() { return src_; }
    std::vector<test_case> take() { return std::move(out_); }
    const convention_spec& conv() const { return conv_; }

private:
    const operation_info& op_;
    convention_spec conv_;
    double_source src_;
    std::vector<test_case> out_;
};

/// Quaternion inputs of every class, for operations on one quaternion.
/// `domain` adds the classes that must be refused (zero, non-finite).
void quaternion_classes(builder& b, long n, bool domain, bool rotation_like,
                        const std::function<values(const Q&)>& wrap);

/// The `wrap` of quaternion_classes for an operation whose one input is the quaternion.
inline values one_quaternion(const Q& q) { return values{q}; }

/// Throws std::invalid_argument("build_cases: no cases for operation NAME"):
/// a family builder given an operation it has no cases for, or an operation
/// of a family without a builder.
[[noreturn]] void no_cases_for(const operation_info& op);

/// The builder of one operation family: adds every case of `op` (an
/// operation of that family) to `b` — `n` random cases per class, and with
/// `curated` the curated ones — drawing from b.src() only (the draw order is
/// what keeps the vectors byte-identical). Throws through no_cases_for for an
/// operation of another family. build_cases() looks the builder up by
/// operation_info::family (its table is in cases.cpp) and then adds the
/// flags and ambiguities read off the finished inputs.
using family_builder = void (*)(builder& b, const operation_info& op, long n, bool curated);

// cases_algebra.cpp
void algebra_cases(builder& b, const operation_info& op, long n, bool curated);  ///< add, subtract, scale, conjugate
void product_cases(builder& b, const operation_info& op, long n, bool curated);
void norm_cases(builder& b, const operation_info& op, long n, bool curated);  ///< squared_norm, norm, normalize, inverse
void error_quaternion_cases(builder& b, const operation_info& op, long n, bool curated);
// cases_rotation.cpp
void axis_angle_cases(builder& b, const operation_info& op, long n, bool curated);  ///< from_ and to_axis_angle
void rotate_cases(builder& b, const operation_info& op, long n, bool curated);
void matrix_cases(builder& b, const operation_info& op, long n, bool curated);  ///< to_matrix
void from_matrix_cases(builder& b, const operation_info& op, long n, bool curated);
// cases_kinematics.cpp
void kinematics_cases(builder& b, const operation_info& op, long n, bool curated);  ///< derivative, propagate
void exp_log_cases(builder& b, const operation_info& op, long n, bool curated);  ///< exp, log, rotation vectors
void slerp_cases(builder& b, const operation_info& op, long n, bool curated);  ///< slerp, angle_between
// cases_euler.cpp: from_euler_, to_euler_, matrix_to_euler_ in every sequence
void euler_cases(builder& b, const operation_info& op, long n, bool curated);
// cases_rodrigues.cpp: Rodrigues and modified Rodrigues parameters
void rodrigues_cases(builder& b, const operation_info& op, long n, bool curated);
// cases_two_vectors.cpp: from_two_vectors (CONVENTIONS.md section 15)
void two_vectors_cases(builder& b, const operation_info& op, long n, bool curated);

/// Flags every to_euler case that is exactly at gimbal lock "GimbalLock",
/// whatever it was built for (a 120-degree turn about (1,1,1) is, for xyz;
/// rounding to binary32 can put a near-lock input exactly on it). In cases_euler.cpp.
void flag_gimbal_lock(std::vector<test_case>& cases, const operation_info& op);

}  // namespace quatref::vec::cases_detail

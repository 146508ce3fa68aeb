// quatref vectors — the helpers the case builders share (cases.cpp and
// cases_parameters.cpp): deterministic doubles, rotations computed in MPFR and
// rounded once, and the per-group builder.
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

/// The builders of cases_parameters.cpp: Euler angles (every sequence) and
/// the Rodrigues-type parameter sets. Return false for other operations.
bool build_parameter_cases(builder& b, const operation_info& op, long n);
/// Flags every to_euler case that is exactly at gimbal lock "GimbalLock",
/// whatever it was built for (a 120-degree turn about (1,1,1) is, for xyz;
/// rounding to binary32 can put a near-lock input exactly on it).
void flag_gimbal_lock(std::vector<test_case>& cases, const operation_info& op);

}  // namespace quatref::vec::cases_detail

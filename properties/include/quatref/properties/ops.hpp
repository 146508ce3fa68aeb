// quatref properties — the implementations a property runs on.
//
// A property is a template over an Ops type with this shape:
//
//   using real = ...;   // the implementation's scalar (double, or a multiprecision type)
//   using wide = ...;   // the checker's arithmetic: enough bits that its own rounding is
//                       // below 2^-100 of every tolerance (so tolerances need not cover it)
//   std::string name() const;
//   vec::convention_spec convention() const;   // product, sense (storage is translated away)
//   wide u() const;                            // unit roundoff of `real`
//   wide underflow() const;                    // relative allowance for underflow (0 when none)
//   bool has(const std::string& op) const;     // the operation is available (by catalogue name)
//   ... every operation of the catalogue on ref::quat<real>, ref::vec3<real>, ref::mat3<real>
//
// subject_ops wraps any quatref::vec::subject (an in-process static adapter
// or a protocol subject) in double; reference_ops<T> (reference_ops.hpp) is
// the reference at the precision of T. Operations that refuse an input throw
// `refused`; a property fails when that happens to an input it calls valid.
#pragma once

#include <quatref/reference/types.hpp>
#include <quatref/reference/scalar.hpp>

#include <quatref/vectors/subject.hpp>

#include <map>
#include <stdexcept>
#include <string>

namespace quatref::prop {

using ref::mat3;
using ref::quat;
using ref::vec3;

/// The implementation refused (threw on) an input.
struct refused : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <class T>
struct axis_angle_of {
    vec3<T> axis;
    T angle;
};

/// A quatref::vec::subject in double (inputs and outputs scalar-first, row-major).
/// A subject that declares binary32 is held to float's unit roundoff, and the
/// laws draw binary32 inputs for it (generators.hpp, "the format the inputs
/// are drawn in").
class subject_ops {
public:
    using real = double;
    using wide = ref::bin_real_t<60>;
    static constexpr bool is_reference = false;

    explicit subject_ops(vec::subject& s);
    std::string name() const { return s_->name(); }
    vec::convention_spec convention() const { return conv_; }
    wide u() const { return ldexp(wide(1), conv_.single() ? -24 : -53); }
    /// Every rounding that underflows adds at most 2^-1075 absolutely; the
    /// properties keep every partial result's scale above 2^-900, so each such
    /// error is below 2^-175 relative, and a few dozen of them below 2^-160.
    /// binary32: at most 2^-150 absolutely, scales above 2^-112.5 (the range
    /// bounds divided by 8), each below 2^-37.5 relative, a few dozen below 2^-32.
    wide underflow() const { return ldexp(wide(1), conv_.single() ? -32 : -160); }
    bool has(const std::string& op) const;

    quat<double> add(const quat<double>& a, const quat<double>& b) const;
    quat<double> conjugate(const quat<double>& a) const;
    quat<double> product(const quat<double>& a, const quat<double>& b) const;
    /// A subject has one product (its convention's): never available.
    quat<double> opposite_product(const quat<double>&, const quat<double>&) const { throw refused("opposite_product is not available"); }
    double squared_norm(const quat<double>& a) const;
    double norm(const quat<double>& a) const;
    quat<double> normalize(const quat<double>& a) const;
    quat<double> inverse(const quat<double>& a) const;
    quat<double> from_axis_angle(const vec3<double>& axis, double angle) const;
    axis_angle_of<double> to_axis_angle(const quat<double>& q) const;
    vec3<double> rotate(const quat<double>& q, const vec3<double>& v) const;
    mat3<double> to_matrix(const quat<double>& q) const;
    quat<double> from_matrix(const mat3<double>& m) const;
    quat<double> error_quaternion(const quat<double>& q, const quat<double>& qd) const;
    quat<double> derivative(const quat<double>& q, const vec3<double>& w) const;
    quat<double> propagate(const quat<double>& q, const vec3<double>& w, double dt) const;
    quat<double> exp(const quat<double>& a) const;
    quat<double> log(const quat<double>& a) const;
    quat<double> from_rotation_vector(const vec3<double>& r) const;
    vec3<double> to_rotation_vector(const quat<double>& q) const;
    quat<double> slerp(const quat<double>& a, const quat<double>& b, double t) const;
    double angle_between(const quat<double>& a, const quat<double>& b) const;
    // CONVENTIONS.md sections 13-14; `sequence` names one of the 24 ("intrinsic_zyx").
    quat<double> from_euler(const std::string& sequence, const vec3<double>& angles) const;
    vec3<double> to_euler(const std::string& sequence, const quat<double>& q) const;
    vec3<double> matrix_to_euler(const std::string& sequence, const mat3<double>& m) const;
    vec3<double> to_rodrigues(const quat<double>& q) const;
    quat<double> from_rodrigues(const vec3<double>& g) const;
    vec3<double> compose_rodrigues(const vec3<double>& g2, const vec3<double>& g1) const;
    vec3<double> rodrigues_rate(const vec3<double>& g, const vec3<double>& w) const;
    vec3<double> to_mrp(const quat<double>& q) const;
    quat<double> from_mrp(const vec3<double>& p) const;
    vec3<double> mrp_shadow(const vec3<double>& p) const;
    vec3<double> mrp_rate(const vec3<double>& p, const vec3<double>& w) const;

private:
    vec::values call(const std::string& op, const vec::values& in) const;
    vec::subject* s_;
    vec::convention_spec conv_;
    mutable std::map<std::string, bool> has_;
};

/// The error budget of an operation in its metric's unit (vectors/README.md
/// "Budgets"): the contract the vectors hold every implementation to, and
/// therefore what a property may assume of each operation it composes.
double budget(const char* op);

}  // namespace quatref::prop

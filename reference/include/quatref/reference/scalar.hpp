// quatref reference — scalar types and the few scalar functions the reference needs.
//
// The reference is templated on its scalar type T. Every function below is
// written so that T never has to be constructed from a double: constants come
// from integers, exact integer ratios or boost::math::constants (the test
// suite compiles the whole reference with a type whose double constructor is
// deleted).
#pragma once

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace quatref::ref {

/// Decimal digits of the default working precision. double has 17 significant
/// digits, so 60 leaves 43 digits of headroom (the issue asks for >= 30).
inline constexpr unsigned default_digits10 = 60;

namespace bmp = boost::multiprecision;

/// Backend 1: GNU MPFR, fixed precision, expression templates off.
template <unsigned Digits10>
using mpfr_real_t = bmp::number<bmp::mpfr_float_backend<Digits10>, bmp::et_off>;

/// Backend 2: Boost's own cpp_bin_float (no MPFR code involved), expression
/// templates off. Independent arithmetic, so the two backends cross-check.
template <unsigned Digits10>
using bin_real_t = bmp::number<bmp::cpp_bin_float<Digits10>, bmp::et_off>;

using mpfr_real = mpfr_real_t<default_digits10>;
using bin_real = bin_real_t<default_digits10>;

/// Thrown for every input the reference refuses: the quaternion analogue of a
/// floating-point "invalid" exception. `what()` says which rule was broken.
class invalid_input : public std::domain_error {
public:
    enum class kind {
        non_finite,      ///< a NaN or infinity among the inputs
        zero_quaternion, ///< inverse/normalisation/rotation of q = 0
        zero_axis,       ///< axis-angle with a zero axis
        reflection,      ///< matrix with det < 0 (an improper rotation)
        singular_matrix, ///< matrix with det = 0 (no nearest rotation)
        no_convergence,  ///< an iteration did not reach working precision
        parameter_singularity, ///< a rotation a parameter set cannot represent (Gibbs vector at pi, MRP shadow of the identity)
    };
    invalid_input(kind k, const std::string& what)
        : std::domain_error(what), kind_(k) {}
    kind which() const noexcept { return kind_; }

private:
    kind kind_;
};

namespace detail {

/// Runs f; an invalid_input it throws is rethrown with `op: ` in front, so
/// that a composite operation's error names the operation the caller called
/// ("slerp: normalize: zero quaternion").
template <class F>
auto named(const char* op, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const invalid_input& e) {
        throw invalid_input(e.which(), std::string(op) + ": " + e.what());
    }
}

template <class T>
bool is_finite(const T& x) {
    if constexpr (std::numeric_limits<T>::is_specialized && std::numeric_limits<T>::is_exact) {
        return true;  // an exact rational (the vector generator's) has no infinities
    } else {
        using std::isfinite;
        using boost::multiprecision::isfinite;
        return isfinite(x);
    }
}

template <class T>
T abs_of(const T& x) {
    return x < T(0) ? -x : x;
}

template <class T>
T sqrt_of(const T& x) {
    using std::sqrt;
    return sqrt(x);
}

/// Fixed-point working precision of T (unit roundoff), 0 for exact types.
template <class T>
T epsilon_of() {
    return std::numeric_limits<T>::epsilon();
}

}  // namespace detail

/// pi at the full precision of T (boost::math::constants, never a double literal).
template <class T>
T pi() {
    return boost::math::constants::pi<T>();
}

}  // namespace quatref::ref

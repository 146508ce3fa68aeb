// quatref reference — strict_real<Base>: a scalar that can be built from
// integers and decimal strings but NOT from double, float or long double, and
// that does not mix with them in arithmetic. Two uses:
//   * strict_real<mpfr_real> compiles the whole reference, proving that no
//     constant in it passes through double precision;
//   * exact_rational = strict_real<rational>: exact arithmetic, with a sqrt
//     that is exact on perfect squares (and throws otherwise), so that the
//     algebra, eq. 19 and Shepperd's method can be checked with no rounding.
#pragma once

#include "scalar.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace quatref::ref {

using rational = bmp::number<bmp::cpp_rational_backend, bmp::et_off>;

template <class Base>
class strict_real {
public:
    static constexpr bool exact = std::is_same_v<Base, rational>;

    strict_real() : v_(0) {}
    strict_real(int i) : v_(i) {}  // NOLINT: exact, so implicit
    strict_real(long i) : v_(i) {}
    strict_real(long long i) : v_(i) {}
    explicit strict_real(const char* s) : v_(s) {}
    explicit strict_real(const Base& b) : v_(b) {}
    strict_real(float) = delete;
    strict_real(double) = delete;
    strict_real(long double) = delete;

    const Base& base() const { return v_; }

    strict_real& operator+=(const strict_real& o) { v_ += o.v_; return *this; }
    strict_real& operator-=(const strict_real& o) { v_ -= o.v_; return *this; }
    strict_real& operator*=(const strict_real& o) { v_ *= o.v_; return *this; }
    strict_real& operator/=(const strict_real& o) { v_ /= o.v_; return *this; }
    friend strict_real operator+(strict_real a, const strict_real& b) { return a += b; }
    friend strict_real operator-(strict_real a, const strict_real& b) { return a -= b; }
    friend strict_real operator*(strict_real a, const strict_real& b) { return a *= b; }
    friend strict_real operator/(strict_real a, const strict_real& b) { return a /= b; }
    friend strict_real operator-(const strict_real& a) { return strict_real(Base(-a.v_)); }
    friend bool operator==(const strict_real& a, const strict_real& b) { return a.v_ == b.v_; }
    friend bool operator!=(const strict_real& a, const strict_real& b) { return a.v_ != b.v_; }
    friend bool operator<(const strict_real& a, const strict_real& b) { return a.v_ < b.v_; }
    friend bool operator>(const strict_real& a, const strict_real& b) { return a.v_ > b.v_; }
    friend bool operator<=(const strict_real& a, const strict_real& b) { return a.v_ <= b.v_; }
    friend bool operator>=(const strict_real& a, const strict_real& b) { return a.v_ >= b.v_; }

    friend std::ostream& operator<<(std::ostream& os, const strict_real& a) { return os << a.v_; }

    friend bool isfinite(const strict_real& a) {
        if constexpr (exact) return true;
        else return static_cast<bool>(boost::multiprecision::isfinite(a.v_));
    }
    /// Exact square root of a rational perfect square; for floating bases the
    /// backend's correctly rounded (MPFR) or faithful (cpp_bin_float) sqrt.
    friend strict_real sqrt(const strict_real& a) {
        if constexpr (exact) {
            using bmp::cpp_int;
            const cpp_int n = bmp::numerator(a.v_), d = bmp::denominator(a.v_);
            if (n < 0) throw std::domain_error("exact sqrt of a negative rational");
            const cpp_int rn = bmp::sqrt(n), rd = bmp::sqrt(d);
            if (rn * rn != n || rd * rd != d)
                throw std::domain_error("exact sqrt: " + a.v_.str() + " is not the square of a rational");
            return strict_real(Base(rn) / Base(rd));
        } else {
            return strict_real(Base(bmp::sqrt(a.v_)));
        }
    }
    friend strict_real cbrt(const strict_real& a) { return strict_real(float_op(a, [](const auto& x) { return Base(bmp::cbrt(x)); })); }
    friend strict_real sin(const strict_real& a) { return float_op(a, [](const auto& x) { return Base(bmp::sin(x)); }); }
    friend strict_real cos(const strict_real& a) { return float_op(a, [](const auto& x) { return Base(bmp::cos(x)); }); }
    friend strict_real exp(const strict_real& a) { return float_op(a, [](const auto& x) { return Base(bmp::exp(x)); }); }
    friend strict_real log(const strict_real& a) { return float_op(a, [](const auto& x) { return Base(bmp::log(x)); }); }
    friend strict_real atan2(const strict_real& y, const strict_real& x) {
        if constexpr (exact) throw std::domain_error("atan2 is not exact on rationals");
        else return strict_real(Base(bmp::atan2(y.v_, x.v_)));
    }

private:
    template <class F>
    static strict_real float_op(const strict_real& a, F f) {
        if constexpr (exact) {
            (void)a; (void)f;
            throw std::domain_error("transcendental function is not exact on rationals");
        } else {
            return strict_real(f(a.v_));
        }
    }
    Base v_;
};

/// Exact rational arithmetic with exact sqrt of perfect squares.
using exact_rational = strict_real<rational>;
/// MPFR at the default precision, with no way in from double.
using strict_mpfr = strict_real<mpfr_real>;

}  // namespace quatref::ref

template <class Base>
class std::numeric_limits<quatref::ref::strict_real<Base>> : public std::numeric_limits<Base> {
    using S = quatref::ref::strict_real<Base>;

public:
    static S epsilon() { return S(std::numeric_limits<Base>::epsilon()); }
    static S min() { return S((std::numeric_limits<Base>::min)()); }
    static S max() { return S((std::numeric_limits<Base>::max)()); }
    static S lowest() { return S(std::numeric_limits<Base>::lowest()); }
    static S infinity() { return S(std::numeric_limits<Base>::infinity()); }
    static S quiet_NaN() { return S(std::numeric_limits<Base>::quiet_NaN()); }
};

// Internal helpers of the self-verification suite: residual measures and a
// small accumulator that turns "worst residual over the cases" into a row.
#pragma once

#include "self_check.hpp"

#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>

#include <algorithm>
#include <cmath>

namespace quatref::verify::detail {

using namespace quatref::ref;

template <class T>
T abs_(const T& x) { return x < T(0) ? -x : x; }

/// max_i |a_i - b_i|
template <class T>
T max_diff(const quat<T>& a, const quat<T>& b) {
    T m(0);
    for (std::size_t i = 0; i < 4; ++i) m = std::max(m, abs_(component(a, i) - component(b, i)));
    return m;
}
template <class T>
T max_diff(const vec3<T>& a, const vec3<T>& b) {
    return std::max({abs_(a.x - b.x), abs_(a.y - b.y), abs_(a.z - b.z)});
}
template <class T>
T max_diff(const mat3<T>& a, const mat3<T>& b) {
    T m(0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m = std::max(m, abs_(a.m[i][j] - b.m[i][j]));
    return m;
}
/// Distance between unit quaternions up to sign (double cover).
template <class T>
T max_diff_up_to_sign(const quat<T>& a, const quat<T>& b) {
    return std::min(max_diff(a, b), max_diff(a, negate(b)));
}

/// Worst ratio residual / (u * scale) over the cases, as one report row.
class worst_ratio {
public:
    worst_ratio(std::string group, std::string name, std::string eqs, std::string backend, std::string unit,
                double bound)
        : row_{std::move(group), std::move(name), std::move(eqs), std::move(backend), std::move(unit), 0, 0, bound} {}
    template <class T>
    void add(const T& residual, const T& u_times_scale) {
        ++row_.cases;
        const double r = residual == T(0) ? double(0) : static_cast<double>(residual / u_times_scale);
        if (!(r <= row_.worst)) row_.worst = std::isnan(r) ? INFINITY : std::max(row_.worst, r);
    }
    /// For exact checks: a case passes only with equality.
    void add_exact(bool equal) {
        ++row_.cases;
        if (!equal) row_.worst = std::max(row_.worst, double(1));
    }
    check done() const { return row_; }

private:
    check row_;
};

}  // namespace quatref::verify::detail

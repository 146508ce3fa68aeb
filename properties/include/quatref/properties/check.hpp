// quatref properties — the checker's side of a property: widening computed
// values into the wide type, distances, and failing with a readable message
// (what was compared, the error and the tolerance in units of u, the
// computed values as exact hex floats). RapidCheck adds the generated inputs
// and the seed.
#pragma once

#include "inputs.hpp"
#include "ops.hpp"

#include <quatref/reference.hpp>

#include <boost/math/constants/constants.hpp>

#include <rapidcheck.h>

#include <sstream>
#include <string>

namespace quatref::prop {

// ---- inputs to values of any precision ----------------------------------------
template <class T> quat<T> lift(const quat_in& q) { return {T(q.w), T(q.x), T(q.y), T(q.z)}; }
template <class T> vec3<T> lift(const vec_in& v) { return {T(v.x), T(v.y), T(v.z)}; }
template <class T> mat3<T> lift(const mat_in& m) {
    mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = T(m.m[i][j]);
    return r;
}

// ---- computed values into the checker's wide type -------------------------------
template <class W, class T> W widen(const T& x) { return static_cast<W>(x); }
template <class W, class T> quat<W> widen(const quat<T>& q) { return {widen<W>(q.w), widen<W>(q.x), widen<W>(q.y), widen<W>(q.z)}; }
template <class W, class T> vec3<W> widen(const vec3<T>& v) { return {widen<W>(v.x), widen<W>(v.y), widen<W>(v.z)}; }
template <class W, class T> mat3<W> widen(const mat3<T>& m) {
    mat3<W> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = widen<W>(m.m[i][j]);
    return r;
}

// ---- distances in the wide type ------------------------------------------------------
template <class W> W abs_w(const W& x) { return x < W(0) ? -x : x; }
template <class W> bool is_nan_w(const W& x) { return !(x == x); }
/// max and min that keep a NaN (so that one NaN component makes a whole
/// distance NaN, and every `error <= tolerance` on it fails): a plain
/// `a < b ? b : a` would drop a NaN b after a finite a.
template <class W> W max_w(const W& a, const W& b) { return is_nan_w(b) || a < b ? b : a; }
template <class W> W min_w(const W& a, const W& b) { return is_nan_w(b) || b < a ? b : a; }
template <class W> W max_diff(const quat<W>& a, const quat<W>& b) {
    return max_w(max_w(abs_w(W(a.w - b.w)), abs_w(W(a.x - b.x))), max_w(abs_w(W(a.y - b.y)), abs_w(W(a.z - b.z))));
}
template <class W> W max_diff(const vec3<W>& a, const vec3<W>& b) {
    return max_w(max_w(abs_w(W(a.x - b.x)), abs_w(W(a.y - b.y))), abs_w(W(a.z - b.z)));
}
template <class W> W max_diff(const mat3<W>& a, const mat3<W>& b) {
    W m(0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m = max_w(m, abs_w(W(a.m[i][j] - b.m[i][j])));
    return m;
}
/// The double cover: the nearer of b and -b.
template <class W> W max_diff_up_to_sign(const quat<W>& a, const quat<W>& b) {
    return min_w(max_diff(a, b), max_diff(a, ref::negate(b)));
}
/// The angle between the rotations of a and b (any non-zero norms):
/// 2 atan2(|vec(a* (.) b)|, |scalar(a* (.) b)|), the vectors' rotation metric's angle.
template <class W> W rotation_angle_between(const quat<W>& a, const quat<W>& b) {
    const quat<W> d = ref::hamilton(ref::conjugate(a), b);
    using std::atan2;
    return W(2) * atan2(ref::length(d.vec()), abs_w(d.w));
}
/// The vectors' rotation metric (in absolute terms, not yet divided by u):
/// max(angle between the rotations, | |c| - 1 |).
template <class W> W rotation_error(const quat<W>& computed, const quat<W>& exact) {
    return max_w(rotation_angle_between(computed, exact), abs_w(W(ref::norm(computed) - W(1))));
}
template <class W> W frobenius(const mat3<W>& m) {
    W s(0);
    for (const auto& row : m.m)
        for (const auto& x : row) s += x * x;
    using std::sqrt;
    return sqrt(s);
}
/// ||M^T M - I||_F: the distance from orthogonality that the from_matrix budget grows with.
template <class W> W orthogonality_defect(const mat3<W>& m) { return frobenius(W(1) * (ref::transpose(m) * m) - ref::identity3<W>()); }

// ---- what every law uses ---------------------------------------------------------------
/// The arithmetic and the budgets of an Ops, for the law structs to derive from.
template <class Ops>
struct law_base {
    using R = typename Ops::real;
    using W = typename Ops::wide;
    /// An operation's budget (vectors/README.md) in the wide type (budgets are dyadic: exact).
    static W B(const char* op) { return W(budget(op)); }
    static W pi() { return boost::math::constants::pi<W>(); }
    static W sqrt_w(const W& x) {
        using std::sqrt;
        return sqrt(x);
    }
    static quat<W> unit(const quat<W>& q) { return ref::normalize(q); }
    static vec3<W> unit_vec(const vec3<W>& v) { return (W(1) / ref::length(v)) * v; }
};

// ---- printing ----------------------------------------------------------------------------
inline std::string show_real(double x) { return hex_and_decimal(x); }
template <class T> std::string show_real(const T& x) { return x.str(40, std::ios_base::scientific); }
template <class T> std::string show(const quat<T>& q) {
    return "[" + show_real(q.w) + ", " + show_real(q.x) + ", " + show_real(q.y) + ", " + show_real(q.z) + "]";
}
template <class T> std::string show(const vec3<T>& v) { return "(" + show_real(v.x) + ", " + show_real(v.y) + ", " + show_real(v.z) + ")"; }
template <class T> std::string show(const mat3<T>& m) {
    std::string s = "{";
    for (int i = 0; i < 3; ++i) s += (i ? "; " : "") + show_real(m.m[i][0]) + ", " + show_real(m.m[i][1]) + ", " + show_real(m.m[i][2]);
    return s + "}";
}

/// Fails the property unless error <= tolerance. `what` names the comparison,
/// `derivation` the tolerance's formula; `values` shows the computed values.
template <class W>
void require_within(const std::string& what, const W& error, const W& tolerance, const W& u,
                    const std::string& derivation, const std::string& values) {
    if (error <= tolerance) return;
    std::ostringstream os;
    os << what << ": error " << static_cast<double>(error / u) << " u > tolerance " << static_cast<double>(tolerance / u)
       << " u (" << derivation << ")\n  computed: " << values;
    RC_FAIL(os.str());
}
/// Fails the property unless `ok`, with the message.
inline void require(bool ok, const std::string& message) {
    if (!ok) RC_FAIL(message);
}

}  // namespace quatref::prop

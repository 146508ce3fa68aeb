// Shared by the tests of quatref::fast::batch::propagate and of its vector
// sin/cos (tests/fast_batch_propagate_test.cpp, tests/fast_batch_sincos_test.cpp):
// the per-ISA fixture, random inputs, the MPFR closed form of eqs. 26-27 and
// the error measures of vectors/README.md.
#pragma once

#include <quatref/fast/batch.hpp>
#include <quatref/fast/operations.hpp>
#include <quatref/reference/kinematics.hpp>
#include <quatref/reference/scalar.hpp>

#include "isa_fixture.hpp"
#include "splitmix64.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

// The ISA translation units' sin/cos, for measuring it (propagate.hpp:
// "Not part of the API"). One symbol per ISA namespace.
namespace quatref::fast::batch {
namespace portable {
void sincos_probe(std::size_t n, const double* x, double* s, double* c);
}
#if defined(__x86_64__)
namespace avx2 {
void sincos_probe(std::size_t n, const double* x, double* s, double* c);
}
namespace avx512 {
void sincos_probe(std::size_t n, const double* x, double* s, double* c);
}
#endif
}  // namespace quatref::fast::batch

namespace quatref::test {

namespace f = quatref::fast;
namespace b = quatref::fast::batch;
namespace ref = quatref::ref;
using M = ref::mpfr_real;
inline constexpr double u = 0x1p-53;

using probe_fn = void (*)(std::size_t, const double*, double*, double*);
inline probe_fn probe_of(b::isa i) {
#if defined(__x86_64__)
    if (i == b::isa::avx512) return &b::avx512::sincos_probe;
    if (i == b::isa::avx2_fma) return &b::avx2::sincos_probe;
#endif
    (void)i;
    return &b::portable::sincos_probe;
}

struct splitmix64 : splitmix64_core {
    double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }  ///< [0, 1)
    double signed_unit() { return 2 * unit() - 1; }                          ///< [-1, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    double log_uniform(double lo_exp, double hi_exp) { return std::exp2(uniform(lo_exp, hi_exp)); }
};

// ---- measures ------------------------------------------------------------------
/// |got - exact| in ulps of exact: ulp(x) = 2^(max(floor(log2|x|), -1022) - 52),
/// ulp(0) = 2^-1074 (vectors/README.md, metric "ulp").
inline double ulp_error(double got, const M& exact) {
    if (exact == 0) return std::fabs(got) / 0x1p-1074;
    int e = 0;
    boost::multiprecision::frexp(exact, &e);  // |exact| in [2^(e-1), 2^e)
    const int ulp_exp = std::max(e - 1, -1022) - 52;
    return static_cast<double>(ldexp(abs(M(got) - exact), -ulp_exp));
}

struct stats {
    double worst = 0, median = 0;
    std::size_t n = 0;
};
inline stats stats_of(std::vector<double> e) {
    stats s;
    s.n = e.size();
    if (e.empty()) return s;
    std::sort(e.begin(), e.end());
    s.worst = e.back(), s.median = e[e.size() / 2];
    return s;
}

struct step {
    f::quat q;
    f::vec3 w;
};
/// The closed form of eqs. 26-27 in MPFR (ref::propagate: Omega-bar(w) q).
inline ref::quat<M> exact_step(const step& s, double dt) {
    return ref::propagate(ref::quat<M>{M(s.q.w), M(s.q.x), M(s.q.y), M(s.q.z)},
                          ref::vec3<M>{M(s.w.x), M(s.w.y), M(s.w.z)}, M(dt));
}
/// The normwise error max_i |got_i - x_i| / (u |q|) of propagate's metric.
inline double normwise_error(const f::quat& got, const ref::quat<M>& x, const f::quat& q) {
    const M qn = sqrt(M(q.w) * q.w + M(q.x) * q.x + M(q.y) * q.y + M(q.z) * q.z);
    const M e = std::max({abs(M(got.w) - x.w), abs(M(got.x) - x.x), abs(M(got.y) - x.y), abs(M(got.z) - x.z)});
    return static_cast<double>(e / (qn * u));
}
/// Propagate's budget 16 + 2 |w| |dt| (vectors/README.md#propagate; the
/// angle-aware budget of vectors/src/budgets.cpp).
inline double budget(const step& s, double dt) {
    const M len = sqrt(M(s.w.x) * s.w.x + M(s.w.y) * s.w.y + M(s.w.z) * s.w.z);
    return 16 + 2 * static_cast<double>(len * std::fabs(dt));
}

// ---- SoA arrays -------------------------------------------------------------------
struct soa {
    std::vector<double> qw, qx, qy, qz, wx, wy, wz;
    explicit soa(const std::vector<step>& in) {
        for (const step& s : in) {
            qw.push_back(s.q.w), qx.push_back(s.q.x), qy.push_back(s.q.y), qz.push_back(s.q.z);
            wx.push_back(s.w.x), wy.push_back(s.w.y), wz.push_back(s.w.z);
        }
    }
    b::quats q() { return {qw.data(), qx.data(), qy.data(), qz.data()}; }
    b::const_vec3s w() const { return {wx.data(), wy.data(), wz.data()}; }
};
struct quat_out {
    std::vector<double> w, x, y, z;
    explicit quat_out(std::size_t n, double fill = 0) : w(n, fill), x(n, fill), y(n, fill), z(n, fill) {}
    b::quats view() { return {w.data(), x.data(), y.data(), z.data()}; }
    f::quat at(std::size_t i) const { return {w[i], x[i], y[i], z[i]}; }
};
inline std::vector<f::quat> run_batch(const std::vector<step>& in, double dt) {
    soa a(in);
    quat_out o(in.size());
    b::propagate(in.size(), a.q(), a.w(), dt, o.view());
    std::vector<f::quat> r;
    for (std::size_t i = 0; i < in.size(); ++i) r.push_back(o.at(i));
    return r;
}

inline bool same_bits(double a, double c) { return std::memcmp(&a, &c, sizeof a) == 0; }
inline bool same_bits(const f::quat& a, const f::quat& c) {
    return same_bits(a.w, c.w) && same_bits(a.x, c.x) && same_bits(a.y, c.y) && same_bits(a.z, c.z);
}
inline std::string str(const f::quat& q) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "(%a, %a, %a, %a)", q.w, q.x, q.y, q.z);
    return buf;
}
inline std::string str(const step& s, double dt) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "q = %s, w = (%a, %a, %a), dt = %a", str(s.q).c_str(), s.w.x, s.w.y, s.w.z, dt);
    return buf;
}

/// Batch against scalar, both computed from the same doubles: each is within
/// (3.5 |H| + 12.6) u |q| of the exact result (the derivation in propagate.hpp;
/// the scalar's is the same with libm's sin and cos, also under 1 ulp), so they
/// differ by at most twice that; plus, for subnormal products, the underflow
/// of the four products of a component, 2^-1075 each, in each of the two. The
/// factor 1 + 2^-30 covers what that first-order bound leaves out, relative
/// O(u (1 + |H|)) <= 2^-31 for the kernel's |H| <= 2^20 (the elements outside
/// it are the scalar's bits: difference 0), and the dozen roundings of qn, hn
/// and tol themselves (12u).
inline ::testing::AssertionResult close_to_scalar(const f::quat& got, const f::quat& want, const step& s, double dt,
                                           std::size_t i) {
    const double qn = std::sqrt(s.q.w * s.q.w + s.q.x * s.q.x + s.q.y * s.q.y + s.q.z * s.q.z);
    const double hn = std::sqrt(s.w.x * s.w.x + s.w.y * s.w.y + s.w.z * s.w.z) * std::fabs(dt) / 2;
    const double tol = 2 * (3.5 * hn + 12.6) * u * qn * (1 + 0x1p-30) + 4 * 0x1p-1074;
    const double d = std::max({std::fabs(got.w - want.w), std::fabs(got.x - want.x), std::fabs(got.y - want.y),
                               std::fabs(got.z - want.z)});
    if (d <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "element " << i << ": " << str(s, dt) << ": batch " << str(got)
                                         << ", scalar " << str(want) << ", difference " << d << " > " << tol;
}

using OnEachIsa = on_each_isa;

}  // namespace quatref::test

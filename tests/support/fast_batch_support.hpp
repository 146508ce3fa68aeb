// Shared by the batch tests (tests/fast_batch_test.cpp,
// tests/fast_batch_rotation_test.cpp, one executable): SoA arrays, the
// random inputs, bitwise and bounded comparisons, long double references, and
// the fixture that runs a test on one ISA (skipped when the CPU lacks it).
#pragma once

#include <quatref/fast/batch.hpp>
#include <quatref/fast/operations.hpp>

#include "isa_fixture.hpp"
#include "splitmix64.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace quatref::fast::batch::detail {
std::size_t fallback_elements();  // dispatch.cpp, not part of the API
}

namespace batch_test {

namespace f = quatref::fast;
namespace b = quatref::fast::batch;

constexpr double u = 0x1p-53;
// The exact references below are long double (64-bit significand): their own
// error is the kernel's bound with u_L = 2^-64 = u / 2048, negligible but
// counted.
static_assert(LDBL_MANT_DIG >= 64, "the references need x87 extended precision");
constexpr double kRef = 1 + 1.0 / 2048;
constexpr std::size_t kMaxLength = 3 * 8 + 1;  // 3W + 1 for the widest ISA

struct splitmix64 : quatref::test::splitmix64_core {
    /// Uniform in [-1, 1) on a 2^-52 grid.
    double signed_unit() { return static_cast<double>(next() >> 11) * 0x1p-52 - 1.0; }
    /// signed_unit() times 2^k, k uniform in [-lo, lo].
    double spread(int lo) { return std::ldexp(signed_unit(), static_cast<int>(next() % (2 * lo + 1)) - lo); }
    f::quat quat() { return {signed_unit(), signed_unit(), signed_unit(), signed_unit()}; }
    f::vec3 vec() { return {signed_unit(), signed_unit(), signed_unit()}; }
};

/// N arrays of n doubles (an SoA of n elements with N components).
template <int N>
struct soa {
    std::vector<double> c[N];
    explicit soa(std::size_t n) {
        for (auto& a : c) a.assign(n, 0.0);
    }
    double* p(int k) { return c[k].data(); }
    std::array<double, N> at(std::size_t i) const {
        std::array<double, N> r;
        for (int k = 0; k < N; ++k) r[k] = c[k][i];
        return r;
    }
    void set(std::size_t i, const std::array<double, N>& v) {
        for (int k = 0; k < N; ++k) c[k][i] = v[k];
    }
};
using quats4 = soa<4>;
using vecs3 = soa<3>;
using mats9 = soa<9>;
inline b::quats qview(quats4& a) { return {a.p(0), a.p(1), a.p(2), a.p(3)}; }
inline b::vec3s vview(vecs3& a) { return {a.p(0), a.p(1), a.p(2)}; }
inline b::mat3s mview(mats9& a) { return {{{a.p(0), a.p(1), a.p(2)}, {a.p(3), a.p(4), a.p(5)}, {a.p(6), a.p(7), a.p(8)}}}; }

inline std::array<double, 4> arr(const f::quat& q) { return {q.w, q.x, q.y, q.z}; }
inline std::array<double, 3> arr(const f::vec3& v) { return {v.x, v.y, v.z}; }
inline std::array<double, 9> arr(const f::mat3& m) {
    std::array<double, 9> r;
    for (int i = 0; i < 9; ++i) r[i] = m.m[i / 3][i % 3];
    return r;
}
inline f::quat as_quat(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }
inline f::vec3 as_vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
inline f::mat3 as_mat(const std::array<double, 9>& a) {
    f::mat3 m;
    for (int i = 0; i < 9; ++i) m.m[i / 3][i % 3] = a[i];
    return m;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <std::size_t N>
inline bool same_bits(const std::array<double, N>& a, const std::array<double, N>& b) {
    for (std::size_t k = 0; k < N; ++k)
        if (!same_bits(a[k], b[k])) return false;
    return true;
}
template <std::size_t N>
inline std::string show(const std::array<double, N>& a) {
    std::string s = "(";
    char buf[40];
    for (std::size_t k = 0; k < N; ++k) {
        std::snprintf(buf, sizeof buf, "%s%a", k ? ", " : "", a[k]);
        s += buf;
    }
    return s + ")";
}
template <std::size_t N>
inline ::testing::AssertionResult bitwise_equal(const std::array<double, N>& got, const std::array<double, N>& want,
                                         std::size_t i) {
    if (same_bits(got, want)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "element " << i << ": got " << show(got) << ", scalar " << show(want);
}

// ---- exact (long double) references ------------------------------------------
using ld = long double;
/// R(q/|q|) (eq. 20), row-major, every entry a quotient of exact-in-ld
/// polynomials (q's components are doubles: ld holds squares, products and
/// their short sums nearly exactly, at any double exponent).
inline std::array<ld, 9> matrix_ld(const f::quat& q) {
    const ld w = q.w, x = q.x, y = q.y, z = q.z;
    const ld n2 = w * w + x * x + y * y + z * z;
    return {(w * w + x * x - y * y - z * z) / n2, 2 * (x * y - w * z) / n2, 2 * (x * z + w * y) / n2,
            2 * (x * y + w * z) / n2, (w * w - x * x + y * y - z * z) / n2, 2 * (y * z - w * x) / n2,
            2 * (x * z - w * y) / n2, 2 * (y * z + w * x) / n2, (w * w - x * x - y * y + z * z) / n2};
}
inline std::array<ld, 3> rotate_ld(const f::quat& q, const f::vec3& v) {
    const auto m = matrix_ld(q);
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
}
inline ld norm_ld(const f::vec3& v) { return std::sqrt(ld(v.x) * v.x + ld(v.y) * v.y + ld(v.z) * v.z); }

/// Within `tol` (absolute) of the exact value, component by component.
template <std::size_t N>
inline ::testing::AssertionResult within(const std::array<double, N>& got, const std::array<ld, N>& exact, ld tol,
                                  std::size_t i) {
    for (std::size_t k = 0; k < N; ++k)
        if (!(std::fabs(got[k] - exact[k]) <= tol))
            return ::testing::AssertionFailure()
                   << "element " << i << ", component " << k << ": got " << show(got) << ", error "
                   << double(std::fabs(got[k] - exact[k]) / (tol > 0 ? tol : 1)) << " of the bound";
    return ::testing::AssertionSuccess();
}

using isa_fixture = quatref::test::on_each_isa;

/// Expects `what` to throw invalid_input whose message contains `text`.
template <class F>
inline void expect_refusal(F what, const std::string& text) {
    try {
        what();
        ADD_FAILURE() << "no exception; expected " << text;
    } catch (const f::invalid_input& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

/// Element i of a test batch: an edge input where i % 7 == 3, else random.
inline bool edge_slot(std::size_t i) { return i % 7 == 3; }

/// How many elements the scalar fallbacks were given since construction.
struct fallback_meter {
    std::size_t start = b::detail::fallback_elements();
    std::size_t count() const { return b::detail::fallback_elements() - start; }
};

}  // namespace batch_test

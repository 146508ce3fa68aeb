// The single-call SIMD paths of quatref::fast (product_kernels.hpp) against
// the generic scalar specification, bit for bit. This file is compiled twice:
// for the baseline target (the SSE2 paths on x86-64) and with
// -march=x86-64-v3 (the AVX paths; that test is skipped on a CPU without
// AVX2). Both paths perform the specification's operations in its order, so
// no tolerance applies: any difference is a bug (a wrong sign mask, a
// permuted lane). NaN results are compared as NaN (payloads may differ with
// the operand order of a SIMD instruction).
#include <quatref/fast/operations.hpp>

#include "test_seed.hpp"

#include "splitmix64.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace {

namespace f = quatref::fast;

bool same(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::memcmp(&a, &b, sizeof a) == 0;
}
::testing::AssertionResult same(const f::quat& a, const f::quat& b) {
    if (same(a.w, b.w) && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << std::hexfloat << "(" << a.w << ", " << a.x << ", " << a.y << ", " << a.z
                                         << ") vs (" << b.w << ", " << b.x << ", " << b.y << ", " << b.z << ")";
}

/// Random doubles: every sign, exponents from subnormal to huge, and the
/// specials, so that a lane or sign mistake cannot hide behind symmetry.
struct sampler : quatref::test::splitmix64_core {
    double any() {
        const std::uint64_t r = next();
        switch (r % 16) {
            case 0: return 0.0;
            case 1: return -0.0;
            case 2: return std::numeric_limits<double>::infinity();
            case 3: return std::numeric_limits<double>::denorm_min() * static_cast<double>(r >> 40);
            case 4: return std::numeric_limits<double>::quiet_NaN();
            default: {
                const double m = static_cast<double>(r >> 11) * 0x1p-53;      // [0, 1)
                const int e = static_cast<int>((r >> 4) % 64) - 32;            // moderate exponents
                return ((r >> 10) & 1 ? -1 : 1) * std::ldexp(m, e);
            }
        }
    }
    f::quat quat() { return {any(), any(), any(), any()}; }
};

TEST(SimdPaths, ProductIsBitwiseTheGenericSpecification) {
    std::printf("[ path     ] %s\n", QUATREF_FAST_PRODUCT_SIMD);
    sampler g{quatref::test::test_seed()};
    for (int i = 0; i < 200000; ++i) {
        const f::quat a = g.quat(), b = g.quat();
        ASSERT_TRUE(same(f::detail::product_simd(a, b), f::detail::product_generic(a, b))) << "case " << i;
    }
    // The basis (eq. 2): each lane's sign and source, one at a time.
    const f::quat e[4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (const auto& a : e)
        for (const auto& b : e) EXPECT_TRUE(same(f::product(a, b), f::detail::product_generic(a, b)));
}

TEST(SimdPaths, DivideIsFourCorrectlyRoundedDivisions) {
    sampler g{quatref::test::test_seed()};
    for (int i = 0; i < 100000; ++i) {
        const f::quat a = g.quat();
        const double d = g.any();
        const f::quat want = {a.w / d, a.x / d, a.y / d, a.z / d};
        ASSERT_TRUE(same(f::detail::divide(a, d), want)) << "case " << i;
    }
}

}  // namespace

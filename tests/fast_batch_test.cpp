// Tests of quatref::fast::batch (impl/include/quatref/fast/batch.hpp) on every
// ISA this CPU supports (the others are skipped, and say so): each batch
// operation against the scalar function of operations.hpp, element by
// element, on random inputs, on edge inputs mixed into otherwise safe chunks,
// at every length 0..3W+1 (full chunks and padded tails), in place, and with
// invalid input (the error names the element's index).
//
// Expected values come from the scalar functions, which the golden vectors
// validate (vectors.fast_passes_level1); the batch kernels are a second
// implementation of the same formulas. Where a kernel performs exactly the
// scalar fast path's operations in the same order (normalize), the test
// demands bitwise equality: no tolerance is needed.
//
// Randomised inputs from a SplitMix64 seeded by quatref::test::test_seed().
#include <quatref/fast/batch.hpp>
#include <quatref/fast/operations.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace f = quatref::fast;
namespace b = quatref::fast::batch;

struct splitmix64 {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [-1, 1) on a 2^-52 grid.
    double signed_unit() { return static_cast<double>(next() >> 11) * 0x1p-52 - 1.0; }
};

/// Four arrays of n doubles (a quaternion SoA).
struct quat_arrays {
    std::vector<double> w, x, y, z;
    explicit quat_arrays(std::size_t n) : w(n), x(n), y(n), z(n) {}
    b::quats view() { return {w.data(), x.data(), y.data(), z.data()}; }
    f::quat at(std::size_t i) const { return {w[i], x[i], y[i], z[i]}; }
    void set(std::size_t i, const f::quat& q) { w[i] = q.w, x[i] = q.x, y[i] = q.y, z[i] = q.z; }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
::testing::AssertionResult bitwise_equal(const f::quat& got, const f::quat& want, std::size_t i) {
    if (same_bits(got.w, want.w) && same_bits(got.x, want.x) && same_bits(got.y, want.y) && same_bits(got.z, want.z))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "element " << i << ": got (" << got.w << ", " << got.x << ", " << got.y
                                         << ", " << got.z << "), scalar (" << want.w << ", " << want.x << ", "
                                         << want.y << ", " << want.z << ")";
}

/// The edge inputs mixed into random chunks: extreme magnitudes and subnormals
/// (the careful path), for the operations that accept them.
std::vector<f::quat> edge_quats() {
    const double big = 0x1p600, tiny = 0x1p-600, sub = std::numeric_limits<double>::denorm_min();
    return {{big, -big, big / 3, 1}, {tiny, tiny, -tiny, 0}, {sub, 0, 0, 0}, {0, sub, -sub, sub}, {0x1p1020, 1, 0, 0}};
}

class BatchOnEachIsa : public ::testing::TestWithParam<b::isa> {
protected:
    void SetUp() override {
        if (!b::isa_supported(GetParam())) GTEST_SKIP() << "this CPU cannot run " << b::isa_name(GetParam());
        saved_ = b::selected_isa();
        b::select_isa(GetParam());
    }
    void TearDown() override {
        if (b::isa_supported(GetParam())) b::select_isa(saved_);
    }
    b::isa saved_ = b::isa::portable;
};

TEST_P(BatchOnEachIsa, NormalizeIsBitwiseTheScalarFunctionAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    const auto edges = edge_quats();
    for (std::size_t n = 0; n <= 3 * 8 + 1; ++n) {
        quat_arrays in(n), out(n);
        for (std::size_t i = 0; i < n; ++i) {
            const f::quat q{rng.signed_unit(), rng.signed_unit(), rng.signed_unit(), rng.signed_unit()};
            in.set(i, (i % 7 == 3) ? edges[i % edges.size()] : q);
        }
        b::normalize(n, in.view(), out.view());
        for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(bitwise_equal(out.at(i), f::normalize(in.at(i)), i)) << "n = " << n;
    }
}

TEST_P(BatchOnEachIsa, NormalizeInPlace) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 37;
    quat_arrays a(n);
    for (std::size_t i = 0; i < n; ++i) a.set(i, {rng.signed_unit(), rng.signed_unit(), rng.signed_unit(), 0x1p-700});
    const quat_arrays before = a;
    b::normalize(n, a.view(), a.view());
    for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(bitwise_equal(a.at(i), f::normalize(before.at(i)), i));
}

TEST_P(BatchOnEachIsa, NormalizeRefusesZeroAndNanNamingTheElement) {
    for (const f::quat bad : {f::quat{0, 0, 0, 0}, f::quat{std::nan(""), 0, 0, 1}}) {
        const std::size_t n = 21;
        quat_arrays in(n), out(n);
        for (std::size_t i = 0; i < n; ++i) in.set(i, {1, 2, 3, 4});
        in.set(17, bad);
        try {
            b::normalize(n, in.view(), out.view());
            ADD_FAILURE() << "no exception";
        } catch (const f::invalid_input& e) {
            EXPECT_NE(std::string(e.what()).find("batch::normalize: element 17: normalize:"), std::string::npos)
                << e.what();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Isa, BatchOnEachIsa,
                         ::testing::Values(b::isa::portable, b::isa::avx2_fma, b::isa::avx512),
                         [](const auto& info) { return std::string(b::isa_name(info.param)); });

TEST(BatchDispatch, SelectingAnUnsupportedIsaIsRefusedAndPortableAlwaysRuns) {
    EXPECT_TRUE(b::isa_supported(b::isa::portable));
    for (b::isa i : {b::isa::avx2_fma, b::isa::avx512})
        if (!b::isa_supported(i)) {
            EXPECT_THROW(b::select_isa(i), std::invalid_argument);
        }
    std::printf("[ isa      ] selected by default: %s\n", b::isa_name(b::selected_isa()));
}

}  // namespace

// Tests of quatref::fast::batch (impl/include/quatref/fast/batch.hpp) on every
// ISA this CPU supports (the others are skipped, and say so): each batch
// operation against the scalar function of operations.hpp, element by
// element, on random inputs, on edge inputs mixed into otherwise safe chunks,
// at every length 0..3W+1 (full chunks and padded tails), in place, and with
// invalid input (the error names the element's index). This file: normalize,
// product, product_accurate, the dispatch; fast_batch_rotation_test.cpp:
// rotate, to_matrix, from_matrix (the same executable).
//
// Expected values come from the scalar functions, which the golden vectors
// validate (vectors.fast_passes_level1); the batch kernels are a second
// implementation of the same formulas. Where a kernel performs exactly the
// scalar fast path's operations in the same order, the test demands bitwise
// equality: no tolerance is needed (normalize, from_matrix and
// product_accurate on every ISA; product and to_matrix on the portable path,
// to_matrix's diagonal on every ISA). Where a kernel fuses multiply-adds or
// evaluates another formula (rotate), the test holds it to the bound derived
// next to the kernel (impl/src/batch/*.hpp), against an exact or nearly exact
// value; an element whose chunk went to the scalar fallback may instead be
// bitwise the scalar, and an element outside the fast range must be.
// That in-range input really takes the SIMD path is checked too (the
// fallbacks count the elements they are given).
//
// Randomised inputs from a SplitMix64 seeded by quatref::test::test_seed().
#include <quatref/fast/accurate.hpp>
#include <quatref/fast/batch.hpp>
#include <quatref/fast/operations.hpp>

#include "fast_batch_support.hpp"
#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace batch_test;

class BatchOnEachIsa : public isa_fixture {};

// ---- normalize -------------------------------------------------------------------

/// The edge inputs mixed into random chunks: extreme magnitudes and subnormals
/// (the careful path), for the operations that accept them.
std::vector<f::quat> edge_quats() {
    const double big = 0x1p600, tiny = 0x1p-600, sub = std::numeric_limits<double>::denorm_min();
    return {{big, -big, big / 3, 1}, {tiny, tiny, -tiny, 0}, {sub, 0, 0, 0}, {0, sub, -sub, sub}, {0x1p1020, 1, 0, 0}};
}

TEST_P(BatchOnEachIsa, NormalizeIsBitwiseTheScalarFunctionAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    const auto edges = edge_quats();
    for (std::size_t n = 0; n <= kMaxLength; ++n) {
        quats4 in(n), out(n);
        for (std::size_t i = 0; i < n; ++i) in.set(i, arr(edge_slot(i) ? edges[i % edges.size()] : rng.quat()));
        b::normalize(n, qview(in), qview(out));
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_TRUE(bitwise_equal(out.at(i), arr(f::normalize(as_quat(in.at(i)))), i)) << "n = " << n;
    }
}

TEST_P(BatchOnEachIsa, NormalizeInPlace) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 37;
    quats4 a(n);
    for (std::size_t i = 0; i < n; ++i) a.set(i, {rng.signed_unit(), rng.signed_unit(), rng.signed_unit(), 0x1p-700});
    const quats4 before = a;
    b::normalize(n, qview(a), qview(a));
    for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(bitwise_equal(a.at(i), arr(f::normalize(as_quat(before.at(i)))), i));
}

TEST_P(BatchOnEachIsa, NormalizeRefusesZeroAndNanNamingTheElement) {
    for (const f::quat bad : {f::quat{0, 0, 0, 0}, f::quat{std::nan(""), 0, 0, 1}}) {
        const std::size_t n = 21;
        quats4 in(n), out(n);
        for (std::size_t i = 0; i < n; ++i) in.set(i, {1, 2, 3, 4});
        in.set(17, arr(bad));
        expect_refusal([&] { b::normalize(n, qview(in), qview(out)); }, "batch::normalize: element 17: normalize:");
    }
}

// ---- product ----------------------------------------------------------------------

/// Random operands over 2^-40..2^40, and edges: NaN, infinity, zero, huge
/// (products overflow), tiny and subnormal (products underflow).
f::quat product_operand(splitmix64& rng, std::size_t i, bool edge) {
    if (!edge) return {rng.spread(40), rng.spread(40), rng.spread(40), rng.spread(40)};
    const double inf = std::numeric_limits<double>::infinity(), sub = std::numeric_limits<double>::denorm_min();
    const f::quat e[] = {{std::nan(""), 1, 2, 3}, {1, inf, 0, 0},          {0, 0, 0, 0},
                         {0x1p600, -0x1p600, 1, 2}, {0x1p-600, 0, 1e-300, 0}, {sub, -sub, 0, sub}};
    return e[i % 6];
}

/// |a||b| in long double: the right side of the product bound (sum |a_i b_j|
/// <= |a||b| by Cauchy-Schwarz, vectors/README.md#product).
ld norms(const f::quat& a, const f::quat& c) {
    const ld na = ld(a.w) * a.w + ld(a.x) * a.x + ld(a.y) * a.y + ld(a.z) * a.z;
    const ld nc = ld(c.w) * c.w + ld(c.x) * c.x + ld(c.y) * c.y + ld(c.z) * c.z;
    return std::sqrt(na * nc);
}

/// The FMA paths' bound (product.hpp): gamma_3 sum |t| <= 3.0000001 u |a||b|
/// against the exact component, plus 2^-1073 for underflow. The exact value
/// is taken as product_accurate's, correctly rounded in this range (off by at
/// most u |acc| from the exact, and 2^-1073 more for tiny products,
/// accurate.hpp); those two are added to the tolerance.
::testing::AssertionResult product_within_bound(const f::quat& got, const f::quat& a, const f::quat& c,
                                                std::size_t i) {
    const f::quat acc = f::product_accurate(a, c);
    const ld scale = norms(a, c);
    const auto g = arr(got), x = arr(acc);
    for (int k = 0; k < 4; ++k) {
        const ld tol = 3.0000001L * u * scale + ld(u) * std::fabs(ld(x[k])) + 2 * 0x1p-1073L;
        if (!(std::fabs(ld(g[k]) - ld(x[k])) <= tol))
            return ::testing::AssertionFailure() << "element " << i << ", component " << k << ": got " << show(g)
                                                 << ", accurate " << show(x);
    }
    return ::testing::AssertionSuccess();
}

bool all_finite(const std::array<double, 4>& q) {
    return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]) && std::isfinite(q[3]);
}

TEST_P(BatchOnEachIsa, ProductAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    for (std::size_t n = 0; n <= kMaxLength; ++n) {
        quats4 a(n), c(n), out(n);
        for (std::size_t i = 0; i < n; ++i) {
            a.set(i, arr(product_operand(rng, i, edge_slot(i))));
            c.set(i, arr(product_operand(rng, i + 3, edge_slot(i) && i % 2 == 1)));
        }
        b::product(n, qview(a), qview(c), qview(out));
        for (std::size_t i = 0; i < n; ++i) {
            const f::quat qa = as_quat(a.at(i)), qc = as_quat(c.at(i));
            const auto want = arr(f::product(qa, qc));
            // Portable: the scalar's operations in its order. FMA: a non-finite
            // result sends its chunk to the scalar (bitwise), a finite one is
            // held to the derived bound.
            if (!fused() || !all_finite(want))
                EXPECT_TRUE(bitwise_equal(out.at(i), want, i)) << "n = " << n;
            else
                EXPECT_TRUE(product_within_bound(as_quat(out.at(i)), qa, qc, i)) << "n = " << n;
        }
    }
}

TEST_P(BatchOnEachIsa, ProductInPlaceAndWithoutFallback) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 1001;
    quats4 a(n), c(n);
    for (std::size_t i = 0; i < n; ++i) a.set(i, arr(rng.quat())), c.set(i, arr(rng.quat()));
    quats4 a0 = a;
    const quats4 c0 = c;
    const fallback_meter meter;
    b::product(n, qview(a), qview(c), qview(a));  // out = a
    b::product(n, qview(a0), qview(c), qview(c));  // out = b
    EXPECT_EQ(meter.count(), 0u) << "in-range input took the scalar fallback";
    for (std::size_t i = 0; i < n; ++i) {
        const f::quat want = f::product(as_quat(a0.at(i)), as_quat(c0.at(i)));
        for (const quats4* got : {&a, &c}) {
            if (fused())
                EXPECT_TRUE(product_within_bound(as_quat(got->at(i)), as_quat(a0.at(i)), as_quat(c0.at(i)), i));
            else
                EXPECT_TRUE(bitwise_equal(got->at(i), arr(want), i));
        }
    }
}

// ---- product_accurate ---------------------------------------------------------------

/// Operands whose exact components lie on or next to a rounding boundary, or
/// cancel to zero: the rounding test must refuse them (and the scalar decide).
std::vector<std::array<f::quat, 2>> hard_products() {
    return {
        {f::quat{1, 0x1p-30, 0, 0}, f::quat{1, -0x1p-23, 0, 0}},                // w = 1 + 2^-53: a tie, to 1
        {f::quat{1, 0x1p-30, 0x1p-60, 0}, f::quat{1, -0x1p-23, -0x1p-50, 0}},   // 1 + 2^-53 + 2^-110: up
        {f::quat{1, -0x1p-30, 0, 0}, f::quat{1, -0x1p-24, 0, 0}},               // 1 - 2^-54: a tie below 1
        {f::quat{1, 1, 0, 0}, f::quat{1, 1, 0, 0}},                             // w = 0 from 1 - 1
        {f::quat{1 + 0x1p-52, 1, 3, 0}, f::quat{1, 1 + 0x1p-52, 0, 3}},         // w = 0, terms not
        {f::quat{0.1, 0.2, 0.3, 0.4}, f::quat{0.4, -0.3, 0.2, -0.1}},
        // Found by a random search over short significands: r's own rounding
        // error (heavy cancellation among the c_j and e_k) moves hi + lo
        // across a boundary; without the margin E of the rounding test the
        // kernel would accept w two ulps off the correctly rounded
        // 0x1.6bf78f24cd9aap-107.
        {f::quat{-0x1.c1e937dc62544p-53, -0x1p-2, 0x1p-2, 0x1p-52},
         f::quat{-0x1.66e22p-53, -0x1p-29, -0x1p-29, 0x1.c0bdc4ac423eep-54}},
    };
}

TEST_P(BatchOnEachIsa, ProductAccurateIsBitwiseTheScalarFunctionAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    const auto hard = hard_products();
    for (std::size_t n = 0; n <= kMaxLength; ++n) {
        quats4 a(n), c(n), out(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (i % 5 == 2) {
                a.set(i, arr(hard[i % hard.size()][0])), c.set(i, arr(hard[i % hard.size()][1]));
            } else {
                a.set(i, arr(product_operand(rng, i, edge_slot(i))));
                c.set(i, arr(product_operand(rng, i + 1, edge_slot(i))));
            }
        }
        b::product_accurate(n, qview(a), qview(c), qview(out));
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_TRUE(bitwise_equal(out.at(i), arr(f::product_accurate(as_quat(a.at(i)), as_quat(c.at(i)))), i))
                << "n = " << n;
    }
}

/// Operands with short significands (27 bits) at nearby exponents, plus a
/// sub-ulp tail on some: their products are exact in 54 bits, so the sums of
/// eq. 5 land on, next to and just past rounding boundaries — where a rounding
/// test that trusted its error bound too much would accept a wrong double.
f::quat near_tie_operand(splitmix64& rng) {
    auto c = [&] {
        const double m = static_cast<double>(rng.next() >> 37) * 0x1p-27;  // 27 bits in [0, 1)
        const double tail = rng.next() % 4 == 0 ? std::ldexp(rng.signed_unit(), -54 - int(rng.next() % 8)) : 0.0;
        return (rng.next() % 2 ? m : -m) * std::ldexp(1.0, -int(rng.next() % 3)) + tail;
    };
    return {c(), c(), c(), c()};
}

TEST_P(BatchOnEachIsa, ProductAccurateIsBitwiseTheScalarFunctionNearTies) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 20000;
    quats4 a(n), c(n), out(n);
    for (std::size_t i = 0; i < n; ++i) a.set(i, arr(near_tie_operand(rng))), c.set(i, arr(near_tie_operand(rng)));
    const fallback_meter meter;
    b::product_accurate(n, qview(a), qview(c), qview(out));
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_TRUE(bitwise_equal(out.at(i), arr(f::product_accurate(as_quat(a.at(i)), as_quat(c.at(i)))), i));
    std::printf("[ accurate ] near ties: %zu of %zu elements through the scalar fallback\n", meter.count(), n);
}

TEST_P(BatchOnEachIsa, ProductAccurateRoundsTiesAndCancellationsCorrectly) {
    // Independent of the scalar: the correctly rounded w (exact rational
    // arithmetic) of the ties and of the search's case.
    const auto hard = hard_products();
    const double want_w[] = {1.0, 1 + 0x1p-52, 1.0, 0, 0, 0, 0x1.6bf78f24cd9aap-107};
    for (int k : {0, 1, 2, 6}) {
        quats4 a(1), c(1), out(1);
        a.set(0, arr(hard[k][0])), c.set(0, arr(hard[k][1]));
        b::product_accurate(1, qview(a), qview(c), qview(out));
        EXPECT_TRUE(same_bits(out.at(0)[0], want_w[k])) << k << ": " << show(out.at(0));
    }
    quats4 a(1), c(1), out(1);
    a.set(0, arr(hard[3][0])), c.set(0, arr(hard[3][1]));
    b::product_accurate(1, qview(a), qview(c), qview(out));
    EXPECT_TRUE(same_bits(out.at(0)[0], 0.0)) << show(out.at(0));  // +0, as the scalar
}

TEST_P(BatchOnEachIsa, ProductAccurateTakesTheSimdPathOnRandomInputAndRefusesHardLanes) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 4096;
    quats4 a(n), c(n), out(n);
    for (std::size_t i = 0; i < n; ++i) a.set(i, arr(rng.quat())), c.set(i, arr(rng.quat()));
    const fallback_meter meter;
    b::product_accurate(n, qview(a), qview(c), qview(a));  // in place, out = a
    EXPECT_EQ(meter.count(), 0u) << "random input failed the rounding test";
    const fallback_meter hard_meter;
    for (const auto& h : hard_products()) {
        quats4 x(1), y(1), o(1);
        x.set(0, arr(h[0])), y.set(0, arr(h[1]));
        b::product_accurate(1, qview(x), qview(y), qview(o));
    }
    EXPECT_GE(hard_meter.count(), 6u) << "ties and cancellations passed the rounding test";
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

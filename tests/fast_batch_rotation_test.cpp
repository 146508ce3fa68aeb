// Tests of the batch rotation operations (impl/include/quatref/fast/batch.hpp)
// on every ISA this CPU supports: rotate (one quaternion per vector, and one
// for all), to_matrix, from_matrix — as in fast_batch_test.cpp (same
// executable, same conventions): every length 0..3W+1, edge inputs mixed into
// chunks, in place, invalid input naming the element.
//
// rotate (one quaternion per vector) and to_matrix: bitwise the scalar on the
// portable path (its operations in its order); on the FMA paths held to the
// bounds the scalar's order is proved to (impl/src/batch/rotate.hpp,
// matrix.hpp): 14.68 u |v| per rotated component (vectors/proofs/rotate.g),
// 8.04 u per off-diagonal entry (to_matrix_offdiag.g; the diagonal is the
// same operations on every ISA, so bitwise). rotate with one quaternion
// evaluates its nearly correctly rounded matrix times v: within 4.01 u |v| on
// every ISA. Against an exact (long double) rotation; an element whose chunk
// went to the scalar fallback may instead be bitwise fast::rotate, and an
// element outside fast::rotate's fast range must be.
// from_matrix: bitwise the scalar on every ISA.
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

class BatchRotationOnEachIsa : public isa_fixture {};

constexpr double kRotateBound = 14.68;    // vectors/proofs/rotate.g, per component, units of u |v|
constexpr double kRotateOneBound = 4.01;  // rotate.hpp, rotate_one
constexpr double kOffDiagonalBound = 8.04;  // vectors/proofs/to_matrix_offdiag.g

/// fast::rotate's fast-path test on the same values (operations.hpp).
bool rotate_in_range(const f::quat& q, const f::vec3& v) {
    const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    const double av = std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z);
    return n2 >= 0x1p-900 && n2 <= 0x1p900 && av >= 0x1p-900 && av <= 0x1p900;
}

/// Quaternions over 2^-20..2^20 per component, and edges that stay valid:
/// extreme and subnormal magnitudes (fast::rotate scales them).
f::quat rotation_quat(splitmix64& rng, std::size_t i, bool edge) {
    if (!edge) return {rng.spread(20), rng.spread(20), rng.spread(20), rng.spread(20)};
    const double sub = std::numeric_limits<double>::denorm_min();
    const f::quat e[] = {{0x1p600, -0x1p600, 0x1p599, 1}, {0x1p-600, 0, 0x1p-601, 0}, {0, sub, 0, 0},
                         {0, 0, 0, 1}, {0x1p460, 0x1p400, 0, 0}};
    return e[i % 5];
}
f::vec3 rotation_vec(splitmix64& rng, std::size_t i, bool edge) {
    if (!edge) return {rng.spread(30), rng.spread(30), rng.spread(30)};
    const double sub = std::numeric_limits<double>::denorm_min();
    const f::vec3 e[] = {{0x1p950, 1, -0x1p949}, {0x1p-950, 0, 0x1p-951}, {0, 0, 0}, {sub, sub, 0}, {3, 4, 12}};
    return e[i % 5];
}

/// Bitwise fast::rotate (required on the portable path and outside the fast
/// range, allowed for a chunk that went to the fallback), else within `bound`
/// u |v| of the exact rotation (counting the long double reference's own
/// error, kRef).
::testing::AssertionResult rotated_well(const std::array<double, 3>& got, const f::quat& q, const f::vec3& v,
                                        double bound, bool fused, std::size_t i) {
    const auto scalar = arr(f::rotate(q, v));
    if (same_bits(got, scalar)) return ::testing::AssertionSuccess();
    if (!fused || !rotate_in_range(q, v))
        return ::testing::AssertionFailure() << "element " << i << " is outside the fast range: got " << show(got)
                                             << ", scalar " << show(scalar);
    return within(got, rotate_ld(q, v), bound * kRef * u * norm_ld(v), i);
}

TEST_P(BatchRotationOnEachIsa, RotateAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    for (std::size_t n = 0; n <= kMaxLength; ++n) {
        quats4 q(n);
        vecs3 v(n), out(n);
        for (std::size_t i = 0; i < n; ++i) {
            q.set(i, arr(rotation_quat(rng, i, edge_slot(i) && i % 2 == 0)));
            v.set(i, arr(rotation_vec(rng, i, edge_slot(i) && i % 2 == 1)));
        }
        b::rotate(n, qview(q), vview(v), vview(out));
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_TRUE(rotated_well(out.at(i), as_quat(q.at(i)), as_vec(v.at(i)), kRotateBound, fused(), i))
                << "n = " << n;
    }
}

TEST_P(BatchRotationOnEachIsa, RotateInPlaceTakesTheSimdPathWithinTheBound) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 2001;
    quats4 q(n);
    vecs3 v(n);
    for (std::size_t i = 0; i < n; ++i) q.set(i, arr(rng.quat())), v.set(i, arr(rng.vec()));
    const vecs3 v0 = v;
    const fallback_meter meter;
    b::rotate(n, qview(q), vview(v), vview(v));
    EXPECT_EQ(meter.count(), 0u);
    for (std::size_t i = 0; i < n; ++i) {
        const f::quat qi = as_quat(q.at(i));
        const f::vec3 vi = as_vec(v0.at(i));
        EXPECT_TRUE(rotated_well(v.at(i), qi, vi, kRotateBound, fused(), i));
        EXPECT_TRUE(within(v.at(i), rotate_ld(qi, vi), kRotateBound * kRef * u * norm_ld(vi), i));
    }
}

TEST_P(BatchRotationOnEachIsa, RotateRefusesNamingTheElement) {
    const std::size_t n = 21;
    for (int bad = 0; bad < 2; ++bad) {
        quats4 q(n);
        vecs3 v(n), out(n);
        for (std::size_t i = 0; i < n; ++i) q.set(i, {1, 2, 3, 4}), v.set(i, {1, 0, 0});
        if (bad == 0) q.set(17, {0, 0, 0, 0});
        if (bad == 1) v.set(17, {1, std::nan(""), 0});
        expect_refusal([&] { b::rotate(n, qview(q), vview(v), vview(out)); }, "batch::rotate: element 17: rotate:");
    }
}

TEST_P(BatchRotationOnEachIsa, RotateOneQuaternionAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    const double sub = std::numeric_limits<double>::denorm_min();
    // Unit, non-unit, half turn, extreme scales, subnormal components: the
    // matrix is made from the scaled quaternion, so all take the SIMD path.
    const std::vector<f::quat> qs = {f::normalize(rng.quat()), rng.quat(), {0, 0, 0, 1}, {0x1p-700, 0x1p-701, 0, -0x1p-700},
                                     {0x1p900, -0x1p900, 0x1p899, 1}, {sub, 2 * sub, 0, 0}, {1, 0, 0, 0}};
    for (const f::quat& q : qs)
        for (std::size_t n = 0; n <= kMaxLength; ++n) {
            vecs3 v(n), out(n);
            for (std::size_t i = 0; i < n; ++i) v.set(i, arr(rotation_vec(rng, i, edge_slot(i))));
            b::rotate(n, q, vview(v), vview(out));
            for (std::size_t i = 0; i < n; ++i) {
                const f::vec3 vi = as_vec(v.at(i));
                const auto scalar = arr(f::rotate(q, vi));
                const double av = std::fabs(vi.x) + std::fabs(vi.y) + std::fabs(vi.z);
                if (!(av >= 0x1p-900 && av <= 0x1p900)) {  // outside fast::rotate's range for v
                    EXPECT_TRUE(bitwise_equal(out.at(i), scalar, i)) << "n = " << n;
                } else if (!same_bits(out.at(i), scalar)) {
                    EXPECT_TRUE(within(out.at(i), rotate_ld(q, vi), kRotateOneBound * kRef * u * norm_ld(vi), i))
                        << "n = " << n << ", q = " << show(arr(q));
                }
            }
        }
}

TEST_P(BatchRotationOnEachIsa, RotateOneQuaternionInPlaceAndRefusals) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 1003;
    const f::quat q = rng.quat();
    vecs3 v(n);
    for (std::size_t i = 0; i < n; ++i) v.set(i, arr(rng.vec()));
    const vecs3 v0 = v;
    const fallback_meter meter;
    b::rotate(n, q, vview(v), vview(v));
    EXPECT_EQ(meter.count(), 0u);
    for (std::size_t i = 0; i < n; ++i) {
        const f::vec3 vi = as_vec(v0.at(i));
        EXPECT_TRUE(within(v.at(i), rotate_ld(q, vi), kRotateOneBound * kRef * u * norm_ld(vi), i));
    }
    // A refused quaternion is element 0's error; a bad vector names its index.
    vecs3 out(21);
    for (std::size_t i = 0; i < 21; ++i) v.set(i, {1, 2, 3});
    expect_refusal([&] { b::rotate(21, f::quat{0, 0, 0, 0}, vview(v), vview(out)); },
                   "batch::rotate: element 0: rotate: the zero quaternion");
    expect_refusal([&] { b::rotate(21, f::quat{1, std::nan(""), 0, 0}, vview(v), vview(out)); },
                   "batch::rotate: element 0: rotate:");
    EXPECT_NO_THROW(b::rotate(0, f::quat{0, 0, 0, 0}, vview(v), vview(out)));
    v.set(17, {0, std::numeric_limits<double>::infinity(), 0});
    expect_refusal([&] { b::rotate(21, q, vview(v), vview(out)); }, "batch::rotate: element 17: rotate:");
}

// ---- to_matrix ---------------------------------------------------------------------

TEST_P(BatchRotationOnEachIsa, ToMatrixAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    for (std::size_t n = 0; n <= kMaxLength; ++n) {
        quats4 q(n);
        mats9 out(n);
        for (std::size_t i = 0; i < n; ++i) q.set(i, arr(rotation_quat(rng, i, edge_slot(i))));
        b::to_matrix(n, qview(q), mview(out));
        for (std::size_t i = 0; i < n; ++i) {
            const f::quat qi = as_quat(q.at(i));
            const auto got = out.at(i), want = arr(f::to_matrix(qi));
            const double n2 = qi.w * qi.w + qi.x * qi.x + qi.y * qi.y + qi.z * qi.z;
            // Bitwise: the portable path, the diagonal (same operations on every
            // ISA), a lane outside the safe range, a chunk that fell back.
            if (!fused() || !(n2 >= 0x1p-900 && n2 <= 0x1p900) || same_bits(got, want)) {
                EXPECT_TRUE(bitwise_equal(got, want, i)) << "n = " << n;
                continue;
            }
            const auto exact = matrix_ld(qi);
            for (int k = 0; k < 9; ++k) {
                if (k % 4 == 0) {
                    EXPECT_TRUE(same_bits(got[k], want[k])) << "element " << i << ", diagonal " << k;
                } else {
                    EXPECT_LE(std::fabs(got[k] - exact[k]), kOffDiagonalBound * kRef * u)
                        << "element " << i << ", entry " << k << ", n = " << n;
                }
            }
        }
    }
}

TEST_P(BatchRotationOnEachIsa, ToMatrixTakesTheSimdPathAndRefusesNamingTheElement) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 1000;
    quats4 q(n);
    mats9 out(n);
    for (std::size_t i = 0; i < n; ++i) q.set(i, arr(rng.quat()));
    const fallback_meter meter;
    b::to_matrix(n, qview(q), mview(out));
    EXPECT_EQ(meter.count(), 0u);
    q.set(17, {0, 0, 0, 0});
    expect_refusal([&] { b::to_matrix(n, qview(q), mview(out)); }, "batch::to_matrix: element 17: to_matrix:");
}

// ---- from_matrix ---------------------------------------------------------------

/// Rotation matrices to rounding (to_matrix of random quaternions: the fast
/// path), and edges: half turns (other pivots), a four-way pivot tie (120
/// degrees about (1,1,1)), non-orthogonal (the projection), scaled by 2 and
/// by 2^600 (the determinant test), a subnormal-scaled one.
f::mat3 test_matrix(splitmix64& rng, std::size_t i, bool edge) {
    if (!edge) return f::to_matrix(rng.quat());
    switch (i % 7) {
        case 0: return f::to_matrix({0, 1, 0, 0});
        case 1: return {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
        case 2: {
            f::mat3 m = f::to_matrix(rng.quat());
            m.m[0][1] += 1e-7;
            return m;
        }
        case 3: {
            f::mat3 m = f::to_matrix(rng.quat());
            for (auto& row : m.m)
                for (double& e : row) e *= 2;
            return m;
        }
        case 4: {
            f::mat3 m = f::to_matrix(rng.quat());
            for (auto& row : m.m)
                for (double& e : row) e *= 0x1p600;
            return m;
        }
        case 5: return f::to_matrix({0, 0, 1, 1e-9});
        default: return {{{0x1p-1060, 0, 0}, {0, 0x1p-1060, 0}, {0, 0, 0x1p-1060}}};
    }
}

TEST_P(BatchRotationOnEachIsa, FromMatrixIsBitwiseTheScalarFunctionAtEveryLength) {
    splitmix64 rng{quatref::test::test_seed()};
    for (std::size_t n = 0; n <= kMaxLength; ++n) {
        mats9 m(n);
        quats4 out(n);
        for (std::size_t i = 0; i < n; ++i) m.set(i, arr(test_matrix(rng, i, edge_slot(i) || i % 11 == 5)));
        b::from_matrix(n, mview(m), qview(out));
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_TRUE(bitwise_equal(out.at(i), arr(f::from_matrix(as_mat(m.at(i)))), i)) << "n = " << n;
    }
}

TEST_P(BatchRotationOnEachIsa, FromMatrixTakesTheSimdPathAndRefusesNamingTheElement) {
    splitmix64 rng{quatref::test::test_seed()};
    const std::size_t n = 1000;
    mats9 m(n);
    quats4 out(n);
    for (std::size_t i = 0; i < n; ++i) m.set(i, arr(test_matrix(rng, i, false)));
    const fallback_meter meter;
    b::from_matrix(n, mview(m), qview(out));
    EXPECT_EQ(meter.count(), 0u);
    m.set(17, arr(f::mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}));
    expect_refusal([&] { b::from_matrix(n, mview(m), qview(out)); },
                   "batch::from_matrix: element 17: from_matrix: det < 0");
    m.set(17, arr(f::mat3{{{1, 0, 0}, {0, std::nan(""), 0}, {0, 0, 1}}}));
    expect_refusal([&] { b::from_matrix(n, mview(m), qview(out)); }, "batch::from_matrix: element 17: from_matrix:");
}

INSTANTIATE_TEST_SUITE_P(Isa, BatchRotationOnEachIsa,
                         ::testing::Values(b::isa::portable, b::isa::avx2_fma, b::isa::avx512),
                         [](const auto& info) { return std::string(b::isa_name(info.param)); });

}  // namespace

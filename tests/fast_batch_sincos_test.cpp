// The vector sin and cos of the batch propagation kernel
// (impl/src/batch/sincos.hpp), measured in ulps against MPFR (201 bits) on
// every ISA this CPU supports, next to glibc's sin and cos on the same
// arguments: over the accepted range |x| <= 2^20, near multiples of pi/2
// (where the reduction cancels), at tiny x and at the bound.
//
// What is asserted, and why:
//   - every result within 1 ulp: fdlibm's kernels are documented below 1 ulp
//     on [-pi/4, pi/4], and the reduction adds a relative error below 2^-76
//     (the derivation in sincos.hpp), which cannot move a result by a
//     measurable fraction of an ulp;
//   - |x| < 2^-27: sin x == x and cos x == 1 exactly. The correctly rounded
//     values: sin x = x (1 - x^2/6 + ...) with x^2/6 < 2^-55.5, less than a
//     quarter of the spacing of doubles next to x, and 1 - x^2/2 with x^2/2 <
//     2^-55, less than half of the spacing 2^-53 below 1;
//   - signs: sin(-x) == -sin(x), cos(-x) == cos(x) bitwise (the kernel works
//     on |x|), and sin(-0) is -0;
//   - glibc's sin and cos within 1 ulp on the same arguments: the tolerance of
//     the propagate test's accuracy comparison rests on it.
// The median is printed for the report, not asserted.
#include "propagate_support.hpp"
#include "test_seed.hpp"

#include <map>

namespace {

using namespace quatref::test;

struct family {
    std::string name;
    std::vector<double> x;
    std::vector<M> sin_x, cos_x;  ///< MPFR, for every x
};

/// The doubles closest to a multiple of pi/2 in [1, 2^20] (the continued
/// fractions of 2^(52-j) pi/2 in each binade [2^j, 2^(j+1))), from a
/// one-off computation with 600-bit pi; the test checks their distance
/// itself, in MPFR.
const double closest_to_multiples[] = {
    0x1.6c6cbc45dc8dep+5,   // k = 29: 2^-60.49
    0x1.6c6cbc45dc8dep+6,   // k = 58: 2^-59.49
    0x1.6c6cbc45dc8dep+7,   // k = 116
    0x1.6c6cbc45dc8dep+11,  // k = 1856: 2^-54.49
    0x1.39c6fd67805a7p+18,  // k = 204551: 2^-54.33
    0x1.921fb54442d18p+0,   // k = 1: pi/2 rounded, 2^-53.86
};

std::vector<family> make_families() {
    splitmix64 rng{quatref::test::test_seed()};
    const double pi = 3.141592653589793238462643383279502884;
    std::vector<family> fs(7);
    fs[0].name = "[0, pi/4]";
    for (int i = 0; i < 20000; ++i) fs[0].x.push_back(rng.uniform(0, pi / 4));
    fs[1].name = "[-2 pi, 2 pi]";
    for (int i = 0; i < 20000; ++i) fs[1].x.push_back(rng.uniform(-2 * pi, 2 * pi));
    fs[2].name = "2^-27 .. 2^20 log";
    for (int i = 0; i < 20000; ++i) fs[2].x.push_back((rng.next() & 1 ? -1 : 1) * rng.log_uniform(-27, 20));
    fs[3].name = "k pi/2 +- 2 ulp";
    const M half_pi = boost::math::constants::half_pi<M>();
    for (int i = 0; i < 2000; ++i) {
        const double k = i < 1000 ? i + 1 : std::floor(rng.uniform(1, 667544));
        double x = static_cast<double>(half_pi * k);
        x = std::nextafter(std::nextafter(x, 0.0), 0.0);
        for (int j = 0; j < 5; ++j, x = std::nextafter(x, 1e300)) fs[3].x.push_back(x);
    }
    fs[4].name = "closest to k pi/2";
    for (double x : closest_to_multiples)
        for (double y : {std::nextafter(x, 0.0), x, std::nextafter(x, 1e300)}) fs[4].x.push_back(y);
    fs[5].name = "tiny (< 2^-27)";
    for (int i = 0; i < 4000; ++i) fs[5].x.push_back((rng.next() & 1 ? -1 : 1) * rng.log_uniform(-1074, -27.01));
    for (double x : {0.0, -0.0, std::numeric_limits<double>::denorm_min(), 0x1p-1022, 0x1.fffffffffffffp-28})
        fs[5].x.push_back(x);
    fs[6].name = "2^20 - 64 .. 2^20";
    for (int i = 0; i < 1000; ++i) fs[6].x.push_back((rng.next() & 1 ? -1 : 1) * rng.uniform(0x1p20 - 64, 0x1p20));
    fs[6].x.push_back(0x1p20), fs[6].x.push_back(-0x1p20);
    for (family& fam : fs)
        for (double x : fam.x) fam.sin_x.push_back(sin(M(x))), fam.cos_x.push_back(cos(M(x)));
    return fs;
}
const std::vector<family>& families() {
    static const std::vector<family> fs = make_families();
    return fs;
}

class SinCosOnEachIsa : public OnEachIsa {};

TEST(SinCosInputs, TheNearMultiplesAreWhereTheReductionCancelsMost) {
    // The inputs the reduction's analysis rests on (sincos.hpp): the closest,
    // 2^-60.49 from 29 pi/2 (quoted to two decimals: within 0.005 of the exponent;
    // MPFR's 201-bit log2 adds 2^-190), and none of the listed ones farther than
    // 2^-53.
    const M half_pi = boost::math::constants::half_pi<M>();
    const double x0 = closest_to_multiples[0];
    EXPECT_NEAR(static_cast<double>(log2(abs(M(x0) - 29 * half_pi))), -60.49, 0.005);
    for (double x : closest_to_multiples) {
        const M k = round(M(x) / half_pi);
        EXPECT_LT(abs(M(x) - k * half_pi), M(0x1p-53)) << x;
    }
}

TEST_P(SinCosOnEachIsa, WithinOneUlpOverTheAcceptedRange) {
    const probe_fn probe = probe_of(GetParam());
    std::printf("[ sincos   ] %-8s %-20s %7s | %9s %9s %9s %9s | glibc %9s %9s %9s %9s\n", b::isa_name(GetParam()),
                "arguments", "n", "sin max", "sin med", "cos max", "cos med", "sin max", "sin med", "cos max",
                "cos med");
    for (const family& fam : families()) {
        const std::size_t n = fam.x.size();
        std::vector<double> s(n), c(n);
        probe(n, fam.x.data(), s.data(), c.data());
        std::vector<double> es, ec, ls, lc;
        for (std::size_t i = 0; i < n; ++i) {
            es.push_back(ulp_error(s[i], fam.sin_x[i])), ec.push_back(ulp_error(c[i], fam.cos_x[i]));
            ls.push_back(ulp_error(std::sin(fam.x[i]), fam.sin_x[i]));
            lc.push_back(ulp_error(std::cos(fam.x[i]), fam.cos_x[i]));
            EXPECT_LT(es.back(), 1.0) << "sin(" << std::hexfloat << fam.x[i] << ") = " << s[i];
            EXPECT_LT(ec.back(), 1.0) << "cos(" << std::hexfloat << fam.x[i] << ") = " << c[i];
            // The propagate test's tolerance assumes libm within 1 ulp as well.
            EXPECT_LT(ls.back(), 1.0) << "glibc sin(" << std::hexfloat << fam.x[i] << ")";
            EXPECT_LT(lc.back(), 1.0) << "glibc cos(" << std::hexfloat << fam.x[i] << ")";
            if (std::fabs(fam.x[i]) < 0x1p-27) {
                EXPECT_TRUE(same_bits(s[i], fam.x[i])) << std::hexfloat << fam.x[i] << ": sin " << s[i];
                EXPECT_EQ(c[i], 1.0) << std::hexfloat << fam.x[i];
            }
        }
        const stats a = stats_of(es), bb = stats_of(ec), la = stats_of(ls), lb = stats_of(lc);
        std::printf("[ sincos   ] %-8s %-20s %7zu | %9.4f %9.4f %9.4f %9.4f | glibc %9.4f %9.4f %9.4f %9.4f\n",
                    b::isa_name(GetParam()), fam.name.c_str(), n, a.worst, a.median, bb.worst, bb.median, la.worst,
                    la.median, lb.worst, lb.median);
    }
}

TEST_P(SinCosOnEachIsa, OddAndEvenBitwise) {
    const probe_fn probe = probe_of(GetParam());
    splitmix64 rng{quatref::test::test_seed()};
    std::vector<double> x, nx;
    for (int i = 0; i < 4000; ++i) x.push_back(rng.log_uniform(-1074, 20)), nx.push_back(-x.back());
    x.push_back(0.0), nx.push_back(-0.0);
    const std::size_t n = x.size();
    std::vector<double> s(n), c(n), ns(n), nc(n);
    probe(n, x.data(), s.data(), c.data());
    probe(n, nx.data(), ns.data(), nc.data());
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_TRUE(same_bits(ns[i], -s[i])) << std::hexfloat << x[i];
        EXPECT_TRUE(same_bits(nc[i], c[i])) << std::hexfloat << x[i];
    }
    EXPECT_TRUE(std::signbit(ns[n - 1]) && ns[n - 1] == 0) << "sin(-0) = " << ns[n - 1];
}

TEST_P(SinCosOnEachIsa, ShortcutBelowPiOver4IsBitwiseTheReduction) {
    // sincos.hpp skips the reduction when every lane is below 0.78125 (k = 0,
    // where it returns r = x, rr = 0 exactly). The same small arguments, once
    // in chunks of their own and once with a large argument in every chunk
    // (every other lane: any W >= 2), must give the same bits.
    const probe_fn probe = probe_of(GetParam());
    splitmix64 rng{quatref::test::test_seed()};
    std::vector<double> alone, mixed;
    for (int i = 0; i < 2000; ++i) {
        const double x = (i % 3 == 0 ? -1 : 1) * rng.uniform(0, 0.78125);
        alone.push_back(x), mixed.push_back(1000.0 + i), mixed.push_back(x);
    }
    alone.push_back(0.78125), mixed.push_back(-3.0), mixed.push_back(0.78125);
    std::vector<double> s1(alone.size()), c1(alone.size()), s2(mixed.size()), c2(mixed.size());
    probe(alone.size(), alone.data(), s1.data(), c1.data());
    probe(mixed.size(), mixed.data(), s2.data(), c2.data());
    for (std::size_t i = 0; i < alone.size(); ++i) {
        EXPECT_TRUE(same_bits(s1[i], s2[2 * i + 1])) << std::hexfloat << alone[i];
        EXPECT_TRUE(same_bits(c1[i], c2[2 * i + 1])) << std::hexfloat << alone[i];
    }
}

INSTANTIATE_TEST_SUITE_P(Isa, SinCosOnEachIsa, ::testing::Values(b::isa::portable, b::isa::avx2_fma, b::isa::avx512),
                         [](const auto& info) { return std::string(b::isa_name(info.param)); });

}  // namespace

// Unit tests for quatref::fast::product_accurate (impl/include/quatref/fast/accurate.hpp):
// the Hamilton product (eq. 5) with every component correctly rounded.
//
// The exact product comes from the reference (quatref::ref::hamilton) in MPFR
// at 1300 decimal digits (4318 bits). That is exact for any double inputs:
// a product of two doubles lies in [2^-2148, 2^2048) and has at most 106
// significant bits, so a sum of four of them spans at most 2048 + 2148 + 2
// (carries) = 4198 bits < 4318, and every MPFR operation on them is exact.
//
// "Correctly rounded" is decided here without any conversion routine: c is
// RN(x) iff 2|x - c| is less than the spacing of the doubles between c and x
// (on x's side of c), or equal to it with c even (ties to even). With the
// exact x that is a yes/no question, so the rates below are counts, and the
// theorem of accurate.hpp (correct rounding whenever every product a_i b_j is
// zero or in [2^-968, 2^1020]) makes the required rate 100%, not a measured
// threshold. Signed zeros: an exact zero may come out as +0 or -0 (both are
// "0 ulp" from it).
//
// Randomised tests draw from the reference's SplitMix64 (Steele, Lea & Flood
// 2014) seeded by quatref::test::test_seed(); replay with QUATREF_SEED=<seed>.
#include <quatref/fast/accurate.hpp>
#include <quatref/fast/operations.hpp>
#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

namespace {

namespace fq = quatref::fast;
namespace ref = quatref::ref;
using exact_t = ref::mpfr_real_t<1300>;
using fq::quat;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<exact_t, 4> exact_product(const quat& a, const quat& b) {
    const ref::quat<exact_t> r = ref::hamilton(ref::quat<exact_t>{exact_t(a.w), exact_t(a.x), exact_t(a.y), exact_t(a.z)},
                                               ref::quat<exact_t>{exact_t(b.w), exact_t(b.x), exact_t(b.y), exact_t(b.z)});
    return {r.w, r.x, r.y, r.z};
}
std::array<double, 4> parts(const quat& q) { return {q.w, q.x, q.y, q.z}; }

/// c == RN(x), round to nearest with ties to even (finite c, no overflow).
bool is_correctly_rounded(double c, const exact_t& x) {
    const exact_t d = x - exact_t(c);
    if (d == 0) return true;
    const double neighbour = std::nextafter(c, d > 0 ? kInf : -kInf);
    const exact_t twice = abs(exact_t(2) * d), spacing = abs(exact_t(neighbour) - exact_t(c));
    const bool even = (std::bit_cast<std::uint64_t>(c) & 1) == 0;
    return twice < spacing || (twice == spacing && even);
}

/// How far c is beyond a correct rounding of x, |c - x| - (larger gap next to c)/2,
/// in units of 2^-1074 (<= 0 for a correctly rounded c).
double excess_over_rounding(double c, const exact_t& x) {
    const exact_t gap_up = exact_t(std::nextafter(c, kInf)) - exact_t(c);
    const exact_t gap_down = exact_t(c) - exact_t(std::nextafter(c, -kInf));
    const exact_t excess = abs(exact_t(exact_t(c) - x)) - (gap_up > gap_down ? gap_up : gap_down) / 2;
    return static_cast<double>(excess * pow(exact_t(2), 1074));
}

/// A double with 52 random fraction bits, a random sign and exponent in [lo, hi].
double with_exponent(ref::splitmix64& g, int lo, int hi) {
    const std::uint64_t r = g.next();
    const double m = 1 + static_cast<double>(r >> 12) * 0x1p-52;
    const int e = lo + static_cast<int>(g.next() % static_cast<std::uint64_t>(hi - lo + 1));
    return (r & 1 ? -1 : 1) * std::ldexp(m, e);
}
double uniform(ref::splitmix64& g) { return static_cast<double>(g.next() >> 11) * 0x1p-52 - 1; }  // [-1, 1)

struct tally {
    long components = 0, correct = 0;
    std::string first_wrong;
    void add(const quat& a, const quat& b) {
        const auto got = parts(fq::product_accurate(a, b));
        const auto want = exact_product(a, b);
        for (int i = 0; i < 4; ++i) {
            ++components;
            if (is_correctly_rounded(got[i], want[i])) {
                ++correct;
            } else if (first_wrong.empty()) {
                char buf[400];
                std::snprintf(buf, sizeof buf, "a = (%a, %a, %a, %a), b = (%a, %a, %a, %a), component %d = %a", a.w, a.x,
                              a.y, a.z, b.w, b.x, b.y, b.z, i, got[i]);
                first_wrong = buf;
            }
        }
    }
    void expect_all_correct(const char* what) const {
        std::printf("[ rate     ] %s: %ld of %ld components correctly rounded\n", what, correct, components);
        EXPECT_EQ(correct, components) << what << ": first wrong: " << first_wrong;
    }
};

// ---- correct rounding on random input (the theorem's range) ------------------

TEST(ProductAccurate, RandomUnitBoxIsAlwaysCorrectlyRounded) {
    ref::splitmix64 g(quatref::test::test_seed());
    tally t;
    for (int i = 0; i < 4000; ++i)
        t.add({uniform(g), uniform(g), uniform(g), uniform(g)}, {uniform(g), uniform(g), uniform(g), uniform(g)});
    t.expect_all_correct("components in [-1, 1)");
}

// Exponents in [-484, 509]: every product in [2^-968, 2^1020) (2^-484 2^-484 at
// the least, (2^510)^2 = 2^1020 excluded at the most), the range of the theorem.
TEST(ProductAccurate, RandomExponentsAcrossTheRangeAreCorrectlyRounded) {
    ref::splitmix64 g(quatref::test::test_seed());
    tally t;
    for (int i = 0; i < 4000; ++i) {
        quat a{}, b{};
        for (double* c : {&a.w, &a.x, &a.y, &a.z, &b.w, &b.x, &b.y, &b.z}) *c = with_exponent(g, -484, 509);
        t.add(a, b);
    }
    t.expect_all_correct("random exponents in [-484, 509]");
}

// Massive cancellation: a.z b.z is set to the double nearest to
// a.w b.w - a.x b.x - a.y b.y, so that w = that sum minus its own rounding is
// a residual up to 2^53 times smaller than the terms, with all its digits
// significant; the vector components of the same inputs are ordinary.
// Deeper still: b.x = fl(a.w b.w) (a.x = 1) leaves w = the rounding error of
// a.w b.w plus a term 2^-80 smaller, cancellation of 106+ bits.
TEST(ProductAccurate, MassiveCancellationIsCorrectlyRoundedAndUsesTheExactPath) {
    ref::splitmix64 g(quatref::test::test_seed());
    tally t;
    long uncertified = 0;
    for (int i = 0; i < 2000; ++i) {
        quat a{uniform(g), uniform(g), uniform(g), 1}, b{uniform(g), uniform(g), uniform(g), 0};
        b.z = a.w * b.w - a.x * b.x - a.y * b.y;
        t.add(a, b);
        quat c{uniform(g), 1, std::ldexp(uniform(g), -40), std::ldexp(uniform(g), -40)};
        quat d{uniform(g), 0, std::ldexp(uniform(g), -40), std::ldexp(uniform(g), -40)};
        d.x = c.w * d.w;
        t.add(c, d);
        namespace det = fq::accurate_detail;
        const std::array<det::exact_product, 4> terms = {det::two_product(c.w, d.w), det::two_product(c.x, -d.x),
                                                         det::two_product(c.y, -d.y), det::two_product(c.z, -d.z)};
        uncertified += !det::certified_sum(terms).certified;
    }
    t.expect_all_correct("massive cancellation");
    // The fast path's certificate bounds its error by 8u T (T ~ u |terms|): a
    // result 2^-106 below the terms is far inside that, so it must defer.
    EXPECT_EQ(uncertified, 2000) << "the certificate accepted a result it cannot vouch for";
}

// ---- hand-derived cases: ties, exact zeros, subnormal results -----------------

TEST(ProductAccurate, TiesRoundToEvenUnlessAFurtherTermBreaksThem) {
    // w = 1*1 - (-2^-53)*1 = 1 + 2^-53, half-way between 1 and 1 + 2^-52: even is 1.
    EXPECT_EQ(fq::product_accurate({1, -0x1p-53, 0, 0}, {1, 1, 0, 0}).w, 1.0);
    // ... and 2^-200 more (- a.y b.y = 2^-100 2^-100) puts it past the half-way point.
    EXPECT_EQ(fq::product_accurate({1, -0x1p-53, -0x1p-100, 0}, {1, 1, 0x1p-100, 0}).w, 1 + 0x1p-52);
    // ... or 2^-200 less keeps it below: 1.
    EXPECT_EQ(fq::product_accurate({1, -0x1p-53, 0x1p-100, 0}, {1, 1, 0x1p-100, 0}).w, 1.0);
    // 1 + 3 * 2^-53 is half-way between 1 + 2^-52 (odd) and 1 + 2^-51 (even): up.
    EXPECT_EQ(fq::product_accurate({1, -0x1.8p-52, 0, 0}, {1, 1, 0, 0}).w, 1 + 0x1p-51);
}

TEST(ProductAccurate, RandomTiesAreBrokenByTheirTinyTerm) {
    // w = m + h + s t with h half an ulp of m (exact: m + h needs 54 bits) and
    // s t = +-2^-300 r: RN is m's neighbour on s t's side, or m's even
    // neighbour when s t = 0. Checked against the exact value.
    ref::splitmix64 g(quatref::test::test_seed());
    tally t;
    for (int i = 0; i < 2000; ++i) {
        const double m = with_exponent(g, -20, 20), h = std::ldexp(std::copysign(1.0, uniform(g)), std::ilogb(m) - 53);
        const double tiny = i % 3 == 0 ? 0 : std::ldexp(uniform(g), -300);
        t.add({m, -h, -tiny, 0}, {1, 1, 1, 0});
    }
    t.expect_all_correct("ties with and without a tie-breaking term");
}

TEST(ProductAccurate, ExactZeroAndSubnormalResults) {
    // (1, 1, 0, 0) (.) (1, 1, 0, 0): w = 1 - 1 = 0 exactly, x = 2.
    const quat z = fq::product_accurate({1, 1, 0, 0}, {1, 1, 0, 0});
    EXPECT_EQ(z.w, 0.0);
    EXPECT_EQ(z.x, 2.0);
    // a.w b.w = 2^-968 (1 + 2^-52)^2 = 2^-968 (1 + 2^-51 + 2^-104) and
    // a.x b.x = 2^-968 (1 + 2^-51): w = 2^-1072, a subnormal, exactly; every
    // product is >= 2^-968, inside the theorem's range.
    const double s = 0x1p-484, e = 1 + 0x1p-52;
    EXPECT_EQ(fq::product_accurate({s * e, s * (1 + 0x1p-51), 0, 0}, {s * e, s, 0, 0}).w, 0x1p-1072);
    // Random residuals of products near 2^-968: results around the subnormal boundary.
    ref::splitmix64 g(quatref::test::test_seed());
    tally t;
    for (int i = 0; i < 2000; ++i) {
        const double aw = std::ldexp(1 + std::fabs(uniform(g)), -484), bw = std::ldexp(1 + std::fabs(uniform(g)), -484);
        t.add({aw, 0x1p-484, 0, 0}, {bw, aw * bw * 0x1p484, 0, 0});
    }
    t.expect_all_correct("subnormal-range residuals");
}

// ---- outside the range ---------------------------------------------------------

// Products below 2^-968 (here 2^-1090 to 2^-1008): the header's bound, the
// correct rounding of a value within 2^-1073 of the exact one, so at most
// 2^-1073 = 2 units of 2^-1074 beyond half a gap of the doubles next to c.
TEST(ProductAccurate, TinyProductsStayWithinTheirDocumentedBound) {
    ref::splitmix64 g(quatref::test::test_seed());
    double worst = -kInf;
    long exact_roundings = 0;
    for (int i = 0; i < 2000; ++i) {
        quat a{}, b{};
        for (double* c : {&a.w, &a.x, &a.y, &a.z, &b.w, &b.x, &b.y, &b.z}) *c = with_exponent(g, -545, -505);
        const auto got = parts(fq::product_accurate(a, b));
        const auto want = exact_product(a, b);
        for (int k = 0; k < 4; ++k) {
            worst = std::max(worst, excess_over_rounding(got[k], want[k]));
            exact_roundings += is_correctly_rounded(got[k], want[k]);
        }
    }
    std::printf("[ worst    ] tiny products: %.3g units of 2^-1074 beyond rounding; %ld of 8000 correctly rounded\n",
                worst, exact_roundings);
    EXPECT_LE(worst, 2.0);
}

// Above 2^1020 a component is the plain product's: here one product overflows.
TEST(ProductAccurate, HugeProductsAreThePlainProducts) {
    const quat a{0x1p600, 1, 2, 3}, b{0x1p600, 4, 5, 6};
    const quat acc = fq::product_accurate(a, b), plain = fq::product(a, b);
    EXPECT_EQ(acc.w, kInf);  // 2^1200 - 32 overflows, as in IEEE arithmetic
    EXPECT_EQ(acc.w, plain.w);
    // x = 4 2^600 + 2^600 + 12 - 15 has products <= 2^602: in range, and
    // 5 2^600 - 3 rounds to 5 2^600 (the doubles there are 2^550 apart).
    EXPECT_EQ(acc.x, 5 * 0x1p600);
    // Right at the bound (max|a| max|b| = 2^1020, so every product <= 2^1020)
    // the exact path still holds.
    tally t;
    t.add({0x1p510, 0x1p509, -0x1p509, 0x1.8p508}, {0x1p510, -0x1p510, 0x1.fffffffffffffp509, 0x1p509});
    t.expect_all_correct("products up to 2^1020");
}

TEST(ProductAccurate, NaNAndInfinityPropagateAsInThePlainProduct) {
    // Hand-derived: w = inf*1 - 0*0 - 0*0 - 0*0 = inf; x = inf*0 + ... = NaN (inf * 0), y, z likewise.
    const quat r = fq::product_accurate({kInf, 0, 0, 0}, {1, 0, 0, 0});
    EXPECT_EQ(r.w, kInf);
    EXPECT_TRUE(std::isnan(r.x) && std::isnan(r.y) && std::isnan(r.z));
    // A NaN anywhere reaches every component (each uses every input once).
    const quat n = fq::product_accurate({1, kNaN, 2, 3}, {4, 5, 6, 7});
    EXPECT_TRUE(std::isnan(n.w) && std::isnan(n.x) && std::isnan(n.y) && std::isnan(n.z));
    // inf - inf: w = inf*inf - inf*inf = NaN; x = inf*inf + inf*inf = inf.
    const quat d = fq::product_accurate({kInf, kInf, 0, 0}, {kInf, kInf, 0, 0});
    EXPECT_TRUE(std::isnan(d.w));
    EXPECT_EQ(d.x, kInf);
    // And bit for bit as product() on every mixture of non-finite components.
    const double specials[] = {kInf, -kInf, kNaN, 1.5, -0.0};
    for (double s : specials)
        for (double t : specials) {
            const quat a{s, 1, t, -2}, b{t, s, 3, 0.5};
            const auto acc = parts(fq::product_accurate(a, b)), plain = parts(fq::product(a, b));
            for (int i = 0; i < 4; ++i)
                EXPECT_TRUE(std::isnan(plain[i]) ? std::isnan(acc[i]) : acc[i] == plain[i]) << s << " " << t << " " << i;
        }
}

// ---- the two summation paths on their own -----------------------------------

// The exact path (Grow-Expansion and the final rounding) on eight terms with
// exponents in [-100, 100] and cancelling pairs x, -x (1 + 2^-k): the inputs
// the certificate refuses, far beyond what products of quaternions give.
TEST(ProductAccurate, ExactSummationIsCorrectlyRoundedOnHardSums) {
    ref::splitmix64 g(quatref::test::test_seed());
    long correct = 0, total = 0;
    for (int i = 0; i < 4000; ++i) {
        std::array<double, 8> terms{};
        for (std::size_t k = 0; k < 8; k += 2) {
            terms[k] = with_exponent(g, -100, 100);
            const int shift = 1 + static_cast<int>(g.next() % 60);
            terms[k + 1] = i % 2 ? -terms[k] * (1 + std::ldexp(1.0, -shift)) : with_exponent(g, -100, 100);
        }
        exact_t exact = 0;
        for (double x : terms) exact += exact_t(x);
        const double got = fq::accurate_detail::correctly_rounded_sum(terms);
        ++total;
        correct += is_correctly_rounded(got, exact);
    }
    std::printf("[ rate     ] exact summation: %ld of %ld correctly rounded\n", correct, total);
    EXPECT_EQ(correct, total);
}

// The certificate never vouches for a wrong result: on random products, and
// on products whose p's cancel (x_3 = -fl(p_1 + p_2), y_3 = 1, and a fourth
// product of the size of the e's: the result is
// then the sum of the small terms e_k, q_k, the very sum the fast path rounds,
// so Dot2 without a sound certificate errs), when it says "certified", the
// value is RN(exact).
TEST(ProductAccurate, CertifiedFastPathIsNeverWrong) {
    namespace det = fq::accurate_detail;
    ref::splitmix64 g(quatref::test::test_seed());
    long certified = 0, wrong = 0;
    for (int i = 0; i < 8000; ++i) {
        std::array<double, 4> x{}, y{};
        for (std::size_t k = 0; k < 4; ++k) {
            x[k] = with_exponent(g, -60, 60);
            y[k] = i % 2 ? with_exponent(g, -60, 60) : uniform(g);
        }
        if (i % 4 == 3) {  // and a fourth term as small as the e's
            x[2] = -(x[0] * y[0] + x[1] * y[1]);
            x[3] = std::ldexp(uniform(g), std::ilogb(x[0] * y[0]) - 53);
            y[2] = y[3] = 1;
        }
        std::array<det::exact_product, 4> t{};
        exact_t exact = 0;
        for (std::size_t k = 0; k < 4; ++k) {
            t[k] = det::two_product(x[k], y[k]);
            exact += exact_t(x[k]) * exact_t(y[k]);
        }
        const det::certified_value r = det::certified_sum(t);
        certified += r.certified;
        wrong += r.certified && !is_correctly_rounded(r.value, exact);
    }
    std::printf("[ rate     ] certificate: %ld of 8000 certified\n", certified);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(certified, 0);
}

}  // namespace

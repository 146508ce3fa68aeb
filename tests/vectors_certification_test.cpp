// The certification of the golden vectors (issue 16; vectors/README.md, "How
// the values are certified"): exact rounding of rationals, Ziv's test on an
// enclosure, the exact facts, and regression tests named after the committed
// tests whose stored digits were false before (a cancellation residue stored
// as an exact zero's value; a gimbal lock missed on a rounded matrix; an
// underflowed exponential stored as an exact 0). Expected decimals come from
// the mathematics (Python's fractions, by hand), never from the generator.
#include <quatref/vectors/evaluate.hpp>
#include <quatref/vectors/exact.hpp>
#include <quatref/vectors/exact_facts.hpp>

#include <gtest/gtest.h>

#include <gmp.h>
#include <mpfr.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

using namespace quatref::vec;

/// A GMP rational n / 2^k or n / d, for the tests.
struct rat {
    mpq_t v;
    rat(long n, unsigned long d) {
        mpq_init(v);
        mpq_set_si(v, n, d);
        mpq_canonicalize(v);
    }
    static rat pow2(long n, long k) {  // n 2^k
        rat r(n, 1);
        if (k >= 0) mpq_mul_2exp(r.v, r.v, static_cast<mp_bitcnt_t>(k));
        else mpq_div_2exp(r.v, r.v, static_cast<mp_bitcnt_t>(-k));
        return r;
    }
    rat plus(const rat& o) const {
        rat r(0, 1);
        mpq_add(r.v, v, o.v);
        return r;
    }
    ~rat() { mpq_clear(v); }
    rat(const rat& o) {
        mpq_init(v);
        mpq_set(v, o.v);
    }
    rat& operator=(const rat& o) {
        mpq_set(v, o.v);
        return *this;
    }
};

TEST(ExactRounding, TiesGoToEvenFromTheRationalItself) {
    // 1 + 2^-53 is halfway between 1 and 1 + 2^-52: even is 1.
    EXPECT_EQ(exact::round_rational(rat(1, 1).plus(rat::pow2(1, -53)).v, false), 1.0);
    // 1 + 3 2^-53 is halfway between 1 + 2^-52 and 1 + 2^-51: even is the latter.
    EXPECT_EQ(exact::round_rational(rat(1, 1).plus(rat::pow2(3, -53)).v, false), 1.0 + 0x1p-51);
    // A hair above the midpoint rounds up: 1 + 2^-53 + 2^-200.
    EXPECT_EQ(exact::round_rational(rat(1, 1).plus(rat::pow2(1, -53)).plus(rat::pow2(1, -200)).v, false), 1.0 + 0x1p-52);
    EXPECT_EQ(exact::round_rational(rat(1, 3).v, false), 1.0 / 3.0);  // IEEE division is correctly rounded
    EXPECT_EQ(exact::round_rational(rat(-2, 3).v, true), static_cast<double>(-2.0f / 3.0f));
    EXPECT_EQ(exact::round_rational(rat(0, 1).v, false), 0.0);
    EXPECT_FALSE(std::signbit(exact::round_rational(rat(0, 1).v, false)));  // an exact zero is +0
}

TEST(ExactRounding, SubnormalsAreRoundedOnceAtTheirOwnQuantum) {
    EXPECT_EQ(exact::round_rational(rat::pow2(3, -1076).v, false), 0x1p-1074);  // 0.75 quantum
    EXPECT_EQ(exact::round_rational(rat::pow2(1, -1075).v, false), 0.0);        // half a quantum: even is 0
    EXPECT_EQ(exact::round_rational(rat::pow2(3, -1075).v, false), 0x1p-1073);  // 1.5 quanta: even is 2
    EXPECT_EQ(exact::round_rational(rat::pow2(1, -150).v, true), 0.0);          // float: half of 2^-149
    EXPECT_EQ(exact::round_rational(rat::pow2(3, -151).v, true), 0x1p-149);
    // 1/3 2^-1060 in double: 14 significant bits of a subnormal, from the rational (no double rounding).
    const rat third_tiny = [] {
        rat r(1, 3);
        mpq_div_2exp(r.v, r.v, 1060);
        return r;
    }();
    EXPECT_EQ(exact::round_rational(third_tiny.v, false), std::ldexp(std::round(std::ldexp(1.0 / 3.0, 14)), -1074));
}

TEST(ExactRounding, BeyondTheLargestFiniteIsInfinite) {
    // DBL_MAX + half its ulp is a tie whose even neighbour is 2^1024: infinite.
    const rat max_plus_half = rat::pow2(1, 1024).plus(rat::pow2(-1, 970));
    EXPECT_TRUE(std::isinf(exact::round_rational(max_plus_half.v, false)));
    const rat just_below = max_plus_half.plus(rat::pow2(-1, 900));
    EXPECT_EQ(exact::round_rational(just_below.v, false), std::numeric_limits<double>::max());
    EXPECT_TRUE(std::isinf(exact::round_rational(rat::pow2(1, 128).v, true)));
}

TEST(ExactDecimal, FortyFourDigitsRoundedToNearestEven) {
    EXPECT_EQ(exact::decimal_rational(rat(1, 3).v), "3.3333333333333333333333333333333333333333333e-01");
    EXPECT_EQ(exact::decimal_rational(rat(2, 3).v), "6.6666666666666666666666666666666666666666667e-01");
    EXPECT_EQ(exact::decimal_rational(rat(-1, 8).v), "-1.2500000000000000000000000000000000000000000e-01");
    EXPECT_EQ(exact::decimal_rational(rat(35, 87).v), "4.0229885057471264367816091954022988505747126e-01");
    // 2^-64 has exactly 45 significant digits, ...0625: a tie, and 2 is even.
    EXPECT_EQ(exact::decimal_rational(rat::pow2(1, -64).v), "5.4210108624275221700372640043497085571289062e-20");
    // 1 - 2^-200 rounds up across the power of ten.
    EXPECT_EQ(exact::decimal_rational(rat(1, 1).plus(rat::pow2(-1, -200)).v),
              "1.0000000000000000000000000000000000000000000e+00");
    EXPECT_EQ(exact::decimal_rational(rat::pow2(1, -1074).v), "4.9406564584124654417656879286822137236505980e-324");
    EXPECT_EQ(exact::decimal_rational(rat(0, 1).v), "0");
}

/// MPFR numbers for the enclosure tests.
struct mp {
    mpfr_t v;
    explicit mp(const char* decimal) {
        mpfr_init2(v, 433);
        mpfr_set_str(v, decimal, 10, MPFR_RNDN);
    }
    ~mp() { mpfr_clear(v); }
};

TEST(ZivTest, AnEnclosureIsRoundedOnlyWhenBothEndsAgree) {
    const mp lo("0.333333333333333333333333333333333333333333333333333"),
        hi("0.333333333333333333333333333333333333333333333333334");
    ASSERT_TRUE(exact::round_enclosure(lo.v, hi.v, false));
    EXPECT_EQ(*exact::round_enclosure(lo.v, hi.v, false), 1.0 / 3.0);
    EXPECT_EQ(*exact::decimal_enclosure(lo.v, hi.v), "3.3333333333333333333333333333333333333333333e-01");
    // Around the midpoint 1 + 2^-53 = 1.00000000000000011102230246251565404236316680908203125.
    const mp below("1.000000000000000111022302462515654042363166809082031"),
        above("1.000000000000000111022302462515654042363166809082032");
    EXPECT_FALSE(exact::round_enclosure(below.v, above.v, false));
    // Around a 44-digit decimal boundary: ...5 at the 45th digit.
    const mp d_lo("0.12345678901234567890123456789012345678901234499999"),
        d_hi("0.12345678901234567890123456789012345678901234500001");
    EXPECT_FALSE(exact::decimal_enclosure(d_lo.v, d_hi.v));
    // An interval around 0 decides nothing (a zero is decided exactly, elsewhere).
    const mp neg("-1e-300"), pos("1e-300");
    EXPECT_FALSE(exact::decimal_enclosure(neg.v, pos.v));
    EXPECT_FALSE(exact::round_enclosure(neg.v, pos.v, false));
}

test_case case_of(const std::string& op, values inputs, convention_spec conv = {}) {
    test_case c;
    c.op = op;
    c.conv = std::move(conv);
    c.inputs = std::move(inputs);
    return c;
}

// ---- regression tests, named after the committed tests that were false -------

// error_quaternion 92816c0dc13f43ba: q (.) qd^-1 = (70, 8, 0, 16)/174 exactly; the
// 201-bit backends stored y as -2^-205 and expected -0x1p-205. With Shuster's
// product (eq. 6, the cross product negated) it is (70, 0, 16, 8)/174.
TEST(CertificationRegression, ErrorQuaternion_92816c0dc13f43ba_IsExactlyZeroInY) {
    const std::string w = "4.0229885057471264367816091954022988505747126e-01";    // 70/174 = 35/87
    const std::string e8 = "4.5977011494252873563218390804597701149425287e-02";   // 8/174 = 4/87
    const std::string e16 = "9.1954022988505747126436781609195402298850575e-02";  // 16/174 = 8/87
    struct expectation {
        convention_spec conv;
        std::vector<std::string> exact;
    };
    for (const expectation& x : {expectation{{}, {w, e8, "0", e16}},
                                 expectation{{"shuster", "scalar_first", "active"}, {w, "0", e16, e8}}}) {
        const evaluation ev = evaluate(case_of("error_quaternion", {{1, 2, 3, 4}, {5, 6, 7, 8}}, x.conv));
        ASSERT_TRUE(ev.certified) << ev.why_not;
        ASSERT_EQ(ev.answers.size(), 1u);
        EXPECT_EQ(ev.answers[0].exact[0], x.exact) << x.conv.product;
        EXPECT_EQ(ev.answers[0].rounded[0][0], 35.0 / 87.0);
        EXPECT_EQ(ev.precision_bits, 0) << "a rational operation is computed exactly";
    }
}

// Class 1 again: q (.) q^-1 is exactly the identity for every q, and the
// denominators |q|^2 = 3 and 7 are not dyadic (no binary precision holds 1/3).
TEST(CertificationRegression, ProductOfQuaternionAndItsInverseHasExactZeros) {
    for (const std::vector<double>& q : {std::vector<double>{1, 1, 1, 0}, std::vector<double>{1, 2, 1, 1}}) {
        const evaluation ev = evaluate(case_of("error_quaternion", {q, q}));
        ASSERT_TRUE(ev.certified) << ev.why_not;
        EXPECT_EQ(ev.answers[0].exact[0][0], "1.0000000000000000000000000000000000000000000e+00");
        for (int i = 1; i < 4; ++i) EXPECT_EQ(ev.answers[0].exact[0][static_cast<std::size_t>(i)], "0");
    }
}

// matrix_to_euler_intrinsic_zyx 60eede7a7b62b859 (flag GimbalLock): row z and
// column x zero but the corner -1, so the nearest rotation is exactly locked
// (b = pi/2); stored were (3.1221..., pi/2, -3.1221...) and scale 2^199.6.
TEST(CertificationRegression, MatrixToEuler_60eede7a7b62b859_NearestRotationIsLocked) {
    const double s = 0x1.3f22a566ff5e5p-5, c = 0x1.ff9c807dceb03p-1;
    const evaluation ev = evaluate(case_of("matrix_to_euler_intrinsic_zyx", {{0, s, c, 0, c, -s, -1, 0, 0}}));
    ASSERT_TRUE(ev.certified) << ev.why_not;
    const answer& a = ev.answers[0];
    EXPECT_EQ(a.exact[0][2], "0") << "quatref's rule: the third angle is 0 at lock";
    EXPECT_EQ(a.rounded[0][1], 0x1.921fb54442d18p+0);  // pi/2
    EXPECT_EQ(a.exact[0][1], "1.5707963267948966192313216916397514420985847e+00");
    EXPECT_TRUE(std::isinf(ev.scale)) << "the angles' condition number is infinite at lock";
    // Rz(a) Ry(pi/2) = [[0, -sin a, cos a], [0, cos a, sin a], [-1, 0, 0]], and M's block
    // [[s, c], [c, -s]] has that form with (-sin a, cos a) = (s, c) scaled by 1/|(s, c)|, so
    // its polar factor's angle is exactly atan2(-s, c). The stored value is its correct
    // rounding (half an ulp), std::atan2 within 1 ulp (glibc): 1.5 ulps apart at most.
    const double want = std::atan2(-s, c);
    EXPECT_LE(std::fabs(a.rounded[0][0] - want), 1.5 * std::ldexp(1.0, std::ilogb(want) - 52));
}

// Class 2 again, for a proper sequence and binary32: intrinsic zxz with row and
// column z zero but M(2, 2) = -1 (b = pi, the sigma pair lost): b is pi and
// the third angle 0; the rounded 2x2 block is not orthogonal.
TEST(CertificationRegression, MatrixToEulerProperSequenceLockedAtPi) {
    const double s = 0x1.3f22a6p-5, c = 0x1.ff9c8p-1;
    for (const convention_spec& conv :
         {convention_spec{}, convention_spec{"hamilton", "scalar_first", "active", "binary32"}}) {
        const evaluation ev = evaluate(case_of("matrix_to_euler_intrinsic_zxz", {{c, s, 0, s, -c, 0, 0, 0, -1}}, conv));
        ASSERT_TRUE(ev.certified) << ev.why_not;
        EXPECT_EQ(ev.answers[0].exact[0][1], "3.1415926535897932384626433832795028841971694e+00");
        EXPECT_EQ(ev.answers[0].exact[0][2], "0");
        EXPECT_TRUE(std::isinf(ev.scale));
    }
}

// Class 1 in an irrational operation: from_euler_intrinsic_xyx a85641f63510cf0d
// (binary32): with c = -a the x component is cos(b/2) sin((a + c)/2) = 0 exactly,
// stored before as -1.85e-68 (both backends' sin(a/2) cos(c/2) + cos(a/2) sin(c/2)).
TEST(CertificationRegression, FromEuler_a85641f63510cf0d_IsExactlyZeroInX) {
    const convention_spec f32{"hamilton", "scalar_first", "active", "binary32"};
    const evaluation ev = evaluate(case_of("from_euler_intrinsic_xyx", {{0x1.921fb6p+1, 1, -0x1.921fb6p+1}}, f32));
    ASSERT_TRUE(ev.certified) << ev.why_not;
    EXPECT_EQ(ev.answers[0].exact[0][1], "0");
    EXPECT_EQ(ev.answers[0].rounded[0][1], 0.0);
    // w = cos(b/2) cos((a + c)/2) = cos(1/2): 0.87758256189037271611628158260382965199164519...
    EXPECT_EQ(ev.answers[0].exact[0][0], "8.7758256189037271611628158260382965199164520e-01");
}

// Class 2 again, binary32: matrix_to_euler_intrinsic_xyz 25b934f2842f2ba2, row x
// and column z zero but M(0, 2) = -1, so b = -pi/2 exactly; stored before as
// (0.3175, -pi/2, 2.8241) with the third angle not 0.
TEST(CertificationRegression, MatrixToEuler_25b934f2842f2ba2_NearestRotationIsLocked) {
    const convention_spec f32{"hamilton", "scalar_first", "active", "binary32"};
    const double s = 0x1.2fb1eep-1, c = 0x1.9c3498p-1;
    const evaluation ev = evaluate(case_of("matrix_to_euler_intrinsic_xyz", {{0, 0, -1, s, -c, 0, -c, -s, 0}}, f32));
    ASSERT_TRUE(ev.certified) << ev.why_not;
    EXPECT_EQ(ev.answers[0].exact[0][1], "-1.5707963267948966192313216916397514420985847e+00");
    EXPECT_EQ(ev.answers[0].exact[0][2], "0");
    EXPECT_TRUE(std::isinf(ev.scale));
    // Rx(a) Ry(-pi/2) = [[0, 0, -1], [-sin a, cos a, 0], [cos a, sin a, 0]], and M's block
    // [[s, -c], [-c, -s]] has that form with (sin a, cos a) proportional to (-s, -c): the
    // exact a is atan2(-s, -c). Stored rounded to float (half a float ulp), std::atan2
    // within 1 double ulp: one float ulp bounds the difference.
    const double want = std::atan2(-s, -c);
    EXPECT_LE(std::fabs(ev.answers[0].rounded[0][0] - want), std::ldexp(1.0, std::ilogb(want) - 23));
}

// log 81f8865a7164f78f: ln|q| for q = (1, e1, e2, e3), |e| ~ 2^-62, is ln(1 + d)/2
// with d = e1^2 + e2^2 + e3^2 ~ 1.9e-37; stored before with 20 of 44 digits wrong
// (both backends rounded |q|^2 alike). Here the digits come from the series
// d/2 - d^2/4 + d^3/6 - d^4/8 in exact rationals (the rest is below 1e-185).
TEST(CertificationRegression, Log_81f8865a7164f78f_NearUnitNormHasEveryDigit) {
    const double e1 = 0x1.13ec533f6ed33p-62, e2 = 0x1.fee3552821115p-63, e3 = -0x1.5b80ee3466002p-62;
    rat d(0, 1);
    for (double e : {e1, e2, e3}) {
        rat x(0, 1), sq(0, 1);
        mpq_set_d(x.v, e);
        mpq_mul(sq.v, x.v, x.v);
        d = d.plus(sq);
    }
    rat series(0, 1), power(1, 1);
    for (long k = 1; k <= 4; ++k) {
        rat term(0, 1);
        mpq_mul(power.v, power.v, d.v);
        mpq_set_si(term.v, k % 2 ? 1 : -1, static_cast<unsigned long>(2 * k));
        mpq_mul(term.v, term.v, power.v);
        series = series.plus(term);
    }
    const evaluation ev = evaluate(case_of("log", {{1, e1, e2, e3}}));
    ASSERT_TRUE(ev.certified) << ev.why_not;
    EXPECT_EQ(ev.answers[0].exact[0][0], exact::decimal_rational(series.v));
    EXPECT_EQ(ev.answers[0].exact[0][0], "9.4039548065782990936123975938321725325701246e-38");
}

// exp b8e0d482119a5a21: e^(-1.7e142) (cos|v|, ...) is far below every
// exponent range; the old files stored its exact value as "0". Its decimal is
// written from log10 |x_i|; the expected digits are mpmath's (tests/recheck_ops.py
// computes e^w with Python's unbounded exponents), the rounding a signed zero.
TEST(CertificationRegression, Exp_b8e0d482119a5a21_UnderflowIsNotAnExactZero) {
    const evaluation ev = evaluate(
        case_of("exp", {{-0x1.1dae878139fb4p+474, 0x1.f0961976a9224p-292, -0x1.d26107ec911a1p+4, 0x1.3f54860437f9fp-924}}));
    ASSERT_TRUE(ev.certified) << ev.why_not;
    EXPECT_EQ(ev.answers[0].exact[0][0],
              "-1.0625903269526936394681849577738064486096155e-2363985433028100867053169309321005407796458393836003306605"
              "8397100970690789318908547874627340925326634440873387684568753439923207654175778995235");
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(ev.answers[0].rounded[0][i], 0.0);
        EXPECT_NE(ev.answers[0].exact[0][i], "0");
    }
    EXPECT_TRUE(std::signbit(ev.answers[0].rounded[0][0])) << "a negative value rounds to -0";
}

// ---- exact facts ----------------------------------------------------------------

TEST(ExactFacts, FromEulerZerosAreDecidedByCollectingExponentials) {
    // zxz (a, 0, -a) is the identity: every vector component exactly 0 (L4),
    // though sin(a/2) cos(a/2) - cos(a/2) sin(a/2) is a residue in any precision.
    const exact_facts f = facts_of(case_of("from_euler_intrinsic_zxz", {{0.7, 0, -0.7}}));
    ASSERT_EQ(f.outputs.size(), 1u);
    EXPECT_EQ(f.outputs[0][0], fact::none);
    for (int i = 1; i < 4; ++i) EXPECT_EQ(f.outputs[0][static_cast<std::size_t>(i)], fact::zero);
    const exact_facts g = facts_of(case_of("from_euler_intrinsic_zxz", {{0.7, 0.1, -0.7}}));
    EXPECT_EQ(g.outputs[0][3], fact::zero);  // z: sin(b/2) terms only in x and y
    EXPECT_EQ(g.outputs[0][1], fact::none);
    const evaluation ev = evaluate(case_of("from_euler_intrinsic_zxz", {{0.7, 0, -0.7}}));
    ASSERT_TRUE(ev.certified) << ev.why_not;
    EXPECT_EQ(ev.answers[0].exact[0][1], "0");
}

TEST(ExactFacts, ToEulerAngleOnTheRangeEndIsPlusPi) {
    // A half turn about z read as intrinsic zyx: a = pi exactly, on the closed end
    // of (-pi, pi]; a computed -pi + residue must not be written.
    const exact_facts f = facts_of(case_of("to_euler_intrinsic_zyx", {{0, 0, 0, 1}}));
    ASSERT_EQ(f.outputs.size(), 1u);
    EXPECT_EQ(f.outputs[0][0], fact::plus_pi);
    EXPECT_EQ(f.outputs[0][1], fact::zero);
    EXPECT_EQ(f.outputs[0][2], fact::zero);
    const evaluation ev = evaluate(case_of("to_euler_intrinsic_zyx", {{0, 0, 0, 1}}));
    ASSERT_TRUE(ev.certified) << ev.why_not;
    EXPECT_EQ(ev.answers[0].rounded[0][0], 0x1.921fb54442d18p+1);
}

TEST(ExactFacts, LockOnAnExactQuaternionIsDecidedInRationals) {
    // [1, 0, 1, 0]/sqrt 2 is a quarter turn about y: intrinsic zyx locked at b = +pi/2.
    EXPECT_EQ(facts_of(case_of("to_euler_intrinsic_zyx", {{1, 0, 1, 0}})).lock, quatref::ref::euler_lock::delta_lost);
    EXPECT_EQ(facts_of(case_of("to_euler_intrinsic_zyx", {{1, 0, -1, 0}})).lock, quatref::ref::euler_lock::sigma_lost);
    EXPECT_EQ(facts_of(case_of("to_euler_intrinsic_zyx", {{1, 0, 0x1.fffffffffffffp-1, 0}})).lock,
              quatref::ref::euler_lock::none);
}

TEST(ExactFacts, DeterminantSignIsExact) {
    // det = 1 - (1 + 2^-52)(1 - 2^-53) = -2^-53 + 2^-105 < 0: a reflection by a hair.
    const double a = 1 + 0x1p-52, b = 1 - 0x1p-53;
    EXPECT_EQ(facts_of(case_of("from_matrix", {{1, a, 0, b, 1, 0, 0, 0, 1}})).det_sign, -1);
    EXPECT_EQ(facts_of(case_of("from_matrix", {{1, 1, 0, 1, 1, 0, 0, 0, 1}})).det_sign, 0);
    EXPECT_EQ(facts_of(case_of("from_matrix", {{1, 0, 0, 0, 1, 0, 0, 0, 1}})).det_sign, 1);
}

}  // namespace

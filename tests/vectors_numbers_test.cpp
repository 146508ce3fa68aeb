// Tests of vectors/src/numbers.cpp: the hexadecimal text of doubles (against
// hand-written strings, and for rounding against std::strtod and std::from_chars
// as oracles), FNV-1a test ids, the atomic file writer and the unit of the ulp metric.
#include <quatref/reference/splitmix64.hpp>
#include <quatref/vectors/numbers.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdio>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace {

using quatref::vec::fnv1a64;
using quatref::vec::format_hex;
using quatref::vec::parse_hex;
using quatref::vec::test_id;
using quatref::vec::ulp_of;
using quatref::vec::write_file_atomically;

struct splitmix64 {
    std::uint64_t state;
    std::uint64_t operator()() { return quatref::ref::splitmix64_next(state); }
};

double from_bits(std::uint64_t b) { return std::bit_cast<double>(b); }
std::uint64_t bits_of(double x) { return std::bit_cast<std::uint64_t>(x); }

std::string hex64(std::uint64_t b) {
    char buf[19];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(b));
    return buf;
}

// Bit-identical equality (distinguishes -0 from +0), any NaN equal to any NaN.
::testing::AssertionResult same_double(double got, double want) {
    if (std::isnan(got) && std::isnan(want)) return ::testing::AssertionSuccess();
    if (bits_of(got) == bits_of(want)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << format_hex(got) << " (bits " << hex64(bits_of(got))
                                         << "), want " << format_hex(want) << " (bits "
                                         << hex64(bits_of(want)) << ")";
}

// The C library's reading of a hex float.
double by_strtod(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// libstdc++'s own hex reader (not the C library's): std::from_chars, which
// takes no sign and no "0x" and leaves the value alone on a range error (a
// result of zero or infinity); then the answer is strtod's.
double by_from_chars(const std::string& s) {
    std::size_t i = 0;
    bool neg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
    if (s.compare(i, 2, "0x") != 0 && s.compare(i, 2, "0X") != 0) return by_strtod(s);
    i += 2;
    double d = 0;
    const auto r = std::from_chars(s.data() + i, s.data() + s.size(), d, std::chars_format::hex);
    if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) return by_strtod(s);
    return neg ? -d : d;
}

// The oracles for correctly rounded reading. glibc's strtod (2.36, the one
// here) rounds over-long hex mantissas twice when the result is subnormal
// (first to 53 bits, then to the subnormal grid), e.g. it reads
// 0x1.eb3637b7d050a8p-1024 as 0x0.7acd8dedf4142p-1022 although the exact
// value is 0x7acd8dedf4142.a * 2^-1074 (5/8 of an ulp above). So strtod is
// the oracle for normal, zero and infinite results, std::from_chars for all
// results. A failure names the text and the oracle.
::testing::AssertionResult rounds_correctly(const std::string& text, double got) {
    const double fc = by_from_chars(text);
    if (!same_double(got, fc)) {
        return ::testing::AssertionFailure() << text << ": from_chars: " << same_double(got, fc).message();
    }
    const double sd = by_strtod(text);
    const bool subnormal = got != 0 && std::fabs(got) < DBL_MIN;
    if (!subnormal && !same_double(got, sd)) {
        return ::testing::AssertionFailure() << text << ": strtod: " << same_double(got, sd).message();
    }
    return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------- format_hex

TEST(FormatHex, KnownStrings) {
    EXPECT_EQ(format_hex(1.0), "0x1p+0");
    EXPECT_EQ(format_hex(-1.0), "-0x1p+0");
    EXPECT_EQ(format_hex(2.0), "0x1p+1");
    EXPECT_EQ(format_hex(0.5), "0x1p-1");
    EXPECT_EQ(format_hex(0.125), "0x1p-3");
    EXPECT_EQ(format_hex(0.1), "0x1.999999999999ap-4");
    EXPECT_EQ(format_hex(-2.5), "-0x1.4p+1");
    EXPECT_EQ(format_hex(3.0), "0x1.8p+1");
    EXPECT_EQ(format_hex(1.0 / 3.0), "0x1.5555555555555p-2");
    EXPECT_EQ(format_hex(1024.0), "0x1p+10");
    EXPECT_EQ(format_hex(1.0 + DBL_EPSILON), "0x1.0000000000001p+0");
    EXPECT_EQ(format_hex(std::nextafter(1.0, 0.0)), "0x1.fffffffffffffp-1");
    EXPECT_EQ(format_hex(DBL_MAX), "0x1.fffffffffffffp+1023");
    EXPECT_EQ(format_hex(-DBL_MAX), "-0x1.fffffffffffffp+1023");
    EXPECT_EQ(format_hex(DBL_MIN), "0x1p-1022");
    EXPECT_EQ(format_hex(5e-324), "0x0.0000000000001p-1022");
    EXPECT_EQ(format_hex(-5e-324), "-0x0.0000000000001p-1022");
    EXPECT_EQ(format_hex(from_bits(0x000fffffffffffffull)), "0x0.fffffffffffffp-1022");
    EXPECT_EQ(format_hex(from_bits(0x0008000000000000ull)), "0x0.8p-1022");
    EXPECT_EQ(format_hex(from_bits(0x0000000000000010ull)), "0x0.000000000001p-1022");
    EXPECT_EQ(format_hex(0.0), "0x0p+0");
    EXPECT_EQ(format_hex(-0.0), "-0x0p+0");
    EXPECT_EQ(format_hex(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(format_hex(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(format_hex(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(format_hex(-std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(format_hex(std::numeric_limits<double>::signaling_NaN()), "nan");
    EXPECT_EQ(format_hex(from_bits(0xfff0000000000001ull)), "nan");
}

// ------------------------------------------------------------- round trips

TEST(HexRoundTrip, EveryClass) {
    const std::vector<double> values = {
        0.0,
        -0.0,
        from_bits(1),                      // min subnormal
        -from_bits(1),
        from_bits(0x000fffffffffffffull),  // max subnormal
        from_bits(0x0000000000123456ull),
        DBL_MIN,                           // min normal
        -DBL_MIN,
        1.0,
        -1.0,
        DBL_MAX,
        -DBL_MAX,
        from_bits(0x3fffffffffffffffull),  // full 52-bit fractions
        from_bits(0x3ff5555555555555ull),
        from_bits(0xc00aaaaaaaaaaaaaull),
        from_bits(0x0010000000000001ull),
        from_bits(0x7fefffffffffffffull),
        0.1,
        std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(),
    };
    for (const double x : values) {
        const std::string text = format_hex(x);
        EXPECT_TRUE(same_double(parse_hex(text), x)) << text;
        EXPECT_TRUE(same_double(by_strtod(text), x)) << text << " (strtod)";
    }
    EXPECT_TRUE(std::isnan(parse_hex(format_hex(std::numeric_limits<double>::quiet_NaN()))));
}

TEST(HexRoundTrip, RandomBitPatterns) {
    splitmix64 rng{quatref::test::test_seed()};
    int failures = 0;
    for (int i = 0; i < 100000 && failures < 10; ++i) {
        const double x = from_bits(rng());
        const std::string text = format_hex(x);
        const double back = parse_hex(text);
        if (std::isnan(x)) {
            EXPECT_EQ(text, "nan");
            EXPECT_TRUE(std::isnan(back));
            continue;
        }
        // Canonical text is exact, so the C library reads it right too.
        const bool ok = same_double(back, x) && same_double(by_strtod(text), x);
        if (!ok) ++failures;
        EXPECT_TRUE(same_double(back, x)) << text;
        EXPECT_TRUE(same_double(by_strtod(text), x)) << text << " (strtod)";
    }
}

// --------------------------------------------------------------- parse_hex

TEST(ParseHex, NonCanonicalForms) {
    EXPECT_TRUE(same_double(parse_hex("0x1p0"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0X1P0"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("+0x1p+0"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x1p-0"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x1.p0"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x.8p1"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x10p-4"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x0001.000p0"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x0.0001p16"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x1p+0000010"), 1024.0));
    EXPECT_TRUE(same_double(parse_hex("0x1.8P+1"), 3.0));
    EXPECT_TRUE(same_double(parse_hex("0x1.4p1"), 2.5));
    EXPECT_TRUE(same_double(parse_hex("-0x1.4p1"), -2.5));
    EXPECT_TRUE(same_double(parse_hex("0xAbC.dEfp0"), by_strtod("0xAbC.dEfp0")));
    EXPECT_TRUE(same_double(parse_hex("0x1.999999999999Ap-4"), 0.1));
    EXPECT_TRUE(same_double(parse_hex("0xc.ccccccccccccdp-7"), 0.1));
    EXPECT_TRUE(same_double(parse_hex("0x1p-1074"), from_bits(1)));
    EXPECT_TRUE(same_double(parse_hex("0x4p-1076"), from_bits(1)));
    EXPECT_TRUE(same_double(parse_hex("0x1p-1022"), DBL_MIN));
    EXPECT_TRUE(same_double(parse_hex("0x1.fffffffffffffp1023"), DBL_MAX));
    EXPECT_TRUE(same_double(parse_hex("0x1fffffffffffffp971"), DBL_MAX));
    EXPECT_TRUE(same_double(parse_hex("0x0.0000000000000000000000000000000000001p148"), 1.0));
    EXPECT_TRUE(same_double(parse_hex("0x10000000000000000000000000000000p-124"), 1.0));

    // Zeros, whatever the exponent.
    EXPECT_TRUE(same_double(parse_hex("0x0p0"), 0.0));
    EXPECT_TRUE(same_double(parse_hex("0x0.0p0"), 0.0));
    EXPECT_TRUE(same_double(parse_hex("0x.0p0"), 0.0));
    EXPECT_TRUE(same_double(parse_hex("0x0.p0"), 0.0));
    EXPECT_TRUE(same_double(parse_hex("-0x0p0"), -0.0));
    EXPECT_TRUE(same_double(parse_hex("-0x0000.0000p+99999"), -0.0));
    EXPECT_TRUE(same_double(parse_hex("0x0p99999999999999999999999999"), 0.0));

    // Out-of-range exponents saturate.
    constexpr double inf = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(same_double(parse_hex("0x1p1024"), inf));
    EXPECT_TRUE(same_double(parse_hex("-0x1p1024"), -inf));
    EXPECT_TRUE(same_double(parse_hex("0x1p99999999999999999999999999"), inf));
    EXPECT_TRUE(same_double(parse_hex("0x1p-99999999999999999999999999"), 0.0));
    EXPECT_TRUE(same_double(parse_hex("-0x1p-99999999999999999999999999"), -0.0));
    EXPECT_TRUE(same_double(parse_hex("0x1p-1076"), 0.0));
    EXPECT_TRUE(same_double(parse_hex("0x1p-2000"), 0.0));
    EXPECT_TRUE(same_double(parse_hex("-0x1p-2000"), -0.0));

    // Named values.
    EXPECT_TRUE(same_double(parse_hex("inf"), inf));
    EXPECT_TRUE(same_double(parse_hex("+inf"), inf));
    EXPECT_TRUE(same_double(parse_hex("-inf"), -inf));
    EXPECT_TRUE(same_double(parse_hex("infinity"), inf));
    EXPECT_TRUE(same_double(parse_hex("-Infinity"), -inf));
    EXPECT_TRUE(same_double(parse_hex("INF"), inf));
    EXPECT_TRUE(std::isnan(parse_hex("nan")));
    EXPECT_TRUE(std::isnan(parse_hex("NaN")));
}

// Over-long mantissas: the exact value lies at, just below or just above a
// half-way point between two doubles; the result must be round-half-even.
TEST(ParseHex, CorrectRoundingAtHalfWay) {
    struct rounding_case {
        const char* text;
        double want;
    };
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double one_up = 1.0 + DBL_EPSILON;           // 1 + 2^-52, odd last bit
    const double two_up = 1.0 + 2 * DBL_EPSILON;       // 1 + 2^-51
    const rounding_case cases[] = {
        // Between 1 and 1 + 2^-52 (1 is even).
        {"0x1.00000000000008p+0", 1.0},                           // exactly half: to even (down)
        {"0x1.0000000000000800000000000000000000p+0", 1.0},       // same, trailing zeros
        {"0x1.00000000000007ffffffffffffffffffffp+0", 1.0},       // just below half
        {"0x1.00000000000008000000000000000000001p+0", one_up},   // just above half (sticky only)
        {"0x1.000000000000080001p+0", one_up},
        {"0x1.0000000000000fffffffffffffp+0", one_up},
        // Between 1 + 2^-52 (odd) and 1 + 2^-51.
        {"0x1.00000000000018p+0", two_up},                        // exactly half: to even (up)
        {"0x1.00000000000017ffffffffffffffffffffp+0", one_up},
        {"0x1.000000000000180000000000000000001p+0", two_up},
        // Same, scaled by digits before the point and by the exponent.
        {"0x100000000000008p-56", 1.0},
        {"0x100000000000018p-56", two_up},
        {"0x8000000000000400000p-75", 1.0},
        {"0x8000000000000c00000p-75", two_up},
        {"0x8000000000000c00000p-76", two_up / 2},
        // Carry into the next binade.
        {"0x1.fffffffffffff8p+0", 2.0},
        {"0x1.fffffffffffff7ffffffffp+0", std::nextafter(2.0, 0.0)},
        {"-0x1.fffffffffffff8p+0", -2.0},
        // Overflow by rounding.
        {"0x1.fffffffffffff8p+1023", inf},
        {"-0x1.fffffffffffff8p+1023", -inf},
        {"0x1.fffffffffffff7ffffffffffffp+1023", DBL_MAX},
        // Gradual underflow: subnormals keep fewer bits.
        {"0x1p-1075", 0.0},                                       // half of min subnormal: to even (0)
        {"-0x1p-1075", -0.0},
        {"0x1.0000000000000000001p-1075", from_bits(1)},
        // (1 + 2^-53) 2^-1075, above half of 2^-1074 by a bit that a first
        // rounding to 53 bits would drop; glibc 2.36's strtod reads 0. Found
        // by tools/fuzz (fuzz_hex_float, CI of stop 24).
        {"-0x1.0000000000000800p-1075", -from_bits(1)},
        {"0x1.00000000000008p-1075", from_bits(1)},
        {"0x0.fffffffffffffffffp-1075", 0.0},
        {"0x1.8p-1074", from_bits(2)},                            // 1.5 ulps: to even (2)
        {"0x1.4p-1074", from_bits(1)},
        {"0x2.8p-1074", from_bits(2)},                            // 2.5 ulps: to even (2)
        {"0x2.80000000000000001p-1074", from_bits(3)},
        {"0x1.00000000000008p-1022", DBL_MIN},                    // normal, half: to even
        {"0x1.00000000000018p-1022", from_bits(0x0010000000000002ull)},
        {"0x0.00000000000018p-1022", from_bits(2)},               // 1.5 * 2^-1074
        {"0x0.fffffffffffff8p-1022", DBL_MIN},                    // subnormal carries into normal
        {"0x0.fffffffffffff7ffffffp-1022", from_bits(0x000fffffffffffffull)},
        {"0x0.0000000000000800000000000000000001p-1022", from_bits(1)},
        {"0x0.08p-1070", 0.0},                                    // 2^-1075: to even (0)
        {"0x0.18p-1070", from_bits(2)},
        {"0x1p-1100", 0.0},
        {"0x8000000000000000p-1138", 0.0},                        // 2^-1075 with a 64-bit mantissa
        {"0x8000000000000001p-1138", from_bits(1)},
        {"0x80000000000000000000001p-1166", from_bits(1)},
        {"0x7fffffffffffffffp-1138", 0.0},
        {"0xffffffffffffffffp-1138", from_bits(1)},
    };
    for (const auto& c : cases) {
        const double got = parse_hex(c.text);
        EXPECT_TRUE(same_double(got, c.want)) << c.text;
        EXPECT_TRUE(rounds_correctly(c.text, got));
    }
}

// Random over-long mantissas at random exponents around every range
// (subnormal, normal, overflow), some forced onto half-way points.
TEST(ParseHex, CorrectRoundingAgainstStrtod) {
    splitmix64 rng{quatref::test::test_seed()};
    int failures = 0;
    for (int i = 0; i < 20000 && failures < 10; ++i) {
        std::string text = (rng() & 1) ? "-0x" : "0x";
        const int before = static_cast<int>(rng() % 4);
        const int after = static_cast<int>(rng() % 28);
        const std::uint64_t kind = rng() % 4;
        std::string digits;
        for (int k = 0; k < before + after; ++k) digits += "0123456789abcdef"[rng() % 16];
        if (kind == 0 && digits.size() > 15) {
            // A half-way pattern for normal results: 1, 52 random bits, a 1 bit, zeros.
            digits[0] = '1';
            digits[14] = '8';
            for (std::size_t k = 15; k < digits.size(); ++k) digits[k] = '0';
        } else if (kind == 1 && digits.size() > 15) {
            // Just below half-way.
            digits[0] = '1';
            digits[14] = '7';
            for (std::size_t k = 15; k < digits.size(); ++k) digits[k] = 'f';
        }
        text += digits.substr(0, static_cast<std::size_t>(before));
        if (after > 0 || rng() % 2) text += ".";
        text += digits.substr(static_cast<std::size_t>(before));
        if (digits.empty()) text += "1";
        const int ranges[] = {-1080, -1060, -1030, -1000, -10, 0, 10, 1000, 1020, 1024};
        const long e = ranges[rng() % 10] + static_cast<long>(rng() % 21) - 10;
        text += "p" + std::to_string(e);
        const double got = parse_hex(text);
        const auto ok = rounds_correctly(text, got);
        if (!ok) ++failures;
        EXPECT_TRUE(ok);
    }
}

// Exact half-way points m + 1/2 (in ulps of the result) written with extra
// digits, and the same nudged by 2^-100 ulp up or down; the expected doubles
// come from the construction: ties go to the even m or m + 1.
TEST(ParseHex, RandomTiesBothWays) {
    splitmix64 rng{quatref::test::test_seed()};
    auto hex_int = [](std::uint64_t v) {
        char buf[20];
        std::snprintf(buf, sizeof buf, "%llx", static_cast<unsigned long long>(v));
        return std::string(buf);
    };
    int failures = 0;
    for (int i = 0; i < 20000 && failures < 10; ++i) {
        const bool subnormal = (rng() & 1) != 0;
        const bool neg = (rng() & 1) != 0;
        std::uint64_t m = 0;
        int q = -1074;  // the result is m * 2^q
        if (subnormal) {
            m = rng() >> (12 + rng() % 52);  // 0 ... 2^52 - 1, all widths
        } else {
            m = (rng() >> 11) | (1ull << 52);
            q = -1074 + static_cast<int>(rng() % 2046);
        }
        const auto value = [&](std::uint64_t k) {
            const double v = subnormal ? from_bits(k) : std::ldexp(static_cast<double>(k), q);
            return neg ? -v : v;
        };
        const std::string sign = neg ? "-0x" : "0x";
        const std::string tie = sign + hex_int(2 * m + 1) + "p" + std::to_string(q - 1);
        const std::string above =
            sign + hex_int(2 * m + 1) + std::string(24, '0') + "1p" + std::to_string(q - 101);
        const std::string below = sign + hex_int(2 * m) + std::string(25, 'f') + "p" + std::to_string(q - 101);
        const struct {
            const std::string& text;
            double want;
        } cases[] = {{tie, value(m % 2 == 0 ? m : m + 1)}, {above, value(m + 1)}, {below, value(m)}};
        for (const auto& c : cases) {
            const double got = parse_hex(c.text);
            const bool ok = same_double(got, c.want) && rounds_correctly(c.text, got);
            if (!ok) ++failures;
            EXPECT_TRUE(same_double(got, c.want)) << c.text;
            EXPECT_TRUE(rounds_correctly(c.text, got));
        }
    }
}

TEST(ParseHex, RejectsMalformedText) {
    const char* bad[] = {
        "", "1.5", "1", "-1.5", "1e5", "0", "0x", "-0x", "0x.", "0x1", "0x1.8", "0x1e5", "0xp0",
        "0x.p0", "0x1p", "0x1p+", "0x1p-", "0x1P", "0x1p0 ", " 0x1p0", "0x1p0x", "0x1p0.5", "0x1p1e2",
        "0x1.2.3p0", "0xgp0", "0x1gp0", "--0x1p0", "+-0x1p0", "++0x1p0", "x1p0", "1p0", "00x1p0",
        "0 x1p0", "0x 1p0", "0x1 p0", "0x1p +0", "0x1p++0", "in", "infx", "infinit", "-", "+", "nanq",
        "nan(0)", "-nanx", "inf ", "0x1,8p0", "0x1p0\n",
    };
    for (const char* text : bad) {
        EXPECT_THROW((void)parse_hex(text), std::invalid_argument) << '"' << text << '"';
    }
    EXPECT_THROW((void)parse_hex(std::string("0x1p0\0", 6)), std::invalid_argument);
    try {
        (void)parse_hex("1.5");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("\"1.5\""), std::string::npos) << e.what();
    }
    try {
        (void)parse_hex("");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("\"\""), std::string::npos) << e.what();
    }
}

// ------------------------------------------------------------- fnv / test id

TEST(Fnv1a64, PublishedValues) {
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
    EXPECT_EQ(fnv1a64(std::string_view("\0", 1)), 0xaf63bd4c8601b7dfull);
    EXPECT_NE(fnv1a64("ab"), fnv1a64("ba"));
}

TEST(TestId, SixteenLowercaseHexDigits) {
    EXPECT_EQ(test_id(""), "cbf29ce484222325");
    EXPECT_EQ(test_id("a"), "af63dc4c8601ec8c");
    EXPECT_EQ(test_id("foobar"), "85944171f73967e8");
    EXPECT_EQ(test_id("a"), test_id(std::string("a")));
    // Leading zero digits are kept: find a content whose hash is below 2^60.
    for (int i = 0;; ++i) {
        const std::string content = "content " + std::to_string(i);
        if (fnv1a64(content) >> 60 == 0) {
            const std::string id = test_id(content);
            EXPECT_EQ(id.size(), 16u);
            EXPECT_EQ(id[0], '0') << content;
            break;
        }
    }
    splitmix64 rng{0x1d};
    for (int i = 0; i < 100; ++i) {
        const std::string content = std::to_string(rng());
        const std::string id = test_id(content);
        ASSERT_EQ(id.size(), 16u);
        for (const char c : id) EXPECT_TRUE((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')) << id;
        EXPECT_EQ(std::strtoull(id.c_str(), nullptr, 16), fnv1a64(content));
    }
}

// ----------------------------------------------------- write_file_atomically

class AtomicWrite : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = std::filesystem::temp_directory_path() /
               ("quatref_numbers_test_" + std::to_string(::getpid()) + "_" + info->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    static std::string read(const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(dir_)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    std::filesystem::path dir_;
};

TEST_F(AtomicWrite, CreatesAndReplacesContent) {
    const auto p = dir_ / "vectors.json";
    write_file_atomically(p, "first version\n");
    EXPECT_EQ(read(p), "first version\n");
    EXPECT_EQ(entries(), std::vector<std::string>{"vectors.json"});

    write_file_atomically(p, "second\n");
    EXPECT_EQ(read(p), "second\n");
    EXPECT_EQ(entries(), std::vector<std::string>{"vectors.json"});

    const std::string binary("a\0b\xff\n", 5);
    write_file_atomically(p, binary);
    EXPECT_EQ(read(p), binary);

    write_file_atomically(p, "");
    EXPECT_TRUE(std::filesystem::exists(p));
    EXPECT_EQ(std::filesystem::file_size(p), 0u);

    std::string big(3'000'000, 'x');
    for (std::size_t i = 0; i < big.size(); i += 4099) big[i] = static_cast<char>('a' + i % 26);
    write_file_atomically(p, big);
    EXPECT_EQ(read(p), big);
    EXPECT_EQ(entries(), std::vector<std::string>{"vectors.json"});
}

TEST_F(AtomicWrite, MissingDirectoryFailsCleanly) {
    const auto p = dir_ / "no_such_dir" / "vectors.json";
    try {
        write_file_atomically(p, "content");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(p.string()), std::string::npos) << what;
        EXPECT_NE(what.find(std::generic_category().message(ENOENT)), std::string::npos) << what;
    }
    EXPECT_FALSE(std::filesystem::exists(dir_ / "no_such_dir"));
    EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicWrite, FailedRenameLeavesTargetAndNoTemporary) {
    // The target is a non-empty directory: the temporary is written, the rename fails.
    const auto p = dir_ / "target";
    std::filesystem::create_directory(p);
    {
        std::ofstream(p / "inside") << "keep";
    }
    EXPECT_THROW(write_file_atomically(p, "content"), std::runtime_error);
    EXPECT_TRUE(std::filesystem::is_directory(p));
    EXPECT_EQ(read(p / "inside"), "keep");
    EXPECT_EQ(entries(), std::vector<std::string>{"target"});
}

// ------------------------------------------------------------------- ulp_of

TEST(UlpOf, Boundaries) {
    EXPECT_EQ(ulp_of(1.0), std::ldexp(1.0, -52));
    EXPECT_EQ(ulp_of(-1.0), std::ldexp(1.0, -52));
    EXPECT_EQ(ulp_of(std::nextafter(1.0, 0.0)), std::ldexp(1.0, -53));
    EXPECT_EQ(ulp_of(2.0), std::ldexp(1.0, -51));
    EXPECT_EQ(ulp_of(std::nextafter(2.0, 0.0)), std::ldexp(1.0, -52));
    EXPECT_EQ(ulp_of(1.5), std::ldexp(1.0, -52));
    EXPECT_EQ(ulp_of(0.1), std::ldexp(1.0, -56));
    EXPECT_EQ(ulp_of(0.0), std::ldexp(1.0, -1074));
    EXPECT_EQ(ulp_of(-0.0), std::ldexp(1.0, -1074));
    EXPECT_EQ(ulp_of(from_bits(1)), std::ldexp(1.0, -1074));
    EXPECT_EQ(ulp_of(from_bits(0x000fffffffffffffull)), std::ldexp(1.0, -1074));
    EXPECT_EQ(ulp_of(DBL_MIN), std::ldexp(1.0, -1074));
    EXPECT_EQ(ulp_of(2 * DBL_MIN), std::ldexp(1.0, -1073));
    EXPECT_EQ(ulp_of(std::ldexp(1.0, -1000)), std::ldexp(1.0, -1052));
    EXPECT_EQ(ulp_of(std::ldexp(1.0, 1000)), std::ldexp(1.0, 948));
    EXPECT_EQ(ulp_of(DBL_MAX), std::ldexp(1.0, 971));
    EXPECT_EQ(ulp_of(-DBL_MAX), std::ldexp(1.0, 971));
    EXPECT_EQ(ulp_of(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isnan(ulp_of(std::numeric_limits<double>::quiet_NaN())));
}

// For every finite x below DBL_MAX the spacing just above |x| is ulp_of(x).
TEST(UlpOf, SpacingOfRandomDoubles) {
    splitmix64 rng{quatref::test::test_seed()};
    for (int i = 0; i < 100000; ++i) {
        const double x = from_bits(rng());
        if (!std::isfinite(x) || std::fabs(x) == DBL_MAX) continue;
        const double a = std::fabs(x);
        ASSERT_EQ(ulp_of(x), std::nextafter(a, std::numeric_limits<double>::infinity()) - a) << format_hex(x);
    }
}

}  // namespace

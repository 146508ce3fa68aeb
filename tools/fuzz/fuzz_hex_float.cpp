// libFuzzer harness: the hex-float parser (numbers.hpp, parse_hex). Any text
// is either refused with std::invalid_argument or read as a double, and a
// double read is
//  (1) text that glibc's strtod also reads to its end (a syntax check: what we
//      accept is a subset of C's hex-float syntax);
//  (2) the double MPFR rounds the same text to (the value oracle): the text is
//      read exactly (16,448 bits hold the digits of any input this harness
//      takes, the exponent range is MPFR's widest) and mpfr_get_d rounds it
//      once, to nearest-even, straight onto the binary64 grid, subnormals
//      included. glibc's strtod is *not* the value oracle: glibc 2.36 rounds
//      some hex subnormals twice (first to 53 bits, then to the subnormal
//      grid): "0x1.00000000000008p-1075" = (1 + 2^-53) 2^-1075, above half of
//      2^-1074, reads as 0 there (found by this harness in CI, stop 24; pinned
//      in tests/vectors_numbers_test.cpp);
//  (3) written back by format_hex to a text that parse_hex reads to the same
//      bits.
// Anything else aborts.
#include <quatref/vectors/numbers.hpp>

#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace {
constexpr std::size_t max_size = 4096;  // long enough for any digit-count effect

double mpfr_reads(const std::string& text) {
    static const bool widened = [] {
        mpfr_set_emin(mpfr_get_emin_min());
        mpfr_set_emax(mpfr_get_emax_max());
        return true;
    }();
    (void)widened;
    mpfr_t v;
    mpfr_init2(v, 4 * max_size + 64);  // every hex digit exactly, so one rounding only
    char* end = nullptr;
    mpfr_strtofr(v, text.c_str(), &end, 0, MPFR_RNDN);
    if (end != text.c_str() + text.size()) std::abort();  // MPFR stops where parse_hex read on
    const double d = mpfr_get_d(v, MPFR_RNDN);
    mpfr_clear(v);
    return d;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > max_size) return 0;
    const std::string text(reinterpret_cast<const char*>(data), size);
    double x = 0;
    try {
        x = quatref::vec::parse_hex(text);
    } catch (const std::invalid_argument&) {
        return 0;  // refused, as documented
    }
    if (text.find('\0') != std::string::npos) std::abort();  // an embedded NUL must never be read
    char* end = nullptr;
    const double c = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) std::abort();  // strtod stops early where parse_hex read on
    if (std::isnan(x) != std::isnan(c)) std::abort();
    if (!std::isnan(x)) {
        const double exact = mpfr_reads(text);
        if (std::memcmp(&x, &exact, sizeof x) != 0) std::abort();  // not the correctly rounded double
        const double back = quatref::vec::parse_hex(quatref::vec::format_hex(x));
        if (std::memcmp(&x, &back, sizeof x) != 0) std::abort();
    }
    return 0;
}

// libFuzzer harness: the hex-float parser (numbers.hpp, parse_hex). Any text
// is either refused with std::invalid_argument or read as a double, and a
// double read is (1) the one glibc's strtod reads from the same text (a
// differential check: both round correctly to nearest-even, so they must
// agree bit for bit, NaN with NaN), and (2) written back by format_hex to a
// text that parse_hex reads to the same bits. Anything else aborts.
#include <numbers.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 4096) return 0;  // long enough for any digit-count effect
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
        if (std::memcmp(&x, &c, sizeof x) != 0) std::abort();  // not the correctly rounded double
        const double back = quatref::vec::parse_hex(quatref::vec::format_hex(x));
        if (std::memcmp(&x, &back, sizeof x) != 0) std::abort();
    }
    return 0;
}

#include <quatref/properties/suite.hpp>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace quatref::prop {

namespace detail {
std::vector<law_result> run_on_reference_mpfr(const vec::convention_spec& c, const run_options& o);
std::vector<law_result> run_on_reference_bin(const vec::convention_spec& c, const run_options& o);
}  // namespace detail

run_options options_from_environment() {
    run_options o;
    if (const char* l = std::getenv("QUATREF_LEVEL"); l && *l) {
        const std::string s = l;
        if (s != "1" && s != "2") throw std::invalid_argument("QUATREF_LEVEL must be 1 or 2, not '" + s + "'");
        o.level = s == "2" ? 2 : 1;
        if (o.level == 2) o.seed = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
    }
    if (const char* s = std::getenv("QUATREF_PROPERTY_SEED"); s && *s) {
        char* end = nullptr;
        errno = 0;
        const unsigned long long v = std::strtoull(s, &end, 10);
        if (errno || *end || *s == '-') throw std::invalid_argument(std::string("QUATREF_PROPERTY_SEED must be a decimal integer, not '") + s + "'");
        o.seed = v;
    }
    // QUATREF_PROPERTY_CASES=N: N cases per law before the cost divisor (the
    // sanitizer stage of .ci/run runs the laws so, at a fraction of level 1).
    if (const char* s = std::getenv("QUATREF_PROPERTY_CASES"); s && *s) {
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(s, &end, 10);
        if (errno || *end || v < 1 || v > 100000000)
            throw std::invalid_argument(std::string("QUATREF_PROPERTY_CASES must be an integer from 1 to 10^8, not '") + s + "'");
        o.cases = static_cast<int>(v);
    }
    return o;
}

std::vector<law_result> run_on_reference(const std::string& backend, const vec::convention_spec& c, const run_options& o) {
    if (backend == "mpfr") return detail::run_on_reference_mpfr(c, o);
    if (backend == "cpp_bin_float") return detail::run_on_reference_bin(c, o);
    throw std::invalid_argument("unknown reference backend '" + backend + "' (mpfr, cpp_bin_float)");
}

bool all_passed(const std::vector<law_result>& r) {
    for (const auto& x : r)
        if (x.st == law_result::status::failed) return false;
    return true;
}

std::string report(const std::string& subject, const std::vector<law_result>& r) {
    std::ostringstream os;
    int passed = 0, failed = 0, skipped = 0;
    for (const auto& x : r) {
        const char* st = x.st == law_result::status::passed ? "passed" : x.st == law_result::status::failed ? "FAILED" : "skipped";
        os << std::left << std::setw(40) << x.name << std::setw(9) << st << std::right << std::setw(7) << x.cases << " cases";
        if (x.st == law_result::status::skipped) os << "  (" << x.message << ")";
        os << "\n";
        (x.st == law_result::status::passed ? passed : x.st == law_result::status::failed ? failed : skipped)++;
    }
    for (const auto& x : r)
        if (x.st == law_result::status::failed) os << "\n" << subject << " / " << x.name << ":\n" << x.message << "\n";
    os << subject << ": " << passed << " laws passed, " << failed << " failed, " << skipped << " skipped\n";
    return os.str();
}

}  // namespace quatref::prop

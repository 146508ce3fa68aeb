// quatref — command line. For now: `quatref selftest`, the reference's
// self-verification report. Exit status: 0 all checks passed, 1 a check
// failed, 2 usage error.
#include <self_check.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

namespace {

constexpr const char* usage =
    "usage: quatref selftest [--seed N] [--cases N] [--verbose]\n"
    "  selftest   verify the high-precision reference against itself: identities on\n"
    "             two backends (MPFR, cpp_bin_float), exact rational cases, and the\n"
    "             agreement of the backends, each against a derived bound\n"
    "             (reference/VERIFICATION.md)\n"
    "  --seed N   seed of the random inputs (default 0x5eed20261213)\n"
    "  --cases N  random cases per check (default 200)\n"
    "  --verbose  print every check, not only the per-group summary and failures\n";

std::string fmt_value(const quatref::verify::check& c, double x) {
    char buf[32];
    if (c.unit == "exact") return x == 0 ? "equal" : "DIFFER";
    std::snprintf(buf, sizeof buf, c.unit == "digits" ? "%.1f" : "%.3g", x);
    return buf;
}

int selftest(int argc, char** argv) {
    quatref::verify::options opt;
    bool verbose = false;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> const char* {
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        if (a == "--seed") opt.seed = std::strtoull(value(), nullptr, 0);
        else if (a == "--cases") opt.cases = std::atoi(value());
        else if (a == "--verbose" || a == "-v") verbose = true;
        else throw std::invalid_argument("unknown option " + a);
    }
    if (opt.cases <= 0) throw std::invalid_argument("--cases must be positive");

    std::printf("quatref reference self-verification\n");
    std::printf("backends: %s\n", quatref::verify::backend_description().c_str());
    std::printf("seed 0x%016llx, %d random cases per check; bounds derived in reference/VERIFICATION.md\n\n",
                static_cast<unsigned long long>(opt.seed), opt.cases);
    const auto rows = quatref::verify::run_self_check(opt);

    int failed = 0;
    std::printf("%-11s %-46s %-11s %-19s %6s %9s %9s  %s\n", "group", "check", "eqs", "backend", "cases", "worst",
                "bound", "unit");
    for (const auto& c : rows) {
        if (!c.passed()) ++failed;
        if (!verbose && c.passed() && c.group != "agreement") continue;
        std::printf("%-11s %-46s %-11s %-19s %6ld %9s %9s  %s%s\n", c.group.c_str(), c.name.c_str(),
                    c.equations.c_str(), c.backend.c_str(), c.cases, fmt_value(c, c.worst).c_str(),
                    fmt_value(c, c.bound).c_str(), c.unit.c_str(), c.passed() ? "" : "  FAILED");
    }
    if (!verbose) {
        std::printf("\nper group (all rows: --verbose):\n");
        std::string last;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const std::string key = rows[i].group + " / " + rows[i].backend;
            if (key == last) continue;
            last = key;
            int n = 0, ok = 0;
            double worst_frac = 0;  // worst / bound over the group's toleranced rows
            for (std::size_t j = i; j < rows.size() && rows[j].group + " / " + rows[j].backend == key; ++j) {
                ++n;
                ok += rows[j].passed();
                if (rows[j].bound > 0 && rows[j].unit != "digits")
                    worst_frac = std::max(worst_frac, rows[j].worst / rows[j].bound);
            }
            std::printf("  %-36s %3d/%-3d passed   worst residual %5.1f%% of its bound\n", key.c_str(), ok, n,
                        100 * worst_frac);
        }
    }
    int ops = 0;
    double min_digits = 1e9, max_ulps = 0;
    for (const auto& c : rows) {
        if (c.unit == "digits") ++ops, min_digits = std::min(min_digits, c.worst);
        if (c.unit == "ulp") max_ulps = std::max(max_ulps, c.worst);
    }
    std::printf("\nbackends agree on all %d operations to at least %.1f digits (floor 50); "
                "cpp_bin_float's elementary functions within %.1f ulps of MPFR\n",
                ops, min_digits, max_ulps);
    std::printf("%zu checks: %zu passed, %d failed\n", rows.size(), rows.size() - failed, failed);
    return failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(usage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    try {
        if (!std::strcmp(argv[1], "selftest")) return selftest(argc - 2, argv + 2);
        std::fprintf(stderr, "quatref: unknown command '%s'\n%s", argv[1], usage);
        return 2;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "quatref: %s\n%s", e.what(), usage);
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "quatref: error: %s\n", e.what());
        return 1;
    }
}

// `quatref selftest`: the reference's self-verification report.
#include "cli.hpp"

#include <self_check.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace quatref::cli {

namespace {
std::string fmt_value(const quatref::verify::check& c, double x) {
    char buf[32];
    if (c.unit == "exact") return x == 0 ? "equal" : "DIFFER";
    std::snprintf(buf, sizeof buf, c.unit == "digits" ? "%.1f" : "%.3g", x);
    return buf;
}

}  // namespace

int cmd_selftest(int argc, char** argv) {
    quatref::verify::options opt;
    bool verbose = false;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seed") opt.seed = parse_u64(a, option_value(argc, argv, i));
        else if (a == "--cases") opt.cases = static_cast<int>(parse_long(a, option_value(argc, argv, i)));
        else if (a == "--verbose" || a == "-v") verbose = true;
        else throw usage_error("unknown option " + a);
    }
    if (opt.cases <= 0) throw usage_error("--cases must be positive");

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


}  // namespace quatref::cli

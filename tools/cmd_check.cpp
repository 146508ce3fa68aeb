// `quatref check`: the conformance gate (vectors/README.md).
#include "cli.hpp"
#include "audit/fingerprint.hpp"

#include <quatref/vectors/baseline.hpp>
#include <quatref/vectors/check.hpp>
#include <quatref/vectors/exec_subject.hpp>
#include <quatref/vectors/numbers.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace quatref::cli {

long compare_with_baseline_file(const vec::check_report& r, const std::string& path, const std::string& indent,
                                std::string& text) {
    vec::baseline_comparison c;
    try {
        c = vec::compare_with_baseline(r, vec::read_baseline_file(path));
    } catch (const vec::baseline_error& e) {
        text += indent + "bad baseline: " + e.what() + "\n";
        return -1;
    }
    for (const auto& line : c.regressions) text += indent + "regression: " + line + "\n";
    auto plural = [](std::size_t n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); };
    text += indent + "baseline " + path + ": " + std::to_string(c.compared) + " cells compared, " +
            plural(c.regressions.size(), "regression") + ", " + plural(c.improvements.size(), "improvement") +
            (c.improvements.empty() ? "" : " (to tighten, re-record on every platform it must hold on)") + ", " +
            plural(c.new_cells.size(), "new cell") + "\n";
    return static_cast<long>(c.regressions.size());
}

int cmd_check(int argc, char** argv) {
    subject_options so;
    std::string json_out, junit_out, baseline_in, baseline_out, baseline_widen;
    std::filesystem::path vectors = default_vectors_dir();
    bool all_flags = false, quiet = false, probe_convention = true;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (so.parse(argc, argv, i)) continue;
        if (a == "--vectors") vectors = option_value(argc, argv, i);
        else if (a == "--json") json_out = option_value(argc, argv, i);
        else if (a == "--junit") junit_out = option_value(argc, argv, i);
        else if (a == "--baseline") baseline_in = option_value(argc, argv, i);
        else if (a == "--write-baseline") baseline_out = option_value(argc, argv, i);
        else if (a == "--widen-baseline") baseline_widen = option_value(argc, argv, i);
        else if (a == "--all-flags") all_flags = true;
        else if (a == "--quiet") quiet = true;
        else if (a == "--no-probe") probe_convention = false;
        else throw usage_error("unknown option " + a);
    }
    so.require_one("check");
    std::unique_ptr<vec::subject> s;
    try {
        s = so.make();
    } catch (const usage_error&) {
        throw;
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "quatref check: %s\n", e.what());
        return 2;
    }
    // The declared convention, probed first (the audit's fingerprint): a wrong
    // declaration would fail hundreds of tests for one reason, so it is named
    // in one line instead, and nothing is judged (exit 2).
    // The probe talks to instances of its own, so that a subject that breaks
    // on a probe keeps its restarts for the check.
    if (probe_convention) {
        std::unique_ptr<vec::subject> probed, raw;
        try {
            probed = so.make();
            raw = so.make_raw();
        } catch (const std::runtime_error& e) {
            std::fprintf(stderr, "quatref check: %s\n", e.what());
            return 2;
        }
        const auto fp = audit::probe(*probed, raw.get(), probed->convention());
        if (!fp.contradictions.empty()) {
            std::string why;
            for (const auto& c : fp.contradictions) why += (why.empty() ? "" : "; ") + c;
            std::fprintf(stderr, "quatref check: the subject's answers contradict its declared convention %s: %s "
                                 "(`quatref audit` shows the evidence; --no-probe checks it as declared)\n",
                         s->convention().str().c_str(), why.c_str());
            return 2;
        }
    }
    vec::check_report rep;
    try {
        rep = vec::run_check(*s, vec::vector_files(vectors));
    } catch (const vec::vector_file_error& e) {
        std::fprintf(stderr, "quatref check: bad vector file: %s\n", e.what());
        return 2;
    }
    // A check that read no test of the subject's convention would pass vacuously:
    // it is an input error instead (the wrong --vectors, or the wrong --convention).
    long matched = 0;
    for (const auto& [key, cells] : rep.cells) matched += cells.at("*").run + cells.at("*").not_available;
    if (matched == 0) {
        std::fprintf(stderr, "quatref check: %s: no test of convention %s among %ld tests: nothing was checked\n",
                     vectors.string().c_str(), rep.convention.str().c_str(), rep.tests_seen);
        return 2;
    }
    if (!quiet) std::fputs(vec::report_text(rep, all_flags).c_str(), stdout);
    if (!json_out.empty()) vec::write_file_atomically(json_out, vec::report_json(rep));
    if (!junit_out.empty()) vec::write_file_atomically(junit_out, vec::report_junit(rep));
    if (rep.failed() > 0 && !quiet) {
        std::printf("\nfirst failures:\n");
        for (std::size_t i = 0; i < rep.failures.size() && i < 20; ++i) {
            const auto& f = rep.failures[i];
            std::printf("  %s %s: %s\n    input %s\n", std::filesystem::path(f.file).filename().c_str(), f.id.c_str(),
                        f.what.c_str(), f.inputs.c_str());
        }
    }
    // A contract that leaves an operation almost no test would pass it vacuously.
    if (const auto thin = rep.thin_under_contract(); !thin.empty()) {
        std::string list;
        for (const auto& t : thin) list += (list.empty() ? "" : ", ") + t;
        std::fprintf(stderr, "quatref check: the contract %s leaves fewer than %ld in-contract tests for: %s\n",
                     rep.contract.str().c_str(), vec::minimum_in_contract_tests, list.c_str());
        return 2;
    }
    // An operation the subject answers with no test for its convention would
    // pass unchecked: an input error (the vectors lack a group), exit 2.
    std::string untested;
    for (const auto& c : rep.coverage())
        if (c.state == vec::coverage_state::no_tests) untested += (untested.empty() ? "" : ", ") + c.operation;
    if (!untested.empty()) {
        std::fprintf(stderr, "quatref check: no tests for this convention (%s) among these vectors, though the subject answers: %s\n",
                     rep.convention.str().c_str(), untested.c_str());
        return 2;
    }
    // A subject that crashed, hung or answered garbage is not a verdict on its
    // numbers: the check went on (restarting it) and reported every test, but
    // the run is an error of the subject's harness, exit 2.
    if (rep.broken > 0) {
        std::fprintf(stderr, "quatref check: the subject broke the protocol on %ld test%s (restarted each time); first: %s\n",
                     rep.broken, rep.broken == 1 ? "" : "s", rep.first_broken.c_str());
        return 2;
    }
    // A baseline: what this subject achieved before; any cell that got worse
    // fails the run, even under the budget (vectors/README.md, "Baselines").
    long regressions = 0;
    if (!baseline_in.empty()) {
        std::string text;
        regressions = compare_with_baseline_file(rep, baseline_in, "", text);
        std::fputs(text.c_str(), regressions < 0 ? stderr : stdout);
        if (regressions < 0) return 2;
    }
    if (!baseline_out.empty()) {
        vec::write_file_atomically(baseline_out, vec::baseline_text(vec::baseline_of(rep)));
        if (!quiet) std::printf("baseline written to %s\n", baseline_out.c_str());
    }
    // --widen-baseline: the loosest of the file and this run (a second platform,
    // whose C library rounds some functions differently); a new file as written.
    if (!baseline_widen.empty()) {
        vec::baseline b = vec::baseline_of(rep);
        try {
            if (std::filesystem::exists(baseline_widen)) b = vec::loosest(vec::read_baseline_file(baseline_widen), b);
        } catch (const vec::baseline_error& e) {
            std::fprintf(stderr, "quatref check: bad baseline: %s\n", e.what());
            return 2;
        }
        vec::write_file_atomically(baseline_widen, vec::baseline_text(b));
        if (!quiet) std::printf("baseline widened in %s\n", baseline_widen.c_str());
    }
    return rep.failed() > 0 || regressions > 0 ? 1 : 0;
}

}  // namespace quatref::cli

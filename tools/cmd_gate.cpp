// `quatref gate`: the main job. Verifies the reference (a short selftest),
// then runs the conformance check of every built-in subject on the committed
// vectors and holds each to its expectation (vectors/expectations.cpp): the
// reference at double and the textbook subject must fail exactly where their
// formulas are known to break, and the Python example adapter (the text
// protocol) must pass every operation it implements, and our own
// implementations (fast, fast-accurate, fast-batch) must do no worse than their
// committed baselines (impl/baselines/, vectors/include/quatref/vectors/baseline.hpp); then the laws of
// properties/ on the reference at 200 bits and on the implementations that
// must satisfy every one (fast, fast-accurate, fast-batch, reference-double).
#include "cli.hpp"

#include "audit/audit.hpp"

#include <builtin_adapters.hpp>
#include <quatref/vectors/check.hpp>
#include <quatref/vectors/exec_subject.hpp>
#include <quatref/vectors/expectations.hpp>
#include <quatref/properties/suite.hpp>
#include <self_check.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

namespace quatref::cli {

namespace {

std::string failing_flags(const vec::check_report& r) {
    std::map<std::string, long> n;
    for (const auto& f : r.failures)
        for (const auto& fl : f.flags) {
            // count a failure under its specific flags; the generic ones only when alone
            const bool generic = fl == "Random" || fl == "Structured" || fl == "NonUnit";
            const bool has_specific = std::any_of(f.flags.begin(), f.flags.end(), [](const std::string& x) {
                return x != "Random" && x != "Structured" && x != "NonUnit";
            });
            if (!generic || !has_specific) ++n[fl];
        }
    std::string s;
    for (const auto& [fl, k] : n) s += (s.empty() ? "" : ", ") + fl + " " + std::to_string(k);
    return s.empty() ? "none" : s;
}

}  // namespace

namespace {

/// Where the gate writes its audit report: <build>/audit for a tool in a
/// build tree (the tool is <build>/tools/quatref), else a folder under the
/// temporary directory.
std::filesystem::path default_audit_out() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec && std::filesystem::exists(exe.parent_path().parent_path() / "CMakeCache.txt", ec))
        return exe.parent_path().parent_path() / "audit";
    return std::filesystem::temp_directory_path() / ("quatref-gate-audit-" + std::to_string(::getpid()));
}

/// The committed baseline of a built-in subject held to one (our own
/// implementations; fast-batch per ISA, whose kernels round differently), or "".
std::string baseline_path(const std::string& subject) {
    const std::filesystem::path dir = std::filesystem::path(QUATREF_SOURCE_DIR) / "impl" / "baselines";
    if (subject == "fast" || subject == "fast-accurate") return (dir / (subject + ".tsv")).string();
    if (subject == "fast-batch") return (dir / ("fast-batch-" + vec::fast_batch_isa() + ".tsv")).string();
    return "";
}

}  // namespace

int cmd_gate(int argc, char** argv) {
    std::filesystem::path vectors = default_vectors_dir(), audit_out = default_audit_out();
    bool audit = true;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--vectors") vectors = option_value(argc, argv, i);
        else if (a == "--audit-out") audit_out = option_value(argc, argv, i);
        else if (a == "--no-audit") audit = false;
        else throw usage_error("unknown option " + a);
    }
    bool ok = true;
    if (const char* m = std::getenv("QUATREF_MUTANT"); m != nullptr && *m != '\0')
        std::printf("QUATREF_MUTANT=%s: a built-in subject is broken on purpose (tools/subjects/mutants.cpp)\n\n", m);

    verify::options so;
    so.cases = 50;
    const auto rows = verify::run_self_check(so);
    long passed = 0;
    for (const auto& c : rows) passed += c.passed();
    std::printf("reference self-verification: %ld/%zu checks passed (tools/quatref selftest for the table)\n", passed,
                rows.size());
    ok &= passed == static_cast<long>(rows.size());

    const auto files = vec::vector_files(vectors);
    std::printf("vectors: %zu files in %s\n\n", files.size(), vectors.string().c_str());
    std::printf("%-18s %6s %6s %6s %5s  %-12s %s\n", "subject", "run", "pass", "fail", "n/a", "verdict", "failing flags");
    auto line = [&](const std::string& name, const vec::check_report& r, bool good, const std::string& why) {
        long na = 0;
        for (const auto& [k, cells] : r.cells) na += cells.at("*").not_available;
        std::printf("%-18s %6ld %6ld %6ld %5ld  %-12s %s\n", name.c_str(), r.run(), r.run() - r.failed(), r.failed(), na,
                    good ? "as expected" : "UNEXPECTED", failing_flags(r).c_str());
        std::printf("%-18s   %s\n", "", why.c_str());
        ok &= good;
    };
    for (const auto& e : vec::builtin_expectations()) {
        auto s = vec::make_builtin_subject(e.subject);
        const vec::check_report r = vec::run_check(*s, files);
        const vec::verdict v = vec::judge(e, r);
        // Our own implementations are also held to what they achieved before
        // (impl/baselines/): a regression under the budget fails the gate too.
        std::string baseline_text;
        long regressions = 0;
        if (const std::string b = baseline_path(e.subject); !b.empty())
            regressions = compare_with_baseline_file(r, b, std::string(21, ' '), baseline_text);
        line(e.subject, r, v.as_expected && regressions == 0, e.why);
        for (std::size_t i = 0; i < v.unexpected.size() && i < 5; ++i)
            std::printf("%-18s   unexpected: %s %s\n", "", v.unexpected[i].id.c_str(), v.unexpected[i].what.c_str());
        std::fputs(baseline_text.c_str(), stdout);
    }
    const std::string py = "/usr/bin/python3";
    const std::string adapter = std::string(QUATREF_SOURCE_DIR) + "/tools/adapters/python_example.py";
    if (access(py.c_str(), X_OK) == 0) {
        vec::exec_options eo;
        eo.command = py + " '" + adapter + "'";
        auto s = vec::make_exec_subject(eo);
        const vec::check_report r = vec::run_check(*s, files);
        line("python-example", r, r.failed() == 0, "tools/adapters/python_example.py over tools/PROTOCOL.md: must pass all it implements");
    } else {
        std::printf("python-example     skipped: %s not found\n", py.c_str());
    }
    // The laws of properties/ (level 1, seed 1) on the implementations that must
    // satisfy all of them, and on the reference at 200 bits.
    std::printf("\n%-18s %6s %6s %6s %7s  %s\n", "laws (level 1)", "laws", "held", "failed", "skipped", "verdict");
    auto law_line = [&](const std::string& name, const std::vector<prop::law_result>& r, bool skips_ok) {
        long held = 0, failed = 0, skipped = 0;
        std::string failing;
        for (const auto& x : r) {
            if (x.st == prop::law_result::status::passed) ++held;
            if (x.st == prop::law_result::status::failed) ++failed, failing += " " + x.name;
            if (x.st == prop::law_result::status::skipped) ++skipped;
        }
        const bool good = failed == 0 && (skips_ok || skipped == 0) && held > 0;
        std::printf("%-18s %6zu %6ld %6ld %7ld  %s%s\n", name.c_str(), r.size(), held, failed, skipped,
                    good ? "as expected" : "UNEXPECTED", failing.c_str());
        ok &= good;
    };
    const prop::run_options lo;
    law_line("reference-mpfr", prop::run_on_reference("mpfr", {}, lo), false);
    for (const char* name : {"fast", "fast-accurate", "reference-double"}) {
        auto s = vec::make_builtin_subject(name);
        law_line(name, prop::run_on_subject(*s, lo), false);
    }
    {
        auto s = vec::make_builtin_subject("fast-batch");
        law_line("fast-batch", prop::run_on_subject(*s, lo), true);  // laws of operations it lacks skip
    }
    // The audit of every third-party library this build reaches: its report is
    // information (the libraries' failures are its content); the gate holds only
    // the recorded findings to still reproduce (tools/audit/FINDINGS.md).
    if (audit) {
        audit::audit_options ao;
        ao.vectors = vectors;
        ao.findings_dir = std::filesystem::path(QUATREF_SOURCE_DIR) / "tools" / "audit" / "findings";
        std::vector<audit::library> todo;
        std::string skipped;
        for (const auto& l : audit::known_libraries(QUATREF_SOURCE_DIR))
            if (l.unavailable.empty()) todo.push_back(l);
            else skipped += "  " + l.name + ": " + l.unavailable + "\n";
        std::printf("\naudit of %zu libraries: quatref::fast and the third-party ones (quatref audit --all; report in %s)\n", todo.size(), audit_out.c_str());
        std::fflush(stdout);
        const audit_run r = run_audits(todo, ao, audit_out.string());
        if (!skipped.empty()) std::printf("not available here:\n%s", skipped.c_str());
        // In CI (CI=true) every library tools/bootstrap installs must be there:
        // one that is not would silently drop its audit (issue 17).
        if (const char* ci = std::getenv("CI"); !skipped.empty() && ci != nullptr && std::string(ci) == "true") {
            std::printf("audit: UNEXPECTED: CI=true and libraries are not available (tools/bootstrap installs them all)\n");
            ok = false;
        }
        const bool good = r.status == 0 && r.unconfirmed == 0;
        std::printf("audit: %s\n", good ? "every recorded finding reproduced" : r.status ? "FAILED to run" : "UNEXPECTED: recorded findings did not reproduce");
        ok &= good;
    }
    std::printf("\ngate: %s\n", ok ? "PASSED" : "FAILED");
    return ok ? 0 : 1;
}

}  // namespace quatref::cli

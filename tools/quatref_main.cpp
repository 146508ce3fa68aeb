// quatref — command line. Exit status: 0 success, 1 a check or conformance
// failure, 2 a usage or input error.
#include "cli.hpp"

#include <quatref/vectors/generate.hpp>
#include <quatref/vectors/subject.hpp>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {

constexpr const char* usage =
    "usage: quatref <command> [options]\n"
    "\n"
    "  gate [--vectors PATH] [--audit-out DIR] [--no-audit]\n"
    "      the main job: a short reference selftest, then every built-in subject\n"
    "      checked on the vectors and held to its expected result (vectors/README.md),\n"
    "      and the laws of properties/ on the reference and on quatref::fast;\n"
    "      then the audit of every third-party library this build reaches (the\n"
    "      report goes to DIR, default <build>/audit), whose recorded findings\n"
    "      must all still reproduce\n"
    "\n"
    "  selftest [--seed N] [--cases N] [--verbose]\n"
    "      verify the high-precision reference against itself: identities on two\n"
    "      backends (MPFR, cpp_bin_float), exact rational cases, and the agreement\n"
    "      of the backends, each against a derived bound (reference/VERIFICATION.md)\n"
    "\n"
    "  gen [--level 1|2] [--out DIR] [--seed N] [--count N] [--shard I/N]\n"
    "      [--family NAME]... [--commit SHA] [--precision binary64|binary32|all]\n"
    "      generate certified golden vectors (vectors/README.md): level 1 is the\n"
    "      committed set (default --out vectors; binary64 and binary32 groups),\n"
    "      level 2 bulk (binary64 unless --precision; --count random cases per\n"
    "      operation, --shard I/N keeps every N-th case from the I-th)\n"
    "\n"
    "  check (--impl NAME | --exec 'COMMAND' [--convention SPEC] [--timeout S]) [--contract SPEC]\n"
    "        [--vectors PATH] [--json FILE] [--junit FILE] [--all-flags] [--quiet]\n"
    "        [--baseline FILE] [--write-baseline FILE] [--widen-baseline FILE] [--no-probe]\n"
    "      run a subject on the vectors (default: the committed level-1 set) and\n"
    "      report, per operation and flag, tests run, passed and failed and the\n"
    "      worst, median and 99th-percentile error against the budget, and the share\n"
    "      of output components that are correctly rounded. --baseline: also fail\n"
    "      where any of those is worse than the recorded run (one line per\n"
    "      regression; --write-baseline records one, --widen-baseline keeps the\n"
    "      loosest of a file and this run, for a second platform). Exit 0: all within\n"
    "      budget; 1: a conformance failure or a regression; 2: a usage,\n"
    "      vector-file or baseline-file error, a subject that broke the\n"
    "      protocol (crashed, hung, answered garbage), answers that contradict the\n"
    "      declared convention (probed first, as the audit does; --no-probe skips\n"
    "      it), or an operation the subject answers with no test for its\n"
    "      convention. Every operation of the files is reported as checked (n\n"
    "      tests), lacked by the subject, or without tests for its convention;\n"
    "      tests of Shuster, passive or scalar-last subjects are derived exactly\n"
    "      from the canonical ones where no group is stated in their convention.\n"
    "      --contract unit[:K],finite,moderate: the inputs the subject promises to\n"
    "      handle (unit quaternions within K u, no NaN/inf, magnitudes in\n"
    "      [2^-64, 2^64]); tests outside are run and reported apart, not judged;\n"
    "      a contract leaving an operation fewer than 20 tests is exit 2.\n"
    "      Built-in subjects: {subjects}.\n"
    "      --exec runs any program that speaks tools/PROTOCOL.md; SPEC e.g.\n"
    "      hamilton,active,scalar_last (add binary32 for a float implementation)\n"
    "\n"
    "  props (--impl NAME | --exec 'COMMAND' [--timeout S]) [--convention SPEC]\n"
    "        [--level 1|2] [--seed N] [--cases N] [--law NAME]... | props --list\n"
    "      run the laws of properties/ (associativity, double cover, Shepperd,\n"
    "      kinematics...) on a subject, or on the reference (--impl reference-mpfr,\n"
    "      reference-cpp_bin_float, in --convention SPEC), each law's tolerance\n"
    "      derived from the operations' budgets (properties/README.md). Level 1:\n"
    "      100 cases per law, seed 1; level 2: 10000, a fresh seed. A failure\n"
    "      prints the minimal counterexample in hex and the seed to replay it.\n"
    "      Exit 0: every law held; 1: a law failed; 2: a usage error.\n"
    "\n"
    "  audit (--lib NAME [--lib NAME]... | --exec 'COMMAND' [--convention SPEC] | --all\n"
    "        | --list)\n"
    "        [--out DIR] [--vectors PATH] [--level 1|2 [--count N] [--seed N]] [--shrink]\n"
    "        [--timeout S]\n"
    "        | audit --render REPORT.json [--out DIR]\n"
    "      audit third-party libraries (tools/audit/README.md): probe each one's\n"
    "      conventions, check it on the vectors of the probed convention, run the\n"
    "      laws, reproduce its recorded findings (tools/audit/findings/), and write\n"
    "      DIR/audit.json, audit.md and audit.html (default DIR quatref-audit).\n"
    "      --level 2 streams N (default 10^6) random level-2 cases per operation\n"
    "      in each library's probed convention, shard by shard (the libraries of\n"
    "      one convention share each shard), with the laws at level 2; --shrink (implied by --level 2) shrinks each operation's failures to\n"
    "      minimal inputs. --list names the libraries this build can reach;\n"
    "      --render draws a stored report's Markdown and HTML again. Exit 0: the\n"
    "      report is written (library failures are its content); 1: a recorded\n"
    "      finding no longer reproduces; 2: a usage error or a library that\n"
    "      cannot start.\n"
    "\n"
    "  --version\n"
    "      the tool's version, the vector format's, the generator's, the audit\n"
    "      report's and the subject protocol's\n";

/// The usage text with the built-in subjects of this build (eigen and glm
/// only where those libraries were found).
std::string usage_text() {
    std::string names;
    for (const auto& n : quatref::vec::builtin_subject_names()) names += (names.empty() ? "" : ", ") + n;
    std::string text = usage;
    const std::string slot = "{subjects}";
    text.replace(text.find(slot), slot.size(), names);
    return text;
}

/// One command's block of the usage text (from "  NAME " to the next blank
/// line), for `quatref NAME --help`; empty for an unknown command.
std::string command_help(const std::string& cmd) {
    const std::string text = usage_text(), start = "\n  " + cmd + " ";
    const auto at = text.find(start);
    if (at == std::string::npos) return "";
    const auto end = text.find("\n\n", at + 1);
    const std::size_t from = at + 3;  // past "\n  "
    return "usage: quatref " + text.substr(from, (end == std::string::npos ? text.size() : end) - from) + "\n";
}

std::string version_text() {
    return std::string("quatref ") + QUATREF_VERSION_STRING + " (vector format " + std::to_string(quatref::vec::format_version) +
           ", generator " + quatref::vec::generator_version + ", audit report quatref-audit/1, subject protocol 1)\n";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(usage_text().c_str(), argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string cmd = argv[1];
    if (cmd == "--version" || cmd == "version") {
        std::fputs(version_text().c_str(), stdout);
        return 0;
    }
    for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            const std::string h = command_help(cmd);
            if (h.empty()) break;  // an unknown command: reported below
            std::fputs(h.c_str(), stdout);
            return 0;
        }
    try {
        if (cmd == "selftest") return quatref::cli::cmd_selftest(argc - 2, argv + 2);
        if (cmd == "gen") return quatref::cli::cmd_gen(argc - 2, argv + 2);
        if (cmd == "check") return quatref::cli::cmd_check(argc - 2, argv + 2);
        if (cmd == "gate") return quatref::cli::cmd_gate(argc - 2, argv + 2);
        if (cmd == "props") return quatref::cli::cmd_props(argc - 2, argv + 2);
        if (cmd == "audit") return quatref::cli::cmd_audit(argc - 2, argv + 2);
        std::fprintf(stderr, "quatref: unknown command '%s' (quatref --help lists them)\n", cmd.c_str());
        return 2;
    } catch (const quatref::cli::usage_error& e) {
        // One line (a CI log shows the reason, not a page of usage); the usage is a --help away.
        std::fprintf(stderr, "quatref %s: %s (quatref %s --help)\n", cmd.c_str(), e.what(), cmd.c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "quatref %s: error: %s\n", cmd.c_str(), e.what());
        return 2;
    }
}

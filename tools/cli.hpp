// quatref command line — the subcommands. Each returns the process exit
// status: 0 success, 1 a check or conformance failure, 2 a usage or input
// error; a usage error is reported by throwing usage_error.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace quatref::vec {
class subject;
struct check_report;
}
namespace quatref::audit {
struct library;
struct audit_options;
}

namespace quatref::cli {

struct usage_error : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// Reads option i's value (argv[i + 1]), advancing i; usage_error if missing.
const char* option_value(int argc, char** argv, int& i);
std::uint64_t parse_u64(const std::string& option, const std::string& text);
long parse_long(const std::string& option, const std::string& text);

/// The subject options that check and props share: --impl NAME, --exec 'CMD',
/// --convention SPEC, --timeout S.
struct subject_options {
    std::string impl, exec, convention;
    std::string contract;  ///< --contract SPEC: the inputs the subject promises to handle (overrides its own)
    double timeout = 10;
    /// Consumes argv[i] (and its value) when it is one of the five; false otherwise.
    bool parse(int argc, char** argv, int& i);
    /// Exactly one of --impl and --exec, or usage_error (naming the built-in subjects).
    void require_one(const char* command) const;
    /// The subject; usage_error for an unknown name or convention, std::runtime_error
    /// when a protocol subject cannot be started.
    std::unique_ptr<vec::subject> make() const;
    /// The same without --contract: the subject as it declares itself.
    std::unique_ptr<vec::subject> make_declared() const;
    /// For --exec: the same program with quaternions passed on unreordered
    /// (declared scalar first), on which the storage order is probed; null for --impl.
    std::unique_ptr<vec::subject> make_raw() const;
};

/// The vectors `check` and `gate` read by default: the installed level-1 set
/// beside an installed tool (<prefix>/share/quatref/vectors, found from
/// /proc/self/exe), else the source tree's vectors/.
std::string default_vectors_dir();

/// The audits of `quatref audit` (tools/cmd_audit.cpp), for the gate too:
/// writes out/audit.{json,md,html} and one summary line per library to
/// stdout. status 2: a library could not start or a file is malformed
/// (reported on stderr); unconfirmed: recorded findings that did not reproduce.
struct audit_run {
    int status = 0;
    long unconfirmed = 0;
};
audit_run run_audits(const std::vector<audit::library>& todo, const audit::audit_options& o, const std::string& out);

/// Compares a check with the baseline file `path` (vectors/include/quatref/vectors/baseline.hpp)
/// and appends to `text` one line per regression, each prefixed by `indent`,
/// then a summary line. Returns the number of regressions, or -1 when the file
/// cannot be read or is not this subject's (said in `text`).
long compare_with_baseline_file(const quatref::vec::check_report& r, const std::string& path, const std::string& indent,
                                std::string& text);

int cmd_selftest(int argc, char** argv);
int cmd_gen(int argc, char** argv);
int cmd_check(int argc, char** argv);
int cmd_gate(int argc, char** argv);
int cmd_props(int argc, char** argv);
int cmd_audit(int argc, char** argv);

}  // namespace quatref::cli

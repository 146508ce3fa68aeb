// quatref vectors — `quatref check`: runs a subject on vector files and
// measures every answer against the exact value, in the group's metric.
#pragma once

#include "subject.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace quatref::vec {

/// A malformed vector file: names the file and, where known, the test id.
struct vector_file_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct failure {
    std::string file, id, comment;
    std::vector<std::string> flags;
    std::string what;     ///< e.g. "error 7.2 > budget 4", "accepted invalid input", "refused: <message>"
    std::string inputs;   ///< the inputs as in the file (hex), for reproduction
};

/// Statistics of one (operation, convention, flag) cell; flag "*" is the whole operation.
struct cell {
    long run = 0, passed = 0, failed = 0, not_available = 0;
    std::vector<double> errors;  ///< of answered valid/acceptable tests, in the metric's unit
    double worst = 0;
    std::string worst_id, worst_inputs;
    double budget = 0;
    std::string unit;
    /// Output components of the answered valid/acceptable tests, and how many
    /// of them have zero error: equal to the expected value, which is the
    /// correctly rounded exact one (so these are the correctly rounded
    /// components). +0 and -0 are equal (an exact zero either way); under the
    /// rotation metric a quaternion is compared with both x and -x (the
    /// double cover) and counts the better; for `acceptable` tests, against
    /// the alternative the error was measured from.
    long components = 0, components_correctly_rounded = 0;
    double median() const;
    double p99() const;
    double correctly_rounded_share() const;  ///< components_correctly_rounded / components (0 when none)
};

/// What a check did with one operation (issue 18): every operation with tests
/// in the files read is one of these, for the subject's convention.
enum class coverage_state {
    checked,   ///< tests ran (natively or derived exactly from the canonical group)
    lacks,     ///< the subject does not have the operation
    no_tests,  ///< the subject answers it, but no test applies to its convention: `check` exits 2
};
const char* name_of(coverage_state s);
struct operation_coverage {
    std::string operation;
    coverage_state state;
    long tests = 0;  ///< run (checked)
};

struct check_report {
    std::string subject, version;
    convention_spec convention;
    long files = 0, tests_seen = 0, tests_skipped_convention = 0;
    /// key: operation + " [" + convention + "]", then flag ("*" for all). The
    /// tests inside the subject's contract: these are judged.
    std::map<std::string, std::map<std::string, cell>> cells;
    /// The subject's declared contract, and the tests outside it: run and
    /// measured as the others, reported apart, never a failure of the check.
    contract_spec contract;
    std::map<std::string, std::map<std::string, cell>> outside_contract;
    /// Operations whose tests the contract leaves fewer than
    /// minimum_in_contract_tests of (it removed some): "OP (n in contract)".
    std::vector<std::string> thin_under_contract() const;
    std::vector<failure> failures;  ///< every failure
    /// Tests where the subject broke the protocol (crashed, hung, answered
    /// garbage: call_result::status::broken), and the first of them as
    /// "FILE test ID: why". They are failures too; `quatref check` exits 2.
    long broken = 0;
    std::string first_broken;
    /// Operations with tests in the files read (any convention), and those of
    /// them the subject answers although none of their tests applies to it.
    std::set<std::string> operations_seen, operations_untested;
    /// One entry per operation of operations_seen, in name order.
    std::vector<operation_coverage> coverage() const;
    long failed() const;
    long run() const;
};

/// One test as the checker saw it (for tools that want more than the
/// statistics, e.g. the audit's error-against-angle plots).
struct test_observation {
    const operation_info* op = nullptr;
    std::string key, id;                 ///< key as in check_report::cells
    const values* inputs = nullptr;      ///< canonical order
    const std::vector<std::string>* flags = nullptr;
    const call_result* answer = nullptr; ///< what the subject said
    bool measured = false;               ///< an answer to a valid/acceptable test, measured
    double error = 0;                    ///< when measured, in the metric's unit
    bool passed = false;
    bool in_contract = true;             ///< inside the subject's contract (else not judged)
};
using test_observer = std::function<void(const test_observation&)>;

/// Every *.json file in the folder `path` but schema.json (or the file `path` itself), sorted.
std::vector<std::filesystem::path> vector_files(const std::filesystem::path& path);

/// Checks subject `s` against the files. Throws vector_file_error for a
/// malformed file (nothing is half-reported: the report is returned only
/// when every file was read).
check_report run_check(subject& s, const std::vector<std::filesystem::path>& files, const test_observer& observe = {});

/// Whether any test of `op` ran or was offered to the subject (key "op [...").
bool operation_has_tests(const check_report& r, const std::string& op);

/// Adds `part` (a run on more files, same subject) into `total`: counts and
/// errors summed, worst kept, at most `max_failures` failures kept per
/// operation key (statistics always complete). For streamed checks (the
/// level-2 audit: one shard of vectors on disk at a time).
void merge_into(check_report& total, const check_report& part, std::size_t max_failures = 200);

/// Machine-readable forms of the report.
std::string report_json(const check_report& r);
std::string report_junit(const check_report& r);
/// The human-readable table.
std::string report_text(const check_report& r, bool all_flags);

}  // namespace quatref::vec

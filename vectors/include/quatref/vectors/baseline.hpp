// quatref vectors — accuracy baselines: budgets that only tighten for one
// implementation (after glibc's libm-test-ulps files).
//
// A vector budget (budgets.hpp) is the proven bound for ANY correct
// implementation; an implementation's own errors are usually well below it,
// so a change that makes it less accurate but stays under the budget passes
// every test. A baseline records what one implementation achieved on one set
// of vectors, per operation key and flag (check_report::cells):
//
//   worst    the largest error (the metric's unit: u, ulps or radians / u),
//   p99      the 99th percentile of the errors,
//   c.r.     the correctly rounded components (of how many).
//
// `quatref check --baseline FILE` fails (exit 1) when any of them gets worse:
// a larger worst or p99, a smaller correctly rounded share, or a cell that is
// no longer measured; one line per regression. `--write-baseline FILE`
// records the run. Improvements are reported so that the file can be
// re-recorded and the bound tightened. The format (vectors/README.md,
// "Baselines") is plain tab-separated text that diffs well.
#pragma once

#include "check.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace quatref::vec {

/// A malformed baseline file, or one recorded for another subject/convention.
struct baseline_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// One recorded cell.
struct baseline_row {
    std::string key, flag;  ///< as in check_report::cells ("to_matrix [hamilton/active/scalar_first]", "*")
    long measured = 0;      ///< errors measured (answered valid/acceptable tests)
    double worst = 0, p99 = 0;
    long components = 0, components_correctly_rounded = 0;
};

struct baseline {
    std::string subject, convention;  ///< the subject's name and convention_spec::str()
    std::vector<baseline_row> rows;
};

/// The baseline of a run: every cell with at least one measured error.
baseline baseline_of(const check_report& r);
/// Its text (one header line "# quatref baseline 1", comments, then rows).
std::string baseline_text(const baseline& b);
/// Reads a baseline's text; `name` is the file, for the messages.
baseline parse_baseline(const std::string& text, const std::string& name);
/// Reads and parses the file; baseline_error when it cannot be read or is malformed.
baseline read_baseline_file(const std::string& path);

/// The loosest of two baselines of one subject and convention, cell by cell:
/// the larger worst and p99, the smaller correctly rounded share; the cells of
/// either. For an implementation whose results differ by platform (the C
/// library picks its math routines by CPU): record on one, widen on the
/// other, and the baseline holds on both. Throws baseline_error when they are
/// of different subjects or conventions.
baseline loosest(const baseline& a, const baseline& b);

struct baseline_comparison {
    long compared = 0;
    std::vector<std::string> regressions;   ///< one line each: what got worse, old -> new
    std::vector<std::string> improvements;  ///< what got better (re-record to tighten)
    std::vector<std::string> new_cells;     ///< measured now, not in the baseline
};

/// Compares a run against a recorded baseline. Throws baseline_error when the
/// baseline is for another subject or convention.
baseline_comparison compare_with_baseline(const check_report& r, const baseline& b);

}  // namespace quatref::vec

// Helpers shared by the Markdown and HTML renderers and the SVG plots: tolerant
// field access (a schema-valid report may omit optional fields or hold null),
// number and error formatting, escaping, and the summary table model (built once
// so that both outputs show the same cells).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace quatref::audit::detail {

using json = nlohmann::json;

inline constexpr const char* report_format = "quatref-audit/1";

// Throws std::invalid_argument unless report is an object with that format.
void check_format(const json& report);

// obj[key] if obj is an object holding key, else a null value (never throws).
const json& field(const json& obj, const char* key);
// v if it is an array, else an empty array.
const json& items(const json& v);
// A scalar as text: strings as they are, numbers formatted, booleans yes/no,
// null/missing/objects as "".
std::string text(const json& v);
// A number with 3 significant digits (integers exactly).
std::string format_number(double v);

// An error value: a JSON number, or the strings "inf"/"nan" (REPORT-FORMAT.md).
struct error_value {
  enum class kind { missing, finite, inf, nan };
  kind k = kind::missing;
  double v = 0;
  bool finite() const { return k == kind::finite; }
  bool non_finite() const { return k == kind::inf || k == kind::nan; }
};
error_value parse_error(const json& v);
// Ordering for "worst": missing < finite (by value) < inf = nan.
bool worse(const error_value& a, const error_value& b);
// "3.18 u", "inf u", "" when missing.
std::string format_error(const json& v, const json& unit);

std::string html_escape(std::string_view s);
// Markdown inline text: escapes the characters Markdown would interpret (|, *,
// _, `, [, ], <, >, &, \) and folds newlines, so table cells stay one cell.
std::string md_text(std::string_view s);
// A Markdown code span (backtick fence longer than any run inside; | escaped
// for tables); "" for empty input.
std::string md_code(std::string_view s);

// The cross-library summary: rows are operations, columns libraries, in order of
// first appearance (libraries[] first, then summary[]).
struct summary_cell {
  bool present = false;     // false: "n/a" (library lacks the operation)
  std::string worst;        // "3.18 u" or "" when no test answered
  int within = -1;          // 1 within budget, 0 over, -1 unknown
  std::string bound;        // "observed" / "proven" / ""
  // to_euler with failures that are only the library's range convention
  // (failed_convention > 0): "⇄ ..." saying how many; when every failure is one,
  // worst is the rotation error and within is 1 (euler_judge.hpp).
  std::string convention_note;
};
struct summary_table {
  std::vector<std::string> libraries, operations;
  std::vector<std::vector<summary_cell>> cells;  // [operation][library]
};
summary_table build_summary(const json& report);
// "✓" within budget, "✗" over, "?" unknown.
const char* budget_mark(int within);

// Indices of the samples to draw: all when there are at most `limit`, else every
// k-th (k = ceil(n / (limit - 1))) plus the worst sample, so that at most `limit`
// are drawn and the worst always is. Samples without a usable angle and error
// are left out.
std::vector<std::size_t> plot_subsample(const json& samples, std::size_t limit);
inline constexpr std::size_t max_plotted_samples = 2000;

}  // namespace quatref::audit::detail

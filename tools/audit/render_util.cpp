#include "render_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace quatref::audit::detail {

void check_format(const json& report) {
  const json& f = field(report, "format");
  if (!f.is_string() || f.get<std::string>() != report_format)
    throw std::invalid_argument(std::string("audit report: \"format\" must be \"") + report_format +
                                "\", got " + (report.is_object() ? f.dump() : "a non-object report"));
}

const json& field(const json& obj, const char* key) {
  static const json null_value;
  if (!obj.is_object()) return null_value;
  auto it = obj.find(key);
  return it == obj.end() ? null_value : *it;
}

const json& items(const json& v) {
  static const json empty = json::array();
  return v.is_array() ? v : empty;
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  // Exact integers below 2^53 print in full (counts, budgets like 15).
  if (v == std::floor(v) && std::fabs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
  if (v.is_number()) return format_number(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return "";
}

error_value parse_error(const json& v) {
  if (v.is_number()) {
    double d = v.get<double>();
    if (std::isnan(d)) return {error_value::kind::nan, d};
    if (std::isinf(d)) return {error_value::kind::inf, d};
    return {error_value::kind::finite, d};
  }
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if (s == "inf" || s == "+inf" || s == "infinity") return {error_value::kind::inf, HUGE_VAL};
    if (s == "nan") return {error_value::kind::nan, NAN};
  }
  return {};
}

bool worse(const error_value& a, const error_value& b) {
  auto rank = [](const error_value& e) {
    return e.k == error_value::kind::missing ? 0 : e.k == error_value::kind::finite ? 1 : 2;
  };
  if (rank(a) != rank(b)) return rank(a) > rank(b);
  return a.finite() && a.v > b.v;
}

std::string format_error(const json& v, const json& unit) {
  std::string s = text(v);
  if (s.empty()) return s;
  std::string u = text(unit);
  return u.empty() ? s : s + " " + u;
}

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string md_text(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      // Entities rather than backslashes for the HTML-significant ones: a
      // Markdown renderer passes raw HTML (<script>) through otherwise.
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '\n': case '\r': out += ' '; break;
      case '|': case '*': case '_': case '`': case '[': case ']': case '\\':
        out += '\\';
        out += c;
        break;
      default: out += c;
    }
  }
  return out;
}

std::string md_code(std::string_view s) {
  if (s.empty()) return "";
  std::size_t run = 0, longest = 0;
  std::string body;
  for (char c : s) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
    if (c == '\n' || c == '\r')
      body += ' ';
    else if (c == '|')
      body += "\\|";  // GFM tables split on | even inside code spans
    else
      body += c;
  }
  std::string fence(longest + 1, '`');
  // A space pad keeps a leading or trailing backtick from joining the fence.
  bool pad = body.front() == '`' || body.back() == '`';
  return fence + (pad ? " " : "") + body + (pad ? " " : "") + fence;
}

namespace {
std::size_t index_of(std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  names.push_back(name);
  return names.size() - 1;
}
}  // namespace

summary_table build_summary(const json& report) {
  summary_table t;
  // Columns and rows first (so that cells can be a dense grid).
  for (const json& lib : items(field(report, "libraries"))) {
    index_of(t.libraries, text(field(lib, "name")));
    for (const json& op : items(field(lib, "operations")))
      index_of(t.operations, text(field(op, "operation")));
  }
  for (const json& row : items(field(report, "summary"))) {
    index_of(t.libraries, text(field(row, "library")));
    index_of(t.operations, text(field(row, "operation")));
  }
  t.cells.assign(t.operations.size(), std::vector<summary_cell>(t.libraries.size()));
  // Only summary rows fill cells: the format has one row per (library,
  // operation) the library has, so anything else is "n/a".
  for (const json& row : items(field(report, "summary"))) {
    summary_cell& c = t.cells[index_of(t.operations, text(field(row, "operation")))]
                             [index_of(t.libraries, text(field(row, "library")))];
    c.present = true;
    c.worst = format_error(field(row, "worst"), field(row, "unit"));
    const json& w = field(row, "within_budget");
    c.within = w.is_boolean() ? (w.get<bool>() ? 1 : 0) : -1;
    c.bound = text(field(row, "bound"));
    const json& fc = field(row, "failed_convention");
    const json& failed = field(row, "failed");
    if (fc.is_number_integer() && fc.get<long>() > 0 && failed.is_number_integer()) {
      const long n = fc.get<long>(), f = failed.get<long>();
      if (n == f) {
        c.worst = format_error(field(row, "worst_rotation"), field(row, "unit")) + " rotation";
        c.within = 1;
        c.convention_note = "⇄ its " + std::to_string(n) + " failures are its range convention";
      } else {
        c.convention_note = "⇄ " + std::to_string(n) + " of " + std::to_string(f) + " failures are its range convention";
      }
    }
  }
  return t;
}

const char* budget_mark(int within) { return within == 1 ? "✓" : within == 0 ? "✗" : "?"; }

std::vector<std::size_t> plot_subsample(const json& samples, std::size_t limit) {
  std::vector<std::size_t> usable;
  const json& all = items(samples);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (field(all[i], "angle").is_number() && parse_error(field(all[i], "error")).k != error_value::kind::missing)
      usable.push_back(i);
  if (usable.size() <= limit || limit < 2) return usable;
  std::size_t worst = usable.front();
  for (std::size_t i : usable)
    if (worse(parse_error(field(all[i], "error")), parse_error(field(all[worst], "error")))) worst = i;
  std::size_t k = (usable.size() + limit - 2) / (limit - 1);  // ceil(n / (limit - 1))
  std::vector<std::size_t> picked;
  for (std::size_t j = 0; j < usable.size(); j += k) picked.push_back(usable[j]);
  if (!std::binary_search(picked.begin(), picked.end(), worst))
    picked.insert(std::lower_bound(picked.begin(), picked.end(), worst), worst);
  return picked;
}

}  // namespace quatref::audit::detail

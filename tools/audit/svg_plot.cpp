#include "svg_plot.hpp"

#include "render_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace quatref::audit::svg {
namespace {

using detail::error_value;
using detail::field;
using detail::html_escape;
using detail::json;
using detail::text;

constexpr double pi = std::numbers::pi;
// Plot area inside the SVG; above it, the band where inf and nan are drawn
// (they have no place on a log axis, but must not be hidden).
constexpr double x0 = 58, x1 = plot_width - 14.0;
constexpr double band_top = 26, band_bottom = 40;
constexpr double y0 = 46, y1 = plot_height - 44.0;
// Errors below this (in the operation's unit), 0 among them, sit on the bottom
// edge: a log axis has no 0, and 1e-3 of a ulp-sized unit is "exact" here.
constexpr double error_floor_log = -3;
// x = 0 (and anything below 1e-18) sits on the left edge, labelled "0".
constexpr double angle_floor_log = -18;
const double angle_top_log = std::log10(pi / 2);

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string decade_label(int k) {
  if (k == 0) return "1";
  if (k == 1) return "10";
  return "1e" + std::to_string(k);
}

std::string svg_open(std::string_view library, std::string_view operation, const char* kind,
                     const std::string& label) {
  return "<svg class=\"plot\" data-library=\"" + html_escape(library) + "\" data-operation=\"" +
         html_escape(operation) + "\" data-kind=\"" + kind + "\" width=\"" + std::to_string(plot_width) +
         "\" height=\"" + std::to_string(plot_height) + "\" viewBox=\"0 0 " + std::to_string(plot_width) + " " +
         std::to_string(plot_height) + "\" role=\"img\" aria-label=\"" + html_escape(label) + "\">\n<title>" +
         html_escape(label) + "</title>\n<text class=\"title\" x=\"" + num(plot_width / 2.0) +
         "\" y=\"16\" text-anchor=\"middle\">" + html_escape(label) + "</text>\n";
}

std::string line(double xa, double ya, double xb, double yb, const char* cls) {
  return "<line class=\"" + std::string(cls) + "\" x1=\"" + num(xa) + "\" y1=\"" + num(ya) + "\" x2=\"" + num(xb) +
         "\" y2=\"" + num(yb) + "\"/>";
}

std::string label(double x, double y, const char* anchor, const std::string& s, const char* cls = "tick") {
  return "<text class=\"" + std::string(cls) + "\" x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor +
         "\">" + html_escape(s) + "</text>";
}

struct point {
  double x_log;
  error_value err;
  std::string id;
};

struct y_axis {
  double lo = error_floor_log, hi = 1;
  double pixel(const error_value& e) const {
    double l = e.v > 0 ? std::max(std::log10(e.v), lo) : lo;
    return y1 - (std::min(l, hi) - lo) / (hi - lo) * (y1 - y0);
  }
};

double x_pixel(double x_log) { return x0 + (x_log - angle_floor_log) / (angle_top_log - angle_floor_log) * (x1 - x0); }

std::string scatter(const std::vector<point>& pts, const y_axis& ya, double budget, std::string_view library,
                    std::string_view operation, const std::string& unit, bool near_pi) {
  std::string s = svg_open(library, operation, near_pi ? "angle-near-pi" : "angle-near-0",
                           std::string(library) + " — " + std::string(operation) + (near_pi ? ": near π" : ": near 0"));
  s += "<rect class=\"area\" x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(x1 - x0) + "\" height=\"" +
       num(y1 - y0) + "\"/>\n";
  s += "<rect class=\"band\" x=\"" + num(x0) + "\" y=\"" + num(band_top) + "\" width=\"" + num(x1 - x0) +
       "\" height=\"" + num(band_bottom - band_top) + "\"/>" +
       label(x0 - 4, band_bottom - 3, "end", "inf/nan") + "\n";
  // y ticks: decades, at most ~8 of them whatever the range (1e-3 .. 1e300).
  int lo = static_cast<int>(ya.lo), hi = static_cast<int>(ya.hi);
  int step = 1;
  for (int nice : {1, 2, 5, 10, 20, 50, 100, 200, 500})
    if ((step = nice) * 8 >= hi - lo) break;
  auto y_tick = [&](int k, const std::string& l) {
    double y = y1 - (k - ya.lo) / (ya.hi - ya.lo) * (y1 - y0);
    s += line(x0 - 4, y, x0, y, "axis") + label(x0 - 6, y + 3.5, "end", l);
  };
  // The bottom edge holds everything below the floor, 0 included.
  y_tick(lo, "≤" + decade_label(lo));
  for (int k = hi; k > lo; --k)
    if (k % step == 0 && (k - lo) * 8 >= step) y_tick(k, decade_label(k));
  // x ticks: 0 on the left edge, then every 4th decade up to 1.
  s += '\n';
  s += line(x0, y1, x0, y1 + 4, "axis") + label(x0, y1 + 15, "middle", "0");
  for (int k = -16; k <= 0; k += 4) {
    double x = x_pixel(k);
    s += line(x, y1, x, y1 + 4, "axis") + label(x, y1 + 15, "middle", decade_label(k));
  }
  s += '\n';
  s += label((x0 + x1) / 2, y1 + 32, "middle", near_pi ? "π − angle (rad)" : "angle (rad)", "axis-label");
  s += "<text class=\"axis-label\" transform=\"translate(13 " + num((y0 + y1) / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">" + html_escape("error (" + unit + ")") + "</text>\n";
  bool has_budget = std::isfinite(budget) && budget > 0;
  if (has_budget) {
    double y = ya.pixel({error_value::kind::finite, budget});
    // Label at the left: the marks crowd the right end (angles near 1 rad).
    s += line(x0, y, x1, y, "budget") + label(x0 + 20, y - 3, "start", "budget " + detail::format_number(budget), "budget-label");
  }
  // Marks grouped by state, colours on the group: keeps each mark short (files
  // of 10^5 marks) and its class exactly "mark".
  const char* groups[] = {"within", "over", "inf", "nan"};
  for (int g = 0; g < 4; ++g) {
    std::string body;
    for (const point& p : pts) {
      int pg = p.err.k == error_value::kind::inf ? 2
               : p.err.k == error_value::kind::nan ? 3
               : (has_budget && p.err.v > budget) ? 1
                                                  : 0;
      if (pg != g) continue;
      double y = g >= 2 ? (band_top + band_bottom) / 2 : ya.pixel(p.err);
      body += "<circle class=\"mark\" cx=\"" + num(x_pixel(p.x_log)) + "\" cy=\"" + num(y) + "\" r=\"2.5\"";
      if (!p.id.empty()) body += " data-id=\"" + html_escape(p.id) + "\"";
      body += "/>\n";
    }
    if (!body.empty()) s += "<g class=\"" + std::string(groups[g]) + "\">\n" + body + "</g>\n";
  }
  if (pts.empty()) s += label((x0 + x1) / 2, (y0 + y1) / 2, "middle", "no samples in this range", "note");
  return s + "</svg>\n";
}

}  // namespace

std::string angle_plots(const json& operation, std::string_view library) {
  const json& samples = field(operation, "samples");
  std::vector<std::size_t> picked = detail::plot_subsample(samples, detail::max_plotted_samples);
  if (picked.empty()) return "";
  std::vector<point> near0, nearpi;
  double max_finite = 0;
  for (std::size_t i : picked) {
    const json& sm = samples[i];
    double angle = std::clamp(field(sm, "angle").get<double>(), 0.0, pi);
    error_value e = detail::parse_error(field(sm, "error"));
    if (e.finite()) max_finite = std::max(max_finite, e.v);
    bool far = angle > pi / 2;
    // pi - angle from the report where it has it: computed from the input
    // directly, it resolves angles within ulp(pi) = 4e-16 of pi.
    const json& pm = field(sm, "pi_minus_angle");
    double x = far ? (pm.is_number() ? std::max(pm.get<double>(), 0.0) : pi - angle) : angle;
    double x_log = x > 0 ? std::max(std::log10(x), angle_floor_log) : angle_floor_log;
    (far ? nearpi : near0).push_back({x_log, e, text(field(sm, "id"))});
  }
  const json& b = field(operation, "budget");
  double budget = b.is_number() ? b.get<double>() : NAN;
  // One decade of headroom above the largest finite error or the budget.
  double top = std::max({max_finite, std::isfinite(budget) ? budget : 0.0, 1.0});
  y_axis ya;
  ya.hi = std::max(ya.lo + 1, std::floor(std::log10(top)) + 1);
  std::string op = text(field(operation, "operation")), unit = text(field(operation, "unit"));
  return scatter(near0, ya, budget, library, op, unit, false) + scatter(nearpi, ya, budget, library, op, unit, true);
}

std::string histogram_plot(const json& operation, std::string_view library) {
  const json& h = field(operation, "histogram");
  const json& counts = detail::items(field(h, "counts"));
  const json& edges = detail::items(field(h, "edges"));
  if (counts.empty()) return "";
  std::string op = text(field(operation, "operation")), unit = text(field(operation, "unit"));
  const json& b = field(operation, "budget");
  double budget = b.is_number() ? b.get<double>() : NAN;
  std::size_t n = counts.size();
  auto count = [&](std::size_t i) { return counts[i].is_number() ? std::max(0.0, counts[i].get<double>()) : 0.0; };
  auto edge = [&](std::size_t i) { return i < edges.size() && edges[i].is_number() ? edges[i].get<double>() : NAN; };
  // REPORT-FORMAT.md: counts[i] is [edges[i], edges[i+1]) and the last count is
  // ">= the last edge", i.e. one count per edge; with one edge more than counts
  // the last bin is closed instead.
  bool open_last = n >= edges.size();
  double max_count = 0;
  for (std::size_t i = 0; i < n; ++i) max_count = std::max(max_count, count(i));
  constexpr double hx0 = 50, hy0 = 30;
  double w = (x1 - hx0) / static_cast<double>(n);
  std::string s = svg_open(library, op, "histogram", std::string(library) + " — " + op + ": error histogram");
  s += "<rect class=\"area\" x=\"" + num(hx0) + "\" y=\"" + num(hy0) + "\" width=\"" + num(x1 - hx0) +
       "\" height=\"" + num(y1 - hy0) + "\"/>\n";
  for (int t = 0; t <= 2; ++t) {
    double c = std::round(max_count * t / 2), y = y1 - (max_count > 0 ? c / max_count : 0) * (y1 - hy0);
    if (t > 0 && max_count == 0) break;
    s += line(hx0 - 4, y, hx0, y, "axis") + label(hx0 - 6, y + 3.5, "end", detail::format_number(c));
  }
  s += "<text class=\"axis-label\" transform=\"translate(13 " + num((hy0 + y1) / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">tests</text>\n";
  s += "<g class=\"bars\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    double hgt = max_count > 0 ? count(i) / max_count * (y1 - hy0) : 0;
    // Red only when the whole bin is over: [0.5, 1) with budget 0.5 holds 0.5.
    bool over = std::isfinite(budget) && edge(i) > budget;
    std::string range(1, '[');
    range += detail::format_number(edge(i)) + ", " +
                        (i + 1 < n || !open_last ? detail::format_number(edge(i + 1)) + ")" : "∞)");
    s += "<rect class=\"mark\"" + std::string(over ? " data-over=\"1\"" : "") + " x=\"" +
         num(hx0 + w * static_cast<double>(i) + 0.5) + "\" y=\"" + num(y1 - hgt) + "\" width=\"" +
         num(std::max(w - 1, 0.5)) + "\" height=\"" + num(hgt) + "\"><title>" + html_escape(range) + ": " +
         detail::format_number(count(i)) + "</title></rect>\n";
  }
  s += "</g>\n";
  // Edge labels at the bin boundaries, thinned to about 8 so they do not overlap.
  std::size_t stride = std::max<std::size_t>(1, (n + 8) / 8);
  for (std::size_t i = 0; i <= n; i += stride) {
    std::string l = i < edges.size() ? detail::format_number(edge(i)) : (open_last && i == n ? "∞" : "");
    double x = hx0 + w * static_cast<double>(i);
    s += line(x, y1, x, y1 + 4, "axis") + label(x, y1 + 15, "middle", l);
  }
  // The budget as a dashed vertical line, placed linearly inside its bin.
  if (std::isfinite(budget))
    for (std::size_t i = 0; i < n; ++i) {
      double lo = edge(i), hi = i + 1 < n || !open_last ? edge(i + 1) : NAN;
      if (!(budget >= lo) || !(budget < hi || std::isnan(hi))) continue;
      double f = std::isfinite(hi) && hi > lo ? (budget - lo) / (hi - lo) : 0;
      double x = hx0 + w * (static_cast<double>(i) + f);
      s += line(x, hy0, x, y1, "budget") + label(x + 3, hy0 + 10, "start", "budget", "budget-label");
      break;
    }
  s += label((hx0 + x1) / 2, y1 + 32, "middle", "error (" + unit + ")", "axis-label");
  return s + "</svg>\n";
}

}  // namespace quatref::audit::svg

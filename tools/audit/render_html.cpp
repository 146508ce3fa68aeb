// The HTML report: the Markdown's content as one self-contained HTML5 file.
// Nothing is fetched (no fonts, scripts, images or style sheets by URL), so the
// report can be mailed, archived as a CI artifact or opened offline and looks
// the same; the plots are static SVG (svg_plot.cpp). Every value from the
// report is escaped with html_escape.
#include "render.hpp"
#include "render_util.hpp"
#include "svg_plot.hpp"

#include <string>

namespace quatref::audit {
namespace {

using namespace detail;

constexpr const char* style = R"css(
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #111; background: #fff; max-width: 80em; }
h1 { font-size: 1.6em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; } h3 { margin-top: 1.4em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.within { background: #e8f5e9; } td.over { background: #fdecea; } td.na { color: #888; }
code { font-family: ui-monospace, monospace; font-size: 0.95em; overflow-wrap: break-word; }
.problems { color: #a00; } .ok { color: #070; }
.plots { display: flex; flex-wrap: wrap; gap: 8px; margin: 0.5em 0 1em; }
svg.plot { background: #fff; border: 1px solid #ddd; font-size: 10px; }
svg.plot .title { font-size: 12px; font-weight: 600; fill: #111; }
svg.plot .tick { fill: #333; } svg.plot .axis-label { fill: #333; font-size: 11px; } svg.plot .note { fill: #888; }
svg.plot .area { fill: none; stroke: #999; } svg.plot .band { fill: #f4e4e4; stroke: none; }
svg.plot .axis { stroke: #666; }
svg.plot .budget { stroke: #d62728; stroke-width: 1.2; stroke-dasharray: 5 3; } svg.plot .budget-label { fill: #d62728; }
svg.plot .within { fill: #1f77b4; fill-opacity: 0.7; } svg.plot .over { fill: #d62728; fill-opacity: 0.7; }
svg.plot .inf { fill: #8b0000; } svg.plot .nan { fill: #7b3fa0; }
svg.plot .bars rect { fill: #1f77b4; } svg.plot .bars rect[data-over] { fill: #d62728; }
)css";

std::string esc(const json& v) { return html_escape(text(v)); }
std::string dash(std::string s) { return s.empty() ? "—" : s; }
std::string code(const std::string& s) { return s.empty() ? "—" : "<code>" + html_escape(s) + "</code>"; }

void summary(std::string& o, const json& report) {
  summary_table t = build_summary(report);
  o += "<h2>Summary</h2>\n";
  if (t.libraries.empty() || t.operations.empty()) {
    o += "<p>No library was audited.</p>\n";
    return;
  }
  o += "<p>Worst error per operation and library; ✓ within budget, ✗ over budget; (observed): the worst error "
       "seen, a lower bound; (proven): a proved upper bound; n/a: the library lacks the operation.</p>\n";
  o += "<table class=\"summary\">\n<tr><th>operation</th>";
  for (const auto& l : t.libraries) o += "<th>" + html_escape(l) + "</th>";
  o += "</tr>\n";
  for (std::size_t r = 0; r < t.operations.size(); ++r) {
    o += "<tr><th>" + code(t.operations[r]) + "</th>";
    for (const summary_cell& c : t.cells[r]) {
      if (!c.present) {
        o += "<td class=\"na\">n/a</td>";
        continue;
      }
      o += std::string("<td class=\"") + (c.within == 1 ? "within" : c.within == 0 ? "over" : "unknown") + "\">" +
           dash(html_escape(c.worst)) + " " + budget_mark(c.within);
      if (!c.bound.empty()) o += " (" + html_escape(c.bound) + ")";
      if (!c.convention_note.empty()) o += " " + html_escape(c.convention_note);
      o += "</td>";
    }
    o += "</tr>\n";
  }
  o += "</table>\n";
}

std::string convention(const json& c) {
  return "product " + code(text(field(c, "product"))) + ", sense " + code(text(field(c, "sense"))) + ", storage " +
         code(text(field(c, "storage")));
}

void fingerprint(std::string& o, const json& lib) {
  const json& fp = field(lib, "fingerprint");
  o += "<h3>Fingerprint</h3>\n";
  const json& traits = items(field(fp, "traits"));
  if (!traits.empty()) {
    o += "<table class=\"traits\">\n<tr><th>trait</th><th>value</th><th>evidence</th></tr>\n";
    for (const json& t : traits)
      o += "<tr><td>" + code(text(field(t, "trait"))) + "</td><td>" + code(text(field(t, "value"))) + "</td><td>" +
           dash(esc(field(t, "evidence"))) + "</td></tr>\n";
    o += "</table>\n";
  }
  if (field(fp, "convention").is_object()) o += "<p>Convention: " + convention(field(fp, "convention")) + ".</p>\n";
  const json& euler = items(field(fp, "euler"));
  if (!euler.empty()) {
    o += "<p>Euler angles (each function's probed sequence; for to_euler, the ranges seen on 1000 random rotations "
         "and the rule at gimbal lock):</p>\n<table class=\"traits\">\n<tr><th>operation</th><th>computes</th>"
         "<th>ranges</th><th>gimbal lock</th></tr>\n";
    for (const json& e : euler)
      o += "<tr><td>" + code(text(field(e, "operation"))) + "</td><td>" + code(text(field(e, "sequence"))) + "</td><td>" +
           dash(esc(field(e, "range_text"))) + "</td><td>" + dash(esc(field(e, "gimbal_lock"))) + "</td></tr>\n";
    o += "</table>\n";
  }
  const json& consistent = field(fp, "consistent");
  const json& problems = items(field(fp, "problems"));
  if (consistent.is_boolean() && consistent.get<bool>() && problems.empty())
    o += "<p class=\"ok\">Consistent: the traits agree with each other and with the declared convention.</p>\n";
  else if (consistent.is_boolean() || !problems.empty()) {
    o += "<p class=\"problems\"><strong>Not consistent:</strong></p>\n<ul class=\"problems\">\n";
    for (const json& p : problems) o += "<li>" + esc(p) + "</li>\n";
    if (problems.empty()) o += "<li>(no reason given)</li>\n";
    o += "</ul>\n";
  }
}

void operations(std::string& o, const json& lib) {
  const json& ops = items(field(lib, "operations"));
  if (ops.empty()) return;
  o += "<h3>Operations</h3>\n<table class=\"operations\">\n<tr><th>operation</th><th>run</th><th>passed</th>"
       "<th>failed</th><th>worst</th><th>witness</th><th>median</th><th>p99</th><th>budget</th></tr>\n";
  for (const json& op : ops) {
    o += "<tr><td>" + code(text(field(op, "operation"))) + "</td>";
    const json& avail = field(op, "available");
    if (avail.is_boolean() && !avail.get<bool>()) {
      o += "<td class=\"na\" colspan=\"8\">n/a (not available)</td></tr>\n";
      continue;
    }
    const json& unit = field(op, "unit");
    for (const char* k : {"run", "passed", "failed"}) o += "<td class=\"num\">" + dash(esc(field(op, k))) + "</td>";
    o += "<td class=\"num\">" + dash(html_escape(format_error(field(op, "worst"), unit))) + "</td><td>" +
         code(text(field(op, "worst_id"))) + "</td>";
    for (const char* k : {"median", "p99", "budget"})
      o += "<td class=\"num\">" + dash(html_escape(format_error(field(op, k), unit))) + "</td>";
    o += "</tr>\n";
  }
  o += "</table>\n";
  // Minimal failing inputs (quatref audit --shrink), where the report has them.
  std::string shrunk;
  for (const json& op : ops)
    for (const json& sh : items(field(op, "shrunk")))
      shrunk += "<li>" + code(text(field(op, "operation"))) + " " + esc(field(sh, "failure")) + "<br>input <code>" +
                esc(field(sh, "input")) + "</code> (shrunk from test " + code(text(field(sh, "from"))) + ")</li>\n";
  if (!shrunk.empty()) o += "<h3>Minimal failing inputs</h3>\n<ul class=\"shrunk\">\n" + shrunk + "</ul>\n";
  // The pictures, one figure per operation that has samples or a histogram.
  std::string name = text(field(lib, "name")), plots;
  for (const json& op : ops) {
    std::string figure = svg::angle_plots(op, name) + svg::histogram_plot(op, name);
    if (!figure.empty()) plots += "<div class=\"plots\">\n" + figure + "</div>\n";
  }
  if (!plots.empty())
    o += "<h3>Plots</h3>\n<p>Error against rotation angle (log scales; errors below 1e-3 of the unit, 0 among "
         "them, on the bottom edge; inf and nan in the shaded top band; the dashed line is the budget), and the "
         "error histogram.</p>\n" + plots;
}

void properties(std::string& o, const json& lib) {
  const json& p = field(lib, "properties");
  if (!p.is_object()) return;
  o += "<h3>Properties</h3>\n<p>Passed " + dash(esc(field(p, "passed"))) + ", failed " + dash(esc(field(p, "failed"))) +
       ", skipped " + dash(esc(field(p, "skipped"))) + ".</p>\n";
  std::string failed;
  for (const json& law : items(field(p, "laws")))
    if (text(field(law, "status")) == "failed") {
      failed += "<li>" + code(text(field(law, "law")));
      std::string msg = text(field(law, "message"));
      if (!msg.empty()) failed += ": <pre>" + html_escape(msg) + "</pre>";
      failed += "</li>\n";
    }
  if (!failed.empty()) o += "<p>Failed laws:</p>\n<ul class=\"laws\">\n" + failed + "</ul>\n";
}

void findings(std::string& o, const json& lib) {
  const json& fs = items(field(lib, "findings"));
  o += "<h3>Findings</h3>\n";
  if (fs.empty()) {
    o += "<p>None.</p>\n";
    return;
  }
  o += "<ul class=\"findings\">\n";
  for (const json& f : fs) {
    o += "<li class=\"finding\"><strong>" + dash(esc(field(f, "class"))) + "</strong> " +
         code(text(field(f, "operation"))) + ": " + dash(esc(field(f, "summary")));
    std::string id = text(field(f, "id"));
    if (!id.empty()) o += " (" + code(id) + ")";
    std::string rows;
    auto row = [&](const char* name, const std::string& value) {
      if (!value.empty() && value != "—") rows += "<tr><th>" + std::string(name) + "</th><td>" + value + "</td></tr>\n";
    };
    row("input", code(text(field(f, "input"))));
    row("expected", code(text(field(f, "expected"))));
    row("observed", code(text(field(f, "observed"))));
    row("error", esc(field(f, "error")));
    row("source", code(text(field(f, "source"))));
    // The upstream issue is shown as text, not as a link: the report must not
    // reference anything outside itself.
    row("upstream", code(text(field(f, "upstream"))));
    const json& c = field(f, "confirmed");
    row("confirmed", c.is_boolean() ? (c.get<bool>() ? "yes, reproduced in this run" : "no") : "");
    if (!rows.empty()) o += "\n<table class=\"finding\">\n" + rows + "</table>";
    o += "</li>\n";
  }
  o += "</ul>\n";
}

}  // namespace

std::string render_html(const json& report) {
  check_format(report);
  std::string date = text(field(report, "generated"));
  std::string title = "quatref audit" + (date.empty() ? "" : " — " + date);
  std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                  html_escape(title) + "</title>\n<style>" + style + "</style>\n</head>\n<body>\n<h1>" +
                  html_escape(title) + "</h1>\n<p>";
  std::string version = text(field(report, "quatref_version"));
  if (!version.empty()) o += "Generated by " + html_escape(version) + ".";
  const json& v = field(report, "vectors");
  if (v.is_object())
    o += " Vectors: " + code(text(field(v, "path"))) + ", level " + dash(esc(field(v, "level"))) + ", " +
         code(text(field(v, "format"))) + ".";
  o += "</p>\n";
  summary(o, report);
  for (const json& lib : items(field(report, "libraries"))) {
    o += "<section class=\"library\" data-library=\"" + esc(field(lib, "name")) + "\">\n<h2>" +
         dash(esc(field(lib, "name"))) + "</h2>\n<p>Version: " + dash(esc(field(lib, "version"))) + ". Kind: " +
         dash(esc(field(lib, "kind"))) + ".";
    std::string cmd = text(field(lib, "command"));
    if (!cmd.empty()) o += " Command: " + code(cmd) + ".";
    if (field(lib, "declared").is_object()) o += " Declared: " + convention(field(lib, "declared")) + ".";
    o += "</p>\n";
    fingerprint(o, lib);
    operations(o, lib);
    properties(o, lib);
    findings(o, lib);
    o += "</section>\n";
  }
  return o + "</body>\n</html>\n";
}

}  // namespace quatref::audit

// The Markdown summary of an audit report (GitHub-flavoured tables). Every value
// from the report goes through md_text or md_code: a library's version string
// or a finding's summary is data, and must not become table syntax or HTML.
#include "render.hpp"
#include "render_util.hpp"

#include <string>

namespace quatref::audit {
namespace {

using namespace detail;

// "—" for an empty cell, so that a missing value is visibly missing.
std::string dash(std::string s) { return s.empty() ? "—" : s; }
// " value |", built by appending: gcc 12's -Wrestrict misfires on
// `"literal" + std::string&&` (GCC bug 105651).
std::string cell(const std::string& v) {
  std::string c(" ");
  c += v;
  c += " |";
  return c;
}

void summary(std::string& o, const json& report) {
  summary_table t = build_summary(report);
  o += "## Summary\n\n";
  if (t.libraries.empty() || t.operations.empty()) {
    o += "No library was audited.\n\n";
    return;
  }
  o += "Worst error per operation and library; ✓ within budget, ✗ over budget; (observed): the worst "
       "error seen, a lower bound; (proven): a proved upper bound; n/a: the library lacks the operation.\n\n";
  o += "| operation |";
  for (const auto& l : t.libraries) o += cell(md_text(l));
  o += "\n|---|";
  for (std::size_t i = 0; i < t.libraries.size(); ++i) o += "---|";
  o += "\n";
  for (std::size_t r = 0; r < t.operations.size(); ++r) {
    o += "| " + md_code(t.operations[r]) + " |";
    for (const summary_cell& c : t.cells[r]) {
      if (!c.present) {
        o += " n/a |";
        continue;
      }
      o += ' ';
      o += dash(md_text(c.worst)) + " " + budget_mark(c.within);
      if (!c.bound.empty()) o += " (" + md_text(c.bound) + ")";
      if (!c.convention_note.empty()) o += " " + md_text(c.convention_note);
      o += " |";
    }
    o += "\n";
  }
  o += "\n";
}

void fingerprint(std::string& o, const json& lib) {
  const json& fp = field(lib, "fingerprint");
  o += "### Fingerprint\n\n";
  const json& traits = items(field(fp, "traits"));
  if (!traits.empty()) {
    o += "| trait | value | evidence |\n|---|---|---|\n";
    for (const json& t : traits)
      o += "| " + md_code(text(field(t, "trait"))) + " | " + dash(md_code(text(field(t, "value")))) + " | " +
           dash(md_text(text(field(t, "evidence")))) + " |\n";
    o += "\n";
  }
  const json& conv = field(fp, "convention");
  if (conv.is_object()) {
    o += "Convention: product " + dash(md_code(text(field(conv, "product")))) + ", sense " +
         dash(md_code(text(field(conv, "sense")))) + ", storage " + dash(md_code(text(field(conv, "storage")))) +
         ".\n\n";
  }
  const json& euler = items(field(fp, "euler"));
  if (!euler.empty()) {
    o += "Euler angles (each function's probed sequence; for to_euler, the ranges seen on 1000 random rotations and "
         "the rule at gimbal lock):\n\n| operation | computes | ranges | gimbal lock |\n|---|---|---|---|\n";
    for (const json& e : euler)
      o += "| " + md_code(text(field(e, "operation"))) + " | " + dash(md_code(text(field(e, "sequence")))) + " | " +
           dash(md_text(text(field(e, "range_text")))) + " | " + dash(md_text(text(field(e, "gimbal_lock")))) + " |\n";
    o += "\n";
  }
  const json& consistent = field(fp, "consistent");
  const json& problems = items(field(fp, "problems"));
  if (consistent.is_boolean() && consistent.get<bool>() && problems.empty())
    o += "Consistent: the traits agree with each other and with the declared convention.\n\n";
  else if (consistent.is_boolean() || !problems.empty()) {
    o += "**Not consistent:**\n\n";
    for (const json& p : problems) o += "- " + md_text(text(p)) + "\n";
    if (problems.empty()) o += "- (no reason given)\n";
    o += "\n";
  }
}

void operations(std::string& o, const json& lib) {
  const json& ops = items(field(lib, "operations"));
  if (ops.empty()) return;
  o += "### Operations\n\n| operation | run | passed | failed | worst | witness | median | p99 | budget |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const json& op : ops) {
    o += "| " + md_code(text(field(op, "operation"))) + " |";
    const json& avail = field(op, "available");
    if (avail.is_boolean() && !avail.get<bool>()) {
      o += " n/a (not available) | | | | | | | |\n";
      continue;
    }
    const json& unit = field(op, "unit");
    for (const char* k : {"run", "passed", "failed"}) o += cell(dash(text(field(op, k))));
    o += cell(dash(md_text(format_error(field(op, "worst"), unit))));
    o += cell(dash(md_code(text(field(op, "worst_id")))));
    for (const char* k : {"median", "p99", "budget"}) o += cell(dash(md_text(format_error(field(op, k), unit))));
    o += "\n";
  }
  o += "\n";
  // Minimal failing inputs (quatref audit --shrink), where the report has them.
  std::string shrunk;
  for (const json& op : ops)
    for (const json& sh : items(field(op, "shrunk")))
      shrunk += "- " + md_code(text(field(op, "operation"))) + " " + md_text(text(field(sh, "failure"))) + ": input " +
                md_code(text(field(sh, "input"))) + " (shrunk from test " + md_code(text(field(sh, "from"))) + ")\n";
  if (!shrunk.empty()) o += "#### Minimal failing inputs\n\n" + shrunk + "\n";
  // to_euler failures by cause (tools/audit/euler_judge.hpp).
  std::string causes;
  for (const json& op : ops) {
    const json& fc = field(op, "failure_classes");
    if (!fc.is_object() || text(field(op, "failed")) == "0") continue;
    causes += "| " + md_code(text(field(op, "operation"))) + " |";
    for (const char* k : {"rotation", "non_finite", "angles", "range_convention"}) causes += cell(dash(text(field(fc, k))));
    causes += cell(dash(md_text(format_error(field(op, "worst_rotation"), field(op, "unit"))))) + "\n";
  }
  if (!causes.empty())
    o += "#### Euler-angle failures by cause\n\n| operation | rotation over budget | NaN/inf | angles | range convention | "
         "worst rotation |\n|---|---|---|---|---|---|\n" + causes + "\n";
}

void properties(std::string& o, const json& lib) {
  const json& p = field(lib, "properties");
  if (!p.is_object()) return;
  o += "### Properties\n\n";
  o += "Passed " + dash(text(field(p, "passed"))) + ", failed " + dash(text(field(p, "failed"))) + ", skipped " +
       dash(text(field(p, "skipped"))) + ".";
  std::string failed;
  for (const json& law : items(field(p, "laws")))
    if (text(field(law, "status")) == "failed") {
      failed += "- " + md_code(text(field(law, "law")));
      std::string msg = text(field(law, "message"));
      if (!msg.empty()) failed += ": " + md_text(msg);
      failed += "\n";
    }
  o += failed.empty() ? "\n\n" : " Failed laws:\n\n" + failed + "\n";
}

void findings(std::string& o, const json& lib) {
  const json& fs = items(field(lib, "findings"));
  o += "### Findings\n\n";
  if (fs.empty()) {
    o += "None.\n\n";
    return;
  }
  for (const json& f : fs) {
    o += "- **" + dash(md_text(text(field(f, "class")))) + "** " + dash(md_code(text(field(f, "operation")))) + ": " +
         dash(md_text(text(field(f, "summary"))));
    std::string id = text(field(f, "id"));
    if (!id.empty()) o += " (" + md_code(id) + ")";
    o += "\n";
    auto item = [&](const char* name, const std::string& value) {
      if (!value.empty()) o += "  - " + std::string(name) + ": " + value + "\n";
    };
    item("input", md_code(text(field(f, "input"))));
    item("expected", md_code(text(field(f, "expected"))));
    item("observed", md_code(text(field(f, "observed"))));
    item("error", md_text(text(field(f, "error"))));
    item("source", md_code(text(field(f, "source"))));
    item("upstream", md_text(text(field(f, "upstream"))));
    const json& c = field(f, "confirmed");
    item("confirmed", c.is_boolean() ? (c.get<bool>() ? "yes, reproduced in this run" : "no") : "");
  }
  o += "\n";
}

}  // namespace

std::string render_markdown(const json& report) {
  check_format(report);
  std::string o = "# quatref audit";
  std::string date = text(field(report, "generated"));
  if (!date.empty()) o += " — " + md_text(date);
  o += "\n\n";
  std::string version = text(field(report, "quatref_version"));
  if (!version.empty()) o += "Generated by " + md_text(version) + ".";
  const json& v = field(report, "vectors");
  if (v.is_object())
    o += " Vectors: " + dash(md_code(text(field(v, "path")))) + ", level " + dash(text(field(v, "level"))) + ", " +
         dash(md_code(text(field(v, "format")))) + ".";
  o += "\n\n";
  summary(o, report);
  for (const json& lib : items(field(report, "libraries"))) {
    o += "## " + dash(md_text(text(field(lib, "name")))) + "\n\n";
    o += "Version: " + dash(md_text(text(field(lib, "version")))) + ". Kind: " + dash(md_text(text(field(lib, "kind")))) +
         ".";
    std::string cmd = text(field(lib, "command"));
    if (!cmd.empty()) o += " Command: " + md_code(cmd) + ".";
    const json& d = field(lib, "declared");
    if (d.is_object())
      o += " Declared: product " + dash(md_code(text(field(d, "product")))) + ", sense " +
           dash(md_code(text(field(d, "sense")))) + ", storage " + dash(md_code(text(field(d, "storage")))) + ".";
    o += "\n\n";
    fingerprint(o, lib);
    operations(o, lib);
    properties(o, lib);
    findings(o, lib);
  }
  return o;
}

}  // namespace quatref::audit

// The audit report's renderers (tools/audit/render.hpp) on a synthetic report,
// tests/data/audit/sample_report.json: two libraries (eigen in process, scipy
// over the protocol), an over-budget operation whose worst is "inf", unavailable
// operations, findings of the three classes, samples at angle 0 and pi with
// errors 0, "inf" and "nan", and text that needs escaping. Every expected count
// is derived here from the JSON, never copied from the output.
#include "render.hpp"
#include "splitmix64.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using quatref::audit::render_html;
using quatref::audit::render_markdown;

json sample_report() {
  std::ifstream in(QUATREF_SOURCE_DIR "/tests/data/audit/sample_report.json");
  if (!in) throw std::runtime_error("cannot open tests/data/audit/sample_report.json");
  return json::parse(in);
}

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + needle.size())) ++n;
  return n;
}

bool is_inf(const json& e) { return e.is_string() && e == "inf"; }
bool is_nan(const json& e) { return e.is_string() && e == "nan"; }

// The "worst" order of REPORT-FORMAT.md's errors: inf and nan above any number.
double rank(const json& e) { return e.is_number() ? e.get<double>() : HUGE_VAL; }

// The drawn subset as render.hpp documents it: all samples when at most 2000,
// else every k-th, k = ceil(n / 1999), plus the worst (the first of the largest).
std::vector<std::size_t> expected_drawn(const json& samples) {
  std::vector<std::size_t> idx;
  const std::size_t n = samples.size(), limit = 2000;
  if (n <= limit) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  std::size_t k = (n + limit - 2) / (limit - 1), worst = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (rank(samples[i]["error"]) > rank(samples[worst]["error"])) worst = i;
  for (std::size_t i = 0; i < n; i += k) idx.push_back(i);
  if (worst % k != 0) idx.push_back(worst);
  return idx;
}

struct svg_plot {
  std::string library, operation, kind, body;
};

std::vector<svg_plot> plots(const std::string& html) {
  std::vector<svg_plot> out;
  static const std::regex open(R"re(<svg class="plot" data-library="([^"]*)" data-operation="([^"]*)" data-kind="([^"]*)")re");
  for (std::sregex_iterator it(html.begin(), html.end(), open), end; it != end; ++it) {
    auto start = static_cast<std::size_t>(it->position(0));
    auto stop = html.find("</svg>", start);
    out.push_back({(*it)[1], (*it)[2], (*it)[3], html.substr(start, stop - start)});
  }
  return out;
}

// The content of <g class="NAME"> ... </g> inside one plot ("" if absent).
std::string group(const std::string& svg, const std::string& name) {
  auto p = svg.find("<g class=\"" + name + "\">");
  if (p == std::string::npos) return "";
  return svg.substr(p, svg.find("</g>", p) - p);
}

// One attribute of the mark with data-id ID.
double mark_attr(const std::string& svg, const std::string& id, const std::string& attr) {
  auto p = svg.find("data-id=\"" + id + "\"");
  if (p == std::string::npos) return NAN;
  auto b = svg.rfind("<circle", p);
  auto a = svg.find(attr + "=\"", b);
  return std::stod(svg.substr(a + attr.size() + 2));
}

std::vector<double> all_attr(const std::string& svg, const std::string& attr) {
  std::vector<double> v;
  static const std::regex mark(R"re(<circle class="mark" cx="([-0-9.]+)" cy="([-0-9.]+)")re");
  for (std::sregex_iterator it(svg.begin(), svg.end(), mark), end; it != end; ++it)
    v.push_back(std::stod((*it)[attr == "cx" ? 1 : 2]));
  return v;
}

// The cells of the Markdown table row that starts with "| FIRST |" after HEADING.
std::vector<std::string> md_row(const std::string& md, const std::string& heading, const std::string& first) {
  auto h = md.find(heading);
  auto p = md.find("\n| " + first + " |", h);
  if (h == std::string::npos || p == std::string::npos) return {};
  std::string line = md.substr(p + 1, md.find('\n', p + 1) - p - 1);
  std::vector<std::string> cells;
  std::string cur;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      const auto first_char = cur.find_first_not_of(' ');
      cells.push_back(first_char == std::string::npos ? "" : cur.substr(first_char, cur.find_last_not_of(' ') - first_char + 1));
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return cells;
}

std::string fmt(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  char buf[32];
  double d = v.get<double>();
  std::snprintf(buf, sizeof buf, d == std::floor(d) ? "%.0f" : "%.3g", d);
  return buf;
}

TEST(AuditRender, SummaryTableHasOneCellPerLibraryAndOperation) {
  const json r = sample_report();
  const std::string md = render_markdown(r);
  std::vector<std::string> libs;
  for (const json& l : r["libraries"]) libs.push_back(l["name"]);
  std::vector<std::string> header = md_row(md, "## Summary", "operation");
  ASSERT_EQ(header.size(), libs.size() + 1) << md;
  for (std::size_t i = 0; i < libs.size(); ++i) EXPECT_EQ(header[i + 1], libs[i]);
  // Every summary row's cell: worst with unit, the budget mark, the bound.
  for (const json& row : r["summary"]) {
    std::vector<std::string> cells = md_row(md, "## Summary", "`" + row["operation"].get<std::string>() + "`");
    ASSERT_EQ(cells.size(), libs.size() + 1) << row["operation"];
    std::size_t col = std::find(libs.begin(), libs.end(), row["library"]) - libs.begin() + 1;
    std::string worst = row["worst"].is_null() ? "—" : fmt(row["worst"]) + " " + row["unit"].get<std::string>();
    std::string mark = row["within_budget"].is_null() ? "?" : row["within_budget"].get<bool>() ? "✓" : "✗";
    EXPECT_EQ(cells[col], worst + " " + mark + " (" + row["bound"].get<std::string>() + ")") << row.dump();
  }
  // A library that lacks an operation (not listed, or "available": false) is n/a.
  for (std::size_t li = 0; li < libs.size(); ++li) {
    const json& lib = r["libraries"][li];
    for (const json& other : r["libraries"])
      for (const json& op : other["operations"]) {
        bool has = false;
        for (const json& mine : lib["operations"])
          has |= mine["operation"] == op["operation"] && mine.value("available", false);
        if (has) continue;
        auto cells = md_row(md, "## Summary", "`" + op["operation"].get<std::string>() + "`");
        ASSERT_EQ(cells.size(), libs.size() + 1);
        EXPECT_EQ(cells[li + 1], "n/a") << lib["name"] << " " << op["operation"];
      }
  }
  // The over-budget operation with an infinite worst, spelled out once.
  EXPECT_NE(md.find("| `rotate` | inf u ✗ (observed) |"), std::string::npos);
}

TEST(AuditRender, MarkdownShowsEveryLibrarySection) {
  const json r = sample_report();
  const std::string md = render_markdown(r);
  for (const json& lib : r["libraries"]) {
    const std::string name = lib["name"];
    auto sec = md.find("\n## " + name + "\n");
    ASSERT_NE(sec, std::string::npos) << name;
    EXPECT_NE(md.find("Version: " + lib["version"].get<std::string>(), sec), std::string::npos);
    EXPECT_NE(md.find("Kind: " + lib["kind"].get<std::string>(), sec), std::string::npos);
    for (const json& t : lib["fingerprint"]["traits"]) {
      auto cells = md_row(md.substr(sec), "### Fingerprint", "`" + t["trait"].get<std::string>() + "`");
      ASSERT_EQ(cells.size(), 3u) << t.dump();
      EXPECT_EQ(cells[1], "`" + t["value"].get<std::string>() + "`");
    }
    const bool consistent = lib["fingerprint"]["consistent"];
    EXPECT_EQ(md.find(consistent ? "Consistent:" : "**Not consistent:**", sec) < md.find("### Operations", sec), true)
        << name;
    for (const json& op : lib["operations"]) {
      auto cells = md_row(md.substr(sec), "### Operations", "`" + op["operation"].get<std::string>() + "`");
      ASSERT_EQ(cells.size(), 9u) << op["operation"];
      if (!op["available"].get<bool>()) {
        EXPECT_EQ(cells[1], "n/a (not available)");
        continue;
      }
      EXPECT_EQ(cells[1], fmt(op["run"]));
      EXPECT_EQ(cells[3], fmt(op["failed"]));
      EXPECT_EQ(cells[4], op["worst"].is_null() ? "—" : fmt(op["worst"]) + " " + op["unit"].get<std::string>());
      EXPECT_EQ(cells[5], op["worst_id"].is_null() ? "—" : "`" + op["worst_id"].get<std::string>() + "`");
      EXPECT_EQ(cells[8], fmt(op["budget"]) + " " + op["unit"].get<std::string>());
    }
    const json& p = lib["properties"];
    EXPECT_NE(md.find("Passed " + fmt(p["passed"]) + ", failed " + fmt(p["failed"]) + ", skipped " + fmt(p["skipped"]),
                      sec),
              std::string::npos);
    for (const json& law : p["laws"])
      EXPECT_EQ(md.find("- `" + law["law"].get<std::string>() + "`", sec) != std::string::npos,
                law["status"] == "failed")
          << law.dump();
    for (const json& f : lib["findings"])
      EXPECT_NE(md.find("- **" + f["class"].get<std::string>() + "** `" + f["operation"].get<std::string>() + "`", sec),
                std::string::npos)
          << f.dump();
  }
  // A | from the data stays inside its cell.
  EXPECT_NE(md.find("from\\_matrix keeps w's sign \\| no rule found"), std::string::npos);
}

TEST(AuditRender, TextFromTheReportIsEscaped) {
  const json r = sample_report();
  const std::string html = render_html(r), md = render_markdown(r);
  ASSERT_NE(r.dump().find("<script>"), std::string::npos);  // the data does need escaping
  EXPECT_EQ(count(html, "<script"), 0u);
  EXPECT_EQ(count(html, "</script"), 0u);
  EXPECT_GE(count(html, "&lt;script&gt;alert(&quot;x&quot;)&amp;&#39;&lt;/script&gt;"), 2u);
  EXPECT_EQ(count(md, "<script"), 0u);
  EXPECT_GE(count(md, "&lt;script&gt;"), 2u);
}

TEST(AuditRender, HtmlReferencesNothingOutsideItself) {
  const json r = sample_report();
  std::string html = render_html(r);
  for (const char* bad : {"src=", "href=", "url(", "@import", "<link", "<img", "<iframe", "<object", "<embed", "<script"})
    EXPECT_EQ(count(html, bad), 0u) << bad;
  // URLs may appear only as the text of a finding's upstream field.
  std::size_t upstreams = 0;
  for (const json& lib : r["libraries"])
    for (const json& f : lib["findings"])
      if (f["upstream"].is_string()) {
        const std::string u = f["upstream"];
        EXPECT_NE(html.find("<code>" + u + "</code>"), std::string::npos);
        for (auto p = html.find(u); p != std::string::npos; p = html.find(u)) html.erase(p, u.size());
        ++upstreams;
      }
  EXPECT_GE(upstreams, 1u);
  EXPECT_EQ(count(html, "http://"), 0u);
  EXPECT_EQ(count(html, "https://"), 0u);
}

// Per plot: what the data says must be drawn.
void expect_plots_match_data(const json& r, const std::string& html) {
  const std::vector<svg_plot> ps = plots(html);
  std::size_t expected_plots = 0;
  for (const json& lib : r["libraries"])
    for (const json& op : lib["operations"]) {
      const bool has_samples = op.contains("samples") && !op["samples"].empty();
      const bool has_hist = op.contains("histogram") && !op["histogram"]["counts"].empty();
      expected_plots += (has_samples ? 2 : 0) + (has_hist ? 1 : 0);
      for (const svg_plot& p : ps) {
        if (p.library != lib["name"] || p.operation != op["operation"]) continue;
        const std::size_t marks = count(p.body, "class=\"mark\"");
        if (p.kind == "histogram") {
          EXPECT_EQ(marks, op["histogram"]["counts"].size()) << p.library << " " << p.operation;
          continue;
        }
        ASSERT_TRUE(p.kind == "angle-near-0" || p.kind == "angle-near-pi") << p.kind;
        const bool far = p.kind == "angle-near-pi";
        std::size_t n = 0, infs = 0, nans = 0, over = 0;
        const double budget = op["budget"];
        for (std::size_t i : expected_drawn(op["samples"])) {
          const json& s = op["samples"][i];
          if ((s["angle"].get<double>() > std::numbers::pi / 2) != far) continue;
          ++n;
          infs += is_inf(s["error"]);
          nans += is_nan(s["error"]);
          over += s["error"].is_number() && s["error"].get<double>() > budget;
        }
        EXPECT_EQ(marks, n) << p.library << " " << p.operation << " " << p.kind;
        EXPECT_EQ(count(group(p.body, "inf"), "class=\"mark\""), infs) << p.library << " " << p.operation;
        EXPECT_EQ(count(group(p.body, "nan"), "class=\"mark\""), nans) << p.library << " " << p.operation;
        EXPECT_EQ(count(group(p.body, "over"), "class=\"mark\""), over) << p.library << " " << p.operation;
        EXPECT_EQ(count(p.body, "class=\"budget\""), 1u);
      }
    }
  EXPECT_EQ(ps.size(), expected_plots);
  EXPECT_EQ(count(html, "class=\"plot\""), expected_plots);
}

TEST(AuditRender, PlotsAndMarksMatchTheData) {
  const json r = sample_report();
  expect_plots_match_data(r, render_html(r));
}

TEST(AuditRender, ExtremeSamplesSitOnTheEdges) {
  const json r = sample_report();
  const std::vector<svg_plot> ps = plots(render_html(r));
  std::size_t checked_zero_error = 0, checked_zero_x = 0;
  for (const json& lib : r["libraries"])
    for (const json& op : lib["operations"])
      for (const json& s : op.value("samples", json::array())) {
        const double a = s["angle"];
        const bool far = a > std::numbers::pi / 2;
        for (const svg_plot& p : ps) {
          if (p.library != lib["name"] || p.operation != op["operation"] ||
              p.kind != (far ? "angle-near-pi" : "angle-near-0"))
            continue;
          const std::vector<double> cx = all_attr(p.body, "cx"), cy = all_attr(p.body, "cy");
          ASSERT_FALSE(cx.empty());
          // Error 0: on the bottom edge (the largest cy of any mark).
          if (s["error"] == 0) {
            EXPECT_EQ(mark_attr(p.body, s["id"], "cy"), *std::max_element(cy.begin(), cy.end()));
            ++checked_zero_error;
          }
          // Angle 0 (near-0 panel) and angle pi (near-pi panel): on the left edge.
          if (a == 0 || a == std::numbers::pi) {
            EXPECT_EQ(mark_attr(p.body, s["id"], "cx"), *std::min_element(cx.begin(), cx.end()));
            ++checked_zero_x;
          }
          // inf and nan: in the top band, above every finite error.
          if (!s["error"].is_number()) {
            for (double y : all_attr(group(p.body, "within") + group(p.body, "over"), "cy")) {
              EXPECT_LT(mark_attr(p.body, s["id"], "cy"), y);
            }
          }
        }
      }
  EXPECT_GE(checked_zero_error, 3u);
  EXPECT_GE(checked_zero_x, 4u);
}

// 5000 samples: a subsample is drawn, and the worst is in it.
TEST(AuditRender, SubsampleKeepsTheWorst) {
  for (const json& worst_error : {json(1.0e5), json("inf")}) {
    json r = sample_report();
    quatref::test::splitmix64_core rng{0x5eed};
    json samples = json::array();
    const std::size_t n = 5000, worst_at = 3001;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = static_cast<double>(rng.next() >> 11) * 0x1p-53;
      const double angle = i % 2 ? std::pow(10.0, -16 * u) : std::numbers::pi - std::pow(10.0, -15 * u);
      char id[17];
      std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(rng.next()));
      samples.push_back({{"angle", angle}, {"error", i == worst_at ? worst_error : json(4 * u)}, {"id", id}});
    }
    json& op = r["libraries"][0]["operations"][2];
    ASSERT_EQ(op["operation"], "to_matrix");
    op["samples"] = samples;
    const std::string html = render_html(r);
    expect_plots_match_data(r, html);
    // Subsampled at all, to at most 2000, and the worst (not on the k-grid) drawn.
    const std::vector<std::size_t> drawn = expected_drawn(samples);
    ASSERT_LE(drawn.size(), 2000u);
    ASSERT_NE(worst_at % ((n + 1998) / 1999), 0u);
    std::size_t marks = 0;
    for (const svg_plot& p : plots(html))
      if (p.library == "eigen" && p.operation == "to_matrix" && p.kind != "histogram")
        marks += count(p.body, "class=\"mark\"");
    EXPECT_EQ(marks, drawn.size());
    EXPECT_LE(marks, 2000u);
    EXPECT_EQ(count(html, "data-id=\"" + samples[worst_at]["id"].get<std::string>() + "\""), 1u);
  }
}

TEST(AuditRender, WrongFormatThrows) {
  json r = sample_report();
  r["format"] = "quatref-audit/2";
  EXPECT_THROW(render_markdown(r), std::invalid_argument);
  EXPECT_THROW(render_html(r), std::invalid_argument);
  r.erase("format");
  EXPECT_THROW(render_html(r), std::invalid_argument);
  EXPECT_THROW(render_markdown(json::array()), std::invalid_argument);
  try {
    render_html(json{{"format", "quatref-vectors/1"}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("quatref-audit/1"), std::string::npos) << e.what();
  }
}

TEST(AuditRender, MissingAndNullFieldsDoNotThrow) {
  const json minimal = {{"format", "quatref-audit/1"}};
  EXPECT_NO_THROW(render_markdown(minimal));
  EXPECT_NO_THROW(render_html(minimal));
  const json sparse = json::parse(R"({
    "format": "quatref-audit/1", "generated": null, "quatref_version": null, "vectors": null,
    "libraries": [
      {"name": "x", "version": null, "kind": null, "command": null, "declared": null, "fingerprint": null,
       "operations": [{"operation": "rotate", "available": true, "unit": null, "budget": null, "worst": null,
                       "samples": [{"angle": null, "error": null}, {"angle": 0.5, "error": "nan"}],
                       "histogram": {"edges": [], "counts": [3]}},
                      {"operation": "exp", "available": false}],
       "properties": {"passed": null, "laws": [{"law": "l", "status": "failed", "message": null}]},
       "findings": [{"class": "defect"}]},
      {"name": "y"}],
    "summary": [{"library": "x", "operation": "rotate", "worst": "nan", "within_budget": null, "bound": "proven"}]
  })");
  std::string md, html;
  ASSERT_NO_THROW(md = render_markdown(sparse));
  ASSERT_NO_THROW(html = render_html(sparse));
  EXPECT_NE(md.find("| `rotate` | nan ? (proven) | n/a |"), std::string::npos) << md;
  // One drawable sample (nan, near 0) and a histogram of one bin.
  EXPECT_EQ(count(html, "class=\"plot\""), 3u);
  EXPECT_EQ(count(html, "class=\"mark\""), 2u);
}

}  // namespace

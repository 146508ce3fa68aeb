// Rendering of an audit report (tools/audit/REPORT-FORMAT.md, `quatref-audit/1`)
// as Markdown and as one self-contained HTML file. Both are computed from the
// JSON alone, so that a stored audit.json can be re-rendered without re-running
// the audit (and so that the renderer can be tested on a synthetic report).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace quatref::audit {

// The Markdown summary: title, cross-library summary table, and per library
// its fingerprint, operations, properties and findings.
// Throws std::invalid_argument if report["format"] is not "quatref-audit/1";
// otherwise tolerates missing, null and empty fields (shown as "—" or omitted).
std::string render_markdown(const nlohmann::json& report);

// The same content as one HTML5 file with inline CSS and inline SVG plots (error
// against rotation angle near 0 and near pi, error histogram); no scripts, no
// external references. Same contract as render_markdown.
std::string render_html(const nlohmann::json& report);

}  // namespace quatref::audit

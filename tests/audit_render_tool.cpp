// audit_render_tool IN.json OUT.html OUT.md: renders an audit report with
// tools/audit/render.hpp, for the headless-browser test (audit_html_chromium_test.sh)
// and for looking at a report by hand.
#include "render.hpp"

#include <nlohmann/json.hpp>

#include <exception>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: audit_render_tool IN.json OUT.html OUT.md\n";
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    if (!in) throw std::runtime_error(std::string("cannot read ") + argv[1]);
    const nlohmann::json report = nlohmann::json::parse(in);
    std::ofstream(argv[2], std::ios::binary) << quatref::audit::render_html(report);
    std::ofstream(argv[3], std::ios::binary) << quatref::audit::render_markdown(report);
  } catch (const std::exception& e) {
    std::cerr << "audit_render_tool: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

// `quatref audit`: third-party libraries probed, checked and reported
// (tools/audit/README.md, tools/audit/REPORT-FORMAT.md).
#include "cli.hpp"

#include "audit/audit.hpp"
#include "audit/render.hpp"

#include <quatref/vectors/check.hpp>
#include <quatref/vectors/exec_subject.hpp>
#include <quatref/vectors/numbers.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

namespace quatref::cli {

namespace {

std::string utc_date() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char b[16];
    std::strftime(b, sizeof b, "%Y-%m-%d", &tm);
    return b;
}

}  // namespace

audit_run run_audits(const std::vector<audit::library>& todo, const audit::audit_options& options, const std::string& out) {
    const std::filesystem::path dir = out;
    audit::audit_options o = options;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        std::fprintf(stderr, "quatref audit: %s: cannot create the folder: %s\n", dir.c_str(), ec.message().c_str());
        return {2, 0};
    }
    o.work_dir = dir / ".work";
    audit::json report;
    report["format"] = "quatref-audit/1";
    report["generated"] = utc_date();
    report["quatref_version"] = std::string("quatref ") + QUATREF_VERSION_STRING;
    // The vectors' path relative to the source tree when inside it (a committed
    // report must not name the machine it was made on).
    std::string vpath = o.vectors.string();
    const std::string src = std::string(QUATREF_SOURCE_DIR) + "/";
    if (vpath.rfind(src, 0) == 0) vpath = vpath.substr(src.size());
    report["vectors"] = o.level2_count > 0
                            ? audit::json{{"path", nullptr}, {"level", 2}, {"format", "quatref-vectors/1"},
                                          {"count_per_operation", o.level2_count}, {"seed", o.level2_seed}}
                            : audit::json{{"path", vpath}, {"level", 1}, {"format", "quatref-vectors/1"}};
    audit::json libs = audit::json::array();
    try {
        for (auto& l : audit::audit_libraries(todo, o)) libs.push_back(std::move(l));
    } catch (const vec::vector_file_error& e) {
        std::fprintf(stderr, "quatref audit: bad vector file: %s\n", e.what());
        return {2, 0};
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "quatref audit: %s\n", e.what());
        return {2, 0};
    }
    long unconfirmed = 0;
    for (const auto& l : libs)
        for (const auto& f : l["findings"])
            if (!f["confirmed"].get<bool>()) {
                ++unconfirmed;
                std::fprintf(stderr, "quatref audit: %s: finding %s no longer reproduces (%s)\n",
                             l["name"].get<std::string>().c_str(), f["id"].get<std::string>().c_str(),
                             f["error"].get<std::string>().c_str());
            }
    report["libraries"] = libs;
    report["summary"] = audit::summary_rows(libs);
    std::filesystem::remove_all(o.work_dir, ec);
    try {
        const std::string text = report.dump();  // once: the file, and the renderers' (unordered) json
        vec::write_file_atomically(dir / "audit.json", text + "\n");
        const nlohmann::json plain = nlohmann::json::parse(text);
        vec::write_file_atomically(dir / "audit.md", audit::render_markdown(plain));
        vec::write_file_atomically(dir / "audit.html", audit::render_html(plain));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "quatref audit: %s\n", e.what());
        return {2, 0};
    }
    for (const auto& l : libs) {
        long run = 0, failed = 0, available = 0;
        for (const auto& op : l["operations"])
            if (op.value("available", false)) ++available, run += op["run"].get<long>(), failed += op["failed"].get<long>();
        std::printf("%-18s %-44s convention %s%s: %ld operations, %ld tests, %ld failed; laws %ld passed, %ld failed; %zu findings\n",
                    l["name"].get<std::string>().c_str(), l["version"].get<std::string>().c_str(),
                    (l["fingerprint"]["convention"]["product"].get<std::string>() + "/" +
                     l["fingerprint"]["convention"]["sense"].get<std::string>() + "/" +
                     l["fingerprint"]["convention"]["storage"].get<std::string>() +
                     (l["fingerprint"]["convention"]["precision"] == "binary32" ? "/binary32" : "")).c_str(),
                    l["fingerprint"]["consistent"].get<bool>() ? "" : " (INCONSISTENT)", available, run, failed,
                    l["properties"]["passed"].get<long>(), l["properties"]["failed"].get<long>(), l["findings"].size());
    }
    return {0, unconfirmed};
}

int cmd_audit(int argc, char** argv) {
    std::vector<std::string> lib_names;
    std::string exec, convention, out = "quatref-audit";
    std::string render;
    bool all = false, list = false;
    audit::audit_options o;
    o.vectors = default_vectors_dir();
    o.findings_dir = std::filesystem::path(QUATREF_SOURCE_DIR) / "tools" / "audit" / "findings";
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--lib") lib_names.push_back(option_value(argc, argv, i));
        else if (a == "--exec") exec = option_value(argc, argv, i);
        else if (a == "--convention") convention = option_value(argc, argv, i);
        else if (a == "--all") all = true;
        else if (a == "--list") list = true;
        else if (a == "--shrink") o.shrink = true;
        else if (a == "--render") render = option_value(argc, argv, i);
        else if (a == "--out") out = option_value(argc, argv, i);
        else if (a == "--vectors") o.vectors = option_value(argc, argv, i);
        else if (a == "--findings") o.findings_dir = option_value(argc, argv, i);
        else if (a == "--level") {
            const long l = parse_long(a, option_value(argc, argv, i));
            if (l != 1 && l != 2) throw usage_error("--level must be 1 or 2");
            o.props_level = static_cast<int>(l);
            if (l == 2) o.shrink = true, o.level2_count = o.level2_count ? o.level2_count : 1000000;
        } else if (a == "--count") {
            o.level2_count = parse_long(a, option_value(argc, argv, i));
            if (o.level2_count <= 0) throw usage_error("--count must be positive");
        } else if (a == "--seed") {
            o.level2_seed = parse_u64(a, option_value(argc, argv, i));
        } else if (a == "--timeout") {
            o.timeout = static_cast<double>(parse_long(a, option_value(argc, argv, i)));
            if (o.timeout <= 0) throw usage_error("--timeout must be positive (seconds)");
        } else throw usage_error("unknown option " + a);
    }
    if (!render.empty()) {
        // A stored report rendered again (a committed report keeps only its JSON and Markdown).
        try {
            std::ifstream in(render);
            if (!in) throw std::runtime_error(render + ": cannot be read");
            const nlohmann::json doc = nlohmann::json::parse(in);
            std::filesystem::create_directories(out);
            vec::write_file_atomically(std::filesystem::path(out) / "audit.md", audit::render_markdown(doc));
            vec::write_file_atomically(std::filesystem::path(out) / "audit.html", audit::render_html(doc));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "quatref audit: --render %s: %s\n", render.c_str(), e.what());
            return 2;
        }
        std::printf("rendered %s into %s/audit.md and audit.html\n", render.c_str(), out.c_str());
        return 0;
    }
    const auto known = audit::known_libraries(QUATREF_SOURCE_DIR);
    if (list) {
        for (const auto& l : known)
            std::printf("%-18s %-11s %s\n", l.name.c_str(), l.kind.c_str(), l.unavailable.empty() ? "available" : ("unavailable: " + l.unavailable).c_str());
        return 0;
    }
    if ((all ? 1 : 0) + (lib_names.empty() ? 0 : 1) + (exec.empty() ? 0 : 1) != 1)
        throw usage_error("audit needs exactly one of --lib NAME (repeatable), --exec 'COMMAND' or --all (quatref audit --list)");
    if (!convention.empty() && exec.empty()) throw usage_error("--convention is for --exec");

    std::vector<audit::library> todo;
    if (all) {
        for (const auto& l : known)
            if (l.unavailable.empty()) todo.push_back(l);
            else std::fprintf(stderr, "quatref audit: skipping %s: %s\n", l.name.c_str(), l.unavailable.c_str());
    } else if (!lib_names.empty()) {
        for (const auto& name : lib_names) {
            const auto it = std::find_if(known.begin(), known.end(), [&](const audit::library& l) { return l.name == name; });
            if (it == known.end()) throw usage_error("unknown library '" + name + "' (quatref audit --list)");
            if (std::any_of(todo.begin(), todo.end(), [&](const audit::library& l) { return l.name == name; }))
                throw usage_error("--lib " + name + " given twice");
            if (!it->unavailable.empty()) {
                std::fprintf(stderr, "quatref audit: %s is not available here: %s\n", name.c_str(), it->unavailable.c_str());
                return 2;
            }
            todo.push_back(*it);
        }
    } else {
        audit::library l;
        l.kind = "protocol";
        l.command = exec;
        try {
            l.declared = vec::parse_convention(convention);
        } catch (const std::invalid_argument& e) {
            throw usage_error(e.what());
        }
        try {
            vec::exec_options eo;
            eo.command = exec;
            eo.convention = l.declared;
            eo.timeout_seconds = o.timeout;
            l.name = vec::make_exec_subject(eo)->name();
        } catch (const std::runtime_error& e) {
            std::fprintf(stderr, "quatref audit: %s\n", e.what());
            return 2;
        }
        todo.push_back(l);
    }

    const audit_run r = run_audits(todo, o, out);
    if (r.status == 2) return 2;
    std::printf("report: %s/audit.json\n", out.c_str());
    // The libraries' failures are the report's content, not an error of the
    // audit; a recorded finding that no longer reproduces is (exit 1).
    return r.unconfirmed ? 1 : 0;
}

}  // namespace quatref::cli

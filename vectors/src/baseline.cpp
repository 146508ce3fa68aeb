// quatref vectors — accuracy baselines (baseline.hpp).
#include <quatref/vectors/baseline.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace quatref::vec {

namespace {

constexpr const char* magic = "# quatref baseline 1";

/// Round-trip text of a double: 17 significant digits ("inf" for infinity).
std::string exact_text(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}
/// Short text for messages.
std::string short_text(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.4g", x);
    return b;
}
std::string share_text(long cr, long n) {
    char b[64];
    std::snprintf(b, sizeof b, "%.2f%% (%ld/%ld)", n ? 100.0 * static_cast<double>(cr) / static_cast<double>(n) : 0.0,
                  cr, n);
    return b;
}

std::vector<std::string> split_tabs(const std::string& line) {
    std::vector<std::string> f;
    std::size_t start = 0;
    for (;;) {
        const std::size_t t = line.find('\t', start);
        f.push_back(line.substr(start, t == std::string::npos ? std::string::npos : t - start));
        if (t == std::string::npos) return f;
        start = t + 1;
    }
}

double number_field(const std::string& s, const std::string& where) {
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || std::isnan(x) || x < 0)
        throw baseline_error(where + ": want a non-negative number, got \"" + s + "\"");
    return x;
}
long count_field(const std::string& s, const std::string& where) {
    errno = 0;
    char* end = nullptr;
    const long long n = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno != 0 || n < 0) throw baseline_error(where + ": want a count, got \"" + s + "\"");
    return static_cast<long>(n);
}

}  // namespace

baseline baseline_of(const check_report& r) {
    baseline b;
    b.subject = r.subject;
    b.convention = r.convention.str();
    for (const auto& [key, flags] : r.cells)
        for (const auto& [flag, c] : flags)
            if (!c.errors.empty())
                b.rows.push_back({key, flag, static_cast<long>(c.errors.size()), c.worst, c.p99(), c.components,
                                  c.components_correctly_rounded});
    return b;
}

std::string baseline_text(const baseline& b) {
    std::ostringstream os;
    os << magic << "\n"
       << "# subject\t" << b.subject << "\n"
       << "# convention\t" << b.convention << "\n"
       << "# What this implementation achieved, per operation and flag: `quatref check --baseline FILE`\n"
       << "# fails when a worst or p99 error grows or the correctly rounded share shrinks (vectors/README.md,\n"
       << "# \"Baselines\"); re-record with --write-baseline only to tighten, or with the reason in the commit.\n"
       << "# operation\tflag\tmeasured\tworst\tp99\tcorrectly_rounded\tcomponents\n";
    for (const auto& row : b.rows)
        os << row.key << "\t" << row.flag << "\t" << row.measured << "\t" << exact_text(row.worst) << "\t"
           << exact_text(row.p99) << "\t" << row.components_correctly_rounded << "\t" << row.components << "\n";
    return os.str();
}

baseline parse_baseline(const std::string& text, const std::string& name) {
    baseline b;
    std::istringstream in(text);
    std::string line;
    long n = 0;
    std::map<std::pair<std::string, std::string>, bool> seen;
    while (std::getline(in, line)) {
        ++n;
        const std::string where = name + ":" + std::to_string(n);
        if (n == 1) {
            if (line != magic) throw baseline_error(where + ": not a quatref baseline (want \"" + magic + "\")");
            continue;
        }
        if (line.empty()) continue;
        if (line[0] == '#') {
            const auto f = split_tabs(line);
            if (f.size() == 2 && f[0] == "# subject") b.subject = f[1];
            if (f.size() == 2 && f[0] == "# convention") b.convention = f[1];
            continue;
        }
        const auto f = split_tabs(line);
        if (f.size() != 7) throw baseline_error(where + ": want 7 tab-separated fields, got " + std::to_string(f.size()));
        baseline_row row{f[0], f[1], count_field(f[2], where), number_field(f[3], where), number_field(f[4], where),
                         count_field(f[6], where), count_field(f[5], where)};
        if (row.components_correctly_rounded > row.components)
            throw baseline_error(where + ": more correctly rounded components than components");
        if (seen[{row.key, row.flag}]) throw baseline_error(where + ": " + row.key + " " + row.flag + " twice");
        seen[{row.key, row.flag}] = true;
        b.rows.push_back(row);
    }
    if (n == 0) throw baseline_error(name + ": empty (want \"" + magic + "\")");
    if (b.subject.empty() || b.convention.empty())
        throw baseline_error(name + ": no \"# subject\" or \"# convention\" line");
    return b;
}

baseline read_baseline_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw baseline_error("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return parse_baseline(text.str(), path);
}

baseline loosest(const baseline& a, const baseline& b) {
    if (a.subject != b.subject || a.convention != b.convention)
        throw baseline_error("cannot widen a baseline of " + a.subject + " (" + a.convention + ") with one of " + b.subject +
                             " (" + b.convention + ")");
    baseline out = a;
    std::map<std::pair<std::string, std::string>, std::size_t> at;
    for (std::size_t i = 0; i < out.rows.size(); ++i) at[{out.rows[i].key, out.rows[i].flag}] = i;
    for (const auto& row : b.rows) {
        const auto k = at.find({row.key, row.flag});
        if (k == at.end()) {
            out.rows.push_back(row);
            continue;
        }
        baseline_row& t = out.rows[k->second];
        t.worst = std::max(t.worst, row.worst);
        t.p99 = std::max(t.p99, row.p99);
        t.measured = std::max(t.measured, row.measured);
        if (static_cast<long long>(row.components_correctly_rounded) * t.components <
            static_cast<long long>(t.components_correctly_rounded) * row.components)
            t.components_correctly_rounded = row.components_correctly_rounded, t.components = row.components;
    }
    return out;
}

baseline_comparison compare_with_baseline(const check_report& r, const baseline& b) {
    if (b.subject != r.subject)
        throw baseline_error("the baseline is of subject " + b.subject + ", this run of " + r.subject);
    if (b.convention != r.convention.str())
        throw baseline_error("the baseline is of convention " + b.convention + ", this run of " + r.convention.str());
    baseline_comparison out;
    std::map<std::pair<std::string, std::string>, bool> recorded;
    for (const auto& row : b.rows) {
        recorded[{row.key, row.flag}] = true;
        const std::string what = row.key + " " + row.flag;
        const auto k = r.cells.find(row.key);
        const cell* c = nullptr;
        if (k != r.cells.end())
            if (const auto f = k->second.find(row.flag); f != k->second.end()) c = &f->second;
        if (c == nullptr || c->errors.empty()) {
            out.regressions.push_back(what + ": no longer measured (the baseline has " + std::to_string(row.measured) +
                                      " errors)");
            continue;
        }
        ++out.compared;
        const double p99 = c->p99();
        if (c->worst > row.worst)
            out.regressions.push_back(what + ": worst " + short_text(row.worst) + " -> " + short_text(c->worst) + " " +
                                      c->unit + " (test " + c->worst_id + ")");
        else if (c->worst < row.worst)
            out.improvements.push_back(what + ": worst " + short_text(row.worst) + " -> " + short_text(c->worst));
        if (p99 > row.p99)
            out.regressions.push_back(what + ": p99 " + short_text(row.p99) + " -> " + short_text(p99) + " " + c->unit);
        else if (p99 < row.p99)
            out.improvements.push_back(what + ": p99 " + short_text(row.p99) + " -> " + short_text(p99));
        // Shares compared exactly, by cross-multiplication (counts below 2^31 each).
        const long long was = static_cast<long long>(row.components_correctly_rounded) * c->components;
        const long long now = static_cast<long long>(c->components_correctly_rounded) * row.components;
        const std::string shares = share_text(row.components_correctly_rounded, row.components) + " -> " +
                                   share_text(c->components_correctly_rounded, c->components);
        if (now < was) out.regressions.push_back(what + ": correctly rounded " + shares);
        else if (now > was) out.improvements.push_back(what + ": correctly rounded " + shares);
    }
    for (const auto& [key, flags] : r.cells)
        for (const auto& [flag, c] : flags)
            if (!c.errors.empty() && !recorded.count({key, flag})) out.new_cells.push_back(key + " " + flag);
    return out;
}

}  // namespace quatref::vec

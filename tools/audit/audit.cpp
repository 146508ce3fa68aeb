// The audit of one library (audit.hpp).
#include "audit.hpp"
#include "euler_judge.hpp"
#include "shrink.hpp"

#include <quatref/vectors/budgets.hpp>

#include <quatref/vectors/catalogue.hpp>
#include <quatref/vectors/cases.hpp>
#include <quatref/vectors/check.hpp>
#include <quatref/vectors/exec_subject.hpp>
#include <quatref/vectors/generate.hpp>
#include <quatref/reference/random.hpp>
#include <quatref/vectors/numbers.hpp>
#include <quatref/properties/suite.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

namespace quatref::audit {

namespace {

/// A subject seen under another convention (the probed one): the checker and
/// the laws pick their vectors and conventions from convention().
class convention_override final : public vec::subject {
public:
    convention_override(vec::subject& s, vec::convention_spec c) : s_(s), c_(std::move(c)) {}
    std::string name() const override { return s_.name(); }
    std::string version() const override { return s_.version(); }
    vec::convention_spec convention() const override { return c_; }
    vec::call_result call(const std::string& op, const vec::values& in) override { return s_.call(op, in); }

private:
    vec::subject& s_;
    vec::convention_spec c_;
};

json error_value(double e) {
    if (std::isnan(e)) return "nan";
    if (std::isinf(e)) return "inf";
    return e;
}
json convention_json(const vec::convention_spec& c) {
    return {{"product", c.product}, {"sense", c.sense}, {"storage", c.storage}, {"precision", c.precision}};
}

constexpr double kPi = 3.14159265358979323846;

/// The rotation angle in [0, pi] of an input, and pi minus it computed
/// directly (near pi, pi - angle in double would lose everything below ulp(pi)).
struct angle_pair {
    double angle, pi_minus;
};
angle_pair quat_angle(const std::vector<double>& q) {
    const double v = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), w = std::fabs(q[0]);
    return {2 * std::atan2(v, w), 2 * std::atan2(w, v)};
}
angle_pair folded(double a) {  // any angle folded to the rotation angle in [0, pi]
    a = std::fmod(std::fabs(a), 2 * kPi);
    if (a > kPi) a = 2 * kPi - a;
    return {a, kPi - a};
}
/// The input's rotation angle, for the error-against-angle plots; false when
/// the operation's input is not a rotation.
bool input_angle(const vec::operation_info& op, const vec::values& in, angle_pair& out) {
    const std::string& n = op.name;
    for (const auto& x : in)
        for (double d : x)
            if (!std::isfinite(d)) return false;
    if (n == "rotate" || n == "to_matrix" || n == "to_axis_angle" || n == "to_rotation_vector" || n == "log" ||
        n == "normalize" || n == "derivative") {
        if (in[0][0] == 0 && in[0][1] == 0 && in[0][2] == 0 && in[0][3] == 0) return false;
        out = quat_angle(in[0]);
        return true;
    }
    if (n == "slerp" || n == "angle_between" || n == "error_quaternion") {
        const auto &a = in[0], &b = in[1];  // the angle of a* b (the rotation between them)
        const std::vector<double> d = {a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3],
                                       a[0] * b[1] - a[1] * b[0] - (a[2] * b[3] - a[3] * b[2]),
                                       a[0] * b[2] - a[2] * b[0] - (a[3] * b[1] - a[1] * b[3]),
                                       a[0] * b[3] - a[3] * b[0] - (a[1] * b[2] - a[2] * b[1])};
        if (d[0] == 0 && d[1] == 0 && d[2] == 0 && d[3] == 0) return false;
        out = quat_angle(d);
        return true;
    }
    if (n == "from_matrix") {
        const auto& m = in[0];
        const double sx = m[7] - m[5], sy = m[2] - m[6], sz = m[3] - m[1];
        const double s = std::sqrt(sx * sx + sy * sy + sz * sz), c = m[0] + m[4] + m[8] - 1;
        out = {std::atan2(s, c), std::atan2(s, -c)};
        return true;
    }
    if (n == "from_axis_angle") return out = folded(in[1][0]), true;
    if (n == "from_rotation_vector") return out = folded(std::sqrt(in[0][0] * in[0][0] + in[0][1] * in[0][1] + in[0][2] * in[0][2])), true;
    if (n == "propagate") {
        const double w = std::sqrt(in[1][0] * in[1][0] + in[1][1] * in[1][1] + in[1][2] * in[1][2]);
        return out = folded(w * in[2][0]), true;
    }
    return false;
}

json histogram(const std::vector<double>& errors) {
    const std::vector<double> edges = {0, 0.125, 0.25, 0.5, 1, 2, 4, 8, 16, 32, 64, 128, 1024, 1048576};
    std::vector<long> counts(edges.size(), 0);
    for (double e : errors) {
        std::size_t i = edges.size() - 1;
        if (!std::isnan(e))
            while (i > 0 && e < edges[i]) --i;
        ++counts[i];
    }
    return {{"edges", edges}, {"counts", counts}};
}

struct sample {
    double angle, pi_minus, error;
    std::string id;
};

std::string hex_list(const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : " ") + vec::format_hex(x);
    return s;
}
std::string hex_values(const vec::values& vs) {
    std::string s;
    for (const auto& v : vs) s += (s.empty() ? "" : " | ") + hex_list(v);
    return s;
}

bool command_succeeds(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()) == 0; }

const std::set<std::string> kOwnSubjects = {"reference-double", "reference-float", "naive", "fast", "fast-accurate", "fast-batch"};

/// The failures of one operation, shrunk: the first failure of each distinct
/// (failure kind, flags) class, at most four, duplicates of a result dropped.
json shrink_operation(vec::subject& s, const std::string& op, const vec::check_report& rep,
                      const std::map<std::string, vec::values>& inputs, const audit_options& o) {
    json out = json::array();
    std::set<std::string> classes;
    std::set<vec::values> results;
    for (const auto& f : rep.failures) {
        if (f.what.rfind(op + " [", 0) != 0 || !inputs.count(f.id)) continue;
        std::string cls = f.what.find("> budget") != std::string::npos ? "error" : f.what.substr(f.what.find(':') + 1);
        for (const auto& fl : f.flags) cls += " " + fl;
        if (!classes.insert(cls).second || classes.size() > 4) continue;
        const shrunk r = shrink_failure(s, op, inputs.at(f.id), f.what, o.work_dir);
        if (!results.insert(r.input).second) continue;
        out.push_back({{"from", f.id}, {"flags", f.flags}, {"input", hex_values(r.input)}, {"failure", r.failure},
                       {"rounds", r.rounds}, {"candidates", r.candidates}});
    }
    return out;
}

}  // namespace

std::vector<library> known_libraries(const std::filesystem::path& src) {
    // quatref::fast first: the yardstick, with proven bounds where Gappa proves them.
    std::vector<library> out = {{"fast", "in-process", "", vec::make_builtin_subject("fast")->convention(), ""}};
    for (const auto& n : vec::builtin_subject_names()) {
        if (kOwnSubjects.count(n)) continue;
        out.push_back({n, "in-process", "", vec::make_builtin_subject(n)->convention(), ""});
    }
    const vec::convention_spec wire_last{"hamilton", "scalar_last", "active"};
    const std::string py = "/usr/bin/python3", js = (src / "tools" / "adapters" / "js").string();
    library scipy{"scipy", "protocol", py + " " + (src / "tools" / "adapters" / "scipy_adapter.py").string(), wire_last, ""};
    if (!std::filesystem::exists(src / "tools" / "adapters" / "scipy_adapter.py"))
        scipy.unavailable = "no tools/adapters/scipy_adapter.py under " + src.string();
    else if (!command_succeeds(py + " -c 'import scipy.spatial.transform'")) scipy.unavailable = py + " cannot import scipy (python3-scipy)";
    out.push_back(scipy);
    std::string js_missing;
    if (!std::filesystem::exists(js + "/threejs_adapter.mjs")) js_missing = "no adapters under " + js;
    else if (!command_succeeds("command -v node")) js_missing = "no node (nodejs)";
    else if (!std::filesystem::exists(js + "/node_modules/three") || !std::filesystem::exists(js + "/node_modules/gl-matrix"))
        js_missing = js + "/node_modules missing (tools/adapters/js/setup)";
    out.push_back({"threejs", "protocol", "node " + js + "/threejs_adapter.mjs", wire_last, js_missing});
    vec::convention_spec wire_last_float = wire_last;
    wire_last_float.precision = "binary32";  // Float32Array storage: every result is a float
    out.push_back({"glmatrix-float32", "protocol", "node " + js + "/glmatrix_adapter.mjs --array-type float32", wire_last_float, js_missing});
    out.push_back({"glmatrix-array", "protocol", "node " + js + "/glmatrix_adapter.mjs --array-type array", wire_last, js_missing});
    return out;
}

std::vector<finding_check> reproduce_findings(vec::subject& s, const vec::convention_spec& c, const std::string& lib,
                                              const audit_options& o, json* findings_out) {
    const auto path = o.findings_dir / (lib + ".json");
    std::vector<finding_check> out;
    if (!std::filesystem::exists(path)) return out;
    std::ifstream in(path);
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
    }
    const auto bad = [&](const std::string& id, const std::string& why) {
        throw std::runtime_error(path.string() + (id.empty() ? "" : ": finding " + id) + ": " + why);
    };
    if (!doc.is_object() || doc.value("format", "") != "quatref-findings/1") bad("", "\"format\" must be \"quatref-findings/1\"");
    if (!doc.contains("findings") || !doc["findings"].is_array()) bad("", "\"findings\" must be an array");
    std::vector<vec::test_case> cases;
    std::vector<const nlohmann::json*> items;
    std::set<std::string> ids;
    for (const auto& f : doc["findings"]) {
        const std::string id = f.value("id", "");
        if (id.empty() || !ids.insert(id).second) bad(id, "missing or duplicate \"id\"");
        const std::string cls = f.value("class", "");
        if (cls != "defect" && cls != "convention" && cls != "limitation") bad(id, "\"class\" must be defect, convention or limitation");
        vec::test_case tc;
        tc.op = f.value("operation", "");
        const vec::operation_info* op = nullptr;
        try {
            op = &vec::operation(tc.op);
        } catch (const std::invalid_argument& e) {
            bad(id, e.what());
        }
        tc.conv = c;  // inputs canonical; the file stores them in c's order, as the checker expects
        if (!f.contains("input") || !f["input"].is_array() || f["input"].size() != op->inputs.size())
            bad(id, "\"input\" must be an array of " + std::to_string(op->inputs.size()) + " arrays of hex floats");
        for (std::size_t i = 0; i < op->inputs.size(); ++i) {
            std::vector<double> v;
            for (const auto& x : f["input"][i]) {
                if (!x.is_string()) bad(id, "inputs must be hex-float strings");
                try {
                    v.push_back(vec::parse_hex(x.get<std::string>()));
                } catch (const std::invalid_argument& e) {
                    bad(id, e.what());
                }
            }
            const std::size_t want = vec::size_of(op->inputs[i].second);
            if (v.size() != want) bad(id, "input " + op->inputs[i].first + " needs " + std::to_string(want) + " numbers");
            tc.inputs.push_back(v);
        }
        tc.comment = "finding " + id;
        tc.ambiguity = f.value("ambiguity", "");
        cases.push_back(tc);
        items.push_back(&f);
    }
    std::filesystem::create_directories(o.work_dir);
    const auto file = o.work_dir / ("findings-" + lib + ".json");
    const std::vector<std::string> test_ids = vec::write_case_file(file, "findings", cases, "the findings of " + path.string());

    // Run them, remembering each test's observation.
    struct seen_test {
        bool passed = false, measured = false;
        double error = 0;
        std::string answer;
    };
    std::map<std::string, seen_test> seen;
    convention_override cs(s, c);
    const vec::check_report rep = vec::run_check(cs, {file}, [&](const vec::test_observation& t) {
        seen_test st;
        st.passed = t.passed;
        st.measured = t.measured;
        st.error = t.error;
        const auto& a = *t.answer;
        st.answer = a.st == vec::call_result::status::ok ? hex_values(a.outputs)
                    : a.st == vec::call_result::status::error ? "refused: " + a.message
                    : a.st == vec::call_result::status::broken ? "broken: " + a.message : "unsupported";
        seen[t.id] = st;
    });
    // The expected answers, from the file just written.
    std::map<std::string, std::string> expected;
    {
        std::ifstream vf(file);
        const auto vd = nlohmann::json::parse(vf);
        for (const auto& g : vd["groups"])
            for (const auto& t : g["tests"]) {
                std::string e;
                if (t["result"] == "invalid") e = "invalid: " + t.value("reason", "");
                else {
                    // In the operation's output order and canonical (w, x, y, z), as
                    // `input` and `observed` are (the file stores the library's order).
                    const auto& ex = t["result"] == "valid" ? t["expected"] : t["alternatives"][0]["expected"];
                    const auto& info = vec::operation(g["operation"].get<std::string>());
                    vec::values vs;
                    for (const auto& [oname, okind] : info.outputs) {
                        std::vector<double> v;
                        for (const auto& x : ex.at(oname)) v.push_back(vec::parse_hex(x.get<std::string>()));
                        vs.push_back(okind == vec::kind::quat ? vec::from_storage(c.storage, v) : v);
                    }
                    e = hex_values(vs);
                }
                expected[t["id"].get<std::string>()] = e;
            }
    }
    if (findings_out) *findings_out = json::array();
    for (std::size_t i = 0; i < items.size(); ++i) {
        const nlohmann::json& f = *items[i];
        finding_check fc;
        fc.id = f["id"].get<std::string>();
        const std::string& tid = test_ids[i];
        const auto it = seen.find(tid);
        const std::string unit = vec::operation(cases[i].op).m == vec::metric::ulp ? "ulp" : "u";
        if (tid.empty()) fc.error = "the reference could not certify this input";
        else if (it == seen.end()) fc.error = "not run (the library lacks " + cases[i].op + ")";
        else {
            fc.observed = it->second.answer;
            fc.expected = expected[tid];
            if (it->second.measured) {
                char b[64];
                std::snprintf(b, sizeof b, "%.3g %s", it->second.error, unit.c_str());
                fc.error = b;
            } else {
                fc.error = it->second.passed ? "refused, as required" : fc.expected.rfind("invalid", 0) == 0 ? "accepted an input it must refuse" : "refused a valid input";
            }
            // A finding claims a failure of the vectors' standard ("fails", the
            // default) or, for a documented convention, that the library holds
            // to it ("holds").
            const bool wants_failure = f.value("expect", "fails") == "fails";
            fc.confirmed = wants_failure ? !it->second.passed : it->second.passed;
        }
        if (findings_out) {
            json j;
            j["id"] = fc.id;
            j["class"] = f["class"];
            j["operation"] = cases[i].op;
            j["summary"] = f.value("summary", "");
            j["input"] = hex_values(cases[i].inputs);
            j["expected"] = fc.expected;
            j["observed"] = fc.observed;
            j["error"] = fc.error;
            j["source"] = f.value("source", "");
            j["upstream"] = f.contains("upstream") && f["upstream"].is_string() ? json(f["upstream"]) : json(nullptr);
            j["confirmed"] = fc.confirmed;
            findings_out->push_back(j);
        }
        out.push_back(fc);
    }
    (void)rep;
    return out;
}

opened_library open_library(const library& lib, double timeout) {
    opened_library r;
    if (lib.kind == "protocol") {
        vec::exec_options eo;
        eo.command = lib.command;
        eo.timeout_seconds = timeout;
        eo.convention = {"hamilton", "scalar_first", "active"};  // unreordered: the raw wire
        eo.raw_wire = true;
        r.raw = vec::make_exec_subject(eo);
        const trait st = probe_storage(*r.raw);
        eo.raw_wire = false;
        eo.convention = lib.declared;
        eo.convention_stated = true;  // a greeting that says otherwise fails the start, naming both
        if (st.value == "scalar_first" || st.value == "scalar_last") eo.convention.storage = st.value;
        r.canonical = vec::make_exec_subject(eo);
    } else {
        r.canonical = vec::make_builtin_subject(lib.name);
    }
    r.fp = probe(*r.canonical, r.raw.get(), lib.declared);
    return r;
}

namespace {

/// One library under audit: started and probed, then fed vector files (level
/// 1: the committed set; level 2: shards shared with the other libraries of
/// its convention), and finally reported.
class library_run {
public:
    library_run(const library& lib, const audit_options& o)
        : lib_(lib), o_(o), opened_(open_library(lib, o.timeout)), s_(*opened_.canonical, opened_.fp.convention) {}

    const vec::convention_spec& convention() const { return opened_.fp.convention; }
    const library& lib() const { return lib_; }

    /// The families with an operation the library answers at all (a level-1
    /// look), so that level 2 makes only vectors it can be checked on.
    std::vector<std::string> answered_families(const std::vector<std::filesystem::path>& level1) {
        const vec::check_report probe_rep = vec::run_check(s_, level1);
        std::vector<std::string> out;
        for (const auto& fam : vec::families()) {
            bool has = false;
            for (const auto& op : vec::operations())
                for (const auto& [key, cells] : probe_rep.cells)
                    has = has || (op.family == fam && key.rfind(op.name + " [", 0) == 0 && cells.at("*").run > 0);
            if (has) out.push_back(fam);
        }
        return out;
    }

    void check(const std::vector<std::filesystem::path>& files) {
        vec::merge_into(rep_, vec::run_check(s_, files, [this](const vec::test_observation& t) { observe(t); }));
    }

    json finish();

private:
    // Samples for the plots: every test at level 1; at level 2 a reservoir of
    // kMaxSamples per operation (SplitMix64, seed 1: the same report every run),
    // the worst always kept.
    static constexpr std::size_t kMaxSamples = 5000;
    void observe(const vec::test_observation& t) {
        angle_pair a;
        if (t.measured && input_angle(*t.op, *t.inputs, a)) {
            const sample x{a.angle, a.pi_minus, t.error, t.id};
            auto& v = samples_[t.op->name];
            const long n = ++seen_[t.op->name];
            if (v.size() < kMaxSamples) v.push_back(x);
            else if (const auto j = pick_.below(static_cast<std::uint64_t>(n)); j < kMaxSamples) v[j] = x;
            auto w = worst_sample_.find(t.op->name);
            if (w == worst_sample_.end() || !(t.error <= w->second.error)) worst_sample_[t.op->name] = x;
        }
        if (!t.passed && o_.shrink && failing_kept_[t.op->name]++ < 200) failing_inputs_[t.id] = *t.inputs;
        if (t.measured && t.op->name.rfind("to_euler_", 0) == 0) observe_euler(t);
    }
    /// to_euler: the rotation term on its own, and why each failure failed
    /// (euler_judge.hpp), so that a range convention is not counted as inaccuracy.
    void observe_euler(const vec::test_observation& t) {
        const std::string seq = vec::euler_sequence_of(t.op->name);
        const bool single = convention().single();
        const auto& q = (*t.inputs)[0];
        const auto& angles = t.answer->outputs[0];
        double& w = worst_rotation_[t.op->name];
        const double rot = euler_rotation_error(seq, q, angles, single);
        if (!(rot <= w)) w = std::isnan(rot) ? INFINITY : rot;
        if (t.passed) return;
        const euler_function* fn = nullptr;
        for (const auto& f : opened_.fp.euler)
            if (f.operation == t.op->name) fn = &f;
        const euler_failure k = judge_euler_failure(seq, q, angles, vec::budget_for(*t.op).budget, single, fn);
        euler_classes_[t.op->name][name_of(k)]++;
    }

    library lib_;
    const audit_options& o_;
    opened_library opened_;
    convention_override s_;
    vec::check_report rep_;
    std::map<std::string, std::vector<sample>> samples_;
    std::map<std::string, long> seen_;
    std::map<std::string, sample> worst_sample_;
    quatref::ref::splitmix64 pick_{1};
    std::map<std::string, vec::values> failing_inputs_;  // test id -> canonical inputs, for shrinking
    std::map<std::string, long> failing_kept_;
    std::map<std::string, double> worst_rotation_;                      // to_euler: the rotation term, in u
    std::map<std::string, std::map<std::string, long>> euler_classes_;  // to_euler: failures by euler_failure
};

json library_run::finish() {
    const library& lib = lib_;
    const audit_options& o = o_;
    const fingerprint& fp = opened_.fp;
    convention_override& s = s_;
    const vec::check_report& rep = rep_;
    json j;
    j["name"] = lib.name;
    j["version"] = opened_.canonical->version();
    j["kind"] = lib.kind;
    j["command"] = lib.kind == "protocol" ? json(lib.command) : json(nullptr);
    j["declared"] = convention_json(lib.declared);
    json traits = json::array();
    for (const auto& t : fp.traits) traits.push_back({{"trait", t.name}, {"value", t.value}, {"evidence", t.evidence}});
    json euler = json::array();
    for (const auto& e : fp.euler) {
        json ej = {{"operation", e.operation}, {"sequence", e.sequence}, {"consistent", e.consistent}, {"evidence", e.evidence}};
        if (e.operation.rfind("to_", 0) == 0) {
            json rs = json::array(), seen = json::array();
            for (int k = 0; k < 3; ++k) {
                rs.push_back({e.ranges[k].first, e.ranges[k].second});
                seen.push_back({e.observed[k].first, e.observed[k].second});
            }
            ej["ranges"] = rs;
            ej["observed"] = seen;
            ej["canonical_ranges"] = e.canonical_ranges;
            ej["range_text"] = e.range_text;
            ej["lock_rule"] = e.lock_rule;
            ej["gimbal_lock"] = e.gimbal_lock;
        }
        euler.push_back(ej);
    }
    j["fingerprint"] = {{"traits", traits}, {"convention", convention_json(fp.convention)}, {"consistent", fp.consistent},
                        {"problems", fp.problems}, {"euler", euler}};

    for (const auto& entry : worst_sample_) {  // the worst is always drawn
        const sample& w = entry.second;  // (not a structured binding: clang 14 cannot capture one)
        auto& v = samples_[entry.first];
        if (std::none_of(v.begin(), v.end(), [&](const sample& x) { return x.id == w.id; })) v.push_back(w);
    }
    json ops = json::array();
    for (const auto& op : vec::operations()) {
        const vec::cell* all = nullptr;
        for (const auto& [key, flags] : rep.cells)
            if (key.rfind(op.name + " [", 0) == 0) all = &flags.at("*");
        if (!all || all->run == 0) {
            ops.push_back({{"operation", op.name}, {"available", false}});
            continue;
        }
        json oj;
        oj["operation"] = op.name;
        oj["available"] = true;
        // binary32 libraries are measured in float's u and ulp: "u32", "ulp32".
        oj["unit"] = fp.convention.single() ? all->unit + "32" : all->unit;
        oj["budget"] = all->budget;
        oj["run"] = all->run;
        oj["passed"] = all->passed;
        oj["failed"] = all->failed;
        const bool any = !all->errors.empty();
        oj["worst"] = any ? error_value(all->worst) : json(nullptr);
        oj["worst_id"] = any ? json(all->worst_id) : json(nullptr);
        oj["worst_inputs"] = any ? json(all->worst_inputs) : json(nullptr);
        oj["median"] = any ? error_value(all->median()) : json(nullptr);
        oj["p99"] = any ? error_value(all->p99()) : json(nullptr);
        oj["correctly_rounded_share"] = all->components ? json(all->correctly_rounded_share()) : json(nullptr);
        json flags = json::array();
        for (const auto& [key, fl] : rep.cells)
            if (key.rfind(op.name + " [", 0) == 0)
                for (const auto& [flag, c] : fl)
                    if (flag != "*")
                        flags.push_back({{"flag", flag}, {"run", c.run}, {"failed", c.failed},
                                         {"worst", c.errors.empty() ? json(nullptr) : error_value(c.worst)}});
        oj["flags"] = flags;
        json sj = json::array();
        for (const auto& x : samples_[op.name])
            sj.push_back({{"angle", x.angle}, {"pi_minus_angle", x.pi_minus}, {"error", error_value(x.error)}, {"id", x.id}});
        oj["samples"] = sj;
        oj["histogram"] = histogram(all->errors);
        if (op.name.rfind("to_euler_", 0) == 0) {
            const auto w = worst_rotation_.find(op.name);
            oj["worst_rotation"] = w == worst_rotation_.end() ? json(nullptr) : error_value(w->second);
            json fc = json::object();
            for (const euler_failure k : {euler_failure::non_finite, euler_failure::rotation, euler_failure::range_convention, euler_failure::angles})
                fc[name_of(k)] = euler_classes_[op.name][name_of(k)];
            oj["failure_classes"] = fc;
        }
        if (o.shrink) oj["shrunk"] = shrink_operation(s, op.name, rep, failing_inputs_, o);
        ops.push_back(oj);
    }
    j["operations"] = ops;

    // The laws, in the probed convention.
    prop::run_options po;
    po.level = o.props_level;
    po.seed = 1;
    // QUATREF_PROPERTY_CASES, as for every run of the laws (the audit CLI test
    // runs its level-2 audits so under the sanitizers).
    po.cases = prop::options_from_environment().cases;
    // (A binary32 library gets binary32 inputs and float's u: properties/README.md.)
    const std::vector<prop::law_result> laws = prop::run_on_subject(s, po);
    json lj = json::array();
    long passed = 0, failed = 0, skipped = 0;
    for (const auto& l : laws) {
        const char* st = l.st == prop::law_result::status::passed ? "passed" : l.st == prop::law_result::status::failed ? "failed" : "skipped";
        (l.st == prop::law_result::status::passed ? passed : l.st == prop::law_result::status::failed ? failed : skipped)++;
        lj.push_back({{"law", l.name}, {"status", st}, {"message", l.st == prop::law_result::status::passed ? "" : l.message}});
    }
    j["properties"] = {{"passed", passed}, {"failed", failed}, {"skipped", skipped}, {"laws", lj}};

    json findings;
    reproduce_findings(s, fp.convention, lib.name, o, &findings);
    if (findings.is_null()) findings = json::array();
    // An unknown or inconsistent convention is itself a finding: the probe's
    // problems, each as a convention finding confirmed by this run's probe.
    for (std::size_t k = 0; k < fp.problems.size(); ++k)
        findings.push_back({{"id", lib.name + "-fingerprint-" + std::to_string(k + 1)}, {"class", "convention"},
                            {"operation", ""}, {"summary", "fingerprint: " + fp.problems[k]}, {"input", ""},
                            {"expected", ""}, {"observed", ""}, {"error", ""}, {"source", "the probes of tools/audit/fingerprint.cpp"},
                            {"upstream", nullptr}, {"confirmed", true}});
    j["findings"] = findings;
    return j;
}

/// f(), with the library's name put before a runtime_error's message (a
/// vector_file_error names its file already and passes unchanged).
template <class F>
auto naming(const library& lib, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const vec::vector_file_error&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(lib.name + ": " + e.what());
    }
}

}  // namespace

std::vector<json> audit_libraries(const std::vector<library>& libs, const audit_options& o) {
    std::vector<std::unique_ptr<library_run>> runs;
    for (const auto& lib : libs) {
        std::fprintf(stderr, "quatref audit: %s ...\n", lib.name.c_str());
        runs.push_back(naming(lib, [&] { return std::make_unique<library_run>(lib, o); }));
    }
    // The level-1 files, listed (and checked against their manifest) once for all libraries.
    const std::vector<std::filesystem::path> level1 = vec::vector_files(o.vectors);
    if (o.level2_count <= 0) {
        for (auto& r : runs) naming(r->lib(), [&] { r->check(level1); });
    } else {
        // Level 2: the libraries of one probed convention share every shard
        // (made once, checked by each, then deleted: one shard on disk at a
        // time). Shards are by seed, not by index: shard i makes count / shards
        // random cases per group with its own seed (shard 0 also the curated and
        // structured ones), so no shard builds the whole run's cases. The shard
        // plan depends only on --count, --seed and the catalogue, never on which
        // libraries run together: `--lib X` sees the same cases as `--all`.
        std::map<std::string, std::vector<library_run*>> by_convention;
        for (auto& r : runs) by_convention[r->convention().str()].push_back(r.get());
        const long total = o.level2_count * static_cast<long>(vec::operations().size()) * 7 / 4;
        const long shards = std::max(1L, total / std::max(1L, o.shard_cases));
        for (auto& [conv, group] : by_convention) {
            vec::gen_options g;
            g.level = 2;
            g.count = (o.level2_count + shards - 1) / shards;
            g.only = group.front()->convention();
            g.binary32 = g.only->single() ? 2 : 0;
            g.commit = "level-2 audit";
            g.out_dir = o.work_dir / "level2";
            std::map<library_run*, std::set<std::string>> wants;  // each library's families
            std::set<std::string> all;
            for (auto* r : group)
                for (const auto& f : naming(r->lib(), [&] { return r->answered_families(level1); })) wants[r].insert(f), all.insert(f);
            g.families.assign(all.begin(), all.end());
            std::filesystem::create_directories(g.out_dir);
            std::string names;
            for (auto* r : group) names += (names.empty() ? "" : ", ") + r->lib().name;
            for (long i = 0; i < shards; ++i) {
                g.seed = o.level2_seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(i + 1));
                g.curated = i == 0;
                const auto made = vec::generate(g);
                for (auto* r : group) {
                    std::vector<std::filesystem::path> files;
                    for (const auto& f : made)
                        if (wants[r].count(f.family)) files.push_back(f.file);
                    naming(r->lib(), [&] { r->check(files); });
                }
                for (const auto& f : made) std::filesystem::remove(f.file);
                std::fprintf(stderr, "quatref audit: level 2 (%s): %s: shard %ld/%ld checked\n", conv.c_str(), names.c_str(),
                             i + 1, shards);
            }
        }
    }
    std::vector<json> out;
    for (auto& r : runs) out.push_back(naming(r->lib(), [&] { return r->finish(); }));
    return out;
}

json audit_library(const library& lib, const audit_options& o) { return audit_libraries({lib}, o).front(); }

json summary_rows(const json& libraries) {
    // quatref::fast's machine-checked bounds (vectors/proofs/README.md: the
    // largest per-component bound of each script, in u, for the evaluation
    // order fast shares with the reference): upper bounds, where every other
    // figure of the table is the worst error seen, a lower bound.
    const std::map<std::string, double> proven = {{"product", 4.0196}, {"rotate", 14.68}, {"to_matrix", 11.047}};
    json rows = json::array();
    for (const auto& lib : libraries)
        for (const auto& op : lib["operations"]) {
            if (!op.value("available", false)) continue;
            json r = {{"library", lib["name"]}, {"operation", op["operation"]}, {"unit", op["unit"]},
                      {"budget", op["budget"]}, {"worst", op["worst"]}, {"within_budget", op["failed"] == 0},
                      {"failed", op["failed"]}, {"run", op["run"]}, {"bound", "observed"}};
            // to_euler: failures that are only the library's range convention
            // (euler_judge.hpp), and the worst rotation error the angles make.
            if (op.contains("failure_classes")) {
                r["failed_convention"] = op["failure_classes"]["range_convention"];
                r["worst_rotation"] = op["worst_rotation"];
            }
            const auto it = proven.find(op["operation"].get<std::string>());
            if (lib["name"] == "fast" && it != proven.end()) {
                r["observed_worst"] = op["worst"];
                r["worst"] = it->second;
                r["bound"] = "proven";
            }
            rows.push_back(r);
        }
    return rows;
}

}  // namespace quatref::audit

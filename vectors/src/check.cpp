#include <quatref/vectors/check.hpp>
#include <quatref/vectors/euler_metric.hpp>
#include <quatref/vectors/manifest.hpp>

#include <quatref/vectors/numbers.hpp>

#include <quatref/reference/scalar.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace quatref::vec {

namespace {

using json = nlohmann::json;
using mp = quatref::ref::mpfr_real_t<40>;  // measuring errors of doubles needs ~110 bits; 136 here

[[noreturn]] void bad(const std::string& file, const std::string& id, const std::string& what) {
    throw vector_file_error(file + (id.empty() ? "" : ": test " + id) + ": " + what);
}

const json& field(const json& o, const char* key, const std::string& file, const std::string& id) {
    if (!o.is_object() || !o.contains(key)) bad(file, id, std::string("missing \"") + key + "\"");
    return o.at(key);
}

std::string str_field(const json& o, const char* key, const std::string& file, const std::string& id) {
    const json& v = field(o, key, file, id);
    if (!v.is_string()) bad(file, id, std::string("\"") + key + "\" is not a string");
    return v.get<std::string>();
}

/// Reads the named values of an input/output object, checking names and sizes.
std::vector<std::vector<std::string>> read_texts(const json& o, const std::vector<std::pair<std::string, kind>>& names,
                                                 const std::string& what, const std::string& file,
                                                 const std::string& id) {
    if (!o.is_object()) bad(file, id, "\"" + what + "\" is not an object");
    std::vector<std::vector<std::string>> out;
    for (const auto& [name, k] : names) {
        if (!o.contains(name)) bad(file, id, "\"" + what + "\" has no \"" + name + "\"");
        const json& a = o.at(name);
        if (!a.is_array() || a.size() != size_of(k))
            bad(file, id, "\"" + what + "." + name + "\" must be an array of " + std::to_string(size_of(k)) + " numbers");
        std::vector<std::string> t;
        for (const auto& x : a) {
            if (!x.is_string()) bad(file, id, "\"" + what + "." + name + "\" holds a non-string");
            t.push_back(x.get<std::string>());
        }
        out.push_back(std::move(t));
    }
    if (o.size() != names.size()) bad(file, id, "\"" + what + "\" has unexpected entries");
    return out;
}

values parse_values(const std::vector<std::vector<std::string>>& t, const std::vector<std::pair<std::string, kind>>& names,
                    const std::string& storage, const std::string& file, const std::string& id) {
    values v;
    for (std::size_t i = 0; i < t.size(); ++i) {
        std::vector<double> d;
        for (const auto& s : t[i]) {
            try {
                d.push_back(parse_hex(s));
            } catch (const std::invalid_argument& e) {
                bad(file, id, e.what());
            }
        }
        v.push_back(names[i].second == kind::quat ? from_storage(storage, d) : d);
    }
    return v;
}

std::vector<std::vector<mp>> parse_exact(const std::vector<std::vector<std::string>>& t,
                                         const std::vector<std::pair<std::string, kind>>& names,
                                         const std::string& storage, const std::string& file, const std::string& id) {
    std::vector<std::vector<mp>> v;
    for (std::size_t i = 0; i < t.size(); ++i) {
        std::vector<mp> d;
        for (const auto& s : t[i]) {
            // A decimal number: digits, one optional '.', optional exponent.
            const bool ok = !s.empty() && s.find_first_not_of("0123456789.eE+-") == std::string::npos;
            if (!ok) bad(file, id, "exact value \"" + s + "\" is not a decimal number");
            try {
                d.emplace_back(s);
            } catch (const std::exception&) {
                bad(file, id, "exact value \"" + s + "\" is not a decimal number");
            }
        }
        if (names[i].second == kind::quat && storage == "scalar_last") d = {d[3], d[0], d[1], d[2]};
        v.push_back(std::move(d));
    }
    return v;
}

/// The spacing of binary32 numbers around |x| (a float held as a double):
/// 2^(e-23) for |x| in [2^e, 2^(e+1)), at least float's 2^-149.
double ulp_of_binary32(double x) {
    if (!std::isfinite(x)) return std::ldexp(1.0, 104);  // FLT_MAX's spacing
    if (x == 0) return std::ldexp(1.0, -149);
    return std::ldexp(1.0, std::max(std::ilogb(x) - 23, -149));
}

mp ulp_mp(const mp& x, double rounded, bool single) {
    const double tiny = single ? ulp_of_binary32(0.0) : ulp_of(0.0);
    if (x == 0) return mp(tiny);
    double u = single ? ulp_of_binary32(rounded) : ulp_of(rounded);
    // x just below a power of two may round up to it: its own spacing is half.
    if (std::isfinite(rounded) && abs(x) < mp(std::abs(rounded)) && std::abs(rounded) == std::ldexp(1.0, std::ilogb(rounded)))
        u /= 2;
    return mp(std::max(u, tiny));
}

/// The error of `got` against the exact answer, in the metric's unit.
double measure(metric m, const values& got, const std::vector<std::vector<mp>>& exact, const values& rounded,
               double scale, bool single) {
    // The unit roundoff of the group's format: errors are in its u (or ulps).
    static const mp u53 = mp(1) / pow(mp(2), 53), u24 = mp(1) / pow(mp(2), 24);
    const mp& u_mp = single ? u24 : u53;
    mp worst(0);
    for (const auto& g : got)
        for (double x : g)
            if (!std::isfinite(x)) return INFINITY;
    if (m == metric::rotation) {
        const auto& c = got[0];
        const auto& e = exact[0];
        const mp cw(c[0]), cx(c[1]), cy(c[2]), cz(c[3]);
        const mp n = sqrt(cw * cw + cx * cx + cy * cy + cz * cz);
        if (n == 0) return INFINITY;
        // d = conj(e) (.) c: the rotation from the exact to the computed answer.
        const mp dw = e[0] * cw + e[1] * cx + e[2] * cy + e[3] * cz;
        const mp dx = e[0] * cx - e[1] * cw - e[2] * cz + e[3] * cy;
        const mp dy = e[0] * cy - e[2] * cw - e[3] * cx + e[1] * cz;
        const mp dz = e[0] * cz - e[3] * cw - e[1] * cy + e[2] * cx;
        const mp angle = mp(2) * atan2(sqrt(dx * dx + dy * dy + dz * dz), mp(abs(dw)));
        worst = std::max(angle, mp(abs(mp(n - 1)))) / u_mp;
        return static_cast<double>(worst);
    }
    for (std::size_t o = 0; o < got.size(); ++o)
        for (std::size_t i = 0; i < got[o].size(); ++i) {
            const mp diff = abs(mp(mp(got[o][i]) - exact[o][i]));
            const mp e = m == metric::ulp ? diff / ulp_mp(exact[o][i], rounded[o][i], single) : diff / (u_mp * mp(scale));
            worst = std::max(worst, e);
        }
    return static_cast<double>(worst);
}

/// How many components of `got` equal the correctly rounded `rounded` (zero
/// error); under the rotation metric, the better of `rounded` and its negation.
long correctly_rounded_components(metric m, const values& got, const values& rounded) {
    auto count = [&](double sign) {
        long n = 0;
        for (std::size_t o = 0; o < got.size(); ++o)
            for (std::size_t i = 0; i < got[o].size(); ++i) n += got[o][i] == sign * rounded[o][i];
        return n;
    };
    return m == metric::rotation ? std::max(count(1), count(-1)) : count(1);
}

long component_count(const values& v) {
    long n = 0;
    for (const auto& x : v) n += static_cast<long>(x.size());
    return n;
}

bool matches(const operation_info& op, const convention_spec& group, const convention_spec& subj) {
    if (group.precision != subj.precision) return false;  // a float library is judged by binary32 vectors only
    if (op.depends_on_product() && group.product != subj.product) return false;
    if (op.depends_on_sense() && group.sense != subj.sense) return false;
    return group.storage == subj.storage;
}

/// How a group's tests apply to a subject (catalogue.hpp, rewrite): natively
/// when the group is stated in the subject's convention on every axis the
/// operation depends on (and in its precision: a float library is judged by
/// binary32 vectors only); derived when the file holds no native group for
/// the operation and this one is the canonical group (Hamilton, active, scalar
/// first) of the subject's precision, rewritten exactly into the subject's
/// convention; else not at all.
enum class use { native, derived, none };

bool canonical(const convention_spec& c) {
    return c.product == "hamilton" && c.sense == "active" && c.storage == "scalar_first";
}

/// The exact rewrite of canonical tests into the subject's convention.
struct derivation {
    std::vector<rewrite> rules;  ///< applied in order; empty: the same tests (storage is a permutation only)
    convention_spec as;          ///< the convention the rewritten tests are stated in
    std::string key_suffix;      ///< " from hamilton/active/scalar_first: operands swapped"
};

derivation derive(const operation_info& op, const convention_spec& source, const convention_spec& subj) {
    derivation d;
    d.as = source;
    d.as.storage = subj.storage;
    if (op.depends_on_product() && subj.product != source.product) d.rules.push_back(op.product_rule), d.as.product = subj.product;
    if (op.depends_on_sense() && subj.sense != source.sense) d.rules.push_back(op.sense_rule), d.as.sense = subj.sense;
    d.key_suffix = " from " + source.str();
    for (std::size_t i = 0; i < d.rules.size(); ++i) d.key_suffix += (i == 0 ? ": " : ", ") + std::string(name_of(d.rules[i]));
    return d;
}

template <class T>
void conjugate(std::vector<T>& q) {
    for (std::size_t i = 1; i < 4; ++i) q[i] = -q[i];
}

/// One rule on a test's canonical inputs and on every expected answer (the
/// correctly rounded values and the exact ones alike).
void apply(rewrite r, const operation_info& op, values& in,
           std::vector<std::pair<values, std::vector<std::vector<mp>>>>& answers) {
    switch (r) {
        case rewrite::same: return;
        case rewrite::swap_operands: std::swap(in[0], in[1]); return;
        case rewrite::conjugate_input: conjugate(in[0]); return;
        case rewrite::transpose_input:
            for (std::size_t i = 0; i < 3; ++i)
                for (std::size_t j = i + 1; j < 3; ++j) std::swap(in[0][3 * i + j], in[0][3 * j + i]);
            return;
        case rewrite::conjugate_quaternions:
            for (std::size_t i = 0; i < op.inputs.size(); ++i)
                if (op.inputs[i].second == kind::quat) conjugate(in[i]);
            for (auto& [rounded, exact] : answers)
                for (std::size_t o = 0; o < op.outputs.size(); ++o)
                    if (op.outputs[o].second == kind::quat) conjugate(rounded[o]), conjugate(exact[o]);
            return;
    }
}

/// A test's inputs as the file would state them in `storage` (for failures
/// and witnesses of derived tests, whose inputs are not the file's).
std::string stated_inputs(const operation_info& op, const values& in, const std::string& storage) {
    nlohmann::ordered_json j;
    for (std::size_t i = 0; i < op.inputs.size(); ++i) {
        std::vector<std::string> t;
        for (double x : op.inputs[i].second == kind::quat ? to_storage(storage, in[i]) : in[i]) t.push_back(format_hex(x));
        j[op.inputs[i].first] = t;
    }
    return j.dump();
}

void record(cell& c, double err, long components, long correctly_rounded, const std::string& id,
            const std::string& inputs) {
    c.errors.push_back(err);
    c.components += components;
    c.components_correctly_rounded += correctly_rounded;
    if (c.errors.size() == 1 || err > c.worst) {
        c.worst = err;
        c.worst_id = id;
        c.worst_inputs = inputs;
    }
}

}  // namespace

double cell::median() const {
    if (errors.empty()) return 0;
    std::vector<double> e = errors;
    std::nth_element(e.begin(), e.begin() + static_cast<long>(e.size() / 2), e.end());
    return e[e.size() / 2];
}
double cell::correctly_rounded_share() const {
    return components == 0 ? 0 : static_cast<double>(components_correctly_rounded) / static_cast<double>(components);
}
double cell::p99() const {
    if (errors.empty()) return 0;
    std::vector<double> e = errors;
    std::sort(e.begin(), e.end());
    return e[std::min(e.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(e.size()))) - 1)];
}

long check_report::failed() const {
    long n = 0;
    for (const auto& [op, flags] : cells) n += flags.at("*").failed;
    return n;
}
long check_report::run() const {
    long n = 0;
    for (const auto& [op, flags] : cells) n += flags.at("*").run;
    return n;
}

std::vector<std::filesystem::path> vector_files(const std::filesystem::path& path) {
    std::vector<std::filesystem::path> out;
    if (std::filesystem::is_directory(path)) {
        for (const auto& e : std::filesystem::directory_iterator(path))
            if (e.path().extension() == ".json" && e.is_regular_file() && e.path().filename() != "schema.json")
                out.push_back(e.path());
        std::sort(out.begin(), out.end());
        verify_manifest(path, out);  // before a single test is read (manifest.hpp)
    } else if (std::filesystem::exists(path)) {
        out.push_back(path);
    } else {
        throw vector_file_error(path.string() + ": no such file or directory");
    }
    if (out.empty()) throw vector_file_error(path.string() + ": no vector files (*.json) there");
    return out;
}

namespace {

/// One file of run_check (which see).
void check_file(check_report& rep, subject& s, const std::filesystem::path& path,
                std::map<std::string, std::string>& seen_ids, const test_observer& observe) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) bad(file, "", "cannot be read");
    json doc;
    try {
        doc = json::parse(in);
    } catch (const json::exception& e) {
        bad(file, "", std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object() || doc.value("format", "") != "quatref-vectors")
        bad(file, "", "not a quatref vector file (\"format\" must be \"quatref-vectors\")");
    if (!doc.contains("format_version") || doc["format_version"] != 1)
        bad(file, "", "unsupported format_version (this checker reads version 1)");
    const json& groups = field(doc, "groups", file, "");
    if (!groups.is_array()) bad(file, "", "\"groups\" is not an array");
    ++rep.files;
    // An input of each operation whose tests this subject's convention skips,
    // to ask the subject whether it has the operation at all (below).
    std::map<std::string, values> first_inputs;
    // The operations this file has a native group of, for the subject (see `use`).
    std::set<std::string> native_ops;
    for (const json& g : groups) {
        if (!g.is_object() || !g.contains("operation") || !g["operation"].is_string() || !g.contains("convention")) continue;
        const std::string name = g["operation"].get<std::string>();
        const json& cj = g["convention"];
        if (!cj.is_object()) continue;
        const convention_spec c{cj.value("product", ""), cj.value("storage", ""), cj.value("sense", ""),
                                cj.value("precision", "binary64")};
        try {
            if (matches(operation(name), c, rep.convention)) native_ops.insert(name);
        } catch (const std::invalid_argument&) {
        }  // named below, where the file is read in earnest
    }
    for (const json& g : groups) {
        const std::string opname = str_field(g, "operation", file, "");
        const operation_info* op = nullptr;
        try {
            op = &operation(opname);
        } catch (const std::invalid_argument& e) {
            bad(file, "", e.what());
        }
        const json& cj = field(g, "convention", file, "");
        convention_spec conv{str_field(cj, "product", file, ""), str_field(cj, "storage", file, ""),
                             str_field(cj, "sense", file, "")};
        if (cj.contains("precision")) {  // optional: binary64 when absent
            conv.precision = str_field(cj, "precision", file, "");
            if (conv.precision != "binary64" && conv.precision != "binary32")
                bad(file, "", "group " + opname + ": precision must be binary64 or binary32");
        }
        if (str_field(g, "metric", file, "") != name_of(op->m))
            bad(file, "", "group " + opname + ": metric must be " + name_of(op->m));
        const json& bj = field(g, "budget", file, "");
        if (!bj.is_number()) bad(file, "", "group " + opname + ": \"budget\" is not a number");
        const double group_budget = bj.get<double>();
        const json& tests = field(g, "tests", file, "");
        if (!tests.is_array()) bad(file, "", "group " + opname + ": \"tests\" is not an array");
        rep.operations_seen.insert(opname);
        const use how = matches(*op, conv, rep.convention) ? use::native
                        : !native_ops.count(opname) && conv.precision == rep.convention.precision && canonical(conv)
                            ? use::derived
                            : use::none;
        const derivation d = derive(*op, conv, rep.convention);
        const std::string key =
            how == use::derived ? opname + " [" + d.as.str() + d.key_suffix + "]" : opname + " [" + conv.str() + "]";
        const bool run_it = how != use::none;
        for (const json& t : tests) {
            ++rep.tests_seen;
            const std::string id = str_field(t, "id", file, "");
            if (const auto [it, fresh] = seen_ids.emplace(id, file); !fresh)
                bad(file, id, "duplicate test id (also in " + it->second + ")");
            const json& flags_j = field(t, "flags", file, id);
            if (!flags_j.is_array()) bad(file, id, "\"flags\" is not an array");
            std::vector<std::string> flags;
            for (const auto& f : flags_j) {
                if (!f.is_string()) bad(file, id, "a flag is not a string");
                flags.push_back(f.get<std::string>());
            }
            const json& input_j = field(t, "input", file, id);
            values inputs =
                parse_values(read_texts(input_j, op->inputs, "input", file, id), op->inputs, conv.storage, file, id);
            result res;
            try {
                res = result_from(str_field(t, "result", file, id));
            } catch (const std::invalid_argument& e) {
                bad(file, id, e.what());
            }
            // The expected answers (parsed even when the subject skips them: a
            // malformed file is an error whoever reads it).
            std::vector<std::pair<values, std::vector<std::vector<mp>>>> answers;
            auto read_answer = [&](const json& a) {
                const auto et = read_texts(field(a, "expected", file, id), op->outputs, "expected", file, id);
                const auto xt = read_texts(field(a, "exact", file, id), op->outputs, "exact", file, id);
                answers.emplace_back(parse_values(et, op->outputs, conv.storage, file, id),
                                     parse_exact(xt, op->outputs, conv.storage, file, id));
            };
            if (res == result::valid) read_answer(t);
            if (res == result::acceptable) {
                const json& alts = field(t, "alternatives", file, id);
                if (!alts.is_array() || alts.empty()) bad(file, id, "\"alternatives\" must be a non-empty array");
                for (const auto& a : alts) read_answer(a);
            }
            double scale = 1;
            if ((op->m == metric::normwise || op->m == metric::euler) && res != result::invalid) {
                try {
                    scale = parse_hex(str_field(t, "scale", file, id));
                } catch (const std::invalid_argument& e) {
                    bad(file, id, e.what());
                }
                if (!(scale > 0)) bad(file, id, "\"scale\" must be positive");
            }
            double budget = group_budget;
            if (t.contains("budget")) {
                if (!t["budget"].is_number()) bad(file, id, "\"budget\" is not a number");
                budget = t["budget"].get<double>();
            }
            if (!run_it) {
                ++rep.tests_skipped_convention;
                if (!first_inputs.count(opname)) first_inputs.emplace(opname, inputs);
                continue;
            }
            if (how == use::derived)
                for (const rewrite r : d.rules) apply(r, *op, inputs, answers);

            const bool inside = in_contract(rep.contract, *op, inputs, conv.single());
            auto& cellmap = inside ? rep.cells : rep.outside_contract;
            const call_result cr = s.call(opname, inputs);
            // Once per test, for witnesses and failures: as in the file, or as rewritten.
            const std::string inputs_text =
                how == use::derived ? stated_inputs(*op, inputs, rep.convention.storage) : input_j.dump();
            std::vector<cell*> targets = {&cellmap[key]["*"]};
            for (const auto& f : flags) targets.push_back(&cellmap[key][f]);
            for (cell* c : targets) {
                c->budget = std::max(c->budget, group_budget);
                c->unit = op->m == metric::ulp ? "ulp" : "u";
            }
            if (cr.st == call_result::status::unsupported) {
                for (cell* c : targets) ++c->not_available;
                continue;
            }
            bool ok = false;
            std::string what;
            double err = 0;
            long rounded_right = 0;  // components with zero error
            if (res == result::invalid) {
                ok = cr.st == call_result::status::error;
                if (!ok)
                    what = cr.st == call_result::status::broken ? "subject failed: " + cr.message
                                                                : "accepted an input it must refuse";
            } else if (cr.st == call_result::status::error) {
                what = "refused a valid input: " + cr.message;
            } else if (cr.st == call_result::status::broken) {
                what = "subject failed: " + cr.message;
            } else {
                if (cr.outputs.size() != op->outputs.size()) {
                    what = "answered with the wrong number of outputs";
                } else {
                    err = INFINITY;
                    bool first = true;
                    for (const auto& [rounded, exact_value] : answers) {
                        const double e = op->m == metric::euler
                                             ? euler_error(euler_sequence_of(op->name), cr.outputs[0], exact_value[0],
                                                           scale, conv.single())
                                             : measure(op->m, cr.outputs, exact_value, rounded, scale, conv.single());
                        const long n = correctly_rounded_components(op->m, cr.outputs, rounded);
                        if (first || e < err || (e == err && n > rounded_right)) err = e, rounded_right = n;
                        first = false;
                    }
                    ok = err <= budget;
                    if (!ok) {
                        std::ostringstream os;
                        os << "error " << err << " " << (op->m == metric::ulp ? "ulp" : "u") << " > budget " << budget;
                        what = os.str();
                    }
                }
            }
            if (cr.st == call_result::status::broken && rep.broken++ == 0)
                rep.first_broken = file + " test " + id + ": " + cr.message;
            const bool measured =
                res != result::invalid && cr.st == call_result::status::ok && cr.outputs.size() == op->outputs.size();
            for (cell* c : targets) {
                ++c->run;
                ok ? ++c->passed : ++c->failed;
                if (measured) record(*c, err, component_count(cr.outputs), rounded_right, id, inputs_text);
            }
            if (observe) observe({op, key, id, &inputs, &flags, &cr, measured, err, ok, inside});
            if (!ok && inside)
                rep.failures.push_back({file, id, t.value("comment", ""), flags, key + ": " + what, inputs_text});
        }
    }
    // An operation with tests in this file but none in the subject's
    // convention: "no tests for this convention" if the subject answers it
    // (asked once, with an input of another convention's test), else the
    // subject lacks it (check_report::coverage).
    for (const auto& [name, in] : first_inputs) {
        if (operation_has_tests(rep, name)) continue;
        if (s.call(name, in).st != call_result::status::unsupported) rep.operations_untested.insert(name);
    }
}

}  // namespace

bool operation_has_tests(const check_report& r, const std::string& op) {
    const std::string prefix = op + " [";
    for (auto it = r.cells.lower_bound(prefix); it != r.cells.end() && it->first.rfind(prefix, 0) == 0; ++it)
        if (it->second.at("*").run + it->second.at("*").not_available > 0) return true;
    return false;
}

std::vector<operation_coverage> check_report::coverage() const {
    std::vector<operation_coverage> out;
    for (const auto& name : operations_seen) {
        operation_coverage c{name, coverage_state::lacks, 0};
        long na = 0;
        const std::string prefix = name + " [";
        for (auto it = cells.lower_bound(prefix); it != cells.end() && it->first.rfind(prefix, 0) == 0; ++it)
            c.tests += it->second.at("*").run, na += it->second.at("*").not_available;
        long outside = 0;
        for (auto it = outside_contract.lower_bound(prefix); it != outside_contract.end() && it->first.rfind(prefix, 0) == 0; ++it)
            outside += it->second.at("*").run;
        if (c.tests > 0 || outside > 0) c.state = coverage_state::checked;  // outside only: thin_under_contract says so
        else if (na == 0 && operations_untested.count(name)) c.state = coverage_state::no_tests;
        out.push_back(c);
    }
    return out;
}

std::vector<std::string> check_report::thin_under_contract() const {
    std::vector<std::string> out;
    if (contract.any_input()) return out;
    std::map<std::string, long> inside, outside, lacked;
    auto op_of = [](const std::string& key) { return key.substr(0, key.find(" [")); };
    for (const auto& [key, flags] : cells) inside[op_of(key)] += flags.at("*").run, lacked[op_of(key)] += flags.at("*").not_available;
    for (const auto& [key, flags] : outside_contract) outside[op_of(key)] += flags.at("*").run;
    for (const auto& [op, n] : outside)
        if (n > 0 && lacked[op] == 0 && inside[op] < minimum_in_contract_tests)
            out.push_back(op + " (" + std::to_string(inside[op]) + " in contract, " + std::to_string(n) + " outside)");
    return out;
}

const char* name_of(coverage_state s) {
    switch (s) {
        case coverage_state::checked: return "checked";
        case coverage_state::lacks: return "subject lacks it";
        case coverage_state::no_tests: return "no tests for this convention";
    }
    return "?";
}

check_report run_check(subject& s, const std::vector<std::filesystem::path>& files, const test_observer& observe) {
    check_report rep;
    rep.subject = s.name();
    rep.version = s.version();
    rep.convention = s.convention();
    rep.contract = s.contract();
    std::map<std::string, std::string> seen_ids;  // id -> its file: ids are unique across the run
    for (const auto& path : files) {
        // A field of the wrong JSON type anywhere in a file (a number where a
        // string is due...) is that file's error too, named as such.
        try {
            check_file(rep, s, path, seen_ids, observe);
        } catch (const json::exception& e) {
            bad(path.string(), "", std::string("malformed: ") + e.what());
        }
    }
    return rep;
}

void merge_into(check_report& total, const check_report& part, std::size_t max_failures) {
    if (total.subject.empty()) total.subject = part.subject, total.version = part.version, total.convention = part.convention;
    total.files += part.files;
    total.tests_seen += part.tests_seen;
    total.tests_skipped_convention += part.tests_skipped_convention;
    total.operations_seen.insert(part.operations_seen.begin(), part.operations_seen.end());
    total.operations_untested.insert(part.operations_untested.begin(), part.operations_untested.end());
    if (total.broken == 0) total.first_broken = part.first_broken;
    total.broken += part.broken;
    if (total.contract.any_input()) total.contract = part.contract;
    for (auto [from, into] : {std::pair{&part.cells, &total.cells}, std::pair{&part.outside_contract, &total.outside_contract}})
    for (const auto& [key, flags] : *from)
        for (const auto& [flag, c] : flags) {
            cell& t = (*into)[key][flag];
            const bool had = !t.errors.empty();
            t.run += c.run, t.passed += c.passed, t.failed += c.failed, t.not_available += c.not_available;
            t.errors.insert(t.errors.end(), c.errors.begin(), c.errors.end());
            if (!c.errors.empty() && (!had || c.worst > t.worst)) t.worst = c.worst, t.worst_id = c.worst_id, t.worst_inputs = c.worst_inputs;
            t.budget = std::max(t.budget, c.budget);
            if (t.unit.empty()) t.unit = c.unit;
            t.components += c.components, t.components_correctly_rounded += c.components_correctly_rounded;
        }
    std::map<std::string, std::size_t> kept;
    for (const auto& f : total.failures) ++kept[f.what.substr(0, f.what.find(':'))];
    for (const auto& f : part.failures)
        if (kept[f.what.substr(0, f.what.find(':'))]++ < max_failures) total.failures.push_back(f);
}

std::string report_text(const check_report& r, bool all_flags) {
    std::ostringstream os;
    os << "subject " << r.subject << " (" << r.version << "), convention " << r.convention.str() << "\n";
    char line[512];
    std::snprintf(line, sizeof line, "%-48s %-18s %6s %6s %6s %5s %10s %10s %10s %8s %9s  %s\n", "operation [convention]",
                  "flag", "run", "pass", "fail", "n/a", "worst", "median", "p99", "budget", "c.rounded", "worst test");
    os << line;
    for (const auto& [key, flags] : r.cells)
        for (const auto& [flag, c] : flags) {
            if (!all_flags && flag != "*" && c.failed == 0) continue;
            char share[16] = "-";
            if (c.components > 0)  // rounded down: 100.00% only when every component is
                std::snprintf(share, sizeof share, "%.2f%%", std::floor(1e4 * c.correctly_rounded_share()) / 100);
            std::snprintf(line, sizeof line, "%-48s %-18s %6ld %6ld %6ld %5ld %10.3g %10.3g %10.3g %8.3g %9s  %s\n",
                          flag == "*" ? key.c_str() : "", flag == "*" ? "(all)" : flag.c_str(), c.run, c.passed,
                          c.failed, c.not_available, c.worst, c.median(), c.p99(), c.budget, share, c.worst_id.c_str());
            os << line;
        }
    // Every operation of the files read, and what was done with it.
    const auto cov = r.coverage();
    long n_checked = 0, n_lacks = 0, n_none = 0;
    for (const auto& c : cov) (c.state == coverage_state::checked ? n_checked : c.state == coverage_state::lacks ? n_lacks : n_none)++;
    os << "operations: " << cov.size() << " in these files; " << n_checked << " checked, " << n_lacks
       << " the subject lacks, " << n_none << " with no tests for convention " << r.convention.str() << "\n";
    for (const auto& c : cov) {
        std::snprintf(line, sizeof line, "  %-34s %s", c.operation.c_str(), name_of(c.state));
        os << line;
        if (c.state == coverage_state::checked) os << " (" << c.tests << " tests)";
        os << "\n";
    }
    if (!r.contract.any_input()) {
        // The tests outside the declared contract: run, measured, not judged.
        long n = 0, failed = 0;
        for (const auto& [key, flags] : r.outside_contract) n += flags.at("*").run, failed += flags.at("*").failed;
        os << "outside the contract (" << r.contract.str() << "): " << n << " tests run, " << n - failed
           << " would pass, " << failed << " would fail; not judged\n";
        for (const auto& [key, flags] : r.outside_contract)
            for (const auto& [flag, c] : flags) {
                if (c.run == 0 || (!all_flags && flag != "*" && c.failed == 0)) continue;
                std::snprintf(line, sizeof line, "  %-46s %-18s %6ld %6ld %6ld %10.3g\n", flag == "*" ? key.c_str() : "",
                              flag == "*" ? "(all)" : flag.c_str(), c.run, c.passed, c.failed, c.worst);
                os << line;
            }
    }
    os << r.run() << " tests run, " << r.run() - r.failed() << " passed, " << r.failed() << " failed ("
       << r.tests_skipped_convention << " tests of other conventions skipped, " << r.files << " files)\n"
       << "c.rounded: the share of output components with zero error, i.e. correctly rounded (equal to the expected value)\n";
    return os.str();
}

std::string report_json(const check_report& r) {
    nlohmann::ordered_json j;
    j["subject"] = r.subject;
    j["version"] = r.version;
    j["convention"] = {{"product", r.convention.product}, {"storage", r.convention.storage}, {"sense", r.convention.sense},
                       {"precision", r.convention.precision}};
    j["tests_run"] = r.run();
    j["tests_failed"] = r.failed();
    j["tests_skipped_convention"] = r.tests_skipped_convention;
    nlohmann::ordered_json ops = nlohmann::ordered_json::array();
    for (const auto& [key, flags] : r.cells)
        for (const auto& [flag, c] : flags)
            ops.push_back({{"operation", key}, {"flag", flag}, {"run", c.run}, {"passed", c.passed}, {"failed", c.failed},
                           {"not_available", c.not_available}, {"worst", std::isfinite(c.worst) ? c.worst : 1e308},
                           {"worst_test", c.worst_id}, {"worst_inputs", c.worst_inputs}, {"median", c.median()},
                           {"p99", c.p99()}, {"budget", c.budget}, {"unit", c.unit}, {"components", c.components},
                           {"components_correctly_rounded", c.components_correctly_rounded},
                           {"correctly_rounded_share", c.correctly_rounded_share()}});
    j["cells"] = ops;
    j["contract"] = r.contract.str();
    nlohmann::ordered_json outside = nlohmann::ordered_json::array();
    for (const auto& [key, flags] : r.outside_contract)
        for (const auto& [flag, c] : flags)
            if (c.run > 0)
                outside.push_back({{"operation", key}, {"flag", flag}, {"run", c.run}, {"passed", c.passed}, {"failed", c.failed},
                               {"worst", std::isfinite(c.worst) ? c.worst : 1e308}, {"worst_test", c.worst_id}});
    j["outside_contract"] = outside;
    nlohmann::ordered_json cov = nlohmann::ordered_json::array();
    for (const auto& c : r.coverage())
        cov.push_back({{"operation", c.operation}, {"status", name_of(c.state)}, {"tests", c.tests}});
    j["operations"] = cov;
    nlohmann::ordered_json f = nlohmann::ordered_json::array();
    for (const auto& x : r.failures)
        f.push_back({{"file", x.file}, {"id", x.id}, {"flags", x.flags}, {"comment", x.comment}, {"what", x.what},
                     {"input", x.inputs}});
    j["failures"] = f;
    return j.dump(1) + "\n";
}

std::string report_junit(const check_report& r) {
    auto esc = [](const std::string& s) {
        std::string o;
        for (char ch : s) {
            switch (ch) {
                case '&': o += "&amp;"; break;
                case '<': o += "&lt;"; break;
                case '>': o += "&gt;"; break;
                case '"': o += "&quot;"; break;
                default: o += ch;
            }
        }
        return o;
    };
    std::ostringstream os;
    os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"quatref check " << esc(r.subject) << "\" tests=\""
       << r.run() << "\" failures=\"" << r.failed() << "\">\n";
    for (const auto& [key, flags] : r.cells) {
        const cell& all = flags.at("*");
        os << " <testsuite name=\"" << esc(key) << "\" tests=\"" << flags.size() - 1 << "\" failures=\"";
        long nf = 0;
        for (const auto& [flag, c] : flags) nf += flag != "*" && c.failed > 0;
        os << nf << "\" skipped=\"" << (all.not_available > 0 ? 1 : 0) << "\">\n";
        for (const auto& [flag, c] : flags) {
            if (flag == "*") continue;
            os << "  <testcase classname=\"" << esc(key) << "\" name=\"" << esc(flag) << "\">";
            if (c.failed > 0) {
                os << "<failure message=\"" << c.failed << " of " << c.run << " failed; worst " << c.worst << " "
                   << c.unit << " (budget " << c.budget << ") at test " << esc(c.worst_id) << "\">";
                for (const auto& x : r.failures)
                    if (x.what.rfind(key + ":", 0) == 0 && std::find(x.flags.begin(), x.flags.end(), flag) != x.flags.end())
                        os << esc(x.id + ": " + x.what + " input " + x.inputs) << "\n";
                os << "</failure>";
            } else if (c.run == 0 && c.not_available > 0) {
                os << "<skipped message=\"not available in this subject\"/>";
            }
            os << "</testcase>\n";
        }
        os << " </testsuite>\n";
    }
    // One case per operation: an operation with no test for the subject's
    // convention fails here (quatref check exits 2), one it lacks is skipped.
    const auto cov = r.coverage();
    long none = 0;
    for (const auto& c : cov) none += c.state == coverage_state::no_tests;
    os << " <testsuite name=\"coverage [" << esc(r.convention.str()) << "]\" tests=\"" << cov.size() << "\" failures=\""
       << none << "\">\n";
    for (const auto& c : cov) {
        os << "  <testcase classname=\"coverage\" name=\"" << esc(c.operation) << "\">";
        if (c.state == coverage_state::no_tests)
            os << "<failure message=\"no tests for this convention (" << esc(r.convention.str()) << ")\"/>";
        else if (c.state == coverage_state::lacks)
            os << "<skipped message=\"the subject lacks it\"/>";
        os << "</testcase>\n";
    }
    os << " </testsuite>\n";
    os << "</testsuites>\n";
    return os.str();
}

}  // namespace quatref::vec

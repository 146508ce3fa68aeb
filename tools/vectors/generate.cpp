#include "generate.hpp"

#include "budgets.hpp"
#include "cases.hpp"
#include "evaluate.hpp"
#include "numbers.hpp"

#include <nlohmann/json.hpp>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace quatref::vec {

namespace {

using ojson = nlohmann::ordered_json;

/// The conventions an operation's vectors are stated in: the default
/// (Hamilton, active, scalar-first) in full; each other product or sense it
/// depends on, and scalar-last storage, with fewer random cases.
std::vector<std::pair<convention_spec, long>> conventions_of(const operation_info& op, long n) {
    std::vector<std::pair<convention_spec, long>> r = {{convention_spec{}, n}};
    if (op.depends_on_product) r.push_back({{"shuster", "scalar_first", "active"}, n / 2});
    if (op.depends_on_sense) r.push_back({{"hamilton", "scalar_first", "passive"}, n / 2});
    const bool has_quat = std::any_of(op.inputs.begin(), op.inputs.end(), [](auto& i) { return i.second == kind::quat; }) ||
                          std::any_of(op.outputs.begin(), op.outputs.end(), [](auto& o) { return o.second == kind::quat; });
    if (has_quat) r.push_back({{"hamilton", "scalar_last", "active"}, n / 4});
    if (op.depends_on_product && op.depends_on_sense) r.push_back({{"shuster", "scalar_last", "passive"}, n / 4});
    return r;
}

std::vector<std::string> hex_list(const std::vector<double>& v) {
    std::vector<std::string> r;
    for (double x : v) r.push_back(format_hex(x));
    return r;
}

ojson named_values(const std::vector<std::pair<std::string, kind>>& names, const values& v, const std::string& storage) {
    ojson o = ojson::object();
    for (std::size_t i = 0; i < names.size(); ++i)
        o[names[i].first] = hex_list(names[i].second == kind::quat ? to_storage(storage, v[i]) : v[i]);
    return o;
}
ojson named_exact(const std::vector<std::pair<std::string, kind>>& names, const std::vector<std::vector<std::string>>& e,
                  const std::string& storage) {
    ojson o = ojson::object();
    for (std::size_t i = 0; i < names.size(); ++i) {
        std::vector<std::string> s = e[i];
        if (names[i].second == kind::quat) s = {s[storage == "scalar_last" ? 1 : 0], s[storage == "scalar_last" ? 2 : 1],
                                               s[storage == "scalar_last" ? 3 : 2], s[storage == "scalar_last" ? 0 : 3]};
        o[names[i].first] = s;
    }
    return o;
}

/// The canonical content a test id is derived from: operation, convention and inputs.
std::string canonical_content(const test_case& c, const operation_info& op) {
    std::string s = c.op + "|" + c.conv.str();
    for (std::size_t i = 0; i < op.inputs.size(); ++i) {
        s += "|" + op.inputs[i].first + "=";
        for (double x : c.inputs[i]) s += format_hex(x) + ",";
    }
    return s;
}

double orthogonality_defect(const std::vector<double>& m) {
    // ||M^T M - I||_F in long double (the budget needs it to a few digits only).
    long double s = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            long double e = (i == j) ? -1.0L : 0.0L;
            for (int k = 0; k < 3; ++k)
                e += static_cast<long double>(m[static_cast<std::size_t>(3 * k + i)]) *
                     static_cast<long double>(m[static_cast<std::size_t>(3 * k + j)]);
            s += e * e;
        }
    return static_cast<double>(std::sqrt(s));
}

std::string provenance_backends() {
    return std::string("MPFR ") + mpfr_get_version() + " and Boost cpp_bin_float " + std::to_string(BOOST_VERSION / 100000) +
           "." + std::to_string(BOOST_VERSION / 100 % 1000) + ", 201 bits (2325 bits where needed)";
}

struct group_out {
    const operation_info* op;
    convention_spec conv;
    std::vector<std::string> lines;  ///< one compact JSON test per line
};

}  // namespace

std::vector<std::string> families() {
    std::vector<std::string> f;
    for (const auto& op : operations())
        if (std::find(f.begin(), f.end(), op.family) == f.end()) f.push_back(op.family);
    return f;
}

std::vector<family_summary> generate(const gen_options& opt) {
    const long per_op = opt.count > 0 ? opt.count : (opt.level == 1 ? 120 : 10000);
    std::vector<family_summary> out;
    std::vector<std::string> fams = opt.families.empty() ? families() : opt.families;

    // Count the cases first, for the progress callback.
    long total = 0, done = 0;
    std::vector<std::pair<const operation_info*, std::vector<test_case>>> work;
    for (const auto& fam : fams)
        for (const auto& op : operations()) {
            if (op.family != fam) continue;
            for (const auto& [conv, n] : conventions_of(op, per_op)) {
                const std::uint64_t seed = opt.seed ^ fnv1a64(op.name + "|" + conv.str());
                auto cases = build_cases(op, conv, seed, n, true);
                std::vector<test_case> kept;
                for (std::size_t i = 0; i < cases.size(); ++i)
                    if (static_cast<long>(i) % opt.shard_count == opt.shard_index) kept.push_back(std::move(cases[i]));
                total += static_cast<long>(kept.size());
                work.emplace_back(&op, std::move(kept));
            }
        }

    for (const auto& fam : fams) {
        family_summary sum;
        sum.family = fam;
        std::vector<group_out> groups;
        std::set<std::string> used_flags, used_ambiguities;
        for (auto& [op, cases] : work) {
            if (op->family != fam) continue;
            group_out g{op, cases.empty() ? convention_spec{} : cases.front().conv, {}};
            std::set<std::string> ids;
            for (const test_case& c : cases) {
                const evaluation ev = evaluate(c);
                if (opt.progress) opt.progress(++done, total);
                if (!ev.certified) {
                    ++sum.uncertified;
                    ++sum.uncertified_reasons[op->name + ": " + ev.why_not];
                    continue;
                }
                const std::string id = test_id(canonical_content(c, *op));
                if (!ids.insert(id).second) continue;  // the same inputs twice: keep one
                ojson t;
                t["id"] = id;
                t["comment"] = c.comment;
                t["flags"] = c.flags;
                t["input"] = named_values(op->inputs, c.inputs, c.conv.storage);
                if (ev.res == result::invalid) {
                    t["result"] = "invalid";
                    t["reason"] = ev.invalid_reason;
                } else {
                    if (ev.res == result::acceptable) {
                        t["result"] = "acceptable";
                        t["ambiguity"] = c.ambiguity;
                        used_ambiguities.insert(c.ambiguity);
                        ojson alts = ojson::array();
                        for (const answer& a : ev.answers)
                            alts.push_back({{"expected", named_values(op->outputs, a.rounded, c.conv.storage)},
                                            {"exact", named_exact(op->outputs, a.exact, c.conv.storage)}});
                        t["alternatives"] = alts;
                    } else {
                        t["result"] = "valid";
                        t["expected"] = named_values(op->outputs, ev.answers[0].rounded, c.conv.storage);
                        t["exact"] = named_exact(op->outputs, ev.answers[0].exact, c.conv.storage);
                    }
                    if (op->m == metric::normwise) t["scale"] = format_hex(ev.scale);
                    if (op->name == "from_matrix" &&
                        std::find(c.flags.begin(), c.flags.end(), "NonOrthogonal") != c.flags.end())
                        t["budget"] = non_orthogonal_budget(budget_for(*op).budget, orthogonality_defect(c.inputs[0]));
                    if (const double b = angle_aware_budget(*op, budget_for(*op).budget, c.inputs);
                        b > budget_for(*op).budget && ev.res != result::invalid)
                        t["budget"] = b;
                }
                for (const auto& f : c.flags) used_flags.insert(f);
                g.lines.push_back(t.dump());
                ++sum.tests;
            }
            groups.push_back(std::move(g));
        }

        // Assemble the file: a fixed layout, one test per line (diff-friendly).
        ojson prov;
        prov["generator"] = std::string("quatref gen ") + generator_version;
        prov["commit"] = opt.commit;
        prov["backends"] = provenance_backends();
        prov["certified_digits"] = certify_digits;
        prov["exact_digits"] = exact_digits;
        prov["seed"] = "0x" + [&] {
            std::ostringstream os;
            os << std::hex << opt.seed;
            return os.str();
        }();
        prov["level"] = opt.level;
        if (opt.shard_count > 1)
            prov["shard"] = std::to_string(opt.shard_index) + "/" + std::to_string(opt.shard_count);
        prov["uncertified_cases_left_out"] = sum.uncertified;
        if (sum.uncertified) prov["uncertified_reasons"] = sum.uncertified_reasons;
        ojson notes = ojson::object();
        for (const auto& f : used_flags) notes[f] = flag_notes().count(f) ? flag_notes().at(f) : "";
        ojson amb = ojson::object();
        for (const auto& a : used_ambiguities) amb[a] = ambiguity_notes().at(a);

        std::string s = "{\n";
        s += " \"format\": \"quatref-vectors\",\n";
        s += " \"format_version\": " + std::to_string(format_version) + ",\n";
        s += " \"family\": " + ojson(fam).dump() + ",\n";
        s += " \"provenance\": " + prov.dump() + ",\n";
        s += " \"number_of_tests\": " + std::to_string(sum.tests) + ",\n";
        s += " \"notes\": {\n";
        for (auto it = notes.begin(); it != notes.end(); ++it)
            s += "  " + ojson(it.key()).dump() + ": " + it.value().dump() + (std::next(it) != notes.end() ? ",\n" : "\n");
        s += " },\n";
        if (!amb.empty()) s += " \"ambiguities\": " + amb.dump() + ",\n";
        s += " \"groups\": [\n";
        for (std::size_t gi = 0; gi < groups.size(); ++gi) {
            const group_out& g = groups[gi];
            const budget_info b = budget_for(*g.op);
            ojson head;
            head["operation"] = g.op->name;
            head["convention"] = {{"product", g.conv.product}, {"storage", g.conv.storage}, {"sense", g.conv.sense}};
            head["equations"] = g.op->equations;
            head["metric"] = name_of(g.op->m);
            head["unit"] = g.op->m == metric::ulp ? "ulp" : "u = 2^-53";
            head["budget"] = b.budget;
            head["budget_derivation"] = "vectors/README.md#" + b.anchor;
            std::string h = head.dump();
            h.pop_back();  // reopen the object to append the tests
            s += "  " + h + ",\"tests\": [\n";
            for (std::size_t i = 0; i < g.lines.size(); ++i)
                s += "   " + g.lines[i] + (i + 1 < g.lines.size() ? ",\n" : "\n");
            s += std::string("  ]}") + (gi + 1 < groups.size() ? ",\n" : "\n");
        }
        s += " ]\n}\n";
        sum.file = opt.out_dir / (fam + ".json");
        write_file_atomically(sum.file, s);
        out.push_back(sum);
    }
    return out;
}

}  // namespace quatref::vec

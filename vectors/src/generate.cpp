#include <quatref/vectors/generate.hpp>

#include <quatref/vectors/budgets.hpp>
#include <quatref/vectors/cases.hpp>
#include <quatref/vectors/evaluate.hpp>
#include <quatref/vectors/numbers.hpp>

#include <nlohmann/json.hpp>
#include <gmp.h>
#include <mpfr.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <algorithm>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <cmath>
#include <set>
#include <sstream>

namespace quatref::vec {

namespace {

using ojson = nlohmann::ordered_json;

/// The conventions an operation's vectors are stated in: the default
/// (Hamilton, active, scalar-first) in full; each other product or sense it
/// depends on, and scalar-last storage, with fewer random cases.
std::vector<std::pair<convention_spec, long>> conventions_of(const operation_info& op, long n, int binary32) {
    std::vector<std::pair<convention_spec, long>> r;
    const bool has_quat = std::any_of(op.inputs.begin(), op.inputs.end(), [](auto& i) { return i.second == kind::quat; }) ||
                          std::any_of(op.outputs.begin(), op.outputs.end(), [](auto& o) { return o.second == kind::quat; });
    if (binary32 != 2) {
        r.push_back({convention_spec{}, n});
        if (op.depends_on_product()) r.push_back({{"shuster", "scalar_first", "active"}, n / 2});
        if (op.depends_on_sense()) r.push_back({{"hamilton", "scalar_first", "passive"}, n / 2});
        if (has_quat) r.push_back({{"hamilton", "scalar_last", "active"}, n / 4});
        if (op.depends_on_product() && op.depends_on_sense()) r.push_back({{"shuster", "scalar_last", "passive"}, n / 4});
    }
    // binary32: the conventions of the float libraries audited (Hamilton, active;
    // scalar-first like glm, scalar-last like Bullet and gl-matrix).
    if (binary32 >= 1) {
        r.push_back({{"hamilton", "scalar_first", "active", "binary32"}, n});
        if (has_quat) r.push_back({{"hamilton", "scalar_last", "active", "binary32"}, n / 4});
    }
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
    return std::string("exact rationals (GMP ") + gmp_version + " mpq) for the rational operations; Boost cpp_bin_float " +
           std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + " at 201 bits and MPFR " +
           mpfr_get_version() + " at 433 bits (433 and 2325 bits where needed) with Ziv's rounding test for the others";
}

}  // namespace

std::vector<std::string> families() {
    std::vector<std::string> f;
    for (const auto& op : operations())
        if (std::find(f.begin(), f.end(), op.family) == f.end()) f.push_back(op.family);
    return f;
}

namespace {

/// An output file written in pieces and published atomically: the text goes
/// to a temporary file beside the target, which replaces the target only
/// when `commit()` succeeds; otherwise the temporary is removed.
class streamed_file {
public:
    explicit streamed_file(std::filesystem::path target)
        : target_(std::move(target)), tmp_(target_.string() + ".partial." + std::to_string(::getpid())) {
        out_.open(tmp_, std::ios::binary | std::ios::trunc);
        if (!out_) throw std::runtime_error(tmp_.string() + ": cannot be written");
    }
    ~streamed_file() {
        if (!committed_) {
            out_.close();
            std::error_code ec;
            std::filesystem::remove(tmp_, ec);
        }
    }
    streamed_file& operator<<(const std::string& s) {
        out_ << s;
        return *this;
    }
    void commit() {
        out_.flush();
        out_.close();
        if (!out_) throw std::runtime_error(tmp_.string() + ": write failed");
        const int fd = ::open(tmp_.c_str(), O_RDONLY);  // the data reaches the disk before the rename
        const bool synced = fd >= 0 && ::fsync(fd) == 0;
        if (fd >= 0) ::close(fd);
        if (!synced || std::rename(tmp_.c_str(), target_.c_str()) != 0)
            throw std::runtime_error(target_.string() + ": cannot be replaced: " + std::strerror(errno));
        committed_ = true;
    }

private:
    std::filesystem::path target_, tmp_;
    std::ofstream out_;
    bool committed_ = false;
};

/// One test as a compact JSON line, or nothing when the case is left out.
std::optional<std::string> test_line(const test_case& c, const operation_info& op, const evaluation& ev) {
    ojson t;
    t["id"] = test_id(canonical_content(c, op));
    t["comment"] = c.comment;
    t["flags"] = c.flags;
    t["input"] = named_values(op.inputs, c.inputs, c.conv.storage);
    if (ev.res == result::invalid) {
        t["result"] = "invalid";
        t["reason"] = ev.invalid_reason;
        return t.dump();
    }
    if (ev.res == result::acceptable) {
        t["result"] = "acceptable";
        t["ambiguity"] = c.ambiguity;
        ojson alts = ojson::array();
        for (const answer& a : ev.answers)
            alts.push_back({{"expected", named_values(op.outputs, a.rounded, c.conv.storage)},
                            {"exact", named_exact(op.outputs, a.exact, c.conv.storage)}});
        t["alternatives"] = alts;
    } else {
        t["result"] = "valid";
        t["expected"] = named_values(op.outputs, ev.answers[0].rounded, c.conv.storage);
        t["exact"] = named_exact(op.outputs, ev.answers[0].exact, c.conv.storage);
    }
    if (op.m == metric::normwise || op.m == metric::euler) t["scale"] = format_hex(ev.scale);
    const double base = budget_for(op).budget;
    if ((op.name == "from_matrix" || op.name.rfind("matrix_to_euler_", 0) == 0) &&
        std::find(c.flags.begin(), c.flags.end(), "NonOrthogonal") != c.flags.end())
        t["budget"] = non_orthogonal_budget(base, orthogonality_defect(c.inputs[0]), c.conv.single());
    if (const double b = angle_aware_budget(op, base, c.inputs); b > base) {
        // An angle so large that the budget exceeds 2^53 u leaves no correct digit
        // to check: such a case says nothing and is left out.
        if (!(b <= (c.conv.single() ? 0x1p24 : 0x1p53))) return std::nullopt;
        t["budget"] = b;
    }
    return t.dump();
}

/// The file's opening up to the groups array, left open.
std::string file_head(const std::string& family, const ojson& prov) {
    std::string h = "{\n \"format\": \"quatref-vectors\",\n \"format_version\": " + std::to_string(format_version) + ",\n";
    h += " \"family\": " + ojson(family).dump() + ",\n \"provenance\": " + prov.dump() + ",\n \"notes\": {\n";
    std::map<std::string, std::string> notes = flag_notes();
    for (const auto& [flag, note] : family_flag_notes(family)) notes[flag] = note;
    for (auto it = notes.begin(); it != notes.end(); ++it)
        h += "  " + ojson(it->first).dump() + ": " + ojson(it->second).dump() + (std::next(it) != notes.end() ? ",\n" : "\n");
    return h + " },\n \"ambiguities\": " + ojson(ambiguity_notes()).dump() + ",\n \"groups\": [\n";
}

/// A group's header object, reopened to take its tests array (left open).
std::string group_head(const operation_info& op, const convention_spec& conv) {
    const budget_info b = budget_for(op);
    ojson head;
    head["operation"] = op.name;
    head["convention"] = {{"product", conv.product}, {"storage", conv.storage}, {"sense", conv.sense}};
    if (conv.single()) head["convention"]["precision"] = conv.precision;  // binary64 groups stay as they were
    head["equations"] = op.equations;
    head["metric"] = name_of(op.m);
    head["unit"] = op.m == metric::ulp ? (conv.single() ? "ulp of binary32" : "ulp") : (conv.single() ? "u = 2^-24" : "u = 2^-53");
    head["budget"] = b.budget;
    head["budget_derivation"] = "vectors/README.md#" + b.anchor;
    std::string h = head.dump();
    h.pop_back();  // reopen the object to append the tests
    return "  " + h + ",\"tests\": [\n";
}

std::string hex_seed(std::uint64_t seed) {
    std::ostringstream os;
    os << "0x" << std::hex << seed;
    return os.str();
}

}  // namespace

std::vector<family_summary> generate(const gen_options& opt) {
    const long per_op = opt.count > 0 ? opt.count : (opt.level == 1 ? 150 : 10000);
    const int binary32 = opt.binary32 >= 0 ? opt.binary32 : (opt.level == 1 ? 1 : 0);
    // The groups of an operation: its conventions, or only opt.only's (with the
    // full count: the convention the caller wants 10^6 tests in).
    const auto convs = [&](const operation_info& op) {
        if (!opt.only) return conventions_of(op, per_op, binary32);
        std::vector<std::pair<convention_spec, long>> r;
        convention_spec c = *opt.only;
        if (!op.depends_on_product()) c.product = "hamilton";  // groups of other operations are stated in the default
        if (!op.depends_on_sense()) c.sense = "active";
        r.push_back({c, per_op});
        return r;
    };
    std::vector<family_summary> out;
    const std::vector<std::string> fams = opt.families.empty() ? families() : opt.families;

    // Progress counts groups' cases as they are built: one group in memory at a time.
    long expected_total = 0, done = 0;
    for (const auto& fam : fams)
        for (const auto& op : operations())
            if (op.family == fam)
                for (const auto& [conv, n] : convs(op)) expected_total += (7 * n) / (4 * opt.shard_count);

    for (const auto& fam : fams) {
        family_summary sum;
        sum.family = fam;
        sum.file = opt.out_dir / (fam + ".json");
        streamed_file f(sum.file);

        ojson prov;
        prov["generator"] = std::string("quatref gen ") + generator_version;
        prov["commit"] = opt.commit;
        prov["backends"] = provenance_backends();
        prov["certified_digits"] = certify_digits;
        prov["exact_digits"] = exact_digits;
        prov["seed"] = hex_seed(opt.seed);
        prov["level"] = opt.level;
        if (opt.shard_count > 1) prov["shard"] = std::to_string(opt.shard_index) + "/" + std::to_string(opt.shard_count);
        f << file_head(fam, prov);

        bool first_group = true;
        for (const auto& op : operations()) {
            if (op.family != fam) continue;
            for (const auto& [conv, n] : convs(op)) {
                const std::uint64_t seed = opt.seed ^ fnv1a64(op.name + "|" + conv.str());
                const std::vector<test_case> cases = build_cases(op, conv, seed, n, opt.curated);
                f << (first_group ? "" : ",\n") << group_head(op, conv);
                first_group = false;
                std::set<std::string> ids;
                bool first_test = true;
                for (std::size_t i = 0; i < cases.size(); ++i) {
                    if (static_cast<long>(i) % opt.shard_count != opt.shard_index) continue;
                    const test_case& c = cases[i];
                    const evaluation ev = evaluate(c);
                    if (opt.progress) opt.progress(++done, std::max(expected_total, done));
                    if (!ev.certified) {
                        ++sum.uncertified;
                        ++sum.uncertified_reasons[op.name + ": " + ev.why_not];
                        continue;
                    }
                    if (!ids.insert(test_id(canonical_content(c, op))).second) continue;  // same inputs twice
                    const std::optional<std::string> line = test_line(c, op, ev);
                    if (!line) {
                        ++sum.uncertified;
                        ++sum.uncertified_reasons[op.name + (conv.single() ? ": too ill-conditioned for any correct digit in float" : ": too ill-conditioned for any correct digit in double")];
                        continue;
                    }
                    f << (first_test ? "" : ",\n") << "   " << *line;
                    first_test = false;
                    ++sum.tests;
                }
                f << (first_test ? "" : "\n") << "  ]}";
            }
        }
        ojson left = ojson::object();
        for (const auto& [why, k] : sum.uncertified_reasons) left[why] = k;
        f << "\n ],\n \"number_of_tests\": " << std::to_string(sum.tests) << ",\n \"uncertified_cases_left_out\": "
          << std::to_string(sum.uncertified) << ",\n \"uncertified_reasons\": " << left.dump() << "\n}\n";
        f.commit();
        out.push_back(sum);
    }
    if (opt.progress) opt.progress(done, done);
    return out;
}

std::vector<std::string> write_case_file(const std::filesystem::path& file, const std::string& family,
                                         const std::vector<test_case>& cases, const std::string& provenance_note) {
    // Groups in first-seen order of (operation, convention).
    std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string key = cases[i].op + "|" + cases[i].conv.str();
        auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key; });
        if (it == groups.end()) groups.push_back({key, {i}});
        else it->second.push_back(i);
    }
    std::vector<std::string> ids(cases.size());
    streamed_file f(file);
    ojson prov;
    prov["generator"] = std::string("quatref gen ") + generator_version;
    prov["backends"] = provenance_backends();
    prov["certified_digits"] = certify_digits;
    prov["exact_digits"] = exact_digits;
    prov["note"] = provenance_note;
    f << file_head(family, prov);
    long tests = 0, left_out = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const test_case& first = cases[groups[g].second.front()];
        const operation_info& op = operation(first.op);
        f << (g == 0 ? "" : ",\n") << group_head(op, first.conv);
        std::set<std::string> seen;
        bool first_test = true;
        for (const std::size_t i : groups[g].second) {
            test_case tc = cases[i];
            infer_ambiguity(tc);
            const evaluation ev = evaluate(tc);
            const std::string id = test_id(canonical_content(tc, op));
            std::optional<std::string> line;
            if (ev.certified) line = test_line(tc, op, ev);
            if (!line) {
                ++left_out;
                continue;
            }
            ids[i] = id;
            if (!seen.insert(id).second) continue;  // the same inputs twice: one test
            f << (first_test ? "" : ",\n") << "   " << *line;
            first_test = false;
            ++tests;
        }
        f << (first_test ? "" : "\n") << "  ]}";
    }
    f << "\n ],\n \"number_of_tests\": " << std::to_string(tests) << ",\n \"uncertified_cases_left_out\": "
      << std::to_string(left_out) << ",\n \"uncertified_reasons\": {}\n}\n";
    f.commit();
    return ids;
}

}  // namespace quatref::vec

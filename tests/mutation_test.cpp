// The mutation test of the conformance gate (issue 5): every deliberately
// broken adapter of tests/mutants/ must be rejected by the committed
// level-1 golden vectors or by the properties (level 1, seed 1), and the
// unbroken quatref::fast, through the same harness, by neither. One test per
// mutant, so a survivor is named in the failure; each prints its row, and the
// whole table (Markdown, as in tests/mutants/README.md) is printed at the
// end of the run.
#include <mutants.hpp>

#include <quatref/properties/suite.hpp>

#include <builtin_adapters.hpp>
#include <quatref/vectors/check.hpp>
#include <fast_adapter.hpp>

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <chrono>
#include <iostream>
#include <sstream>

namespace {

namespace prop = quatref::prop;
namespace vec = quatref::vec;
using prop::mutants::mutant;

struct outcome {
    long vector_failures = 0, vector_tests = 0;
    std::string first_vector;        ///< "operation [convention] {flags}: what" of the first failure
    std::vector<std::string> laws_failed, laws_skipped;
    double seconds = 0;
    bool by_vectors() const { return vector_failures > 0; }
    bool by_properties() const { return !laws_failed.empty(); }
    std::string caught_by() const {
        return by_vectors() && by_properties() ? "both" : by_vectors() ? "vectors" : by_properties() ? "properties" : "NONE (survivor)";
    }
};

/// Both checks on one subject, exactly as the gate runs them (no special cases).
outcome run_both(vec::subject& s) {
    const auto t0 = std::chrono::steady_clock::now();
    outcome o;
    const vec::check_report r = vec::run_check(s, vec::vector_files(QUATREF_SOURCE_DIR "/vectors"));
    o.vector_failures = r.failed(), o.vector_tests = r.run();
    if (!r.failures.empty()) {
        const vec::failure& f = r.failures.front();
        // what = "operation [convention]: error ..." (check.cpp).
        std::string flags;
        for (const auto& fl : f.flags) flags += (flags.empty() ? "" : ",") + fl;
        const auto colon = f.what.find("]: ");
        o.first_vector = f.what.substr(0, colon == std::string::npos ? f.what.size() : colon + 1) + " {" + flags + "}" +
                         (colon == std::string::npos ? "" : ": " + f.what.substr(colon + 3));
    }
    for (const auto& l : prop::run_on_subject(s, prop::run_options{})) {
        if (l.st == prop::law_result::status::failed) o.laws_failed.push_back(l.name);
        if (l.st == prop::law_result::status::skipped) o.laws_skipped.push_back(l.name);
    }
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? "-" : s;
}
/// A '|' in a Markdown table cell is written "\|".
std::string cell(const std::string& s) {
    std::string r;
    for (char c : s) r += c == '|' ? std::string("\\|") : std::string(1, c);
    return r;
}

struct row {
    std::string name, bug, origin;
    outcome o;
    std::string verdict;  ///< the "caught by" column
};
std::vector<row>& rows() {
    static std::vector<row> r;
    return r;
}
std::string header() {
    return "| mutant | bug | origin | vector failures | first failing vector | laws failed | caught by |\n"
           "|---|---|---|---|---|---|---|\n";
}
std::string line(const row& r) {
    std::ostringstream os;
    os << "| `" << r.name << "` | " << cell(r.bug) << " | " << cell(r.origin) << " | " << r.o.vector_failures << " / "
       << r.o.vector_tests << " | " << cell(r.o.first_vector.empty() ? "-" : r.o.first_vector.substr(0, 160)) << " | "
       << cell(join(r.o.laws_failed)) << " | " << r.verdict << " |\n";
    return os.str();
}

/// Prints the whole table once every test of this process has run.
class table_printer : public testing::Environment {
public:
    void TearDown() override {
        if (rows().empty()) return;
        double total = 0;
        int vectors_only = 0, properties_only = 0, both = 0, none = 0;
        for (const auto& r : rows()) {
            total += r.o.seconds;
            if (r.name == "fast (control)") continue;
            if (r.o.by_vectors() && r.o.by_properties()) ++both;
            else if (r.o.by_vectors()) ++vectors_only;
            else if (r.o.by_properties()) ++properties_only;
            else ++none;
        }
        std::cout << "\n" << header();
        for (const auto& r : rows()) std::cout << line(r);
        std::cout << "\n" << both + vectors_only + properties_only + none << " mutants: caught by both " << both << ", vectors only " << vectors_only
                  << ", properties only " << properties_only << ", neither " << none << "; " << total << " s for all subjects run\n";
    }
};
[[maybe_unused]] const auto* const printer = testing::AddGlobalTestEnvironment(new table_printer);

class Mutant : public testing::TestWithParam<std::size_t> {};

TEST_P(Mutant, IsRejectedByVectorsOrProperties) {
    const mutant& m = prop::mutants::mutants().at(GetParam());
    auto s = m.make();
    ASSERT_EQ(s->name(), m.name);
    const outcome o = run_both(*s);
    const bool caught = o.by_vectors() || o.by_properties();
    row r{m.name, m.bug, m.origin, o, caught ? o.caught_by() : m.known_survivor.empty() ? "NONE (survivor)" : "NONE (known survivor)"};
    rows().push_back(r);
    std::cout << header() << line(r);
    if (m.known_survivor.empty()) {
        EXPECT_TRUE(caught) << "mutant " << m.name << " (" << m.bug << ") survives both the golden vectors and the properties";
    } else {
        // A gap of the gate, reported in tests/mutants/README.md; when the
        // gate learns to catch it, this says so (drop the mark, update the README).
        EXPECT_FALSE(caught) << "known survivor " << m.name << " is now caught by " << o.caught_by()
                             << ": remove its known_survivor note and update tests/mutants/README.md";
        std::cout << "known survivor: " << m.known_survivor << "\n";
    }
}

std::string label(const testing::TestParamInfo<std::size_t>& i) {
    std::string s = prop::mutants::mutants().at(i.param).name;
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

INSTANTIATE_TEST_SUITE_P(Mutation, Mutant, testing::Range<std::size_t>(0, prop::mutants::mutants().size()), label);

// The control: the same harness on the unbroken implementation finds nothing,
// so a mutant's rejection is its bug's doing, not the harness's.
TEST(MutationControl, FastPassesBoth) {
    auto s = vec::make_builtin_subject("fast");
    row r{"fast (control)", "none", "impl/", run_both(*s), "- (control)"};
    rows().push_back(r);
    std::cout << header() << line(r);
    EXPECT_GT(r.o.vector_tests, 5000);
    EXPECT_EQ(r.o.vector_failures, 0) << r.o.first_vector;
    EXPECT_TRUE(r.o.laws_failed.empty()) << join(r.o.laws_failed);
    EXPECT_TRUE(r.o.laws_skipped.empty()) << join(r.o.laws_skipped);
}

// The control in every convention quatref::fast can declare: the adapter of
// fast with the convention's product (eq. 5 or 6), sense (active R or passive
// A = R^T, and the matrix conversions to match) and error quaternion (eq. 23
// with the convention's product), and either storage order (the checker reads
// that convention's groups; values reach the adapter in canonical order).
namespace conv {
namespace f = quatref::fast;
using namespace quatref::vec::fast_subject;
template <bool Shuster, bool Passive, bool ScalarLast>
struct fast_declaring : fast_adapter {
    static vec::convention_spec convention() {
        return {Shuster ? "shuster" : "hamilton", ScalarLast ? "scalar_last" : "scalar_first", Passive ? "passive" : "active"};
    }
    static vec::quat_d product(const vec::quat_d& a, const vec::quat_d& b) {
        return out(Shuster ? f::shuster_product(in(a), in(b)) : f::product(in(a), in(b)));
    }
    static vec::vec3_d rotate(const vec::quat_d& q, const vec::vec3_d& v) {
        return out(Passive ? f::rotate_passive(in(q), in(v)) : f::rotate(in(q), in(v)));
    }
    static vec::mat3_d to_matrix(const vec::quat_d& q) { return out(Passive ? f::to_matrix_passive(in(q)) : f::to_matrix(in(q))); }
    static vec::quat_d from_matrix(const vec::mat3_d& m) { return out(Passive ? f::from_matrix_passive(in(m)) : f::from_matrix(in(m))); }
    static vec::quat_d error_quaternion(const vec::quat_d& q, const vec::quat_d& qd) {
        if (!Shuster) return fast_adapter::error_quaternion(q, qd);
        f::detail::require_finite(in(q), "error_quaternion");
        return out(f::shuster_product(in(q), f::inverse(in(qd))));  // q (x) qd^-1
    }
};
using factory = std::unique_ptr<vec::subject> (*)();
const std::vector<std::pair<std::string, factory>>& all() {
    static const std::vector<std::pair<std::string, factory>> v = {
        {"hamilton_active_scalar_first", vec::make_static_subject<fast_declaring<false, false, false>>},
        {"hamilton_active_scalar_last", vec::make_static_subject<fast_declaring<false, false, true>>},
        {"hamilton_passive_scalar_first", vec::make_static_subject<fast_declaring<false, true, false>>},
        {"hamilton_passive_scalar_last", vec::make_static_subject<fast_declaring<false, true, true>>},
        {"shuster_active_scalar_first", vec::make_static_subject<fast_declaring<true, false, false>>},
        {"shuster_active_scalar_last", vec::make_static_subject<fast_declaring<true, false, true>>},
        {"shuster_passive_scalar_first", vec::make_static_subject<fast_declaring<true, true, false>>},
        {"shuster_passive_scalar_last", vec::make_static_subject<fast_declaring<true, true, true>>},
    };
    return v;
}
}  // namespace conv

class MutationControlConvention : public testing::TestWithParam<std::size_t> {};

TEST_P(MutationControlConvention, FastPassesBoth) {
    const auto& [name, make] = conv::all().at(GetParam());
    auto s = make();
    const outcome o = run_both(*s);
    EXPECT_GT(o.vector_tests, 1000) << name;  // read, not vacuous (scalar-last groups exist only for quaternion operations)
    EXPECT_EQ(o.vector_failures, 0) << name << ": " << o.first_vector;
    EXPECT_TRUE(o.laws_failed.empty()) << name << ": " << join(o.laws_failed);
    EXPECT_TRUE(o.laws_skipped.empty()) << name << ": " << join(o.laws_skipped);
}

INSTANTIATE_TEST_SUITE_P(EveryConvention, MutationControlConvention, testing::Range<std::size_t>(0, conv::all().size()),
                         [](const testing::TestParamInfo<std::size_t>& i) { return conv::all().at(i.param).first; });

// The known survivor is really wrong (not an artefact of a tight contract):
// for |q| = 1 + 2^-24 it returns q itself, 2^28 ulps from q/|q| (budget: 4):
// exactly, 0.5 (1 + 2^-24) - 0.5 = 2^-25 = 2^28 ulps of 0.5 (2^-53).
TEST(MutationKnownSurvivor, NormalizeShortcutIsReallyWrong) {
    using prop::mutants::adapters::normalize_nearly_unit_unchanged;
    const double l = 1 + 0x1p-24;
    const vec::quat_d q{0.5 * l, 0.5 * l, 0.5 * l, 0.5 * l};
    const vec::quat_d got = normalize_nearly_unit_unchanged::normalize(q);
    const vec::quat_d want = prop::mutants::adapters::base::normalize(q);
    EXPECT_EQ(want.w, 0.5);
    EXPECT_EQ(got.w - want.w, 0x1p-25) << "the mutant normalised after all";
}

}  // namespace

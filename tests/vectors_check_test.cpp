// quatref check: the built-in subjects fail exactly in the categories where
// their formulas are known to break and pass everywhere else; malformed vector
// files are errors that name the file and the test; reports are well formed.
#include <check.hpp>
#include <expectations.hpp>
#include <builtin_adapters.hpp>
#include <numbers.hpp>

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace {

using namespace quatref::vec;
namespace fs = std::filesystem;

const fs::path committed = fs::path(QUATREF_SOURCE_DIR) / "vectors";

bool has_any(const std::vector<std::string>& flags, const std::set<std::string>& of) {
    return std::any_of(flags.begin(), flags.end(), [&](const std::string& f) { return of.count(f) > 0; });
}
std::string op_of(const failure& f) { return f.what.substr(0, f.what.find(' ')); }

const check_report& report_of(const std::string& name) {
    static std::map<std::string, check_report> cache;
    if (!cache.count(name)) {
        auto s = make_builtin_subject(name);
        cache[name] = run_check(*s, vector_files(committed));
    }
    return cache[name];
}

// The reference at double uses the plain formulas (sums of squares with no
// scaling): it must fail only where squares overflow or underflow.
TEST(CheckBuiltinSubjects, ReferenceAtDoubleFailsOnlyAtExtremeMagnitudes) {
    const check_report& r = report_of("reference-double");
    ASSERT_GT(r.run(), 5000);
    const std::set<std::string> extreme = {"Huge", "Tiny", "Subnormal", "WideRange", "RandomBits"};
    std::set<std::string> failing_ops;
    for (const failure& f : r.failures) {
        EXPECT_TRUE(has_any(f.flags, extreme)) << f.id << ": " << f.what;
        failing_ops.insert(op_of(f));
    }
    for (const char* op : {"norm", "normalize", "inverse", "rotate", "to_matrix", "to_axis_angle", "log"})
        EXPECT_TRUE(failing_ops.count(op)) << op << " should fail at extreme magnitudes in double";
    for (const char* op : {"add", "subtract", "scale", "conjugate", "product", "slerp", "from_matrix", "derivative"})
        EXPECT_FALSE(failing_ops.count(op)) << op << " has no sum of squares to overflow in these vectors";
}

// The textbook subject: trace-only Shepperd, acos angles, unscaled norms,
// unit-only formulas, 0/0 at zero angles and rates.
TEST(CheckBuiltinSubjects, NaiveFailsExactlyInItsKnownCategories) {
    const check_report& r = report_of("naive");
    std::set<std::pair<std::string, std::string>> seen;
    for (const failure& f : r.failures) {
        // Never on plain random or structured input of the kind the formulas assume.
        const bool ordinary = std::all_of(f.flags.begin(), f.flags.end(),
                                          [](const std::string& x) { return x == "Random" || x == "Structured"; });
        EXPECT_FALSE(ordinary) << f.id << ": " << f.what;
        for (const auto& flag : f.flags) seen.insert({op_of(f), flag});
    }
    const std::pair<std::string, std::string> expected[] = {
        {"from_matrix", "NearPi"},          {"from_matrix", "ExactlyPi"},      {"from_matrix", "Reflection"},
        {"to_axis_angle", "NearIdentity"},  {"to_axis_angle", "NonUnit"},      {"log", "NearIdentity"},
        {"norm", "Huge"},                   {"norm", "Tiny"},                  {"inverse", "ZeroQuaternion"},
        {"rotate", "NonUnit"},              {"to_matrix", "NonUnit"},          {"error_quaternion", "NonUnit"},
        {"from_axis_angle", "NonUnit"},     {"exp", "ZeroVector"},             {"propagate", "ZeroRate"},
        {"from_rotation_vector", "ZeroVector"}, {"angle_between", "NearlyEqual"}, {"to_rotation_vector", "Identity"},
    };
    for (const auto& e : expected) EXPECT_TRUE(seen.count(e)) << "naive should fail " << e.first << " on " << e.second;
}

// The gate's expectations agree with the two tests above, and they can fail:
// a failure outside the allowed categories is reported as unexpected.
TEST(CheckBuiltinSubjects, GateExpectationsHoldAndCatchAnUnexpectedFailure) {
    for (const expectation& e : builtin_expectations()) {
        const check_report& r = report_of(e.subject);
        EXPECT_TRUE(judge(e, r).as_expected) << e.subject;
        check_report broken = r;
        broken.failures.push_back({"f", "0000000000000000", "", {"Random"}, "product [x]: injected", ""});
        const verdict v = judge(e, broken);
        EXPECT_FALSE(v.as_expected) << e.subject;
        ASSERT_EQ(v.unexpected.size(), 1u);
        EXPECT_EQ(v.unexpected[0].id, "0000000000000000");
    }
}

// ---- malformed files -------------------------------------------------------

class MalformedVectors : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() / ("quatref_malformed_" + std::to_string(::getpid()));
    void SetUp() override { fs::create_directories(dir); }
    void TearDown() override { fs::remove_all(dir); }

    /// The committed product file with one edit applied to its first test line.
    fs::path edited(const std::string& name, const std::string& from, const std::string& to) {
        std::ifstream in(committed / "product.json");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const auto pos = text.find(from);
        EXPECT_NE(pos, std::string::npos) << from;
        if (pos != std::string::npos) text.replace(pos, from.size(), to);
        const fs::path p = dir / name;
        write_file_atomically(p, text);
        return p;
    }
    std::string error_of(const fs::path& p) {
        auto s = make_builtin_subject("reference-double");
        try {
            run_check(*s, {p});
        } catch (const vector_file_error& e) {
            return e.what();
        }
        return "";
    }
};

TEST_F(MalformedVectors, BadHexNumberNamesFileAndTest) {
    const std::string e = error_of(edited("hex.json", "\"0x1.c79db327defaap-1\"", "\"0x1.c7zz\""));
    EXPECT_NE(e.find("hex.json"), std::string::npos) << e;
    EXPECT_NE(e.find("test c4eb83f409a184d3"), std::string::npos) << e;
    EXPECT_NE(e.find("0x1.c7zz"), std::string::npos) << e;
}
TEST_F(MalformedVectors, TruncatedFileIsNotJson) {
    std::ifstream in(committed / "product.json");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    write_file_atomically(dir / "cut.json", text.substr(0, text.size() / 2));
    const std::string e = error_of(dir / "cut.json");
    EXPECT_NE(e.find("cut.json"), std::string::npos);
    EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
}
TEST_F(MalformedVectors, WrongShapesAndFieldsAreNamed) {
    EXPECT_NE(error_of(edited("short.json", "\"a\":[\"0x1.c79db327defaap-1\",", "\"a\":[")).find("array of 4"),
              std::string::npos);
    EXPECT_NE(error_of(edited("result.json", "\"result\":\"valid\"", "\"result\":\"maybe\"")).find("maybe"),
              std::string::npos);
    EXPECT_NE(error_of(edited("op.json", "\"operation\":\"product\"", "\"operation\":\"frobnicate\"")).find("frobnicate"),
              std::string::npos);
    EXPECT_NE(error_of(edited("version.json", "\"format_version\": 1", "\"format_version\": 2")).find("format_version"),
              std::string::npos);
    EXPECT_NE(error_of(edited("metric.json", "\"metric\":\"normwise\"", "\"metric\":\"ulp\"")).find("metric"),
              std::string::npos);
    EXPECT_NE(error_of(edited("exact.json", "\"2.2865554874082535473882770618508261409302106e-01\"", "\"two\"")).find("two"),
              std::string::npos);
    EXPECT_NE(error_of(dir / "missing.json").find("cannot be read"), std::string::npos);
}
TEST_F(MalformedVectors, EmptyFolderAndMissingPathAreErrors) {
    EXPECT_THROW(vector_files(dir), vector_file_error);
    EXPECT_THROW(vector_files(dir / "nope"), vector_file_error);
}

// ---- reports -----------------------------------------------------------------

TEST(CheckReports, JsonAndJunitAreWellFormedAndAgreeWithTheReport) {
    const check_report& r = report_of("naive");
    const auto j = nlohmann::json::parse(report_json(r));
    EXPECT_EQ(j["tests_run"].get<long>(), r.run());
    EXPECT_EQ(j["tests_failed"].get<long>(), r.failed());
    EXPECT_EQ(j["failures"].size(), r.failures.size());
    const std::string x = report_junit(r);
    EXPECT_EQ(x.rfind("<?xml", 0), 0u);
    EXPECT_NE(x.find("failures=\"" + std::to_string(r.failed()) + "\""), std::string::npos);
    EXPECT_EQ(std::count(x.begin(), x.end(), '<') - std::count(x.begin(), x.end(), '>'), 0);  // no stray brackets
    EXPECT_NE(x.find("<failure message="), std::string::npos);
}

// A subject that leaves operations out gets "not available", not failures.
struct product_only {
    static constexpr const char* name = "product-only";
    static std::string version() { return "test"; }
    static convention_spec convention() { return {}; }
    static quat_d product(const quat_d& a, const quat_d& b) {
        return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
    }
};
TEST(CheckReports, MissingOperationsAreNotAvailableNotFailures) {
    auto s = make_static_subject<product_only>();
    const check_report r = run_check(*s, vector_files(committed));
    EXPECT_EQ(r.failed(), 0);
    EXPECT_GT(r.cells.at("product [hamilton/active/scalar_first]").at("*").passed, 300);
    EXPECT_GT(r.cells.at("norm [hamilton/active/scalar_first]").at("*").not_available, 200);
    EXPECT_EQ(r.cells.at("norm [hamilton/active/scalar_first]").at("*").run, 0);
}

}  // namespace

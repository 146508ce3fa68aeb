// quatref check: the built-in subjects fail exactly in the categories where
// their formulas are known to break and pass everywhere else; malformed vector
// files are errors that name the file and the test; reports are well formed.
#include <quatref/vectors/check.hpp>
#include <quatref/vectors/manifest.hpp>
#include <quatref/vectors/expectations.hpp>
#include <builtin_adapters.hpp>
#include <quatref/vectors/numbers.hpp>

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
        {"to_euler_intrinsic_zyx", "GimbalLock"}, {"to_euler_extrinsic_xyx", "GimbalLock"},
        {"to_euler_intrinsic_zyx", "NearGimbalLock"}, {"to_euler_intrinsic_zxz", "NonUnit"},
        {"to_rodrigues", "ParameterSingularity"}, {"to_mrp", "NonUnit"}, {"mrp_shadow", "ZeroVector"},
        {"from_rodrigues", "Huge"}, {"from_mrp", "Huge"},
        {"matrix_to_euler_intrinsic_zyx", "GimbalLock"}, {"matrix_to_euler_extrinsic_zyz", "NearGimbalLock"},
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
TEST_F(MalformedVectors, EmptyFileAndMissingFormatVersion) {
    write_file_atomically(dir / "empty.json", "");
    EXPECT_NE(error_of(dir / "empty.json").find("empty.json: not valid JSON"), std::string::npos) << error_of(dir / "empty.json");
    const std::string e = error_of(edited("nover.json", "\"format_version\": 1,", ""));
    EXPECT_NE(e.find("nover.json"), std::string::npos) << e;
    EXPECT_NE(e.find("format_version"), std::string::npos) << e;
}
TEST_F(MalformedVectors, DuplicateTestIdsAreRefusedNamingBothFiles) {
    // The same file twice: every id appears twice in the run.
    const fs::path a = edited("a.json", "\"format\"", "\"format\""), b = edited("b.json", "\"format\"", "\"format\"");
    auto s = make_builtin_subject("naive");
    try {
        run_check(*s, {a, b});
        FAIL() << "no error";
    } catch (const vector_file_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("b.json"), std::string::npos) << m;
        EXPECT_NE(m.find("duplicate test id (also in " + a.string() + ")"), std::string::npos) << m;
    }
}
TEST_F(MalformedVectors, AManifestMismatchIsRefusedBeforeAnyTestIsRead) {
    // A folder with the committed product.json and a manifest of it: accepted;
    // then the file edited, an unlisted file added, a listed one removed, a
    // malformed manifest line: each refused, naming the file (or the line).
    std::ifstream in(committed / "product.json", std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    write_file_atomically(dir / "product.json", text);
    const std::string line = sha256_hex(text) + "  product.json\n";
    write_file_atomically(dir / "MANIFEST.sha256", line);
    EXPECT_EQ(vector_files(dir).size(), 1u);
    auto message = [&] {
        try {
            vector_files(dir);
        } catch (const vector_file_error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    write_file_atomically(dir / "product.json", text + " ");
    EXPECT_NE(message().find("product.json: does not match"), std::string::npos) << message();
    write_file_atomically(dir / "product.json", text);
    write_file_atomically(dir / "extra.json", text);
    EXPECT_NE(message().find("extra.json: not listed in"), std::string::npos) << message();
    fs::remove(dir / "extra.json");
    write_file_atomically(dir / "MANIFEST.sha256", line + sha256_hex("x") + "  gone.json\n");
    EXPECT_NE(message().find("gone.json: listed in"), std::string::npos) << message();
    write_file_atomically(dir / "MANIFEST.sha256", line + "not a line\n");
    EXPECT_NE(message().find("MANIFEST.sha256:2: not a sha256sum line"), std::string::npos) << message();
    write_file_atomically(dir / "MANIFEST.sha256", line + line);
    EXPECT_NE(message().find("listed twice"), std::string::npos) << message();
    // The committed folder matches its manifest (vector_files checks it on every run).
    EXPECT_NO_THROW(vector_files(committed));
}
TEST(Sha256, KnownAnswersOfFips180) {
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");  // 56 bytes: the length needs a second block
    EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    EXPECT_EQ(sha256_hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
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

// ---- the count of correctly rounded components --------------------------------

// A crafted file: three products whose correctly rounded values are exact small
// integers — 1 (.) 1 = 1, i (.) i = -1, (1 + i) (.) (1 + i) = 2i — and
// from_matrix(I) = 1; a subject that answers each with a known deviation.
const char* const kCraftedVectors = R"({"format": "quatref-vectors", "format_version": 1, "groups": [
 {"operation": "product", "convention": {"product": "hamilton", "storage": "scalar_first", "sense": "active"},
  "metric": "normwise", "budget": 4.0, "tests": [
  {"id": "0000000000000001", "flags": ["Structured"], "input": {"a": ["0x1p+0", "0x0p+0", "0x0p+0", "0x0p+0"],
   "b": ["0x1p+0", "0x0p+0", "0x0p+0", "0x0p+0"]}, "result": "valid",
   "expected": {"q": ["0x1p+0", "0x0p+0", "0x0p+0", "0x0p+0"]}, "exact": {"q": ["1", "0", "0", "0"]}, "scale": "0x1p+0"},
  {"id": "0000000000000002", "flags": ["Structured"], "input": {"a": ["0x0p+0", "0x1p+0", "0x0p+0", "0x0p+0"],
   "b": ["0x0p+0", "0x1p+0", "0x0p+0", "0x0p+0"]}, "result": "valid",
   "expected": {"q": ["-0x1p+0", "0x0p+0", "0x0p+0", "0x0p+0"]}, "exact": {"q": ["-1", "0", "0", "0"]}, "scale": "0x1p+0"},
  {"id": "0000000000000003", "flags": ["Structured"], "input": {"a": ["0x1p+0", "0x1p+0", "0x0p+0", "0x0p+0"],
   "b": ["0x1p+0", "0x1p+0", "0x0p+0", "0x0p+0"]}, "result": "valid",
   "expected": {"q": ["0x0p+0", "0x1p+1", "0x0p+0", "0x0p+0"]}, "exact": {"q": ["0", "2", "0", "0"]}, "scale": "0x1p+1"}]},
 {"operation": "from_matrix", "convention": {"product": "hamilton", "storage": "scalar_first", "sense": "active"},
  "metric": "rotation", "budget": 16.0, "tests": [
  {"id": "0000000000000004", "flags": ["Identity"], "input": {"m": ["0x1p+0", "0x0p+0", "0x0p+0", "0x0p+0", "0x1p+0",
   "0x0p+0", "0x0p+0", "0x0p+0", "0x1p+0"]}, "result": "valid",
   "expected": {"q": ["0x1p+0", "0x0p+0", "0x0p+0", "0x0p+0"]}, "exact": {"q": ["1", "0", "0", "0"]}}]}]})";

/// Answers: test 1 exactly; test 2 with x = -0 (an exact zero: counts);
/// test 3 with x one ulp above 2 (the one wrong component of twelve); the
/// identity matrix with -1 (the other sheet of the double cover: all four count).
struct known_deviations {
    static constexpr const char* name = "known-deviations";
    static std::string version() { return "test"; }
    static convention_spec convention() { return {}; }
    static quat_d product(const quat_d& a, const quat_d&) {
        if (a.w == 1 && a.x == 0) return {1, 0, 0, 0};
        if (a.w == 0) return {-1, -0.0, 0, 0};
        return {0, std::nextafter(2.0, 3.0), 0, 0};
    }
    static quat_d from_matrix(const mat3_d&) { return {-1, 0, 0, 0}; }
};

TEST(CheckReports, CorrectlyRoundedComponentsAreCountedPerOperation) {
    const fs::path dir = fs::temp_directory_path() / ("quatref_crafted_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    write_file_atomically(dir / "crafted.json", kCraftedVectors);
    auto s = make_static_subject<known_deviations>();
    const check_report r = run_check(*s, {dir / "crafted.json"});
    fs::remove_all(dir);
    EXPECT_EQ(r.failed(), 0);  // one ulp of 2 is 2^-51 = 4u, over the scale 2: 2u < 4u
    const cell& product = r.cells.at("product [hamilton/active/scalar_first]").at("*");
    EXPECT_EQ(product.components, 12);
    EXPECT_EQ(product.components_correctly_rounded, 11);
    EXPECT_DOUBLE_EQ(product.correctly_rounded_share(), 11.0 / 12.0);
    const cell& from_matrix = r.cells.at("from_matrix [hamilton/active/scalar_first]").at("*");
    EXPECT_EQ(from_matrix.components, 4);
    EXPECT_EQ(from_matrix.components_correctly_rounded, 4);
    const auto j = nlohmann::json::parse(report_json(r));
    bool seen = false;
    for (const auto& c : j["cells"])
        if (c["operation"] == "product [hamilton/active/scalar_first]" && c["flag"] == "*") {
            seen = true;
            EXPECT_EQ(c["components"].get<long>(), 12);
            EXPECT_EQ(c["components_correctly_rounded"].get<long>(), 11);
            EXPECT_DOUBLE_EQ(c["correctly_rounded_share"].get<double>(), 11.0 / 12.0);
        }
    EXPECT_TRUE(seen);
    // Rounded down in the text: 11/12 = 91.666..% shows as 91.66%.
    EXPECT_NE(report_text(r, false).find("91.66%"), std::string::npos) << report_text(r, false);
}

// fast-accurate's product on level 1: the theorem of impl/.../accurate.hpp
// (every component correctly rounded when each product a_i b_j is zero or in
// [2^-968, 2^1020]) decides, from the inputs alone, which components must be
// correctly rounded; those must all be, and the checker's reported share must
// be at least their share of all components (the others, tiny or huge
// products, carry no such guarantee).
bool products_in_accurate_range(const std::vector<double>& a, const std::vector<double>& b) {
    for (double x : a)
        for (double y : b) {
            if (x == 0 || y == 0) continue;
            // 2^(ex + ey) <= |x y| < 2^(ex + ey + 2): in range if ex + ey is in [-968, 1018].
            const int e = std::ilogb(x) + std::ilogb(y);
            if (!std::isfinite(x) || !std::isfinite(y) || e < -968 || e > 1018) return false;
        }
    return true;
}

TEST(CheckAccurateProduct, CorrectlyRoundedWhereverTheTheoremApplies) {
    std::ifstream in(committed / "product.json");
    const auto doc = nlohmann::json::parse(in);
    auto s = make_builtin_subject("fast-accurate");
    long components = 0, in_range = 0, in_range_right = 0;
    for (const auto& g : doc["groups"]) {
        if (g["operation"] != "product" || g["convention"]["product"] != "hamilton" ||
            g["convention"]["storage"] != "scalar_first" || g["convention"].value("precision", "binary64") != "binary64")
            continue;
        for (const auto& t : g["tests"]) {
            if (t["result"] != "valid") continue;
            std::vector<double> a, b, want;
            for (const auto& x : t["input"]["a"]) a.push_back(parse_hex(x.get<std::string>()));
            for (const auto& x : t["input"]["b"]) b.push_back(parse_hex(x.get<std::string>()));
            for (const auto& x : t["expected"]["q"]) want.push_back(parse_hex(x.get<std::string>()));
            const call_result r = s->call("product", {a, b});
            ASSERT_EQ(r.st, call_result::status::ok);
            components += 4;
            if (!products_in_accurate_range(a, b)) continue;
            for (std::size_t i = 0; i < 4; ++i) {
                ++in_range;
                in_range_right += r.outputs[0][i] == want[i];
                EXPECT_EQ(r.outputs[0][i], want[i]) << t["id"] << " component " << i;
            }
        }
    }
    ASSERT_GT(in_range, 0);
    EXPECT_EQ(in_range_right, in_range);
    const check_report rep = run_check(*s, {committed / "product.json"});
    const cell& c = rep.cells.at("product [hamilton/active/scalar_first]").at("*");
    EXPECT_EQ(c.components, components);
    const double threshold = static_cast<double>(in_range) / static_cast<double>(components);
    std::printf("[ share    ] fast-accurate product: %.4f correctly rounded, threshold %.4f (%ld of %ld components in range)\n",
                c.correctly_rounded_share(), threshold, in_range, components);
    EXPECT_GE(c.correctly_rounded_share(), threshold);
    EXPECT_EQ(c.failed, 0);
}

}  // namespace

// Every recorded finding of tools/audit/findings/ reproduced against the
// library installed here, from its minimal input (tools/audit/FINDINGS.md):
// a finding that stops reproducing (a library fixed upstream, or a wrong
// claim) fails here with the library's answer and the certified one.
#include <audit.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using quatref::audit::library;

const std::filesystem::path kSource = QUATREF_SOURCE_DIR;

class Findings : public ::testing::TestWithParam<std::string> {};

TEST_P(Findings, EveryRecordedFindingReproduces) {
    const std::string name = GetParam();
    const auto file = kSource / "tools" / "audit" / "findings" / (name + ".json");
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "no findings recorded for " << name;
    const library* lib = nullptr;
    const auto known = quatref::audit::known_libraries(kSource);
    for (const auto& l : known)
        if (l.name == name) lib = &l;
    if (!lib) GTEST_SKIP() << name << " is not built into this tool (its library was not found)";
    if (!lib->unavailable.empty()) GTEST_SKIP() << name << ": " << lib->unavailable;
    quatref::audit::audit_options o;
    o.findings_dir = kSource / "tools" / "audit" / "findings";
    o.work_dir = std::filesystem::path(::testing::TempDir()) / ("quatref-findings-" + name);
    const auto opened = quatref::audit::open_library(*lib, 20);
    const auto checks = quatref::audit::reproduce_findings(*opened.canonical, opened.fp.convention, name, o);
    EXPECT_FALSE(checks.empty()) << file << " has no findings";
    for (const auto& c : checks)
        EXPECT_TRUE(c.confirmed) << name << " finding " << c.id << " does not reproduce: " << c.error << "\n  observed "
                                 << c.observed << "\n  expected " << c.expected;
}

INSTANTIATE_TEST_SUITE_P(Audit, Findings,
                         ::testing::Values("eigen", "glm", "glm-float", "boost-math", "ceres", "kdl", "bullet", "bullet-float", "tf2",
                                           "scipy", "threejs", "glmatrix-float32", "glmatrix-array"),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (char& ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

TEST(Findings, AMalformedFindingsFileIsAClearError) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "quatref-bad-findings";
    std::filesystem::create_directories(dir);
    quatref::audit::audit_options o;
    o.findings_dir = dir;
    o.work_dir = dir / "work";
    auto s = quatref::vec::make_builtin_subject("fast");
    const auto write = [&](const std::string& text) {
        std::ofstream(dir / "fast.json") << text;
    };
    const auto message = [&]() -> std::string {
        try {
            quatref::audit::reproduce_findings(*s, s->convention(), "fast", o);
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "(no error)";
    };
    write("{");
    EXPECT_NE(message().find("not valid JSON"), std::string::npos) << message();
    write(R"({"format": "quatref-findings/1", "findings": [{"id": "a", "class": "bug", "operation": "norm", "input": [["0x1p+0", "0x0p+0", "0x0p+0", "0x0p+0"]]}]})");
    EXPECT_NE(message().find("finding a: \"class\" must be"), std::string::npos) << message();
    write(R"({"format": "quatref-findings/1", "findings": [{"id": "a", "class": "defect", "operation": "norm", "input": [["0x1p+0", "1.5", "0x0p+0", "0x0p+0"]]}]})");
    EXPECT_NE(message().find("finding a"), std::string::npos) << message();
    write(R"({"format": "quatref-findings/1", "findings": [{"id": "a", "class": "defect", "operation": "norm", "input": [["0x1p+0"]]}]})");
    EXPECT_NE(message().find("needs 4 numbers"), std::string::npos) << message();
    // A claim that is false for the library: fast's norm of 2^600 is right, so a
    // "fails" finding on it does not reproduce.
    write(R"({"format": "quatref-findings/1", "findings": [{"id": "a", "class": "defect", "operation": "norm", "input": [["0x1p+600", "0x0p+0", "0x0p+0", "0x0p+0"]]}]})");
    const auto checks = quatref::audit::reproduce_findings(*s, s->convention(), "fast", o);
    ASSERT_EQ(checks.size(), 1u);
    EXPECT_FALSE(checks[0].confirmed);
    EXPECT_EQ(checks[0].observed, "0x1p+600");
}

}  // namespace

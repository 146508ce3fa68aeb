// Every recorded finding of tools/audit/findings/ reproduced against the
// library installed here, from its minimal input (tools/audit/FINDINGS.md):
// a finding that stops reproducing (a library fixed upstream, or a wrong
// claim) fails here with the library's answer and the certified one.
#include <audit.hpp>
#include <euler_judge.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

// euler_judge.hpp: why a to_euler answer failed. The rotation q_x(0.3) q_y(0.5)
// q_z(0.7) (intrinsic xyz) has the canonical angles (0.3, 0.5, 0.7) and also
// (0.3 + pi, pi - 0.5, 0.7 + pi), the triple a library with Eigen's ranges
// ([0, pi] x [-pi, pi] x [-pi, pi]) would give for a first angle of 0.3 - pi.
TEST(EulerJudge, ASameRotationInTheLibrarysRangesIsItsRangeConvention) {
    using namespace quatref::audit;
    constexpr double pi = 3.14159265358979323846;
    const double c3 = std::cos(0.15), s3 = std::sin(0.15), c5 = std::cos(0.25), s5 = std::sin(0.25), c7 = std::cos(0.35),
                 s7 = std::sin(0.35);
    // q_x q_y = (c3 c5, s3 c5, c3 s5, s3 s5); times q_z:
    const std::vector<double> q = {c3 * c5 * c7 - s3 * s5 * s7, s3 * c5 * c7 + c3 * s5 * s7, c3 * s5 * c7 - s3 * c5 * s7,
                                   c3 * c5 * s7 + s3 * s5 * c7};
    const std::vector<double> canonical = {0.3, 0.5, 0.7}, shifted = {0.3 - pi, pi - 0.5, 0.7 - pi};
    // q is R(0.3, 0.5, 0.7) rounded (the half angles are the doubles 0.3/2 etc.
    // exactly), in u = 2^-53 of rotation angle: each (cos, sin) pair within 1 ulp
    // (2u relative) each turns its factor by at most |cos sin| 4u = 2u, 4u of
    // rotation: 12u; each component, two triple products (two roundings each)
    // and a sum, is within 3u (|t1| + |t2|) of the exact one, normwise 3 sqrt2 u,
    // 8.5u of rotation: 20.5u in all (euler_rotation_error's own 136-bit error is
    // below 2^-60 u). shifted: each angle off by at most |pi - fl(pi)| = 1.11u plus
    // the rounding of a difference in [2, 4) (2u), which turns the rotation by as
    // much (R_i(a + e) = R_i(a) R_i(e)): 3 x 3.11u more, 29.9u.
    EXPECT_LT(euler_rotation_error("intrinsic_xyz", q, canonical, false), 20.5);
    EXPECT_LT(euler_rotation_error("intrinsic_xyz", q, shifted, false), 29.9);
    euler_function eigen_like;
    eigen_like.operation = "to_euler_intrinsic_xyz";
    eigen_like.canonical_ranges = false;
    eigen_like.ranges[0] = {-pi, pi};  // this toy's first angle may be negative, its middle one beyond pi/2
    eigen_like.ranges[1] = {-pi, pi};
    eigen_like.ranges[2] = {-pi, pi};
    EXPECT_EQ(judge_euler_failure("intrinsic_xyz", q, shifted, 80, false, &eigen_like), euler_failure::range_convention);
    // Not explained by a range convention: quatref's ranges, or none probed, or outside the library's own.
    euler_function canon = eigen_like;
    canon.canonical_ranges = true;
    EXPECT_EQ(judge_euler_failure("intrinsic_xyz", q, shifted, 80, false, &canon), euler_failure::angles);
    EXPECT_EQ(judge_euler_failure("intrinsic_xyz", q, shifted, 80, false, nullptr), euler_failure::angles);
    euler_function narrow = eigen_like;
    narrow.ranges[1] = {-pi / 2, pi / 2};
    EXPECT_EQ(judge_euler_failure("intrinsic_xyz", q, shifted, 80, false, &narrow), euler_failure::angles);
}

TEST(EulerJudge, AWrongRotationOrNaNIsNeverAConvention) {
    using namespace quatref::audit;
    constexpr double pi = 3.14159265358979323846;
    euler_function lib;
    lib.canonical_ranges = false;
    for (auto& r : lib.ranges) r = {-7, 7};
    const std::vector<double> q = {1, 0, 0, 0};
    EXPECT_EQ(judge_euler_failure("intrinsic_zyx", q, {1e-12, 0, 0}, 80, false, &lib), euler_failure::rotation);  // 9000 u
    EXPECT_EQ(judge_euler_failure("intrinsic_zyx", q, {NAN, 0, 0}, 80, false, &lib), euler_failure::non_finite);
    // (pi, pi, pi) is the identity in intrinsic zyx ((a + pi, pi - b, c + pi) of (0, 0, 0)).
    EXPECT_EQ(judge_euler_failure("intrinsic_zyx", q, {pi, pi, pi}, 80, false, &lib), euler_failure::range_convention);
    // A non-unit q stands for q / |q|; binary32 counts in 2^-24. Exact: from_euler
    // of (0, 0, 0) is 1 (cos 0, sin 0 exact in MPFR), 1* (.) [2, 0] = [2, 0] and
    // atan2(0, 2) = 0: no rounding at all.
    EXPECT_EQ(euler_rotation_error("intrinsic_zyx", {2, 0, 0, 0}, {0, 0, 0}, false), 0);
    // A turn of 2^-24 about z measured in 2^-24: exactly 1 at 136 bits to within a few
    // of its ulps (cos/sin of 2^-25, the product with 1, sqrt, atan2, the scaling by
    // 2^24 exact), far inside the half ulp of 1 below (2^-54) and above (2^-53): the
    // conversion to double rounds it to 1 exactly.
    EXPECT_EQ(euler_rotation_error("intrinsic_zyx", q, {0x1p-24, 0, 0}, true), 1);
}

}  // namespace

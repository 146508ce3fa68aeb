// The property harness itself: the generators draw what they promise, a
// failure is reported with hex counterexamples and a replay line and replays
// identically from its seed, missing operations skip, and the level switch
// parses strictly.
#include <quatref/properties/generators.hpp>
#include <quatref/properties/suite.hpp>

#include <quatref/reference.hpp>

#include <builtin_adapters.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdlib>

namespace {

namespace prop = quatref::prop;
namespace gen = quatref::prop::gen;
using W = quatref::ref::bin_real_t<60>;

W norm_of(const prop::quat_in& q) { return quatref::ref::norm(quatref::ref::quat<W>{W(q.w), W(q.x), W(q.y), W(q.z)}); }

// ---- generators --------------------------------------------------------------------
// A unit quaternion made in double is 1 within 2^-50 = 8u (u = 2^-53; sin and
// cos within 1 ulp = 2u relative, the C library's bound of vectors/README.md;
// first order, the O(u^2) terms far below the 0.5u left). By kind:
//  - uniform: components a cos t1, a sin t1, b sin t2, b cos t2 with a^2 + b^2
//    = 1 exactly (1 - u1 is exact): sqrt u, sin/cos 2u, the product u, so each
//    within 4u relative: | |q|^2 - 1 | <= 8u, | |q| - 1 | <= 4u;
//  - a direction n (c = 1 - 2 f exact, c^2 u, 1 - c^2 u, sqrt u, cos/sin 2u,
//    products u): | |n|^2 - 1 | <= u c^2 + 9u (1 - c^2) <= 9u;
//  - angle d or pi - d: (cos, sin) 2u relative each (4u on their squares),
//    s n_i one product (2u on its square): | |q|^2 - 1 | <= 4u w^2 + (4 + 9 + 2)u s^2
//    <= 15u, | |q| - 1 | <= 7.5u; exactly 0 or pi (w, s = 1, 0 or 0, 1): |n|'s 4.5u.
// The largest, 7.5u, is below 8u = 2^-50.
RC_GTEST_PROP(Generators, RotationsAreUnitToRounding, ()) {
    const auto q = *gen::rotation();
    RC_ASSERT(abs(norm_of(q) - W(1)) <= ldexp(W(1), -50));
}

RC_GTEST_PROP(Generators, QuaternionsAreNonZeroAndWithinTheirExponentRange, ()) {
    const auto q = *gen::quaternion(-250, 250, 40);
    const W n = norm_of(q);
    // The largest component is in [2^e, 2^(e+1)), so |q| is in [2^e, 2 * 2^(e+1)).
    RC_ASSERT(n >= ldexp(W(1), -250));
    RC_ASSERT(n < ldexp(W(1), 252));
}

RC_GTEST_PROP(Generators, VectorsAreNonZero, ()) {
    const auto v = *gen::vector(-500, 500);
    RC_ASSERT(v.x != 0 || v.y != 0 || v.z != 0);
}

// The tied pair is the largest in magnitude and within 3 ulps: the generator
// steps b from a by at most three nextafter steps, each of one ulp of the
// larger of its two ends, so |a - b| <= 3 ulp(max(a, b)) (a step across a
// binade, e.g. from 1 - 2^-53 up to 1 + 2^-51, is larger than 3 ulp(a)).
RC_GTEST_PROP(Generators, ShepperdBoundaryPairsAreTiedLargest, ()) {
    const auto c = *gen::shepperd_boundary_matrix();
    const double a[4] = {std::fabs(c.q.w), std::fabs(c.q.x), std::fabs(c.q.y), std::fabs(c.q.z)};
    int i = c.branch, j = -1;
    for (int k = 0; k < 4; ++k)
        if (k != i && (j < 0 || a[k] > a[j])) j = k;
    RC_ASSERT(std::fabs(a[i] - a[j]) <= 3 * std::ldexp(1.0, std::ilogb(std::fmax(a[i], a[j])) - 52));
    for (int k = 0; k < 4; ++k)
        if (k != i && k != j) RC_ASSERT(a[k] < std::min(a[i], a[j]));
}

// The stated bound on ||M - R||_F holds (computed here independently, at 200 bits).
RC_GTEST_PROP(Generators, PerturbedMatricesRespectTheirBound, ()) {
    const auto c = *gen::perturbed_matrix();
    const auto r = quatref::ref::active_matrix(quatref::ref::normalize(quatref::ref::quat<W>{W(c.q.w), W(c.q.x), W(c.q.y), W(c.q.z)}));
    W s(0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const W d = W(c.m.m[i][j]) - r.m[i][j];
            s += d * d;
        }
    RC_ASSERT(sqrt(s) <= W(c.perturbation));
    // The largest stated bound: nine entries e 2^-k with |e| < 1 and k >= 6 give
    // ||eps E||_F < 3 2^-6 (a double; the rounding of the 200-bit sqrt to double is
    // monotone, so at most 3 2^-6); plus 6 input_u = 6 2^-53 (the sum, 3 2^-6 + 6 2^-53,
    // is a double: rounding it is exact), then one nextafter up, one ulp of a value in
    // [2^-5, 2^-4): 2^-57.
    RC_ASSERT(c.perturbation <= 3 * 0x1p-6 + 6 * 0x1p-53 + 0x1p-57);
}

// ---- reports ---------------------------------------------------------------------------
const prop::law_result& law_of(const std::vector<prop::law_result>& r, const std::string& name) {
    for (const auto& x : r)
        if (x.name == name) return x;
    throw std::logic_error(name);
}

// The textbook subject's trace-only matrix conversion fails at Shepperd's
// boundaries (w tied with x, so 1 + trace may be small): a failure carries the
// counterexample in hex and the replay line, and the same seed replays it.
TEST(PropertyReports, FailureHasHexCounterexampleAndReplaysFromItsSeed) {
    prop::run_options o;
    o.only = {"shepperd_boundaries", "propagate_constant_rate"};
    auto s = quatref::vec::make_builtin_subject("naive");
    const auto first = prop::run_on_subject(*s, o), second = prop::run_on_subject(*s, o);
    const auto& f = law_of(first, "propagate_constant_rate");
    ASSERT_EQ(f.st, prop::law_result::status::failed);
    EXPECT_NE(f.message.find("0x"), std::string::npos) << f.message;
    EXPECT_NE(f.message.find("replay: QUATREF_LEVEL=1 QUATREF_PROPERTY_SEED=1"), std::string::npos) << f.message;
    EXPECT_EQ(f.message, law_of(second, "propagate_constant_rate").message);
    EXPECT_EQ(law_of(first, "shepperd_boundaries").st, prop::law_result::status::failed);
    EXPECT_FALSE(prop::all_passed(first));
}

// Eigen has no exp, log or propagate: those laws are skipped, and say why.
#ifdef QUATREF_SUBJECT_EIGEN
TEST(PropertyReports, MissingOperationsSkip) {
    prop::run_options o;
    o.only = {"exp_log_round_trip", "propagate_coning_convergence", "product_associative"};
    auto s = quatref::vec::make_builtin_subject("eigen");
    const auto r = prop::run_on_subject(*s, o);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(law_of(r, "exp_log_round_trip").st, prop::law_result::status::skipped);
    EXPECT_NE(law_of(r, "exp_log_round_trip").message.find("not available: exp, log"), std::string::npos);
    EXPECT_EQ(law_of(r, "propagate_coning_convergence").st, prop::law_result::status::skipped);
    EXPECT_EQ(law_of(r, "product_associative").st, prop::law_result::status::passed);
    EXPECT_EQ(law_of(r, "product_associative").cases, 100);
}
#endif

TEST(PropertyReports, CasesFollowTheLevelAndTheCost) {
    prop::run_options o;
    o.only = {"product_associative", "propagate_coning_convergence"};
    o.cases = 40;
    auto s = quatref::vec::make_builtin_subject("fast");
    const auto r = prop::run_on_subject(*s, o);
    EXPECT_EQ(law_of(r, "product_associative").cases, 40);
    EXPECT_EQ(law_of(r, "propagate_coning_convergence").cases, 4);  // cost 10
}

TEST(PropertyOptions, LevelAndSeedFromTheEnvironment) {
    setenv("QUATREF_LEVEL", "2", 1);
    setenv("QUATREF_PROPERTY_SEED", "42", 1);
    auto o = prop::options_from_environment();
    EXPECT_EQ(o.level, 2);
    EXPECT_EQ(o.seed, 42u);
    setenv("QUATREF_LEVEL", "3", 1);
    EXPECT_THROW(prop::options_from_environment(), std::invalid_argument);
    setenv("QUATREF_LEVEL", "1", 1);
    setenv("QUATREF_PROPERTY_SEED", "-1", 1);
    EXPECT_THROW(prop::options_from_environment(), std::invalid_argument);
    setenv("QUATREF_PROPERTY_SEED", "12x", 1);
    EXPECT_THROW(prop::options_from_environment(), std::invalid_argument);
    unsetenv("QUATREF_LEVEL");
    unsetenv("QUATREF_PROPERTY_SEED");
    o = prop::options_from_environment();
    EXPECT_EQ(o.level, 1);
    EXPECT_EQ(o.seed, 1u);
}

TEST(PropertyOptions, CasesFromTheEnvironment) {
    // The sanitizer stage of .ci/run runs the laws at QUATREF_PROPERTY_CASES=20
    // (so this test keeps and restores what the environment had).
    const char* had = std::getenv("QUATREF_PROPERTY_CASES");
    const std::string kept = had ? had : "";
    unsetenv("QUATREF_PROPERTY_CASES");
    EXPECT_EQ(prop::options_from_environment().cases, 0);
    setenv("QUATREF_PROPERTY_CASES", "20", 1);
    auto o = prop::options_from_environment();
    EXPECT_EQ(o.cases, 20);
    auto s = quatref::vec::make_builtin_subject("fast");
    o.only = {"product_associative"};
    EXPECT_EQ(law_of(prop::run_on_subject(*s, o), "product_associative").cases, 20);
    for (const char* bad : {"0", "-3", "12x", "100000001"}) {
        setenv("QUATREF_PROPERTY_CASES", bad, 1);
        EXPECT_THROW(prop::options_from_environment(), std::invalid_argument) << bad;
    }
    if (had) setenv("QUATREF_PROPERTY_CASES", kept.c_str(), 1);
    else unsetenv("QUATREF_PROPERTY_CASES");
}

}  // namespace

// The laws of properties/ on the implementations that must satisfy all of
// them: the reference at 60 digits on both backends (Hamilton/active and
// Shuster/passive), the reference instantiated at double and at float (binary32:
// float inputs, u = 2^-24, properties/README.md), and quatref::fast
// (plain, accurate product, and the batch API at n = 1 where it has the operation). One test per (implementation, law); a
// failure prints RapidCheck's minimal counterexample and the replay line.
// Level and seed: QUATREF_LEVEL, QUATREF_PROPERTY_SEED (properties/README.md).
#include <quatref/properties/suite.hpp>

#include <builtin_adapters.hpp>

#include <gtest/gtest.h>

#include <map>
#include <memory>

namespace {

namespace prop = quatref::prop;
namespace vec = quatref::vec;

struct target {
    std::string subject;  ///< a built-in subject, or "reference-mpfr" / "reference-cpp_bin_float"
    vec::convention_spec conv;
    bool complete = true;  ///< has every operation (else laws it cannot run are skipped)
    std::string label() const {
        std::string s = subject + "_" + conv.product + "_" + conv.sense;
        for (char& c : s)
            if (!isalnum(static_cast<unsigned char>(c))) c = '_';
        return s;
    }
};

/// The reference run at its own precision (run_on_reference), not a built-in subject.
bool is_backend(const std::string& subject) { return subject == "reference-mpfr" || subject == "reference-cpp_bin_float"; }

/// The result of one law on a target. CTest runs each test in its own
/// process, so each runs its own law only (running every law of the target and
/// keeping one cost each process 43 times the work: about 2.8 s instead of
/// 0.07 s per test under AddressSanitizer).
prop::law_result result_of(const target& t, const std::string& law) {
    auto o = prop::options_from_environment();
    o.only = {law};
    std::vector<prop::law_result> r;
    if (is_backend(t.subject)) {
        r = prop::run_on_reference(t.subject.substr(10), t.conv, o);
    } else {
        auto s = vec::make_builtin_subject(t.subject);
        r = prop::run_on_subject(*s, o);
    }
    for (auto& x : r)
        if (x.name == law) return x;
    throw std::logic_error("no law " + law);
}

struct case_ {
    target t;
    std::string law;
};

std::vector<case_> cases() {
    const vec::convention_spec hamilton{}, jpl{"shuster", "scalar_last", "passive"};
    const std::vector<target> targets = {
        {"reference-mpfr", hamilton}, {"reference-mpfr", jpl}, {"reference-cpp_bin_float", hamilton},
        {"reference-double", hamilton}, {"reference-float", hamilton}, {"fast", hamilton}, {"fast-accurate", hamilton},
        {"fast-batch", hamilton, false},
    };
    std::vector<case_> r;
    for (const auto& t : targets) {
        for (const auto& l : prop::catalogue(is_backend(t.subject))) r.push_back({t, l.name});
    }
    return r;
}

class Laws : public testing::TestWithParam<case_> {};

TEST_P(Laws, Hold) {
    const prop::law_result r = result_of(GetParam().t, GetParam().law);
    if (!GetParam().t.complete && r.st == prop::law_result::status::skipped) GTEST_SKIP() << r.message;
    ASSERT_NE(r.st, prop::law_result::status::skipped) << r.message;
    EXPECT_EQ(r.st, prop::law_result::status::passed) << r.message;
    EXPECT_GT(r.cases, 0);
}

INSTANTIATE_TEST_SUITE_P(Properties, Laws, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<case_>& i) { return i.param.t.label() + "__" + i.param.law; });

}  // namespace

// The protocol's answer and greeting readers (exec_subject.hpp), line by line:
// what a subject may say and how each line is taken. (The processes around
// them, crashes, hangs, restarts, are tests/check_exec_test.py; the readers are
// also fuzzed: tools/fuzz/fuzz_protocol_answer.cpp.)
#include <quatref/vectors/catalogue.hpp>
#include <quatref/vectors/exec_subject.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

namespace vec = quatref::vec;
using st = vec::call_result::status;

vec::call_result product(const std::string& line, const std::string& storage = "scalar_first") {
    return vec::parse_answer(vec::operation("product"), storage, line);
}

TEST(ProtocolAnswers, OkWithExactlyTheOperationsOutputs) {
    const auto r = product("ok 0x1p+0 0x0p+0 -0x1.8p+1 0x1p-1074");
    ASSERT_EQ(r.st, st::ok);
    ASSERT_EQ(r.outputs.size(), 1u);
    EXPECT_EQ(r.outputs[0], (std::vector<double>{1, 0, -3, 0x1p-1074}));
    // Scalar-last storage: the answer (x, y, z, w) comes back scalar-first.
    EXPECT_EQ(product("ok 0x1p+1 0x1p+2 0x1p+3 0x1p+0", "scalar_last").outputs[0], (std::vector<double>{1, 2, 4, 8}));
    // Two outputs (axis, angle): 3 + 1 numbers.
    const auto aa = vec::parse_answer(vec::operation("to_axis_angle"), "scalar_first", "ok 0x1p+0 0x0p+0 0x0p+0 0x1p+1");
    ASSERT_EQ(aa.st, st::ok);
    EXPECT_EQ(aa.outputs[1], (std::vector<double>{2}));
}

TEST(ProtocolAnswers, NanAndInfinityAreAnswersNotProtocolErrors) {
    const auto r = product("ok nan inf -inf 0x0p+0");
    ASSERT_EQ(r.st, st::ok);
    EXPECT_TRUE(std::isnan(r.outputs[0][0]));
    EXPECT_EQ(r.outputs[0][1], INFINITY);
}

TEST(ProtocolAnswers, ErrorAndUnsupported) {
    EXPECT_EQ(product("error zero quaternion").st, st::error);
    EXPECT_EQ(product("error zero quaternion").message, "zero quaternion");
    EXPECT_EQ(product("error").st, st::error);
    EXPECT_EQ(product("unsupported").st, st::unsupported);
}

TEST(ProtocolAnswers, GarbageIsBrokenWithAReason) {
    struct bad_line {
        const char* line;
        const char* reason;
    };
    for (const bad_line b : {bad_line{"ok 0x1p+0 0x0p+0 0x0p+0", "3 numbers, product has 4"},
                             bad_line{"ok 0x1p+0 0x0p+0 0x0p+0 0x0p+0 0x0p+0", "more than 4 numbers"},
                             bad_line{"ok 1.0 0x0p+0 0x0p+0 0x0p+0", "1.0"},  // decimal: not an exact hex float
                             bad_line{"ok 0x1p+0 0x0p+0 0x0p+0 0x0p", "0x0p"}, bad_line{"okay", "garbage answer: \"okay\""},
                             bad_line{"", "garbage answer: \"\""}, bad_line{"errors happen", "garbage answer"},
                             bad_line{"unsupported now", "garbage answer"}, bad_line{"OK 0x1p+0", "garbage answer"}}) {
        const auto r = product(b.line);
        EXPECT_EQ(r.st, st::broken) << b.line;
        EXPECT_EQ(r.message.rfind("garbage answer", 0), 0u) << b.line << ": " << r.message;
        EXPECT_NE(r.message.find(b.reason), std::string::npos) << b.line << ": " << r.message;
    }
    // An enormous answer is refused without reading it all.
    std::string huge = "ok";
    for (int i = 0; i < 100000; ++i) huge += " 0x1p+0";
    EXPECT_NE(product(huge).message.find("more than 4 numbers"), std::string::npos);
}

TEST(ProtocolGreeting, HelloNameVersion) {
    std::string name, version, convention;
    EXPECT_TRUE(vec::parse_hello("hello toyquat 1.2 (built today)", name, version, convention));
    EXPECT_EQ(name, "toyquat");
    EXPECT_EQ(version, "1.2 (built today)");
    EXPECT_EQ(convention, "");
    EXPECT_TRUE(vec::parse_hello("hello solo", name, version, convention));
    EXPECT_EQ(version, "");
    EXPECT_FALSE(vec::parse_hello("hello", name, version, convention));
    EXPECT_FALSE(vec::parse_hello("hi toyquat 1", name, version, convention));
    EXPECT_FALSE(vec::parse_hello("", name, version, convention));
}

// A declared convention is a whole word of the greeting, taken out of the version.
TEST(ProtocolGreeting, ConventionWordIsTheDeclaredConvention) {
    std::string name, version, convention;
    EXPECT_TRUE(vec::parse_hello("hello jpl 2.0 convention=shuster,passive,scalar_last (C)", name, version, convention));
    EXPECT_EQ(name, "jpl");
    EXPECT_EQ(version, "2.0 (C)");
    EXPECT_EQ(convention, "shuster,passive,scalar_last");
    EXPECT_TRUE(vec::parse_hello("hello x 1 myconvention=shuster", name, version, convention));
    EXPECT_EQ(convention, "");  // not the word convention=
    EXPECT_EQ(version, "1 myconvention=shuster");
}

}  // namespace

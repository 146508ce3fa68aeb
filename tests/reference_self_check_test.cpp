// Every row of the self-verification suite (reference/verify) must pass.
#include <self_check.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

namespace {

using quatref::verify::check;

void expect_all_pass(const std::vector<check>& rows, std::size_t min_rows) {
    ASSERT_GE(rows.size(), min_rows);
    for (const check& c : rows) {
        EXPECT_TRUE(c.passed()) << c.group << " / " << c.name << " [" << c.backend << "]: worst " << c.worst
                                << " vs bound " << c.bound << " " << c.unit << " over " << c.cases << " cases";
        EXPECT_GT(c.cases, 0) << c.name;
    }
}

quatref::verify::options opts() {
    quatref::verify::options o;
    o.seed = quatref::test::test_seed();
    o.cases = 100;
    return o;
}

TEST(ReferenceSelfCheck, ExactRationalIdentitiesHoldWithEquality) {
    expect_all_pass(quatref::verify::exact_checks(opts()), 16);
}
TEST(ReferenceSelfCheck, MpfrIdentitiesWithinDerivedBounds) {
    expect_all_pass(quatref::verify::identity_checks_mpfr(opts()), 30);
}
TEST(ReferenceSelfCheck, BinFloatIdentitiesWithinDerivedBounds) {
    expect_all_pass(quatref::verify::identity_checks_bin_float(opts()), 30);
}
TEST(ReferenceSelfCheck, BackendsAgreeToFiftyDigits) {
    expect_all_pass(quatref::verify::backend_agreement_checks(opts()), 20);
}

// The checks can fail: a row whose worst residual exceeds its bound, or that
// saw no case, reports failure.
TEST(ReferenceSelfCheck, RowsReportFailure) {
    check c{"g", "n", "-", "b", "u", 10, 2.0, 1.0};
    EXPECT_FALSE(c.passed());
    c.worst = 0.5;
    EXPECT_TRUE(c.passed());
    c.cases = 0;
    EXPECT_FALSE(c.passed());
    check d{"agreement", "n", "-", "b", "digits", 10, 49.0, 50.0};
    EXPECT_FALSE(d.passed());
}

}  // namespace

// A test that compared nothing must not pass (issue 17). GoogleTest counts
// failed assertions only, so a test whose helper returns early (an operation
// the subject lacks, a filter that matched no case) passes with zero checks.
// A fixture derived from must_check<Base> counts what it compared (checked())
// and what it could not (lacking(what)); it ends with finish(), which skips
// naming what was lacking when nothing was compared; and its TearDown fails a
// test that neither compared anything nor skipped, so that a new test which
// forgets finish(), or a helper that stops comparing, cannot pass empty.
#pragma once

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace quatref::test {

template <class Base = ::testing::Test>
class must_check : public Base {
protected:
    void TearDown() override {
        if (checks_ == 0 && !this->IsSkipped() && !this->HasFailure())
            ADD_FAILURE() << "the test compared nothing and did not skip (must_check.hpp)";
    }
    /// One comparison made (an assertion that could fail).
    void checked() { ++checks_; }
    /// Something the test wanted to compare and could not (e.g. an operation the subject lacks).
    void lacking(const std::string& what) { lacked_.insert(what); }
    long checks() const { return checks_; }
    /// Skips, naming up to three things lacked, when nothing was compared; `who` prefixes the reason.
    void finish(const std::string& who) {
        if (checks_ > 0) return;
        std::string lacked;
        int shown = 0;
        for (const auto& w : lacked_)
            if (shown++ < 3) lacked += (lacked.empty() ? "" : ", ") + w;
        if (lacked_.size() > 3) lacked += ", ... (" + std::to_string(lacked_.size()) + " in all)";
        GTEST_SKIP() << who << " has none of the operations this test checks: " << lacked;
    }

private:
    long checks_ = 0;
    std::set<std::string> lacked_;
};

}  // namespace quatref::test

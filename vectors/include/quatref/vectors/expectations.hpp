// quatref vectors — what each built-in subject is expected to get wrong. The
// vectors are only worth something if they catch known bugs and nothing
// else: the gate (`quatref gate`) and tests/vectors_check_test.cpp hold each
// subject to its expectation.
#pragma once

#include "check.hpp"

#include <set>
#include <string>
#include <vector>

namespace quatref::vec {

struct expectation {
    std::string subject;
    std::string why;  ///< the formulas' known weakness, in words
    /// A failure is allowed only if the test carries one of these flags.
    /// With both sets empty no failure is allowed at all.
    std::set<std::string> may_fail_on;
    /// If non-empty: a failure is allowed only if the test carries a flag
    /// outside this set (the subject must pass inputs that only have these).
    std::set<std::string> must_pass_plain;
};

const std::vector<expectation>& builtin_expectations();

struct verdict {
    bool as_expected = true;
    std::vector<failure> unexpected;  ///< failures the expectation does not allow
};

verdict judge(const expectation& e, const check_report& r);

}  // namespace quatref::vec

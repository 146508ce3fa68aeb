#include <quatref/vectors/expectations.hpp>

#include <algorithm>

namespace quatref::vec {

const std::vector<expectation>& builtin_expectations() {
    static const std::vector<expectation> e = {
        {"fast", "quatref::fast (impl/): must pass every test, extremes included", {}, {}},
        {"fast-accurate", "quatref::fast with the correctly rounded product: must pass every test", {}, {}},
        {"fast-batch", "quatref::fast's batch API (n = 1, the kernels of the best ISA or QUATREF_FAST_ISA): must pass every test",
         {}, {}},
        {"reference-double",
         "the plain formulas of the reference in double: sums of squares overflow and underflow",
         {"Huge", "Tiny", "Subnormal", "WideRange", "RandomBits"},
         {}},
        {"naive",
         "textbook formulas: trace-only matrix conversion, acos angles, unit-only formulas, 0/0 at zero "
         "angles and rates, unscaled norms, no input checks",
         {},
         {"Random", "Structured"}},
    };
    return e;
}

verdict judge(const expectation& e, const check_report& r) {
    verdict v;
    for (const failure& f : r.failures) {
        bool allowed = false;
        if (!e.may_fail_on.empty())
            allowed = std::any_of(f.flags.begin(), f.flags.end(), [&](const auto& x) { return e.may_fail_on.count(x) > 0; });
        if (!e.must_pass_plain.empty())
            allowed = std::any_of(f.flags.begin(), f.flags.end(),
                                  [&](const auto& x) { return e.must_pass_plain.count(x) == 0; });
        if (!allowed) v.unexpected.push_back(f);
    }
    v.as_expected = v.unexpected.empty();
    return v;
}

}  // namespace quatref::vec

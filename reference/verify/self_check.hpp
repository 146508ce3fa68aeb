// quatref reference — the self-verification suite. Each check measures the
// worst residual of one identity (or the worst disagreement between the two
// backends) over seeded random inputs, against a bound derived in
// reference/VERIFICATION.md. `quatref selftest` prints the table;
// tests/reference_self_check_test.cpp asserts that every check passes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace quatref::verify {

struct check {
    std::string group;      ///< algebra, rotation, matrix, exp-log, kinematics, agreement, exact
    std::string name;       ///< the identity, e.g. "(a.b).c = a.(b.c)"
    std::string equations;  ///< design-document equations it exercises, e.g. "5, 7"
    std::string backend;    ///< mpfr, cpp_bin_float, rational, mpfr~cpp_bin_float
    std::string unit;       ///< what `worst` and `bound` are measured in
    long cases = 0;
    double worst = 0;       ///< measured; for unit "digits" the smallest agreement seen
    double bound = 0;       ///< derived limit; for "digits" a floor
    /// A check that saw no case proves nothing and fails.
    bool passed() const { return cases > 0 && (unit == "digits" ? worst >= bound : worst <= bound); }
};

struct options {
    std::uint64_t seed = 0x5EED'2026'12'13ull;
    int cases = 200;  ///< random cases per check
};

/// Runs every check. Never throws for a failed identity: a failure is a row
/// with passed() == false. Throws only if the reference itself throws
/// (which, on the valid inputs used here, is also a failure of the reference).
std::vector<check> run_self_check(const options& opt);

/// Runs the floating-point identity checks for one backend.
std::vector<check> identity_checks_mpfr(const options& opt);
std::vector<check> identity_checks_bin_float(const options& opt);
/// Compares the two backends operation by operation on the same inputs.
std::vector<check> backend_agreement_checks(const options& opt);
/// Exact-rational checks (residual 0 required).
std::vector<check> exact_checks(const options& opt);

/// Human-readable description of both backends (precision in bits and digits).
std::string backend_description();

}  // namespace quatref::verify

// quatref vectors — the expected outputs of a case, certified independently of
// any working precision's rounding noise (vectors/README.md, "How the values
// are certified"): the rational operations in exact rational arithmetic; the
// others by the reference at two clearly different precisions on two backends
// (cpp_bin_float 201 bits, MPFR 433 bits; MPFR 433 and 2325 bits when that
// does not decide), each within a derived error bound of the other, rounded
// only when the whole enclosure rounds to one double and one 44-digit decimal
// (Ziv's test); zeros, pi and gimbal lock decided exactly (exact_facts.hpp).
#pragma once

#include "cases.hpp"

#include <optional>
#include <string>
#include <vector>

namespace quatref::vec {

/// One answer: per output, the correctly rounded doubles and the exact value
/// as decimal strings with `exact_digits` significant digits.
struct answer {
    values rounded;
    std::vector<std::vector<std::string>> exact;
};

struct evaluation {
    result res = result::valid;
    std::string invalid_reason;        ///< for invalid: the reference's message
    std::vector<answer> answers;       ///< valid: one; acceptable: every alternative; invalid: none
    double scale = 1;                  ///< the normwise metric's scale (vectors/README.md)
    bool certified = true;
    std::string why_not;               ///< when not certified: which check failed
    int precision_bits = 433;          ///< the precision the answer was certified at (0: exact)
};

inline constexpr int exact_digits = 44;   ///< significant digits of the exact values (>= 40)
/// Every one of the exact_digits is certified (the provenance's certified_digits).
inline constexpr int certify_digits = exact_digits;

evaluation evaluate(const test_case& c);

/// The answer of one backend alone (MPFR at 433 bits, cpp_bin_float at 201),
/// rounded to double, without certification (for benchmarks: what each
/// backend costs). Throws for invalid input.
enum class backend { mpfr, cpp_bin_float };
values compute_with(backend b, const test_case& c);

}  // namespace quatref::vec

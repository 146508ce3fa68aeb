// quatref vectors — the expected outputs of a case, certified: computed by
// the reference on both backends (MPFR and cpp_bin_float, 201 bits; again at
// 2325 bits when 201 are not enough), written only if the backends agree far
// beyond double precision and the correctly rounded double is unambiguous.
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
    int precision_bits = 201;          ///< the precision the answer was certified at
};

inline constexpr int exact_digits = 44;   ///< significant digits of the exact values (>= 40)
inline constexpr int certify_digits = 45; ///< backends must agree to this many digits

evaluation evaluate(const test_case& c);

/// The answer of one backend alone, at 201 bits, rounded to double, without
/// certification (for benchmarks: what each backend costs). Throws for invalid input.
enum class backend { mpfr, cpp_bin_float };
values compute_with(backend b, const test_case& c);

}  // namespace quatref::vec

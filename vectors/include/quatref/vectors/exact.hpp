// quatref vectors — rounding decided exactly (vectors/README.md, "How the
// values are certified").
//
// Two kinds of certified value reach a vector file:
//   - an exact rational (the operations whose result is a rational function of
//     the dyadic inputs, computed in GMP's mpq arithmetic): its rounding to
//     binary64 / binary32 and its 44-digit decimal are computed here from the
//     rational itself, in integer arithmetic, so they are correct by
//     construction (a zero is "0", a tie is a tie);
//   - an enclosure [lo, hi] of an irrational value (Ziv's test): the rounding
//     is written only when both ends round to the same double (or float) and
//     to the same 44-digit decimal; rounding to nearest is monotone, so every
//     value between them — the exact one among them — rounds the same.
#pragma once

#include <gmp.h>
#include <mpfr.h>

#include <optional>
#include <string>

namespace quatref::vec::exact {

inline constexpr int decimal_digits = 44;  ///< significant digits of a stored exact value

/// The decimal digits of an integer (GMP's mpz_get_str, freed as GMP says).
std::string integer_text(const mpz_t z);

/// The rational q correctly rounded (nearest, ties to even) to binary64 or,
/// when `single`, to binary32 (held as the double it equals): one rounding,
/// from q itself, with the format's subnormals; +-inf when q is beyond the
/// format's largest finite number after rounding. 0 for q = 0.
double round_rational(const mpq_t q, bool single);

/// q correctly rounded (nearest, ties to even) to 44 significant decimal
/// digits, written d.ddd...de+XX (at least two exponent digits); "0" for 0.
std::string decimal_rational(const mpq_t q);

/// The rounding of every number in [lo, hi] when it is one value: to binary64,
/// or binary32 when `single`; nothing when the two ends round differently.
std::optional<double> round_enclosure(const mpfr_t lo, const mpfr_t hi, bool single);

/// The 44-digit decimal of every number in [lo, hi] (nearest) when it is one
/// string; nothing when the two ends round differently, or when the interval
/// contains 0 (an exact zero is never decided by an enclosure).
std::optional<std::string> decimal_enclosure(const mpfr_t lo, const mpfr_t hi);

}  // namespace quatref::vec::exact

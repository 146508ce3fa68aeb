// quatref vectors — numbers and files: the exact text form of a double in the
// vector files (C99 hexadecimal floating point, produced and read here without
// the C library, so the files are byte-identical on every platform), the
// content-derived test ids, the atomic file writer, and the unit of the `ulp`
// metric.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace quatref::vec {

/// The canonical hexadecimal text of x, built from its bit pattern:
///   normal     [-]0x1.<hex digits>p<+|-><exp>   trailing zero digits dropped,
///                                               no '.' when none remain (0x1p+0)
///   subnormal  [-]0x0.<hex digits>p-1022        the 13 fraction digits, trailing zeros dropped
///   zero       0x0p+0, -0x0p+0
///   infinity   inf, -inf
///   NaN        nan                              (sign and payload dropped)
/// Examples: 1.0 -> "0x1p+0", 0.1 -> "0x1.999999999999ap-4", -2.5 -> "-0x1.4p+1",
/// 5e-324 -> "0x0.0000000000001p-1022".
std::string format_hex(double x);

/// Parses any C99 hexadecimal floating-point number: [+|-] 0x|0X, hex digits
/// with an optional '.' (at least one digit), then a mandatory binary exponent
/// p|P [+|-] decimal digits; or [+|-] inf | infinity | nan (case-insensitive;
/// NaN is returned as the positive quiet NaN). Nothing may precede or follow
/// (no white space). Correctly rounded to nearest, ties to even, whatever the
/// number of digits, with gradual underflow to subnormals (and to signed zero)
/// and overflow to signed infinity. Everything else (empty text, decimal
/// numbers such as "1.5", a bare "0x", a missing exponent, trailing
/// characters) throws std::invalid_argument whose message quotes the text.
/// parse_hex(format_hex(x)) is bit-identical to x for every non-NaN x.
double parse_hex(const std::string& s);

/// FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t fnv1a64(std::string_view bytes);

/// A stable test id: fnv1a64 of the test's canonical content, as 16 lowercase
/// hex digits (zero-padded).
std::string test_id(std::string_view canonical_content);

/// Replaces the file p by `content` atomically: the content goes to a new
/// temporary file in p's directory (named after p, the process id and a
/// per-process counter), which is fsync'ed and then renamed over p (the
/// directory is then fsync'ed, best effort). Readers see either the old p or
/// the complete new one, never a partial file. On any error the temporary is
/// removed and std::runtime_error is thrown, naming the path and the errno
/// text; p is then untouched.
void write_file_atomically(const std::filesystem::path& p, std::string_view content);

/// The unit of the `ulp` metric: 2^(max(e, -1022) - 52) where e = floor(log2 |x|),
/// for finite nonzero x; 2^-1074 for ±0. Always positive; it is the spacing of
/// the doubles in [2^e, 2^(e+1)) (so ulp_of(1.0) = 2^-52, ulp_of(DBL_MAX) = 2^971,
/// and 2^-1074 for every subnormal). Returns +inf for ±inf and NaN for NaN.
double ulp_of(double x);

}  // namespace quatref::vec

// quatref vectors — the inputs of the golden vectors: curated edge cases,
// structured enumerations and seeded random cases, per operation, each with
// the flags that name the class of difficulty it targets. Only doubles here;
// evaluating the expected outputs is evaluate.hpp's job.
#pragma once

#include "catalogue.hpp"

#include <quatref/reference/random.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace quatref::vec {

struct test_case {
    std::string op;
    convention_spec conv;
    values inputs;  ///< canonical order (quaternions scalar-first)
    std::vector<std::string> flags;
    std::string comment;
    /// Filled by the builder for cases whose answer is not unique: the name of
    /// the ambiguity (see `acceptable_reasons()`); empty otherwise.
    std::string ambiguity;
};

/// The flags, each with the note that goes into the vector files.
const std::map<std::string, std::string>& flag_notes();
/// Notes of the flags only `family` uses (written in its file only, after
/// flag_notes(); a key of both takes this note there): Parallel,
/// Antiparallel, NearlyParallel, NearlyAntiparallel for two_vectors.
const std::map<std::string, std::string>& family_flag_notes(const std::string& family);
/// The ambiguities that make a result `acceptable`, with their notes.
const std::map<std::string, std::string>& ambiguity_notes();

/// Generator of doubles with our own integer-to-double mapping (vectors/README.md).
class double_source {
public:
    explicit double_source(std::uint64_t seed) : g_(seed) {}
    /// Uniform in [-1, 1) on the grid 2^-52: (next() >> 11) * 2^-52 - 1.
    double uniform();
    /// Uniform in [lo, hi) as lo + (hi - lo) * (next() >> 11) * 2^-53.
    double uniform(double lo, double hi);
    /// A random finite double from a random bit pattern (every exponent).
    double any_finite();
    /// (1 + f) 2^e with e uniform in [lo, hi], random fraction and sign.
    double with_exponent(int lo, int hi);
    std::uint64_t below(std::uint64_t n) { return g_.below(n); }
    bool coin() { return g_.next() >> 63; }

private:
    quatref::ref::splitmix64 g_;
};

/// For a case built elsewhere (a finding, a shrink candidate): the
/// ambiguity the builders would have given it, read off its inputs: a half
/// turn's axis sign (to_axis_angle, to_rotation_vector with w = 0) and slerp
/// between exactly orthogonal quaternions (both arcs are shortest).
void infer_ambiguity(test_case& c);

/// A double input mapped into binary32 (vectors/README.md, "binary32"):
/// exponents within +-60 kept, those beyond compressed onto float's range
/// (2^1023 -> 2^127, 2^-1074 -> 2^-149), the significand rounded to float.
/// 0, infinities and NaN unchanged.
double to_binary32_input(double x);

/// Every case of one operation in one convention, at the given level; for a
/// binary32 convention, with every input mapped by to_binary32_input.
/// Level 1: curated + structured + `random_count` random cases.
std::vector<test_case> build_cases(const operation_info& op, const convention_spec& conv, std::uint64_t seed,
                                   long random_count, bool with_curated);

}  // namespace quatref::vec

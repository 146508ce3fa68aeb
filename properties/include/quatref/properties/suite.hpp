// quatref properties — running the laws on an implementation.
//
//   auto results = quatref::prop::run_on_subject(subject, quatref::prop::options_from_environment());
//   std::cout << quatref::prop::report(results);
//
// Levels: 1 (the default, for every CI run: 100 cases per law, a fixed seed,
// so a run is reproducible) and 2 (nightly: 10000 cases per law, a fresh seed
// unless one is given). QUATREF_LEVEL and QUATREF_PROPERTY_SEED set them from
// the environment. A failure reports RapidCheck's minimal counterexample (hex
// floats) and the seed and level that replay it.
#pragma once

#include "law.hpp"

#include <quatref/vectors/subject.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace quatref::prop {

struct run_options {
    int level = 1;
    std::uint64_t seed = 1;         ///< the run's seed; each law's is derived from it and its name
    std::vector<std::string> only;  ///< run only these laws (all when empty)
    int cases = 0;                  ///< cases per law before the cost divisor (0: 100 at level 1, 10000 at level 2)
};

/// Level and seed from QUATREF_LEVEL (1 or 2) and QUATREF_PROPERTY_SEED
/// (decimal), cases from QUATREF_PROPERTY_CASES (1..10^8, before each law's
/// cost divisor); level 2 without a seed takes one from the clock. Bad values
/// throw std::invalid_argument naming the variable.
run_options options_from_environment();

struct law_result {
    enum class status { passed, failed, skipped };
    std::string name, group;
    status st = status::passed;
    int cases = 0;              ///< cases that passed
    std::string message;        ///< failure: the law's message, counterexample, replay line; skip: why
    std::uint64_t seed = 0;     ///< the law's RapidCheck seed
};

/// The laws a subject runs (include_reference_only: also those that need what
/// only the reference has, such as both products).
std::vector<law_info> catalogue(bool include_reference_only = false);

/// The laws on a subject (in-process adapter or protocol subject) in its own
/// convention. Laws whose operations the subject lacks are skipped.
std::vector<law_result> run_on_subject(vec::subject& s, const run_options& o);
/// The laws on the reference at 60 significant digits, backend "mpfr" or
/// "cpp_bin_float", in the given convention (tolerances scaled by its unit roundoff).
std::vector<law_result> run_on_reference(const std::string& backend, const vec::convention_spec& c, const run_options& o);

/// A plain-text table (one line per law) and every failure's message.
std::string report(const std::string& subject, const std::vector<law_result>& r);
/// True when no law failed.
bool all_passed(const std::vector<law_result>& r);

}  // namespace quatref::prop

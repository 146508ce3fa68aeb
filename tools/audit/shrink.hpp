// quatref audit — shrinking a failing vector test to a minimal input (after
// the shrinkers of property-based testing): each round proposes simpler
// inputs (a component set to 0, rounded to a power of two, its significand
// cut to fewer bits, its exponent halved towards 0), has the reference
// certify their expected answers exactly as `quatref gen` does, runs them on
// the library, and keeps the simplest that still fails *the same way*
// (the error over budget stays an error over budget: shrinking a NonUnit
// failure must not end at the zero quaternion, which fails for another
// reason).
#pragma once

#include <quatref/vectors/subject.hpp>

#include <filesystem>
#include <string>

namespace quatref::audit {

struct shrunk {
    vec::values input;    ///< canonical order
    std::string failure;  ///< the checker's failure text for it
    int rounds = 0, candidates = 0;
};

/// How simple an input is (smaller is simpler): per component 0 for zero,
/// else 1 + the significant bits of its significand + |exponent| / 64, and
/// 1/2 more for a negative sign (so -0 shrinks to +0).
double complexity(const vec::values& in);

/// Shrinks `input`, a failing test of `op` on `s` (in the subject's own
/// convention), for at most `max_rounds` rounds. `failure` is the
/// original failure text; its kind ("error ... > budget", "accepted an
/// input it must refuse", "refused a valid input", "subject failed") is what
/// every step must keep. Scratch files go to work_dir.
shrunk shrink_failure(vec::subject& s, const std::string& op, const vec::values& input, const std::string& failure,
                      const std::filesystem::path& work_dir, int max_rounds = 64);

}  // namespace quatref::audit

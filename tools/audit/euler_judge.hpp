// quatref audit — why a library's to_euler answer failed the vectors' `euler`
// metric (vectors/README.md: max of the rotation the angles make, the angle
// errors over their condition number kappa, and the excess over quatref's
// canonical ranges). A library whose ranges are not quatref's (Eigen's first
// angle in [0, pi]) returns another, equally valid triple: its angles differ
// from the expected ones by pi here and there, so the angle and range terms
// fail while the rotation is right. That is a convention difference, not an
// accuracy failure, and is counted apart:
//
//   non_finite        an angle is NaN or infinite
//   rotation          the rotation the angles make is off by more than the budget
//   range_convention  rotation within budget, the library's probed ranges are
//                     not quatref's, and every angle is inside the library's own
//                     (probed) ranges: the same rotation in its convention
//   angles            rotation within budget but not explained by a range
//                     convention: angles off by more than kappa allows (e.g. near
//                     gimbal lock) or outside even the library's own ranges
//
// Tests: tests/audit_findings_test.cpp, EulerJudge.*.
#pragma once

#include "fingerprint.hpp"

#include <string>
#include <vector>

namespace quatref::audit {

enum class euler_failure { non_finite, rotation, range_convention, angles };
const char* name_of(euler_failure f);

/// The rotation term alone, in u (2^-53, or 2^-24 when single): the angle
/// between R(angles) of `sequence` and R(q / |q|), computed at 136 bits.
double euler_rotation_error(const std::string& sequence, const std::vector<double>& q, const std::vector<double>& angles,
                            bool single);

/// Classifies one failed to_euler test. `fn` is the library's probed function
/// (null when the fingerprint has none: then never range_convention).
euler_failure judge_euler_failure(const std::string& sequence, const std::vector<double>& q,
                                  const std::vector<double>& angles, double budget, bool single,
                                  const euler_function* fn);

}  // namespace quatref::audit

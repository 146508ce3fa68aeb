// quatref vectors — the `euler` metric (vectors/README.md, "Metrics"): how
// far computed Euler angles are from the exact ones, judged on the rotation
// they make, on the angles scaled by their condition number, and on the
// canonical ranges.
#pragma once

#include <quatref/reference/scalar.hpp>

#include <string>
#include <vector>

namespace quatref::vec {

using measure_real = quatref::ref::mpfr_real_t<40>;  ///< 136 bits: errors of doubles need ~110

/// max(angle between R(got) and R(exact), max angle error / kappa, range
/// excess) / u, with u = 2^-53 (2^-24 when single). The first and third
/// angle errors are measured modulo 2 pi; kappa = infinity (exact gimbal
/// lock) drops the angle term. `sequence` is e.g. "intrinsic_zyx".
double euler_error(const std::string& sequence, const std::vector<double>& got, const std::vector<measure_real>& exact,
                   double kappa, bool single);

}  // namespace quatref::vec

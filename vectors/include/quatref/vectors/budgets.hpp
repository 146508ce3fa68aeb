// quatref vectors — the error budget of each operation's group, in its
// metric's unit, derived in vectors/README.md ("Budgets") for a good double
// implementation. Budgets only tighten: a change that raises one must say why.
#pragma once

#include "catalogue.hpp"

#include <string>

namespace quatref::vec {

struct budget_info {
    double budget;          ///< in ulps (metric ulp) or u = 2^-53 (normwise, rotation)
    std::string anchor;     ///< section of vectors/README.md with the derivation
};

budget_info budget_for(const operation_info& op);

/// For from_matrix on a non-orthogonal matrix M, the budget grows with the
/// distance of M from orthogonality d = ||M^T M - I||_F: budget + d / u
/// (vectors/README.md, "from_matrix").
double non_orthogonal_budget(double base, double d, bool single = false);

/// Operations whose answer depends on an angle computed from the inputs
/// (|v| for exp, |r| for from_rotation_vector, |w| dt for propagate, and t
/// for slerp, which scales log's error): an error of a few u relative in that
/// angle is unavoidable, so the budget is budget + slope * angle with slope
/// 3, 3, 2 and 11 (vectors/README.md, "Condition-aware budgets").
/// Returns the budget unchanged for other operations.
double angle_aware_budget(const operation_info& op, double base, const values& inputs);

/// from_two_vectors (CONVENTIONS.md section 15): base + 2.25 / sin(phi/2), phi the
/// angle between -a and b, computed from the exact inputs and rounded up to a
/// multiple of 1/16 (vectors/README.md, "from_two_vectors"); the base where the
/// inputs are exactly antiparallel (the rule's half turn), zero or not finite.
/// angle_aware_budget returns it for from_two_vectors.
double two_vectors_budget(double base, const values& inputs);

}  // namespace quatref::vec

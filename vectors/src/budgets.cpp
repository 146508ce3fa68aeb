#include <quatref/vectors/budgets.hpp>

#include <cmath>

namespace quatref::vec {

budget_info budget_for(const operation_info& op) {
    // From the operation table (operation_table.hpp); derivations: vectors/README.md.
    return {op.budget, op.budget_anchor};
}

double non_orthogonal_budget(double base, double d, bool single) { return base + d * (single ? 0x1p24 : 0x1p53); }

double angle_aware_budget(const operation_info& op, double base, const values& in) {
    auto len = [](const std::vector<double>& v, std::size_t from) {
        long double s = 0;
        for (std::size_t i = from; i < v.size(); ++i) s += static_cast<long double>(v[i]) * v[i];
        return static_cast<double>(std::sqrt(s));
    };
    double slope = 0, angle = 0;
    if (op.name == "exp") slope = 3, angle = len(in[0], 1);
    else if (op.name == "from_rotation_vector") slope = 3, angle = len(in[0], 0);
    else if (op.name == "propagate") slope = 2, angle = len(in[1], 0) * std::abs(in[2][0]);
    else if (op.name == "slerp") slope = 11, angle = std::abs(in[2][0]);  // |t|: log's error is scaled by t
    else return base;
    return std::isfinite(angle) ? base + slope * angle : base;
}

}  // namespace quatref::vec

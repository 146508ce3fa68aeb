#include <quatref/vectors/budgets.hpp>

#include <cmath>
#include <map>

namespace quatref::vec {

budget_info budget_for(const operation_info& op) {
    // name -> (budget, README anchor). Derivations: vectors/README.md.
    static const std::map<std::string, budget_info> table = {
        {"add", {0.5, "add-subtract-scale"}},
        {"subtract", {0.5, "add-subtract-scale"}},
        {"scale", {0.5, "add-subtract-scale"}},
        {"conjugate", {0, "conjugate"}},
        {"product", {4.03125, "product"}},
        {"squared_norm", {4, "squared_norm"}},
        {"norm", {3, "norm"}},
        {"normalize", {4, "normalize"}},
        {"inverse", {5, "inverse"}},
        {"from_axis_angle", {10, "from_axis_angle"}},
        {"to_axis_angle", {12, "to_axis_angle"}},
        {"rotate", {15, "rotate"}},
        {"to_matrix", {12, "to_matrix"}},
        {"from_matrix", {16, "from_matrix"}},
        {"error_quaternion", {9, "error_quaternion"}},
        {"derivative", {3, "derivative"}},
        {"propagate", {16, "propagate"}},
        {"exp", {16, "exp"}},
        {"log", {10, "log"}},
        {"from_rotation_vector", {16, "from_rotation_vector"}},
        {"to_rotation_vector", {24, "to_rotation_vector"}},
        {"slerp", {36, "slerp"}},
        {"angle_between", {24, "angle_between"}},
        {"to_rodrigues", {4, "to_rodrigues"}},
        {"from_rodrigues", {8, "from_rodrigues"}},
        {"compose_rodrigues", {4, "compose_rodrigues"}},
        {"rodrigues_rate", {6, "rodrigues_rate"}},
        {"to_mrp", {5, "to_mrp"}},
        {"from_mrp", {10, "from_mrp"}},
        {"mrp_shadow", {4, "mrp_shadow"}},
        {"mrp_rate", {19, "mrp_rate"}},
    };
    // The 24 sequences share one derivation each (vectors/README.md).
    if (op.name.rfind("from_euler_", 0) == 0) return {40, "from_euler"};
    if (op.name.rfind("to_euler_", 0) == 0) return {80, "to_euler"};
    if (op.name.rfind("matrix_to_euler_", 0) == 0) return {96, "matrix_to_euler"};
    return table.at(op.name);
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

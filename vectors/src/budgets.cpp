#include <quatref/vectors/budgets.hpp>

#include <quatref/reference/scalar.hpp>

#include <cmath>
#include <limits>

namespace quatref::vec {

namespace {
double inf_double() { return std::numeric_limits<double>::infinity(); }
}  // namespace


budget_info budget_for(const operation_info& op) {
    // From the operation table (operation_table.hpp); derivations: vectors/README.md.
    return {op.budget, op.budget_anchor};
}

double non_orthogonal_budget(double base, double d, bool single) { return base + d * (single ? 0x1p24 : 0x1p53); }

double two_vectors_budget(double base, const values& in) {
    // sin(phi/2) = |X| / (2 |a||b|) = sqrt((N + D) / (2 N)), N = |a||b|, D = a.b,
    // with N + D = |a x b|^2 / (N - D) when D < 0 (no cancellation), in MPFR:
    // the inputs' products are exact there, so the value is right to many digits.
    using mp = quatref::ref::mpfr_real;
    for (const auto& v : in)
        for (double x : v)
            if (!std::isfinite(x)) return base;
    const mp ax(in[0][0]), ay(in[0][1]), az(in[0][2]), bx(in[1][0]), by(in[1][1]), bz(in[1][2]);
    const mp na = ax * ax + ay * ay + az * az, nb = bx * bx + by * by + bz * bz;
    if (na == 0 || nb == 0) return base;  // refused: an invalid test
    const mp cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    const mp v2 = cx * cx + cy * cy + cz * cz, d = ax * bx + ay * by + az * bz;
    // Exactly antiparallel: the rule's half turn (CONVENTIONS.md section 15) is
    // the answer, computed from copies of a's components: the base budget.
    if (v2 == 0) return base;
    const mp n = sqrt(na * nb);
    const mp npd = d >= 0 ? n + d : v2 / (n - d);
    const mp sin_half = sqrt(npd / (mp(2) * n));
    // Rounded up to a multiple of 1/16 u (then exact in the file's decimal).
    const double term = static_cast<double>(mp(2.25) / sin_half);
    return base + std::ceil(std::nextafter(term, inf_double()) * 16) / 16;
}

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
    else if (op.name == "from_two_vectors") return two_vectors_budget(base, in);
    else return base;
    return std::isfinite(angle) ? base + slope * angle : base;
}

}  // namespace quatref::vec

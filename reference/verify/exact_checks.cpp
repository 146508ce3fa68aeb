// Exact checks: with rational inputs the algebra, the matrices of eqs. 19-20,
// Shepperd's method on rational unit quaternions and the kinematics matrices
// involve no rounding at all, so every identity must hold with equality.
#include "check_support.hpp"

#include <quatref/reference/strict_scalar.hpp>

namespace quatref::verify {
namespace {

using namespace detail;
using Q = exact_rational;

quat<Q> basis(int i) {
    quat<Q> e{Q(0), Q(0), Q(0), Q(0)};
    component(e, static_cast<std::size_t>(i)) = Q(1);
    return e;
}

/// Eq. 2 as a table: e_r e_s = sign * e_index, with e0 = 1, e1 = i, e2 = j, e3 = k
/// (i^2 = j^2 = k^2 = ijk = -1 gives ij = k, jk = i, ki = j and their negatives).
struct unit_product { int sign, index; };
constexpr unit_product eq2_table[4][4] = {
    {{1, 0}, {1, 1}, {1, 2}, {1, 3}},
    {{1, 1}, {-1, 0}, {1, 3}, {-1, 2}},
    {{1, 2}, {-1, 3}, {-1, 0}, {1, 1}},
    {{1, 3}, {1, 2}, {-1, 1}, {-1, 0}},
};

quat<Q> rational_unit(splitmix64& g) { return random_rational_unit<Q>(g, 30); }

}  // namespace

std::vector<check> exact_checks(const options& opt) {
    auto row = [](const char* group, const char* name, const char* eqs) {
        return worst_ratio(group, name, eqs, "rational", "exact", 0);
    };
    worst_ratio table = row("exact", "hamilton(e_r, e_s) = eq. 2 table", "2, 5");
    for (int r = 0; r < 4; ++r)
        for (int s = 0; s < 4; ++s) {
            const unit_product e = eq2_table[r][s];
            table.add_exact(hamilton(basis(r), basis(s)) == scale(Q(e.sign), basis(e.index)));
        }
    worst_ratio expand = row("exact", "eq. 5 = bilinear expansion over eq. 2", "2, 5");
    worst_ratio assoc = row("exact", "associativity of . and x", "5, 6, 7");
    worst_ratio dist = row("exact", "distributivity of . and x", "4, 5, 6, 7");
    worst_ratio swap = row("exact", "a.b = bxa", "5, 6");
    worst_ratio four = row("exact", "|a.b|^2 = |a|^2 |b|^2 (four squares)", "5, 10");
    worst_ratio inv = row("exact", "q.q^-1 = 1", "9");
    worst_ratio orth = row("exact", "R(q) orthogonal, det 1 (rational unit q)", "19, 20");
    worst_ratio rot = row("exact", "R(q) v = q.[0,v].q^-1", "18, 20");
    worst_ratio comp = row("exact", "R(q.p) = R(q)R(p), A(qxp) = A(q)A(p)", "15, 19, 20");
    worst_ratio kin = row("exact", "Omega(w) q = Xi(q) [0,w]", "24, 25");
    worst_ratio err = row("exact", "error_quaternion(q, q) = 1", "23");
    worst_ratio shep[4] = {row("exact", "Shepperd(R(q)) = +-q, branch q0", "21, 22"),
                           row("exact", "Shepperd(R(q)) = +-q, branch q1", "21, 22"),
                           row("exact", "Shepperd(R(q)) = +-q, branch q2", "21, 22"),
                           row("exact", "Shepperd(R(q)) = +-q, branch q3", "21, 22")};

    splitmix64 g(opt.seed ^ 0xE8AC7ull);
    for (int k = 0; k < opt.cases; ++k) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1), c = random_quat<Q>(g, 1);
        quat<Q> sum{Q(0), Q(0), Q(0), Q(0)};
        for (int r = 0; r < 4; ++r)
            for (int s = 0; s < 4; ++s) {
                const unit_product e = eq2_table[r][s];
                const Q coef = component(a, r) * component(b, s) * Q(e.sign);
                component(sum, static_cast<std::size_t>(e.index)) += coef;
            }
        expand.add_exact(hamilton(a, b) == sum);
        assoc.add_exact(hamilton(hamilton(a, b), c) == hamilton(a, hamilton(b, c)) &&
                        shuster(shuster(a, b), c) == shuster(a, shuster(b, c)));
        dist.add_exact(hamilton(a, add(b, c)) == add(hamilton(a, b), hamilton(a, c)) &&
                       hamilton(add(b, c), a) == add(hamilton(b, a), hamilton(c, a)) &&
                       shuster(a, add(b, c)) == add(shuster(a, b), shuster(a, c)));
        swap.add_exact(hamilton(a, b) == shuster(b, a));
        four.add_exact(squared_norm(hamilton(a, b)) == squared_norm(a) * squared_norm(b));
        if (!(a == quat<Q>{})) inv.add_exact(hamilton(a, inverse(a)) == quat<Q>::identity());

        const quat<Q> q = rational_unit(g), p = rational_unit(g);
        const mat3<Q> R = active_matrix(q);
        orth.add_exact(transpose(R) * R == identity3<Q>() && determinant(R) == Q(1));
        const vec3<Q> v = random_vec3<Q>(g, 1);
        rot.add_exact(R * v == rotate(q, v));
        comp.add_exact(active_matrix(hamilton(q, p)) == R * active_matrix(p) &&
                       passive_matrix(shuster(q, p)) == passive_matrix(q) * passive_matrix(p));
        kin.add_exact(derivative_eq24(a, v) == derivative_eq25(a, v));
        if (!(a == quat<Q>{})) err.add_exact(error_quaternion(product_rule::shuster, a, a) == quat<Q>::identity());
        const shepperd_result<Q> sr = shepperd_active(R);
        shep[static_cast<int>(sr.branch)].add_exact(sr.q == q || sr.q == negate(q));
    }
    std::vector<check> out;
    for (const worst_ratio* w : {&table, &expand, &assoc, &dist, &swap, &four, &inv, &orth, &rot, &comp, &kin, &err})
        out.push_back(w->done());
    for (const auto& s : shep) out.push_back(s.done());
    return out;
}

}  // namespace quatref::verify

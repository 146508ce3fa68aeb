// Case builders of the family rodrigues (reference/CONVENTIONS.md section 14):
// Rodrigues (Gibbs) and modified Rodrigues parameters, their composition,
// shadow sets and rates. Same rules as cases.cpp: our own integer-to-double
// mapping, transcendental values computed in MPFR and rounded once, at most
// one draw per full-expression argument list.
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace quatref::vec::cases_detail {

namespace {

namespace r = quatref::ref;

/// g = tan(psi/2) n or p = tan(psi/4) n for a random axis, in MPFR, rounded.
V parameters_of(double_source& src, const mp& psi, bool modified) {
    const V n = unit_axis(src);
    const mp t = tan(modified ? psi / mp(4) : psi / mp(2));
    return {rd(t * mp(n[0])), rd(t * mp(n[1])), rd(t * mp(n[2]))};
}

}  // namespace

void rodrigues_cases(builder& b, const operation_info& op, long n, bool) {
    const std::string& name = op.name;
    auto& src = b.src();
    const long nr = std::max(8L, n / 4);
    const bool modified = name == "from_mrp" || name == "mrp_shadow" || name == "mrp_rate";
    if (name == "to_rodrigues" || name == "to_mrp") {
        quaternion_classes(b, nr, true, true, one_quaternion);
        return;
    }
    if (name == "from_rodrigues" || name == "from_mrp" || name == "mrp_shadow") {
        for (long i = 0; i < nr; ++i) b.add({random_vec(src)}, {"Random"}, "components in [-1, 1)");
        for (long i = 0; i < nr / 4; ++i) {
            const int k = static_cast<int>(src.below(41)) - 20;
            b.add({scaled(random_vec(src), k)}, {"Random"}, "components times 2^k, |k| <= 20");
        }
        for (int k = 10; k <= 50; k += 20) {
            b.add({parameters_of(src, r::pi<mp>() - mp(1) / pow(mp(2), k), modified)}, {"NearPi"},
                  "rotation by pi - 2^-" + std::to_string(k) + (modified ? ": |p| ~ 1" : ": |g| ~ 2^" + std::to_string(k + 1)));
            b.add({parameters_of(src, mp(1) / pow(mp(2), k), modified)}, {"NearIdentity"},
                  "rotation by 2^-" + std::to_string(k));
        }
        if (modified)
            for (int k = 1; k <= 30; k += 7) {
                const V p = parameters_of(src, r::pi<mp>() - mp(1) / pow(mp(2), k), true);
                const mp p2 = mp(p[0]) * mp(p[0]) + mp(p[1]) * mp(p[1]) + mp(p[2]) * mp(p[2]);
                b.add({V{rd(-mp(p[0]) / p2), rd(-mp(p[1]) / p2), rd(-mp(p[2]) / p2)}}, {"ShadowSet"},
                      "a shadow set, |p| >= 1");
            }
        b.add({scaled(random_vec(src), 600)}, {"Huge"}, "components ~ 2^600: |x|^2 overflows unscaled");
        b.add({scaled(random_vec(src), -600)}, {"Tiny"}, "components ~ 2^-600: |x|^2 underflows unscaled");
        {
            V v = random_vec(src);
            v[src.below(3)] = random_subnormal(src);
            b.add({scaled(v, -1000)}, {"Subnormal", "Tiny"}, "components near and below the normal range");
        }
        b.add({V{0, 0, 0}}, {"ZeroVector", "Identity"}, "zero: the identity");
        b.add({V{0, 0.6, -0.8}}, {"Structured"}, modified ? "|p| = 1 exactly: a half turn" : "|g| = 1: a quarter turn");
        b.add({V{nan_, 0, 0}}, {"NonFinite"}, "NaN");
        b.add({V{0, -inf, 0}}, {"NonFinite"}, "infinite component");
        return;
    }
    if (name == "compose_rodrigues") {
        for (long i = 0; i < nr; ++i) b.add({random_vec(src), random_vec(src)}, {"Random"}, "components in [-1, 1)");
        for (long i = 0; i < nr / 4; ++i) {
            const int k = static_cast<int>(src.below(11)) - 5;
            b.add({scaled(random_vec(src), k), scaled(random_vec(src), -k)}, {"Random"}, "scaled by 2^k and 2^-k");
        }
        for (int k = 10; k <= 40; k += 15) {  // g2 . g1 = 1 - 2^-k: the composition turns by nearly pi
            const V g1 = random_vec(src);
            const mp n2 = mp(g1[0]) * mp(g1[0]) + mp(g1[1]) * mp(g1[1]) + mp(g1[2]) * mp(g1[2]);
            const mp f = (mp(1) - mp(1) / pow(mp(2), k)) / n2;
            b.add({V{rd(f * mp(g1[0])), rd(f * mp(g1[1])), rd(f * mp(g1[2]))}, g1}, {"NearPi", "Cancellation"},
                  "g2 . g1 ~ 1 - 2^-" + std::to_string(k) + ": 1 - g2 . g1 cancels");
        }
        b.add({V{0.5, 1, 0}, V{1, 0.5, 5}}, {"ParameterSingularity"}, "g2 . g1 = 1 exactly: the composition turns by pi");
        b.add({V{0, 0, 0}, random_vec(src)}, {"ZeroVector", "Identity"}, "first the identity");
        b.add({V{1, 0, 0}, V{-1, 0, 0}}, {"Structured"}, "a turn and its inverse: the identity");
        b.add({V{nan_, 0, 0}, V{0, 0, 1}}, {"NonFinite"}, "NaN");
        return;
    }
    // rates: rodrigues_rate, mrp_rate
    for (long i = 0; i < nr; ++i) b.add({random_vec(src), random_vec(src)}, {"Random"}, "parameters and rate in [-1, 1)");
    for (long i = 0; i < nr / 4; ++i) {
        const int k = static_cast<int>(src.below(21)) - 10;
        b.add({scaled(random_vec(src), k), scaled(random_vec(src), -k)},
              {modified && k > 0 ? "ShadowSet" : "Random"}, "parameters times 2^k, rate times 2^-k");
    }
    b.add({parameters_of(src, r::pi<mp>() - mp(1) / pow(mp(2), 20), modified), random_vec(src)}, {"NearPi"},
          modified ? "|p| ~ 1: 1 - |p|^2 cancels" : "|g| ~ 2^21");
    b.add({random_vec(src), V{0, 0, 0}}, {"ZeroRate"}, "zero rate");
    b.add({V{0, 0, 0}, random_vec(src)}, {"ZeroVector", "Identity"}, "at the identity");
    b.add({V{nan_, 0, 0}, V{0, 0, 1}}, {"NonFinite"}, "NaN parameter");
    b.add({V{0, 0, 1}, V{0, inf, 0}}, {"NonFinite"}, "infinite rate");
}

}  // namespace quatref::vec::cases_detail

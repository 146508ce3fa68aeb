// Case builder of the family two_vectors: from_two_vectors(a, b), the shortest
// arc taking a's direction to b's (CONVENTIONS.md section 15). Same rules as
// cases.cpp: SplitMix64 draws mapped by our own rules, anything irrational
// computed in MPFR and rounded once, at most one random draw per
// full-expression argument list. The classes, by flag (their notes:
// family_flag_notes, cases.cpp): Parallel, Antiparallel (exact: along each
// axis, on every tie of the half-turn rule, generic), NearlyAntiparallel and
// NearlyParallel (2^-k and 1e-8 off, and one ulp), Orthogonal, Tiny and Huge
// (2^-+500 and 2^-+1000), NonUnit, Random, ZeroVector and NonFinite (invalid).
// Budget per test: 16 + 2.25 / sin(phi/2) (budgets.cpp, two_vectors_budget);
// a case whose budget exceeds 2^53 u (2^24 u in binary32) says nothing and
// the generator leaves it out (the one-ulp antiparallel ones in double).
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <cmath>
#include <string>

namespace quatref::vec::cases_detail {

namespace {

V neg(const V& v) { return {-v[0], -v[1], -v[2]}; }

/// A unit vector perpendicular to a (a x r normalised, in MPFR, rounded once).
V perpendicular(const V& a, const V& r) {
    const mp c0 = mp(a[1]) * mp(r[2]) - mp(a[2]) * mp(r[1]), c1 = mp(a[2]) * mp(r[0]) - mp(a[0]) * mp(r[2]),
             c2 = mp(a[0]) * mp(r[1]) - mp(a[1]) * mp(r[0]);
    const mp n = sqrt(c0 * c0 + c1 * c1 + c2 * c2);
    return {rd(c0 / n), rd(c1 / n), rd(c2 / n)};
}

/// s (a/|a| + eps p) for a unit p perpendicular to a: the direction of a turned
/// by about eps (atan eps), rounded once.
V tilted(const V& a, const V& p, const mp& eps, double s) {
    const mp n = sqrt(mp(a[0]) * mp(a[0]) + mp(a[1]) * mp(a[1]) + mp(a[2]) * mp(a[2]));
    V r(3);
    for (std::size_t i = 0; i < 3; ++i) r[i] = rd(mp(s) * (mp(a[i]) / n + eps * mp(p[i])));
    return r;
}

}  // namespace

void two_vectors_cases(builder& b, const operation_info& op, long n, bool) {
    if (op.name != "from_two_vectors") no_cases_for(op);
    auto& s = b.src();
    for (long i = 0; i < n; ++i) {
        const V a = random_vec(s);
        const V c = random_vec(s);
        b.add({a, c}, {"Random"}, "two vectors, components uniform in [-1, 1)");
    }
    for (long i = 0; i < n / 4; ++i) {
        const int ka = static_cast<int>(s.below(41)) - 20;
        const int kb = static_cast<int>(s.below(41)) - 20;
        const V a = scaled(random_vec(s), ka);
        const V c = scaled(random_vec(s), kb);
        b.add({a, c}, {"NonUnit"}, "lengths 2^" + std::to_string(ka) + " and 2^" + std::to_string(kb) + " (about)");
    }
    // Parallel and antiparallel, exactly: along each axis, on the ties of the
    // half-turn rule (a's smallest component: first of ties), and generic (b a
    // power of two times +-a, exact).
    for (int i = 0; i < 3; ++i) {
        V e = {0, 0, 0};
        e[static_cast<std::size_t>(i)] = 1;
        const std::string axis(1, static_cast<char>('x' + i));
        b.add({e, e}, {"Parallel", "Structured"}, "a = b = e_" + axis);
        b.add({e, scaled(e, 3)}, {"Parallel", "Structured"}, "b = 8 a, a = e_" + axis);
        b.add({e, neg(e)}, {"Antiparallel", "Structured"}, "b = -a, a = e_" + axis);
        b.add({scaled(e, -2), neg(scaled(e, 5))}, {"Antiparallel", "Structured"}, "b = -128 a, a = e_" + axis + " / 4");
    }
    for (const V& a : {V{1, 1, 1}, V{0, 1, 1}, V{1, 0, 1}, V{1, 1, 0}, V{-2, 1, 1}, V{1, -2, 1}, V{3, 4, 0}, V{0, 0.6, -0.8}})
        b.add({a, neg(a)}, {"Antiparallel", "Structured"}, "b = -a on a tie of the half-turn rule or with a zero component");
    for (long i = 0; i < n / 8; ++i) {
        const V a = random_vec(s);
        const int k = static_cast<int>(s.below(21)) - 10;
        b.add({a, scaled(a, k)}, {"Parallel"}, "b = 2^" + std::to_string(k) + " a");
        const V c = random_vec(s);
        b.add({c, neg(scaled(c, k))}, {"Antiparallel"}, "b = -2^" + std::to_string(k) + " a");
    }
    // Nearly parallel and antiparallel: b turned from +-a by about eps, a
    // random; then one ulp: b = +-a with one component one ulp away.
    for (const int k : {10, 20, 27, 35, 45}) {
        const V a = random_vec(s);
        const V r = random_vec(s);
        const V p = perpendicular(a, r);
        const mp eps = mp(1) / pow(mp(2), k);
        b.add({a, tilted(a, p, eps, 1)}, {"NearlyParallel"}, "b turned 2^-" + std::to_string(k) + " rad from a");
        b.add({a, tilted(a, p, eps, -1)}, {"NearlyAntiparallel"}, "b turned 2^-" + std::to_string(k) + " rad from -a");
    }
    for (int i = 0; i < 4; ++i) {
        const V a = random_vec(s);
        const V r = random_vec(s);
        const V p = perpendicular(a, r);
        const mp eps = mp(1) / mp(100000000);
        b.add({a, tilted(a, p, eps, 1)}, {"NearlyParallel"}, "b turned 1e-8 rad from a");
        b.add({a, tilted(a, p, eps, -1)}, {"NearlyAntiparallel"}, "b turned 1e-8 rad from -a");
    }
    for (int i = 0; i < 3; ++i) {
        const V a = random_vec(s);
        V up = a, down = neg(a);
        up[static_cast<std::size_t>(i)] = std::nextafter(up[static_cast<std::size_t>(i)], inf);
        down[static_cast<std::size_t>(i)] = std::nextafter(down[static_cast<std::size_t>(i)], inf);
        b.add({a, up}, {"NearlyParallel"}, "b = a with one component one ulp up");
        b.add({a, down}, {"NearlyAntiparallel"}, "b = -a with one component one ulp up");
    }
    b.add({V{1, 0, 0}, V{-1, 0x1p-52, 0}}, {"NearlyAntiparallel", "Structured"}, "b = -e_x + 2^-52 e_y");
    b.add({V{1, 0, 0}, V{-1, 0x1p-26, 0}}, {"NearlyAntiparallel", "Structured"}, "b = -e_x + 2^-26 e_y");
    // Orthogonal: the axes, exact integer pairs, and random (rounded once).
    b.add({V{1, 0, 0}, V{0, 1, 0}}, {"Orthogonal", "Structured"}, "e_x to e_y");
    b.add({V{0, 1, 0}, V{0, 0, 1}}, {"Orthogonal", "Structured"}, "e_y to e_z");
    b.add({V{0, 0, 1}, V{1, 0, 0}}, {"Orthogonal", "Structured"}, "e_z to e_x");
    b.add({V{1, 2, 3}, V{3, 0, -1}}, {"Orthogonal", "Structured"}, "(1, 2, 3) to (3, 0, -1)");
    b.add({V{1, 1, 0}, V{1, -1, 5}}, {"Orthogonal", "Structured"}, "(1, 1, 0) to (1, -1, 5)");
    for (long i = 0; i < n / 8; ++i) {
        const V a = random_vec(s);
        const V r = random_vec(s);
        b.add({a, perpendicular(a, r)}, {"Orthogonal"}, "b perpendicular to a (rounded once)");
    }
    // Magnitudes: both huge, both tiny, one of each (only directions matter).
    for (const int k : {500, 1000}) {
        const V a = scaled(random_vec(s), k);
        const V c = scaled(random_vec(s), k);
        b.add({a, c}, {"Huge"}, "both ~ 2^" + std::to_string(k));
        const V d = scaled(random_vec(s), -k);
        const V e = scaled(random_vec(s), -k);
        b.add({d, e}, {"Tiny"}, "both ~ 2^-" + std::to_string(k));
        const V f = scaled(random_vec(s), k);
        const V g = scaled(random_vec(s), -k);
        b.add({f, g}, {"Huge", "Tiny"}, "a ~ 2^" + std::to_string(k) + ", b ~ 2^-" + std::to_string(k));
        b.add({f, neg(scaled(f, -2 * k))}, {"Huge", "Tiny", "Antiparallel"}, "b = -2^-" + std::to_string(2 * k) + " a, a ~ 2^" + std::to_string(k));
    }
    {
        const V a = random_vec(s);
        b.add({V{random_subnormal(s), 0, 0}, a}, {"Subnormal", "Tiny"}, "a subnormal along e_x");
    }
    // Invalid: a zero vector has no direction; NaN and infinity.
    b.add({V{0, 0, 0}, V{1, 0, 0}}, {"ZeroVector"}, "a = 0: no direction");
    b.add({V{1, 2, 3}, V{0, 0, 0}}, {"ZeroVector"}, "b = 0: no direction");
    b.add({V{0, 0, 0}, V{0, 0, 0}}, {"ZeroVector"}, "a = b = 0");
    b.add({V{-0.0, 0, -0.0}, V{0, 1, 0}}, {"ZeroVector"}, "a = -0: no direction");
    b.add({V{nan_, 0, 1}, V{1, 0, 0}}, {"NonFinite"}, "NaN in a");
    b.add({V{1, 0, 0}, V{0, nan_, 0}}, {"NonFinite"}, "NaN in b");
    b.add({V{inf, 0, 0}, V{1, 0, 0}}, {"NonFinite"}, "infinite a");
    b.add({V{1, 0, 0}, V{0, 0, -inf}}, {"NonFinite"}, "infinite b");
}

}  // namespace quatref::vec::cases_detail

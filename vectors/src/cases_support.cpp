// The helpers every case builder shares (cases_support.hpp): deterministic
// doubles on the unit sphere and axis, rotations by a chosen angle computed in
// MPFR and rounded once, scaled and random inputs, rotation matrices, and the
// classes of quaternion inputs of the operations on one quaternion. Same rules
// as cases.cpp (at most one random draw per full-expression argument list).
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <bit>
#include <cmath>
#include <functional>

namespace quatref::vec::cases_detail {

double rd(const mp& x) { return static_cast<double>(x); }  // correctly rounded (mpfr_get_d, nearest)

Q unit_random(double_source& s) {
    // Marsaglia (1972): two points in the unit disc give a uniform point on S^3.
    double x1, x2, x3, x4, s1, s2;
    do x1 = s.uniform(), x2 = s.uniform(), s1 = x1 * x1 + x2 * x2;
    while (s1 >= 1 || s1 == 0);
    do x3 = s.uniform(), x4 = s.uniform(), s2 = x3 * x3 + x4 * x4;
    while (s2 >= 1 || s2 == 0);
    const mp f = sqrt((mp(1) - mp(s1)) / mp(s2));
    return {x1, x2, rd(mp(x3) * f), rd(mp(x4) * f)};
}

V unit_axis(double_source& s) {
    double x, y, z, n;
    do x = s.uniform(), y = s.uniform(), z = s.uniform(), n = x * x + y * y + z * z;
    while (n >= 1 || n < 1e-6);
    const mp len = sqrt(mp(x) * mp(x) + mp(y) * mp(y) + mp(z) * mp(z));
    return {rd(mp(x) / len), rd(mp(y) / len), rd(mp(z) / len)};
}

/// [cos(a/2), sin(a/2) n] for a unit axis n, with the half-angle trig in MPFR.
/// `angle` is given in MPFR so that pi - 2^-40 is meant exactly.
Q rotation(const V& n, const mp& angle) {
    const mp h = angle / mp(2);
    const mp c = cos(h), sn = sin(h);
    return {rd(c), rd(sn * mp(n[0])), rd(sn * mp(n[1])), rd(sn * mp(n[2]))};
}

Q scaled(const Q& q, int k) {
    Q r = q;
    for (double& x : r) x = std::ldexp(x, k);
    return r;
}

V random_vec(double_source& s) { return {s.uniform(), s.uniform(), s.uniform()}; }
Q random_quat(double_source& s) { return {s.uniform(), s.uniform(), s.uniform(), s.uniform()}; }
double random_subnormal(double_source& s) {
    const double x = std::bit_cast<double>(s.below((1ull << 52) - 1) + 1);
    return s.coin() ? -x : x;
}

/// The active rotation matrix of q (any non-zero q), exact in MPFR, rounded once.
std::vector<double> matrix_of(const Q& q, bool passive) {
    using namespace quatref::ref;
    const mat3<mp> R = active_matrix(quat<mp>{mp(q[0]), mp(q[1]), mp(q[2]), mp(q[3])});
    std::vector<double> m(9);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m[static_cast<std::size_t>(3 * i + j)] = rd(passive ? R.m[j][i] : R.m[i][j]);
    return m;
}

double trace9(const std::vector<double>& m) { return m[0] + m[4] + m[8]; }


/// Quaternion inputs of every class, for operations on one quaternion.
/// `domain` adds the classes that must be refused (zero, non-finite).
void quaternion_classes(builder& b, long n, bool domain, bool rotation_like,
                        const std::function<values(const Q&)>& wrap) {
    auto& s = b.src();
    for (long i = 0; i < n; ++i) b.add(wrap(random_quat(s)), {"Random"}, "components uniform in [-1, 1)");
    for (long i = 0; i < n / 2; ++i) b.add(wrap(unit_random(s)), {"Random"}, "uniform rotation (unit to rounding)");
    for (long i = 0; i < n / 4; ++i) {
        const int k = static_cast<int>(s.below(61)) - 30;
        b.add(wrap(scaled(unit_random(s), k == 0 ? 7 : k)), {"NonUnit"}, "unit quaternion times 2^k, |k| <= 30");
    }
    for (long i = 0; i < n / 8; ++i) {
        const int kh = 900 + static_cast<int>(s.below(100));
        b.add(wrap(scaled(unit_random(s), kh)), {"Huge", "NonUnit"}, "norm 2^900 .. 2^1000: squares overflow");
        const int kt = -1000 + static_cast<int>(s.below(100));
        b.add(wrap(scaled(unit_random(s), kt)), {"Tiny", "NonUnit"}, "norm 2^-1000 .. 2^-900: squares underflow");
        Q q = random_quat(s);
        const std::size_t at = s.below(4);
        q[at] = random_subnormal(s);
        b.add(wrap(scaled(q, -1020)), {"Subnormal", "Tiny", "NonUnit"}, "components near and below the normal range");
        Q w(4);
        for (double& x : w) x = s.with_exponent(-500, 500);
        b.add(wrap(w), {"WideRange", "NonUnit"}, "components with exponents from -500 to 500");
        Q bits(4);
        for (double& x : bits) x = s.any_finite();
        b.add(wrap(bits), {"RandomBits", "NonUnit"}, "components from random bit patterns: any exponent");
    }
    if (rotation_like) {
        for (int k = 10; k <= 60; k += 5) {
            b.add(wrap(rotation(unit_axis(s), mp(1) / pow(mp(2), k))), {"NearIdentity"},
                  "rotation by 2^-" + std::to_string(k) + " rad");
            b.add(wrap(rotation(unit_axis(s), quatref::ref::pi<mp>() - mp(1) / pow(mp(2), k))), {"NearPi"},
                  "rotation by pi - 2^-" + std::to_string(k) + " rad");
        }
        for (int i = 0; i < 6; ++i) {
            const V a = unit_axis(s);
            b.add(wrap({0.0, a[0], a[1], a[2]}), {"ExactlyPi"}, "w = 0 exactly: a half turn");
        }
        b.add(wrap({1, 0, 0, 0}), {"Structured", "Identity"}, "the identity");
        b.add(wrap({-1, 0, 0, 0}), {"Structured", "Identity"}, "-1, the identity's other sign");
        b.add(wrap({0, 1, 0, 0}), {"Structured", "ExactlyPi"}, "half turn about x");
        b.add(wrap({0, 0, 0, -1}), {"Structured", "ExactlyPi"}, "half turn about z, negative sign");
        b.add(wrap({0.5, 0.5, 0.5, 0.5}), {"Structured"}, "120 degrees about (1,1,1)");
        b.add(wrap({0.5, -0.5, 0.5, -0.5}), {"Structured"}, "120 degrees, mixed signs");
        const double h = rd(sqrt(mp(1) / mp(2)));
        b.add(wrap({h, h, 0, 0}), {"Structured"}, "quarter turn about x");
        b.add(wrap({h, 0, 0, -h}), {"Structured"}, "quarter turn about -z");
        b.add(wrap({-h, 0, h, 0}), {"Structured"}, "quarter turn about -y, negative w");
    }
    if (domain) {
        b.add(wrap({0, 0, 0, 0}), {"ZeroQuaternion"}, "the zero quaternion");
        b.add(wrap({-0.0, 0, -0.0, 0}), {"ZeroQuaternion"}, "signed zeros");
        b.add(wrap({nan_, 0, 0, 0}), {"NonFinite"}, "NaN component");
        b.add(wrap({1, inf, 0, 0}), {"NonFinite"}, "infinite component");
        b.add(wrap({0.5, 0.5, -inf, nan_}), {"NonFinite"}, "infinity and NaN");
    }
}

}  // namespace quatref::vec::cases_detail

// Case builders. Every input is a double built deterministically: integer
// draws from SplitMix64 mapped to doubles by our own rules (cases.hpp), and
// any value that needs a transcendental function (a rotation by a chosen
// angle, a point on S^3) computed in MPFR and rounded once, so that the
// inputs do not depend on the C library's sin and cos.
//
// Determinism rule: at most one random draw per full-expression argument
// list — the evaluation order of function arguments is unspecified (gcc and
// clang differ), so draws go into named variables or braced lists, whose
// elements are evaluated in order.
#include <quatref/vectors/cases.hpp>

#include <quatref/vectors/exact_facts.hpp>
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>

namespace quatref::vec {

namespace cases_detail {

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

}  // namespace cases_detail

using namespace cases_detail;

double double_source::uniform() { return static_cast<double>(g_.next() >> 11) * 0x1p-52 - 1.0; }
double double_source::uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(g_.next() >> 11) * 0x1p-53);
}
double double_source::any_finite() {
    double x;
    do x = std::bit_cast<double>(g_.next());
    while (!std::isfinite(x));
    return x;
}
double double_source::with_exponent(int lo, int hi) {
    const std::uint64_t frac = g_.next() >> 12;  // 52 random fraction bits
    const int e = lo + static_cast<int>(g_.below(static_cast<std::uint64_t>(hi - lo + 1)));
    const double m = 1.0 + static_cast<double>(frac) * 0x1p-52;
    return (g_.next() >> 63 ? -1.0 : 1.0) * std::ldexp(m, e);
}

const std::map<std::string, std::string>& flag_notes() {
    static const std::map<std::string, std::string> notes = {
        {"Random", "seeded random input: components uniform in [-1, 1), or a uniform rotation"},
        {"Structured", "enumerated input with exactly representable values (axis-aligned and 120-degree turns, signs)"},
        {"Identity", "the identity rotation, as +1 or -1"},
        {"NearIdentity", "rotation angle 2^-60 .. 2^-10: formulas through acos(w) or sqrt(1 - w^2) lose digits here"},
        {"NearPi", "rotation angle within 2^-10 of pi: w is tiny; trace-only matrix conversion fails here"},
        {"ExactlyPi", "a half turn (w = 0): the axis sign and the double cover are ambiguous"},
        {"NonUnit", "a quaternion or axis whose norm is not 1: formulas that assume |q| = 1 fail here"},
        {"Huge", "magnitudes 2^900 .. 2^1000: unscaled sums of squares overflow"},
        {"Tiny", "magnitudes 2^-1000 .. 2^-900: unscaled sums of squares underflow"},
        {"Subnormal", "at least one subnormal component"},
        {"WideRange", "components with very different exponents (2^-500 .. 2^500)"},
        {"RandomBits", "components from random 64-bit patterns (every finite double, every exponent)"},
        {"AngleBelowHalf", "a rotation angle (or the angle between two rotations) below 1/2 rad: acos loses digits "
                           "there as 1/sin(angle/2)"},
        {"Cancellation", "the exact result is much smaller than its terms"},
        {"ShepperdBoundary", "two of Shepperd's four pivots 4 q_i^2 are equal or nearly equal"},
        {"TraceNegative", "trace of the rotation matrix < 0 (angle > 2 pi / 3): the q0 pivot is not the best"},
        {"NonOrthogonal", "a proper matrix that is not orthogonal; the expected answer is the nearest rotation's quaternion"},
        {"Reflection", "det < 0: not a rotation; the operation must refuse it"},
        {"Singular", "det = 0: no nearest rotation; the operation must refuse it"},
        {"NonFinite", "a NaN or infinite input; the operation must refuse it"},
        {"ZeroQuaternion", "the zero quaternion: no inverse, no direction, no rotation; the operation must refuse it"},
        {"ZeroAxis", "a zero rotation axis; the operation must refuse it"},
        {"ZeroVector", "a zero vector part or rotation vector: 0/0 in the naive formula"},
        {"SmallAngle", "a rotation vector or rate step with angle 2^-60 .. 2^-10"},
        {"AngleAbovePi", "an input angle or rotation-vector length above pi"},
        {"ZeroRate", "angular rate exactly zero: the limit of eq. 27"},
        {"LargeStep", "|w| dt above 2 pi"},
        {"NearlyEqual", "two rotations less than 2^-20 rad apart"},
        {"Antipodal", "the two quaternions have a negative dot product: the shorter arc goes through -q"},
        {"Orthogonal", "the two quaternions have dot product 0: rotations pi apart, two shortest arcs"},
        {"Extrapolation", "slerp parameter outside [0, 1]"},
        {"GimbalLock", "Euler angles exactly at gimbal lock (middle angle +-pi/2 Tait-Bryan, 0 or pi proper): only "
                       "the sum or difference of the other two is determined; asin(1.0000001) and 0/0 live here"},
        {"NearGimbalLock", "Euler angles 1e-3 .. 1e-12 (or 1 ulp) from gimbal lock: the first and third angles are "
                           "ill-conditioned, the rotation they make is not"},
        {"GimbalLockUlp", "one component 1 ulp from an exact gimbal lock: a tolerance-based lock test snaps here"},
        {"AngleWrap", "an Euler angle at or near +-pi, where the canonical range (-pi, pi] wraps"},
        {"ParameterSingularity", "a rotation the parameter set cannot represent (Gibbs vector of a half turn, a "
                                 "composition turning by pi): the operation must refuse it"},
        {"ShadowSet", "modified Rodrigues parameters with |p| > 1 (the shadow set of -q)"},
    };
    return notes;
}

const std::map<std::string, std::string>& ambiguity_notes() {
    static const std::map<std::string, std::string> notes = {
        {"EitherAxisSignAtPi", "at angle pi, axis n and -n (rotation vector r and -r, MRP p and -p) are the same rotation; "
                               "`alternatives` lists both"},
        {"EitherArcAtOrthogonal", "when q0.q1 = 0 both arcs are shortest; `alternatives` lists the result along "
                                  "each"},
    };
    return notes;
}

void infer_ambiguity(test_case& c) {
    if (!c.ambiguity.empty()) return;
    for (const auto& v : c.inputs)
        for (double x : v)
            if (!std::isfinite(x)) return;
    if ((c.op == "to_axis_angle" || c.op == "to_rotation_vector" || c.op == "to_mrp") && c.inputs[0][0] == 0 &&
        !(c.inputs[0][1] == 0 && c.inputs[0][2] == 0 && c.inputs[0][3] == 0))
        c.ambiguity = "EitherAxisSignAtPi";
    if (c.op == "slerp") {
        // a . b = 0 decided in exact rationals (exact_facts), never at a working precision.
        const auto &a = c.inputs[0], &b = c.inputs[1];
        const auto zero = [](const std::vector<double>& q) { return q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0; };
        if (!zero(a) && !zero(b) && facts_of(c).dot_sign == 0) c.ambiguity = "EitherArcAtOrthogonal";
    }
}

double to_binary32_input(double x) {
    if (x == 0 || !std::isfinite(x)) return x;
    // Exponents within +-60 are kept (products of two such stay in float's
    // range); beyond, [61, 1023] is compressed linearly onto [61, 127] and
    // [-1074, -61] onto [-149, -61], so a double input that overflows or
    // underflows a square (2^600, 2^-600, a subnormal) becomes a float input
    // that does the same in float (2^98, 2^-107, a float subnormal). The
    // significand is then rounded to float's 24 bits, once (the scaled double
    // is exact, its conversion to float correctly rounded, subnormals included).
    const int e = std::ilogb(x);
    int f = e;
    if (e > 60) f = 60 + static_cast<int>(std::lround((e - 60) * (127.0 - 60) / (1023 - 60)));
    if (e < -60) f = -60 - static_cast<int>(std::lround((-60 - e) * (149.0 - 60) / (1074 - 60)));
    const double m = std::ldexp(std::scalbn(x, -e), f);  // x's significand at exponent f (exact: f in float's range)
    return static_cast<double>(static_cast<float>(m));
}

std::vector<test_case> build_cases(const operation_info& op, const convention_spec& conv, std::uint64_t seed,
                                   long n, bool curated) {
    builder b(op, conv, seed);
    auto& s = b.src();
    const std::string& name = op.name;
    auto one = [](const Q& q) { return values{q}; };

    if (name == "add" || name == "subtract" || name == "product" || name == "error_quaternion") {
        const bool domain = name == "error_quaternion";
        for (long i = 0; i < n; ++i) b.add({random_quat(s), random_quat(s)}, {"Random"}, "components in [-1, 1)");
        for (long i = 0; i < n / 2; ++i) b.add({unit_random(s), unit_random(s)}, {"Random"}, "two uniform rotations");
        for (long i = 0; i < n / 4; ++i) {
            const int k1 = static_cast<int>(s.below(41)) - 20, k2 = static_cast<int>(s.below(41)) - 20;
            b.add({scaled(unit_random(s), k1 ? k1 : 3), scaled(unit_random(s), k2 ? k2 : -3)}, {"NonUnit"},
                  "unit quaternions times 2^k1, 2^k2");
        }
        for (long i = 0; i < n / 8; ++i) {
            const int k = 400 + static_cast<int>(s.below(100));
            b.add({scaled(unit_random(s), k), scaled(unit_random(s), name == "add" || name == "subtract" ? k : -k)},
                  {"Huge", "NonUnit"}, "magnitudes 2^400 .. 2^500");
            b.add({scaled(unit_random(s), -k), scaled(unit_random(s), name == "add" || name == "subtract" ? -k : -200)},
                  {"Tiny", "NonUnit"}, "magnitudes 2^-500 .. 2^-400 (and 2^-200)");
            Q a = random_quat(s), c = random_quat(s);
            const std::size_t at = s.below(4);
            a[at] = random_subnormal(s);
            b.add({a, c}, {"Subnormal"}, "a subnormal component among ordinary ones");
            Q w(4), z(4);
            for (double& x : w) x = s.with_exponent(-250, 250);
            for (double& x : z) x = s.with_exponent(-250, 250);
            b.add({w, z}, {"WideRange", "NonUnit"}, "components with exponents from -250 to 250");
        }
        if (name == "product" || name == "subtract") {
            for (long i = 0; i < n / 4; ++i) {  // a (.) b with a nearly (x) or exactly a multiple of b*'s inverse
                const Q a = unit_random(s);
                const Q c = {a[0], -a[1], -a[2], -a[3]};
                Q bq = name == "product" ? c : a;
                const std::size_t at = s.below(4);
                bq[at] += std::ldexp(s.uniform(), -30);
                b.add({a, bq}, {"Cancellation"},
                      name == "product" ? "a (.) ~a*: the vector part cancels" : "a - ~a: every component cancels");
            }
        }
        if (domain) {
            b.add({unit_random(s), Q{0, 0, 0, 0}}, {"ZeroQuaternion"}, "desired attitude is zero");
            b.add({unit_random(s), Q{nan_, 0, 0, 1}}, {"NonFinite"}, "NaN in the desired attitude");
            b.add({Q{inf, 0, 0, 1}, unit_random(s)}, {"NonFinite"}, "infinity in the current attitude");
            for (int k = 10; k <= 50; k += 10) {
                const Q q = unit_random(s);
                const Q d = rotation(unit_axis(s), mp(1) / pow(mp(2), k));
                const quatref::ref::quat<mp> qm{mp(q[0]), mp(q[1]), mp(q[2]), mp(q[3])},
                    dm{mp(d[0]), mp(d[1]), mp(d[2]), mp(d[3])};
                const auto p = quatref::ref::hamilton(qm, dm);
                b.add({q, Q{rd(p.w), rd(p.x), rd(p.y), rd(p.z)}}, {"NearlyEqual"},
                      "desired attitude 2^-" + std::to_string(k) + " rad from the current one");
            }
        }
        if (curated) {
            b.add({Q{0, 1, 0, 0}, Q{0, 0, 1, 0}}, {"Structured"}, "i and j");
            b.add({Q{0, 0, 1, 0}, Q{0, 1, 0, 0}}, {"Structured"}, "j and i");
            b.add({Q{1, 2, 3, 4}, Q{5, 6, 7, 8}}, {"Structured"}, "small integers");
        }
    } else if (name == "scale") {
        for (long i = 0; i < n; ++i) b.add({{s.uniform()}, random_quat(s)}, {"Random"}, "s and components in [-1, 1)");
        for (long i = 0; i < n / 4; ++i) {
            b.add({{s.with_exponent(400, 500)}, scaled(random_quat(s), 400)}, {"Huge"}, "s ~ 2^450, |a| ~ 2^400");
            b.add({{s.with_exponent(-500, -400)}, scaled(random_quat(s), -500)}, {"Tiny", "Subnormal"},
                  "products in the subnormal range");
        }
    } else if (name == "conjugate") {
        quaternion_classes(b, n, false, false, one);
    } else if (name == "squared_norm" || name == "norm" || name == "normalize" || name == "inverse") {
        const bool domain = name == "normalize" || name == "inverse";
        quaternion_classes(b, n, domain, name == "normalize", one);
        if (!domain) b.add({Q{0, 0, 0, 0}}, {"ZeroQuaternion"}, "zero has norm zero (a valid answer)");
    } else if (name == "to_axis_angle" || name == "to_rotation_vector" || name == "to_matrix" || name == "log" ||
               name == "exp") {
        const bool domain = name != "exp";
        quaternion_classes(b, n, domain, name != "exp", one);
        if (name == "exp") {
            for (int k = 10; k <= 60; k += 10)
                b.add({Q{s.uniform(), std::ldexp(s.uniform(), -k), 0, std::ldexp(s.uniform(), -k)}}, {"SmallAngle"},
                      "vector part ~ 2^-" + std::to_string(k));
            b.add({Q{0.5, 0, 0, 0}}, {"ZeroVector"}, "a real quaternion");
            b.add({Q{-3, 0, 0, 0}}, {"ZeroVector"}, "a negative real quaternion");
            for (int i = 0; i < 8; ++i)
                b.add({Q{s.uniform(-20, 20), s.uniform(-50, 50), s.uniform(-50, 50), s.uniform(-50, 50)}},
                      {"AngleAbovePi"}, "|v| up to 87: many turns");
        }
        if (name == "log") {
            for (auto& c : b.take()) {  // a negative real has many logarithms: leave those out
                const auto& q = c.inputs[0];
                if (!(q[1] == 0 && q[2] == 0 && q[3] == 0 && q[0] < 0)) b.add(c.inputs, c.flags, c.comment);
            }
        }
    } else if (name == "rotate") {
        quaternion_classes(b, n, true, true, [&](const Q& q) { return values{q, random_vec(s)}; });
        for (long i = 0; i < n / 8; ++i) {
            b.add({unit_random(s), scaled(random_vec(s), 900)}, {"Huge"}, "vector ~ 2^900");
            b.add({unit_random(s), scaled(random_vec(s), -1000)}, {"Tiny"}, "vector ~ 2^-1000");
        }
        b.add({unit_random(s), V{nan_, 0, 1}}, {"NonFinite"}, "NaN in the vector");
    } else if (name == "from_axis_angle") {
        for (long i = 0; i < n; ++i)
            b.add({unit_axis(s), {s.uniform(-3.14159, 3.14159)}}, {"Random"}, "unit axis, angle in (-pi, pi)");
        for (long i = 0; i < n / 4; ++i) {
            const int k = static_cast<int>(s.below(41)) - 20;
            b.add({scaled(random_vec(s), k), {s.uniform(-3, 3)}}, {"NonUnit"}, "axis of any length: it is normalised");
            b.add({unit_axis(s), {s.uniform(-1000, 1000)}}, {"AngleAbovePi"}, "angle up to 1000 rad");
        }
        for (int k = 10; k <= 60; k += 5) {
            b.add({unit_axis(s), {std::ldexp(1.0, -k)}}, {"NearIdentity"}, "angle 2^-" + std::to_string(k));
            b.add({unit_axis(s), {rd(quatref::ref::pi<mp>() - mp(1) / pow(mp(2), k))}}, {"NearPi"},
                  "angle pi - 2^-" + std::to_string(k) + " (rounded)");
        }
        b.add({V{1, 0, 0}, {rd(quatref::ref::pi<mp>())}}, {"NearPi"}, "angle = double(pi), just below pi");
        b.add({V{0, 0, 0}, {1.0}}, {"ZeroAxis"}, "zero axis");
        b.add({V{0, 0, 0}, {0.0}}, {"ZeroAxis"}, "zero axis, zero angle");
        b.add({V{1, 0, 0}, {nan_}}, {"NonFinite"}, "NaN angle");
        b.add({V{inf, 0, 0}, {1.0}}, {"NonFinite"}, "infinite axis");
        b.add({scaled(unit_axis(s), 1000), {1.0}}, {"Huge", "NonUnit"}, "axis of length 2^1000");
        b.add({scaled(unit_axis(s), -1060), {1.0}}, {"Subnormal", "NonUnit"}, "subnormal axis");
    } else if (name == "from_matrix") {
        const bool passive = conv.sense == "passive";
        auto mat = [&](const Q& q) { return matrix_of(q, passive); };
        for (long i = 0; i < n; ++i) {
            const auto m = mat(unit_random(s));
            std::vector<std::string> f = {"Random"};
            if (trace9(m) < 0) f.push_back("TraceNegative");
            b.add({m}, f, "the rounded matrix of a uniform rotation");
        }
        for (int k = 10; k <= 50; k += 10) {
            b.add({mat(rotation(unit_axis(s), mp(1) / pow(mp(2), k)))}, {"NearIdentity"},
                  "rotation by 2^-" + std::to_string(k));
            b.add({mat(rotation(unit_axis(s), quatref::ref::pi<mp>() - mp(1) / pow(mp(2), k)))},
                  {"NearPi", "TraceNegative"}, "rotation by pi - 2^-" + std::to_string(k));
        }
        for (int i = 0; i < 4; ++i) {  // each Shepperd branch as the only good pivot: a half turn about axis i
            Q q = {0, 0, 0, 0};
            q[static_cast<std::size_t>(i)] = 1;
            b.add({mat(q)}, {"Structured", i ? "ExactlyPi" : "Identity"}, "pivot q" + std::to_string(i) + " only");
        }
        const double h = 0.5;
        b.add({mat({h, h, h, h})}, {"Structured", "ShepperdBoundary"}, "all four pivots equal");
        b.add({mat({0, 0.6, 0.8, 0})}, {"Structured", "ExactlyPi", "TraceNegative"}, "half turn about (0.6, 0.8, 0)");
        for (long i = 0; i < n / 8; ++i) {  // two equal largest components
            // a >= rest needs a^2 >= (1 - c^2) / 3; rest^2 = 1 - 2 a^2 - c^2 >= 0 needs a^2 <= (1 - c^2) / 2.
            const double a = s.uniform(0.58, 0.68), c = s.uniform(-0.2, 0.2);
            const mp rest = sqrt(mp(1) - mp(2) * mp(a) * mp(a) - mp(c) * mp(c));
            const std::size_t p = s.below(4), q2 = (p + 1 + s.below(3)) % 4;
            Q q = {0, 0, 0, 0};
            q[p] = a;
            q[q2] = s.coin() ? a : -a;
            std::size_t others[2], k = 0;
            for (std::size_t j = 0; j < 4; ++j)
                if (j != p && j != q2) others[k++] = j;
            q[others[0]] = c;
            q[others[1]] = rd(rest);
            b.add({mat(q)}, {"ShepperdBoundary"}, "two equal largest |q_i|");
        }
        for (long i = 0; i < n / 4; ++i) {
            auto m = mat(unit_random(s));
            const int k = 10 + static_cast<int>(s.below(20));
            for (double& e : m) e += std::ldexp(s.uniform(), -k);
            b.add({m}, {"NonOrthogonal"}, "rotation + 2^-" + std::to_string(k) + " noise");
        }
        {
            auto m = mat(unit_random(s));
            for (double& e : m) e *= 3;
            b.add({m}, {"NonOrthogonal"}, "3 times a rotation");
            auto r = mat(unit_random(s));
            for (double& e : r) e = -e;
            b.add({r}, {"Reflection"}, "minus a rotation");
            b.add({std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, -1}}, {"Reflection", "Structured"}, "diag(1, 1, -1)");
            auto sw = mat(unit_random(s));
            for (int j = 0; j < 3; ++j) std::swap(sw[static_cast<std::size_t>(j)], sw[static_cast<std::size_t>(3 + j)]);
            b.add({sw}, {"Reflection"}, "a rotation with two rows swapped");
            b.add({std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 0}}, {"Singular", "Structured"}, "diag(1, 1, 0)");
            b.add({std::vector<double>{1, 2, 3, 2, 4, 6, 0, 0, 1}}, {"Singular"}, "two parallel rows");
            auto bad = mat(unit_random(s));
            bad[4] = nan_;
            b.add({bad}, {"NonFinite"}, "NaN entry");
            bad[4] = inf;
            b.add({bad}, {"NonFinite"}, "infinite entry");
        }
    } else if (name == "derivative") {
        for (long i = 0; i < n; ++i) b.add({unit_random(s), random_vec(s)}, {"Random"}, "unit q, rate in [-1, 1)");
        for (long i = 0; i < n / 4; ++i) {
            const int k = static_cast<int>(s.below(41)) - 20;
            b.add({random_quat(s), scaled(random_vec(s), k)}, {"NonUnit"}, "any q, rate 2^-20 .. 2^20");
        }
        b.add({unit_random(s), V{0, 0, 0}}, {"ZeroRate"}, "zero rate");
    } else if (name == "propagate") {
        for (long i = 0; i < n; ++i)
            b.add({unit_random(s), random_vec(s), {s.uniform(0, 1)}}, {"Random"}, "unit q, rate in [-1, 1), dt < 1");
        for (long i = 0; i < n / 4; ++i) {
            b.add({random_quat(s), random_vec(s), {s.uniform(0, 1)}}, {"NonUnit"}, "any q");
            const int ks = -10 - static_cast<int>(s.below(50));
            b.add({unit_random(s), scaled(random_vec(s), ks), {s.uniform(0, 1)}}, {"SmallAngle"},
                  "tiny rate: no 0/0 in sin(|w| dt/2)/|w|");
            const int kl = 3 + static_cast<int>(s.below(4));
            b.add({unit_random(s), scaled(random_vec(s), kl), {s.uniform(1, 2)}}, {"LargeStep"}, "|w| dt up to 100");
        }
        b.add({unit_random(s), V{0, 0, 0}, {0.01}}, {"ZeroRate"}, "zero rate: the identity step");
        b.add({unit_random(s), V{0, -0.0, 0}, {1.0}}, {"ZeroRate"}, "zero rate with a signed zero");
        b.add({unit_random(s), V{nan_, 0, 0}, {0.01}}, {"NonFinite"}, "NaN rate");
        b.add({unit_random(s), V{0, 0, 1}, {inf}}, {"NonFinite"}, "infinite dt");
    } else if (name == "from_rotation_vector") {
        for (long i = 0; i < n; ++i) b.add({random_vec(s)}, {"Random"}, "components in [-1, 1)");
        for (long i = 0; i < n / 4; ++i) {
            const int k = 2 + static_cast<int>(s.below(8));
            b.add({scaled(random_vec(s), k)}, {"AngleAbovePi"}, "length up to 1000");
        }
        for (int k = 10; k <= 60; k += 5)
            b.add({scaled(unit_axis(s), -k)}, {"SmallAngle", "NearIdentity"}, "length 2^-" + std::to_string(k));
        b.add({V{0, 0, 0}}, {"ZeroVector"}, "zero: the identity");
        b.add({V{nan_, 0, 0}}, {"NonFinite"}, "NaN");
    } else if (name == "slerp" || name == "angle_between") {
        const bool sl = name == "slerp";
        auto t = [&]() { return std::vector<double>{s.uniform(0, 1)}; };
        auto wrap = [&](const Q& a, const Q& c, std::vector<double> tt) {
            values v{a, c};
            if (sl) v.push_back(std::move(tt));
            return v;
        };
        for (long i = 0; i < n; ++i) {
            const Q a = unit_random(s), c = unit_random(s);
            double d = 0;
            for (std::size_t j = 0; j < 4; ++j) d += a[j] * c[j];
            std::vector<std::string> f = {"Random"};
            if (d < 0) f.push_back("Antipodal");
            b.add(wrap(a, c, t()), f, "two uniform rotations");
        }
        for (long i = 0; i < n / 4; ++i) {
            const Q a = scaled(unit_random(s), 5), c = scaled(unit_random(s), -7);
            b.add(wrap(a, c, t()), {"NonUnit"}, "non-unit inputs");
            if (sl) {
                const Q a2 = unit_random(s), c2 = unit_random(s);
                b.add(wrap(a2, c2, {s.uniform(-2, 3)}), {"Extrapolation"}, "t in [-2, 3)");
            }
        }
        for (int k = 20; k <= 60; k += 5) {
            const Q a = unit_random(s), d = rotation(unit_axis(s), mp(1) / pow(mp(2), k));
            const quatref::ref::quat<mp> am{mp(a[0]), mp(a[1]), mp(a[2]), mp(a[3])}, dm{mp(d[0]), mp(d[1]), mp(d[2]), mp(d[3])};
            const auto p = quatref::ref::hamilton(am, dm);
            const Q c = {rd(p.w), rd(p.x), rd(p.y), rd(p.z)};
            b.add(wrap(a, c, {0.25}), {"NearlyEqual"}, "2^-" + std::to_string(k) + " rad apart");
            b.add(wrap(a, Q{-c[0], -c[1], -c[2], -c[3]}, {0.75}), {"NearlyEqual", "Antipodal"},
                  "2^-" + std::to_string(k) + " rad apart, opposite signs");
        }
        if (sl) {
            const Q a = unit_random(s), c = unit_random(s);
            b.add(wrap(a, c, {0.0}), {"Structured"}, "t = 0");
            b.add(wrap(a, c, {1.0}), {"Structured"}, "t = 1");
            b.add(wrap(Q{1, 0, 0, 0}, Q{0, 1, 0, 0}, {0.5}), {"Orthogonal"}, "identity and a half turn",
                  "EitherArcAtOrthogonal");
            b.add(wrap(Q{0.5, 0.5, 0.5, 0.5}, Q{0.5, -0.5, -0.5, 0.5}, {0.25}), {"Orthogonal"},
                  "dot product exactly 0", "EitherArcAtOrthogonal");
        } else {
            const Q a = unit_random(s);
            b.add(wrap(a, Q{-a[0], -a[1], -a[2], -a[3]}, {}), {"Antipodal"}, "q and -q: angle 0");
            b.add(wrap(Q{1, 0, 0, 0}, Q{0, 0, 1, 0}, {}), {"Orthogonal", "Structured"}, "angle pi exactly");
        }
        b.add(wrap(Q{0, 0, 0, 0}, unit_random(s), {0.5}), {"ZeroQuaternion"}, "zero first input");
        b.add(wrap(unit_random(s), Q{nan_, 0, 0, 0}, {0.5}), {"NonFinite"}, "NaN input");
        if (sl) {
            const Q a = unit_random(s), c = unit_random(s);
            b.add(wrap(a, c, {nan_}), {"NonFinite"}, "NaN t");
        }
    } else if (!build_parameter_cases(b, op, n)) {
        throw std::invalid_argument("build_cases: no cases for operation " + name);
    }
    // Ambiguities the builder can recognise from the input: a half turn's axis.
    std::vector<test_case> out = b.take();
    // binary32: every input mapped into float (to_binary32_input), before the
    // flags and ambiguities below are read off the inputs.
    if (conv.single())
        for (auto& c : out) {
            for (auto& v : c.inputs)
                for (double& x : v) x = to_binary32_input(x);
            c.comment += " (binary32: rounded to float, exponents beyond +-60 compressed)";
        }
    flag_gimbal_lock(out, op);
    // Every quaternion input (and rotation axis) that is not unit to 2^-40 is
    // flagged NonUnit, whatever class it was built for: formulas that assume
    // |q| = 1 fail on all of them (e.g. the random components in [-1, 1)).
    for (auto& c : out) {
        bool non_unit = false;
        for (std::size_t i = 0; i < op.inputs.size(); ++i) {
            const bool q = op.inputs[i].second == kind::quat, axis = op.inputs[i].first == "axis";
            if (!q && !axis) continue;
            mp n2(0);
            for (double x : c.inputs[i]) n2 += mp(x) * mp(x);
            // 2^-40 in binary64; in binary32 a unit quaternion rounded to float is
            // off by up to ~4 2^-24, so there 2^-20.
            if (isfinite(n2) && n2 != 0 && abs(n2 - mp(1)) > mp(1) / pow(mp(2), conv.single() ? 20 : 40)) non_unit = true;
        }
        if (non_unit && std::find(c.flags.begin(), c.flags.end(), "NonUnit") == c.flags.end())
            c.flags.push_back("NonUnit");
    }
    // A rotation angle below 1/2 rad is where acos(w) (or acos of a dot product)
    // loses digits, as 1/sin(angle/2): flag it wherever such an angle is read.
    const bool reads_angle = name == "to_axis_angle" || name == "to_rotation_vector" || name == "log" ||
                             name == "angle_between" || name == "slerp";
    if (reads_angle)
        for (auto& c : out) {
            auto has = [&](const char* f) { return std::find(c.flags.begin(), c.flags.end(), f) != c.flags.end(); };
            if (has("NonFinite") || has("ZeroQuaternion") || has("NearIdentity") || has("NearlyEqual")) continue;
            mp cw(0), vn2(0), n2(0);
            if (name == "angle_between" || name == "slerp") {  // the relative rotation a^-1 b
                const auto& a = c.inputs[0];
                const auto& q = c.inputs[1];
                const quatref::ref::quat<mp> am{mp(a[0]), mp(a[1]), mp(a[2]), mp(a[3])},
                    bm{mp(q[0]), mp(q[1]), mp(q[2]), mp(q[3])};
                const auto d = quatref::ref::hamilton(quatref::ref::conjugate(am), bm);
                cw = d.w, vn2 = d.x * d.x + d.y * d.y + d.z * d.z;
            } else {
                const auto& q = c.inputs[0];
                cw = mp(q[0]), vn2 = mp(q[1]) * mp(q[1]) + mp(q[2]) * mp(q[2]) + mp(q[3]) * mp(q[3]);
            }
            n2 = cw * cw + vn2;
            if (!isfinite(n2) || n2 == 0 || vn2 == 0) continue;
            const mp angle = mp(2) * atan2(sqrt(vn2), mp(abs(cw)));
            if (angle < mp(1) / mp(2)) c.flags.push_back("AngleBelowHalf");
        }
    if (name == "to_rodrigues")  // a half turn has no Gibbs vector: an invalid test, named
        for (auto& c : out)
            if (c.inputs[0][0] == 0 && !(c.inputs[0][1] == 0 && c.inputs[0][2] == 0 && c.inputs[0][3] == 0))
                c.flags.push_back("ParameterSingularity");
    if (name == "to_axis_angle" || name == "to_rotation_vector" || name == "to_mrp")
        for (auto& c : out) {
            const auto& q = c.inputs[0];
            if (q[0] == 0 && !(q[1] == 0 && q[2] == 0 && q[3] == 0) && std::isfinite(q[1]) && std::isfinite(q[2]) &&
                std::isfinite(q[3]))
                c.ambiguity = "EitherAxisSignAtPi";
        }
    return out;
}

}  // namespace quatref::vec

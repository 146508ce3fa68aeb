// Edge-case unit tests for quatref::fast (impl/include/quatref/fast/operations.hpp).
//
// Every expected value is derived by hand, from an exact identity, or from the
// defining formula of reference/CONVENTIONS.md evaluated in long double on the
// exact double inputs (never by running the code under test). Conventions:
// Hamilton product, active rotation v' = q v q^-1, scalar first (w, x, y, z),
// canonical sign w > 0 (w = 0: first non-zero component positive), angles in
// [0, pi], axis (1, 0, 0) at angle 0.
//
// Tolerances are the budgets of vectors/README.md (units there: ulp, or u =
// 2^-53 against the metric of the operation: normwise, rotation), written next
// to each use with their derivation; where a test asks for more than the
// README's absolute budget (relative accuracy of tiny results), the bound is
// derived in the same standard model from the same per-step figures.
//
// Long-double reference values: this file needs a long double with at least
// 64 significand bits (x86-64). Its relative rounding 2^-64 = 2^-11 u is below
// 0.001 u and neglected in every tolerance; its exponent range (+-16382) holds
// every square below (2^(+-2148)).
//
// Randomised tests draw from a SplitMix64 (Steele, Lea & Flood 2014) seeded by
// quatref::test::test_seed(); replay with QUATREF_SEED=<printed seed>.
#include <quatref/fast/operations.hpp>

#include "splitmix64.hpp"
#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace fq = quatref::fast;
using fq::mat3;
using fq::quat;
using fq::vec3;

namespace {

using ld = long double;
static_assert(std::numeric_limits<ld>::digits >= 64, "reference values need an extended long double");
static_assert(std::is_base_of_v<std::domain_error, fq::invalid_input>);

constexpr double u = 0x1p-53;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDenormMin = 0x1p-1074;
const ld kPi = 3.141592653589793238462643383279502884L;

// ---- Budgets of vectors/README.md (derivations there, summarised here) -------
// norm: sqrt of four positive squares: 2u + u relative, i.e. <= 3 ulp.
constexpr double kNormUlp = 3;
// squared_norm: four positive squares summed, gamma_4 = 4u, i.e. <= 4 ulp.
constexpr double kSquaredNormUlp = 4;
// normalize: q_i / |q|: 3u + u, 4 ulp.
constexpr double kNormalizeUlp = 4;
// inverse: q*_i / |q|^2: 4u + u, 5 ulp.
constexpr double kInverseUlp = 5;
// from_axis_angle: |n| 2.5u, sin(a/2)/|n| 5.5u (a common factor: angle),
// s n_i u each (axis, 2u in angle), cos 2u: 9.5u, rotation metric 10u.
constexpr double kFromAxisAngleU = 10;
// to_axis_angle: axis 3.5u, angle 2 atan2(|v|, |w|) 8.8u; normwise, scale 1.
constexpr double kToAxisAngleU = 12;
// rotate: q^-1 5u per component, the first product 6.6u |q||v|, the second
// 3-4u: < 15u (machine-checked in vectors/proofs: 14.67u); normwise, scale |v|.
constexpr double kRotateU = 15;
// to_matrix: diagonal entry 4u + 2u + u, 1/|q|^2 5u, the product u, the shared
// squares counted once: 12u (machine-checked: 11.05u diagonal); scale 1.
constexpr double kToMatrixU = 12;
// from_matrix: polar factor 3u per entry, Shepperd 4u, normalisation 4u:
// quaternion within 8u, its rotation 16u (rotation metric).
constexpr double kFromMatrixU = 16;
// error_quaternion: inverse 5u + product 4u; normwise, scale |q|/|q_d|.
constexpr double kErrorQuaternionU = 9;
// derivative: gamma_3 |q||w|, halved exactly; normwise, scale |q||w|/2.
constexpr double kDerivativeU = 3;
// log: ln|q| 3u + 2u|ln|q||, vector 7u of its length; scale max(1, |log q|).
constexpr double kLogU = 10;
// to_rotation_vector: normalisation 4u, log's vector 7u of a length <= pi/2,
// doubled: 22u; normwise, scale 1.
constexpr double kToRotationVectorU = 24;
// angle_between: directions 10u, doubled by 2 atan2, + atan2's 2u pi/2: 23u.
constexpr double kAngleBetweenU = 24;
double slerp_budget(double t) { return 36 + 11 * std::fabs(t); }             // rotation metric
double propagate_budget(double wdt) { return 16 + 2 * std::fabs(wdt); }      // normwise, scale |q|
double exp_budget(double vnorm) { return 16 + 3 * vnorm; }                   // normwise, scale |exp a|
double from_rotation_vector_budget(double r) { return 16 + 3 * r; }          // rotation metric
// A perturbation E (entries <= e) of a rotation matrix turns its nearest
// rotation by at most ||E||_F / sqrt 2 to first order (the polar factor of
// R + E is R (I + skew(R^T E)), and |omega| = ||[omega x]||_F / sqrt 2 <=
// ||R^T E||_F / sqrt 2). Rounding an exact rotation matrix to doubles (e = u/2,
// ||E||_F <= 1.5u) costs 1.06u: we add 2u.
constexpr double kMatrixRoundingU = 2;
// Round trip through to_matrix: its entries are within 12u (normwise, scale 1),
// so ||E||_F <= 36u and the rotation moves by <= 36u / sqrt 2 = 25.5u: 26u.
constexpr double kToMatrixPropagatedU = 26;

// ---- long-double reference arithmetic ------------------------------------------
struct lq {
    ld w, x, y, z;
};
struct lv {
    ld x, y, z;
};
struct lm {
    ld m[3][3];
};

lq L(const quat& q) { return {q.w, q.x, q.y, q.z}; }
lv L(const vec3& v) { return {v.x, v.y, v.z}; }
lm L(const mat3& a) {
    lm r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j];
    return r;
}
lq mul(const lq& a, const lq& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
lq conj(const lq& a) { return {a.w, -a.x, -a.y, -a.z}; }
lq neg(const lq& a) { return {-a.w, -a.x, -a.y, -a.z}; }
ld dot(const lq& a, const lq& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
ld norm(const lq& a) { return std::sqrt(dot(a, a)); }
ld norm(const lv& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
lq scaled(const lq& a, ld s) { return {a.w * s, a.x * s, a.y * s, a.z * s}; }
lq unit(const lq& a) { return scaled(a, 1 / norm(a)); }
lq canonical(const lq& a) {
    const ld first = a.w != 0 ? a.w : a.x != 0 ? a.x : a.y != 0 ? a.y : a.z;
    return first < 0 ? neg(a) : a;
}
/// [cos(angle/2), sin(angle/2) n/|n|] (eq. 14).
lq axis_angle_q(const lv& n, ld angle) {
    const ld s = std::sin(angle / 2) / norm(n);
    return {std::cos(angle / 2), s * n.x, s * n.y, s * n.z};
}
/// The active matrix of q/|q| (CONVENTIONS.md section 3).
lm matrix(const lq& q) {
    const ld w = q.w, x = q.x, y = q.y, z = q.z, n2 = dot(q, q);
    lm r;
    r.m[0][0] = (w * w + x * x - y * y - z * z) / n2;
    r.m[0][1] = 2 * (x * y - w * z) / n2;
    r.m[0][2] = 2 * (x * z + w * y) / n2;
    r.m[1][0] = 2 * (x * y + w * z) / n2;
    r.m[1][1] = (w * w - x * x + y * y - z * z) / n2;
    r.m[1][2] = 2 * (y * z - w * x) / n2;
    r.m[2][0] = 2 * (x * z - w * y) / n2;
    r.m[2][1] = 2 * (y * z + w * x) / n2;
    r.m[2][2] = (w * w - x * x - y * y + z * z) / n2;
    return r;
}
lm transpose(const lm& a) {
    lm t;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
    return t;
}
lm mul(const lm& a, const lm& b) {
    lm c;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            c.m[i][j] = 0;
            for (int k = 0; k < 3; ++k) c.m[i][j] += a.m[i][k] * b.m[k][j];
        }
    return c;
}
lv mul(const lm& a, const lv& v) {
    return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
            a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
mat3 rounded(const lm& a) {
    mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = static_cast<double>(a.m[i][j]);
    return r;
}
mat3 transpose(const mat3& a) {
    mat3 t;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
    return t;
}
mat3 scaled(const mat3& a, double s) {
    mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = s * a.m[i][j];
    return r;
}
/// ||M^T M - I||_F of a double matrix, in long double (the README's d).
ld orthogonality_defect(const mat3& a) {
    const lm m = L(a), p = mul(transpose(m), m);
    ld s = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const ld e = p.m[i][j] - (i == j ? 1 : 0);
            s += e * e;
        }
    return std::sqrt(s);
}
/// The conventions' slerp, q0 (.) (q0^-1 (.) q1')^t on the shorter arc.
lq slerp_ref(const lq& a, const lq& b, ld t) {
    const lq p = unit(a);
    lq r = unit(b);
    if (dot(p, r) < 0) r = neg(r);
    const lq d = mul(conj(p), r);
    const ld vn = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (vn == 0) return p;
    const ld th = t * std::atan2(vn, d.w), f = std::sin(th) / vn;
    return mul(p, lq{std::cos(th), f * d.x, f * d.y, f * d.z});
}

// ---- metrics (vectors/README.md#metrics) ---------------------------------------
ld ulp_of(ld x) {
    if (x == 0) return 0x1p-1074L;
    return std::ldexp(1.0L, std::max(std::ilogb(x), -1022) - 52);
}
/// |c - x| / ulp(x), ulp with the README's subnormal floor.
double ulps(double c, ld x) {
    if (!std::isfinite(c)) return kInf;
    return static_cast<double>(std::fabs(c - x) / ulp_of(x));
}
/// Relative error in units of u (x != 0).
double rel_u(double c, ld x) {
    if (!std::isfinite(c)) return kInf;
    return static_cast<double>(std::fabs(c - x) / std::fabs(x) / u);
}
bool finite(const quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double normwise_u(const quat& c, const lq& x, ld scale) {
    if (!finite(c)) return kInf;
    const ld e = std::max({std::fabs(c.w - x.w), std::fabs(c.x - x.x), std::fabs(c.y - x.y), std::fabs(c.z - x.z)});
    return static_cast<double>(e / (u * scale));
}
double normwise_u(const vec3& c, const lv& x, ld scale) {
    if (!finite(c)) return kInf;
    const ld e = std::max({std::fabs(c.x - x.x), std::fabs(c.y - x.y), std::fabs(c.z - x.z)});
    return static_cast<double>(e / (u * scale));
}
double normwise_u(const mat3& c, const lm& x, ld scale) {
    ld e = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            if (!std::isfinite(c.m[i][j])) return kInf;
            e = std::max(e, std::fabs(c.m[i][j] - x.m[i][j]));
        }
    return static_cast<double>(e / (u * scale));
}
/// max(angle(c, x), | |c| - 1 |) / u, angle = 2 atan2(|vec(x* c)|, |scalar(x* c)|)
/// (double cover folded); x need not be unit.
double rotation_u(const quat& c, const lq& x) {
    if (!finite(c)) return kInf;
    const lq d = mul(conj(unit(x)), L(c));
    const ld angle = 2 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::fabs(d.w));
    return static_cast<double>(std::max(angle, std::fabs(norm(L(c)) - 1)) / u);
}
bool is_canonical(const quat& q) {
    const double first = q.w != 0 ? q.w : q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
    return first > 0;
}

std::string str(const quat& q) {
    char b[160];
    std::snprintf(b, sizeof b, "(%a, %a, %a, %a)", q.w, q.x, q.y, q.z);
    return b;
}
std::string str(const vec3& v) {
    char b[120];
    std::snprintf(b, sizeof b, "(%a, %a, %a)", v.x, v.y, v.z);
    return b;
}

/// The operation refuses with quatref::fast::invalid_input whose message starts
/// with "<op>:".
template <class F>
::testing::AssertionResult refuses(F&& f, const std::string& op) {
    try {
        (void)f();
    } catch (const fq::invalid_input& e) {
        const std::string m = e.what();
        if (m.rfind(op + ":", 0) == 0) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "invalid_input thrown, but its message \"" << m
                                             << "\" does not start with \"" << op << ":\"";
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "threw another exception: " << e.what();
    }
    return ::testing::AssertionFailure() << "did not throw (" << op << ")";
}
/// Refuses with invalid_input, whatever the message.
template <class F>
::testing::AssertionResult refuses_any(F&& f) {
    try {
        (void)f();
    } catch (const fq::invalid_input&) {
        return ::testing::AssertionSuccess();
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "threw another exception: " << e.what();
    }
    return ::testing::AssertionFailure() << "did not throw";
}

// ---- SplitMix64 ------------------------------------------------------------------
struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() { return quatref::ref::splitmix64_next(state); }
    /// Uniform in [-1, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1p-52 - 1; }
    /// Uniform in the unit 4-ball minus a small core (rejection): a non-unit q
    /// whose direction is uniform.
    quat in_ball() {
        for (;;) {
            const quat q{uniform(), uniform(), uniform(), uniform()};
            const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
            if (n2 <= 1 && n2 >= 1e-4) return q;
        }
    }
    quat rotation() { return fq::normalize(in_ball()); }
    vec3 vector() { return {uniform(), uniform(), uniform()}; }
};

quat ldexp(const quat& q, int e) {
    return {std::ldexp(q.w, e), std::ldexp(q.x, e), std::ldexp(q.y, e), std::ldexp(q.z, e)};
}

const quat kIdentity{1, 0, 0, 0};

// ================================================================================
// Polynomial operations: exact on small integers, NaN propagates, no throw.
// ================================================================================

TEST(Polynomial, HamiltonUnitTableIsExact) {
    // i j = k, j i = -k, j k = i, k j = -i, k i = j, i k = -j, i^2 = j^2 = k^2 = -1
    // (eq. 2); every component is a sum of products of 0 and +-1: exact.
    const quat one{1, 0, 0, 0}, i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
    struct Row {
        quat a, b, expected;
        const char* name;
    };
    const Row rows[] = {
        {i, j, k, "ij = k"},         {j, i, {0, 0, 0, -1}, "ji = -k"}, {j, k, i, "jk = i"},
        {k, j, {0, -1, 0, 0}, "kj = -i"}, {k, i, j, "ki = j"},         {i, k, {0, 0, -1, 0}, "ik = -j"},
        {i, i, {-1, 0, 0, 0}, "ii = -1"}, {j, j, {-1, 0, 0, 0}, "jj = -1"}, {k, k, {-1, 0, 0, 0}, "kk = -1"},
        {one, k, k, "1k = k"},       {k, one, k, "k1 = k"},
    };
    for (const Row& r : rows) {
        const quat p = fq::product(r.a, r.b);
        EXPECT_EQ(p.w, r.expected.w) << r.name;
        EXPECT_EQ(p.x, r.expected.x) << r.name;
        EXPECT_EQ(p.y, r.expected.y) << r.name;
        EXPECT_EQ(p.z, r.expected.z) << r.name;
    }
    // ijk = -1.
    const quat ijk = fq::product(fq::product(i, j), k);
    EXPECT_EQ(ijk.w, -1);
    EXPECT_EQ(ijk.x, 0);
    EXPECT_EQ(ijk.y, 0);
    EXPECT_EQ(ijk.z, 0);
}

TEST(Polynomial, SmallIntegerProductsAreExact) {
    // a = (1, 2, 3, 4), b = (5, 6, 7, 8), by hand from eq. 5:
    //   w = 5 - 12 - 21 - 32 = -60, va x vb = (2,3,4) x (6,7,8) = (-4, 8, -4),
    //   a0 vb + b0 va = (16, 22, 28), so a b = (-60, 12, 30, 24) and
    //   b a = (-60, 20, 14, 32). Integers below 2^53: exact.
    const quat a{1, 2, 3, 4}, b{5, 6, 7, 8};
    const quat ab = fq::product(a, b), ba = fq::product(b, a), sab = fq::shuster_product(a, b);
    EXPECT_EQ(ab.w, -60);
    EXPECT_EQ(ab.x, 12);
    EXPECT_EQ(ab.y, 30);
    EXPECT_EQ(ab.z, 24);
    EXPECT_EQ(ba.w, -60);
    EXPECT_EQ(ba.x, 20);
    EXPECT_EQ(ba.y, 14);
    EXPECT_EQ(ba.z, 32);
    // Shuster's product (eq. 6) is b (.) a.
    EXPECT_EQ(sab.w, -60);
    EXPECT_EQ(sab.x, 20);
    EXPECT_EQ(sab.y, 14);
    EXPECT_EQ(sab.z, 32);
    // a (.) b - a (x) b = [0, 2 va x vb] = (0, -8, 16, -8).
    const quat diff = fq::subtract(ab, sab);
    EXPECT_EQ(diff.w, 0);
    EXPECT_EQ(diff.x, -8);
    EXPECT_EQ(diff.y, 16);
    EXPECT_EQ(diff.z, -8);
}

TEST(Polynomial, ShusterProductIsReversedHamiltonProductBitwise) {
    // a (x) b = b (.) a holds bitwise (CONVENTIONS.md section 2: every rounded
    // operation has an identical counterpart).
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 1000; ++n) {
        const quat a = ldexp(rng.in_ball(), static_cast<int>(rng.next() % 64) - 32), b = rng.in_ball();
        const quat s = fq::shuster_product(a, b), p = fq::product(b, a);
        ASSERT_EQ(s.w, p.w) << str(a) << " " << str(b);
        ASSERT_EQ(s.x, p.x) << str(a) << " " << str(b);
        ASSERT_EQ(s.y, p.y) << str(a) << " " << str(b);
        ASSERT_EQ(s.z, p.z) << str(a) << " " << str(b);
    }
}

TEST(Polynomial, LinearOperationsAreExactOrCorrectlyRounded) {
    const quat a{1, 2, 3, 4}, b{5, 6, 7, 8};
    const quat s = fq::add(a, b), d = fq::subtract(a, b), c = fq::scale(-2.5, a), k = fq::conjugate({1, -2, 3, -4});
    // Small integers and halves: exact.
    EXPECT_EQ(s.w, 6);
    EXPECT_EQ(s.x, 8);
    EXPECT_EQ(s.y, 10);
    EXPECT_EQ(s.z, 12);
    EXPECT_EQ(d.w, -4);
    EXPECT_EQ(d.x, -4);
    EXPECT_EQ(d.y, -4);
    EXPECT_EQ(d.z, -4);
    EXPECT_EQ(c.w, -2.5);
    EXPECT_EQ(c.x, -5);
    EXPECT_EQ(c.y, -7.5);
    EXPECT_EQ(c.z, -10);
    // conjugate: budget 0 (negation is exact).
    EXPECT_EQ(k.w, 1);
    EXPECT_EQ(k.x, 2);
    EXPECT_EQ(k.y, -3);
    EXPECT_EQ(k.z, 4);
    // One rounding per component: within 0.5 ulp (README add/subtract/scale).
    // 3 * fl(0.1) and fl(0.1) + fl(0.2) are exact in long double (55 bits).
    const quat t = fq::scale(3, {0.1, -0.1, 0.7, 1e300});
    EXPECT_LE(ulps(t.w, 3 * static_cast<ld>(0.1)), 0.5);
    EXPECT_LE(ulps(t.x, -3 * static_cast<ld>(0.1)), 0.5);
    EXPECT_LE(ulps(t.y, 3 * static_cast<ld>(0.7)), 0.5);
    EXPECT_LE(ulps(t.z, 3 * static_cast<ld>(1e300)), 0.5);
    const quat p = fq::add({0.1, 1, 1e-320, -1e308}, {0.2, 0x1p-53, 3e-320, -1e308});
    EXPECT_LE(ulps(p.w, static_cast<ld>(0.1) + static_cast<ld>(0.2)), 0.5);
    EXPECT_EQ(p.x, 1);  // 1 + 2^-53 is a tie: rounds to the even 1
    EXPECT_LE(ulps(p.y, static_cast<ld>(1e-320) + static_cast<ld>(3e-320)), 0.5);  // subnormal: exact
    EXPECT_EQ(p.z, -kInf);  // -2e308 is beyond -DBL_MAX by more than half an ulp: rounds to -inf
}

TEST(Polynomial, NormsOfSmallIntegersAreExact) {
    // Squares and sums of small integers are exact; sqrt(25) = 5, sqrt(4) = 2
    // are exact (sqrt is correctly rounded).
    EXPECT_EQ(fq::squared_norm({1, 2, 3, 4}), 30);
    EXPECT_EQ(fq::squared_norm({-1, -2, -3, -4}), 30);
    EXPECT_EQ(fq::norm({1, 2, 2, 4}), 5);
    EXPECT_EQ(fq::norm({0, 0, -3, 4}), 5);
    EXPECT_EQ(fq::norm({1, 1, 1, 1}), 2);
    EXPECT_EQ(fq::norm({0, 0, 0, 0}), 0);
    EXPECT_EQ(fq::squared_norm({0, 0, 0, 0}), 0);
    EXPECT_EQ(fq::squared_norm({0.5, 0.5, 0.5, 0.5}), 1);
}

TEST(Polynomial, DerivativeOfSmallIntegersIsExact) {
    // q' = 1/2 q (.) [0, w] (eq. 24): by hand.
    const quat d1 = fq::derivative({1, 0, 0, 0}, {2, 4, 6});  // 1/2 (0, 2, 4, 6)
    EXPECT_EQ(d1.w, 0);
    EXPECT_EQ(d1.x, 1);
    EXPECT_EQ(d1.y, 2);
    EXPECT_EQ(d1.z, 3);
    const quat d2 = fq::derivative({0, 1, 0, 0}, {0, 2, 0});  // 1/2 i (2 j) = k
    EXPECT_EQ(d2.w, 0);
    EXPECT_EQ(d2.x, 0);
    EXPECT_EQ(d2.y, 0);
    EXPECT_EQ(d2.z, 1);
    // (1,2,3,4) (.) (0,1,1,1) = (-9, 0, 3, 0): w = -2-3-4, x = 1+3-4, y = 1-2+4, z = 1+2-3.
    const quat d3 = fq::derivative({1, 2, 3, 4}, {1, 1, 1});
    EXPECT_EQ(d3.w, -4.5);
    EXPECT_EQ(d3.x, 0);
    EXPECT_EQ(d3.y, 1.5);
    EXPECT_EQ(d3.z, 0);
    // A random case against the budget: 3u normwise, scale |q||w|/2.
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 200; ++n) {
        const quat q = rng.in_ball();
        const vec3 w = rng.vector();
        const quat d = fq::derivative(q, w);
        const lq x = scaled(mul(L(q), lq{0, w.x, w.y, w.z}), 0.5L);
        EXPECT_LE(normwise_u(d, x, norm(L(q)) * norm(L(w)) / 2), kDerivativeU) << str(q);
    }
}

TEST(Polynomial, NaNAndInfinityPropagateWithoutThrowing) {
    const quat qn{kNaN, 0, 0, 0}, q1{1, 2, 3, 4};
    auto all_nan = [](const quat& q) {
        return std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z);
    };
    EXPECT_NO_THROW({
        const quat a = fq::add(qn, q1);
        EXPECT_TRUE(std::isnan(a.w));
        EXPECT_EQ(a.x, 2);
    });
    EXPECT_NO_THROW(EXPECT_TRUE(std::isnan(fq::subtract(q1, qn).w)));
    EXPECT_NO_THROW(EXPECT_TRUE(all_nan(fq::scale(kNaN, q1))));
    EXPECT_NO_THROW(EXPECT_TRUE(std::isnan(fq::conjugate(qn).w)));
    // a.w occurs in every component of a (.) b and of b (x) a: all NaN.
    EXPECT_NO_THROW(EXPECT_TRUE(all_nan(fq::product(qn, q1))));
    EXPECT_NO_THROW(EXPECT_TRUE(all_nan(fq::shuster_product(q1, qn))));
    EXPECT_NO_THROW(EXPECT_TRUE(std::isnan(fq::squared_norm(qn))));
    EXPECT_NO_THROW(EXPECT_TRUE(std::isnan(fq::norm({1, kNaN, 0, 0}))));
    EXPECT_NO_THROW(EXPECT_EQ(fq::norm({-kInf, 1, 0, 0}), kInf));
    EXPECT_NO_THROW(EXPECT_EQ(fq::squared_norm({0, 0, kInf, 0}), kInf));
    // derivative: b.x, b.y, b.z each occur in every component of q (.) [0, w].
    EXPECT_NO_THROW(EXPECT_TRUE(all_nan(fq::derivative(q1, {kNaN, 0, 0}))));
    EXPECT_NO_THROW(EXPECT_TRUE(std::isnan(fq::derivative(qn, {1, 0, 0}).x)));
}

// ================================================================================
// Norms, normalize, inverse at extreme magnitudes.
// ================================================================================

TEST(Norm, ExactWhenTheScaledSumOfSquaresIsExact) {
    // Scaling by a power of two is exact, 3^2 + 4^2 = 25 and sqrt(25) = 5 are
    // exact, so these are exact (0 ulp); the unscaled sums overflow to inf or
    // underflow to 0.
    EXPECT_EQ(fq::norm({0x1.8p1001, 0x1p1002, 0, 0}), 0x1.4p1002);           // 5 2^1000
    EXPECT_EQ(fq::norm({0, 0x1.8p-1059, 0x1p-1058, 0}), 0x1.4p-1058);        // 5 2^-1060
    EXPECT_EQ(fq::norm({0, 3 * kDenormMin, 4 * kDenormMin, 0}), 5 * kDenormMin);
    EXPECT_EQ(fq::norm({-kDenormMin, 0, 0, 0}), kDenormMin);
    // 2^1024 is beyond DBL_MAX + ulp/2 (= 2^1024 - 2^970): the rounded norm is +inf.
    EXPECT_EQ(fq::norm({0x1p1023, 0x1p1023, 0x1p1023, 0x1p1023}), kInf);
    EXPECT_EQ(fq::norm({0x1p1022, 0x1p1022, 0x1p1022, 0x1p1022}), 0x1p1023);
    EXPECT_EQ(fq::norm({0x1p-1000, 1, 0, 0}), 1);  // sqrt(1 + 2^-2000) rounds to 1
}

TEST(Norm, DecimalHugeAndTinyWithinTheirDerivedBound) {
    // Two non-zero components: two squares (u/2 each), one sum (u/2), sqrt
    // (halves: u/2, plus its own u/2): relative error <= u, and a relative
    // error u is below 1 ulp. So 1 ulp against the exact norm of the inputs.
    // (A subnormal result adds the last rounding, 0.5 ulp, to a relative error
    // that is then far below an ulp: still <= 1 ulp.)
    const quat cases[] = {{3e300, 4e300, 0, 0}, {1e308, 1e308, 0, 0}, {0, 0, 3e-300, -4e-300},
                          {0, 1e-310, 0, 2e-310}, {1e-160, 0, 0, 1e-160}};
    for (const quat& q : cases) {
        EXPECT_LE(ulps(fq::norm(q), norm(L(q))), 1) << str(q);
    }
    // And against the decimal 5e300: the inputs are within u/2 of 3e300, 4e300,
    // which moves the exact norm by <= u/2 relative (< 0.5 ulp), and 5e300 is
    // within 0.5 ulp of fl(5e300): 1 + 0.5 + 0.5 = 2 ulp.
    EXPECT_LE(ulps(fq::norm({3e300, 4e300, 0, 0}), static_cast<ld>(5e300)), 2);
    // Four components: the README budget, 3 ulp.
    const quat four[] = {{8e307, -8e307, 8e307, 8e307}, {1e-160, 2e-160, -3e-160, 4e-160},
                         {1e-320, 2e-320, 3e-320, 4e-320}, {1e154, 1e-154, 1e154, 1e-300}};
    for (const quat& q : four) EXPECT_LE(ulps(fq::norm(q), norm(L(q))), kNormUlp) << str(q);
}

TEST(SquaredNorm, ExtremeMagnitudes) {
    // Exact: scaled squares and sum exact, 25 * 2^1016 and 25 * 2^-1040 representable.
    EXPECT_EQ(fq::squared_norm({0x1.8p509, 0x1p510, 0, 0}), 25 * 0x1p1016);
    EXPECT_EQ(fq::squared_norm({0, 0x1.8p-519, 0, 0x1p-518}), 25 * 0x1p-1040);
    // Budget 4 ulp (ulp floored at 2^-1074 for subnormal results).
    const quat cases[] = {{1e150, -2e150, 3e150, 4e150}, {1e-160, 1e-160, 1e-160, 1e-160}, {3e-170, 0, 0, 1e-160},
                          {1e-100, 1e-200, 1e-300, 0}};
    for (const quat& q : cases) EXPECT_LE(ulps(fq::squared_norm(q), dot(L(q), L(q))), kSquaredNormUlp) << str(q);
    // 2e308 exceeds DBL_MAX by more than half an ulp: the rounded value is +inf.
    EXPECT_EQ(fq::squared_norm({1e154, 1e154, 0, 0}), kInf);
    // 1e-400 is below half the least subnormal: the rounded value is 0.
    EXPECT_EQ(fq::squared_norm({1e-200, 0, 0, 0}), 0);
}

TEST(Normalize, ExtremeMagnitudes) {
    // (0, 3 2^-1060, 4 2^-1060, 0) -> (0, 0.6, 0.8, 0): budget 4 ulp; here the
    // scaled squares, their sum and sqrt (0.75^2 + 1 = 1.5625 = 1.25^2) are
    // exact, so only the division rounds: 0.5 ulp (0.6L and 0.8L are within
    // 2^-64 relative, 0.001 ulp, of 3/5 and 4/5, which are not midpoints).
    {
        const quat n = fq::normalize({0, 3 * 0x1p-1060, 4 * 0x1p-1060, 0});
        EXPECT_EQ(n.w, 0);
        EXPECT_LE(ulps(n.x, 0.6L), 0.5);
        EXPECT_LE(ulps(n.y, 0.8L), 0.5);
        EXPECT_EQ(n.z, 0);
    }
    const quat cases[] = {{3e300, 4e300, 0, 0},         {1e308, 1e308, 1e308, 1e308},  {-1e308, 0, 1e-308, 1e300},
                          {0, 3 * kDenormMin, 0, -4 * kDenormMin}, {1e-320, 0, 0, 0},  {1e-160, -1e-170, 2e-160, 0},
                          {0x1p-1000, 1, 0, 0},         {-1, 0, 0x1p1000, 0},          {5e-324, 5e-324, 5e-324, 5e-324}};
    for (const quat& q : cases) {
        const quat n = fq::normalize(q);
        const lq x = unit(L(q));
        EXPECT_LE(ulps(n.w, x.w), kNormalizeUlp) << str(q);
        EXPECT_LE(ulps(n.x, x.x), kNormalizeUlp) << str(q);
        EXPECT_LE(ulps(n.y, x.y), kNormalizeUlp) << str(q);
        EXPECT_LE(ulps(n.z, x.z), kNormalizeUlp) << str(q);
    }
    // A component 2^-1000 below the largest keeps its sign (and value, 4 ulp).
    EXPECT_LT(fq::normalize({-0x1p-1000, 1, 0, 0}).w, 0);
    EXPECT_LT(fq::normalize({-1, 0, 0x1p1000, 0}).w, 0);
}

TEST(Inverse, ExtremeMagnitudes) {
    // q^-1 = q* / |q|^2. (3, 4) 2^-540 -> (3, -4) 2^540 / 25; the unscaled
    // |q|^2 = 25 2^-1080 underflows to 0. Budget 5 ulp (floored at 2^-1074:
    // the last case is subnormal, 1 / (4 fl(1e308)) = 2.5e-309).
    const quat cases[] = {{0x1.8p-539, 0x1p-538, 0, 0}, {3e300, 4e300, 0, 0},   {1e308, 1e308, 1e308, 1e308},
                          {1e-160, -2e-160, 0, 2e-160}, {1e-300, 0, 1e-305, 0}, {2, 0, 0, 0}};
    for (const quat& q : cases) {
        const quat r = fq::inverse(q);
        const lq x = scaled(conj(L(q)), 1 / dot(L(q), L(q)));
        EXPECT_LE(ulps(r.w, x.w), kInverseUlp) << str(q);
        EXPECT_LE(ulps(r.x, x.x), kInverseUlp) << str(q);
        EXPECT_LE(ulps(r.y, x.y), kInverseUlp) << str(q);
        EXPECT_LE(ulps(r.z, x.z), kInverseUlp) << str(q);
    }
    // Exact: (0, 0, 2^-1000, 0)^-1 = (0, 0, -2^1000, 0).
    const quat e = fq::inverse({0, 0, 0x1p-1000, 0});
    EXPECT_EQ(e.w, 0);
    EXPECT_EQ(e.x, 0);
    EXPECT_EQ(e.y, -0x1p1000);
    EXPECT_EQ(e.z, 0);
}

// ================================================================================
// Axis-angle.
// ================================================================================

TEST(FromAxisAngle, HugeTinyAndSubnormalAxes) {
    // The axis is any non-zero vector; |n| of these overflows or underflows
    // unless scaled. Budget 10u, rotation metric.
    struct Case {
        vec3 axis;
        double angle;
    };
    const Case cases[] = {
        {{0, 0x1.8p1001, 0x1p1002}, 1.0},          {{1e308, 1e308, 1e308}, 2.0},
        {{-1e308, 0, 1e300}, -3.0},                {{0, 3 * kDenormMin, 4 * kDenormMin}, 1.0},
        {{kDenormMin, 0, 0}, 1.5707963267948966},  {{1e-200, -1e-200, 1e-200}, -0.5},
        {{1e-310, 2e-320, 0}, 3.0},                {{1e300, 1e-300, 0}, 1.0},
    };
    for (const Case& c : cases) {
        const quat q = fq::from_axis_angle(c.axis, c.angle);
        EXPECT_LE(rotation_u(q, axis_angle_q(L(c.axis), c.angle)), kFromAxisAngleU) << str(c.axis) << " " << c.angle;
    }
}

TEST(FromAxisAngle, SmallAngleLimits) {
    // Angle 0: [cos 0, sin 0 n] = (1, 0, 0, 0): sin 0 = 0 and cos 0 = 1 exactly.
    for (const vec3& n : {vec3{1, 0, 0}, vec3{1e-300, 2, -3}, vec3{0, 0, kDenormMin}}) {
        const quat q = fq::from_axis_angle(n, 0);
        EXPECT_EQ(q.w, 1);
        EXPECT_EQ(q.x, 0);
        EXPECT_EQ(q.y, 0);
        EXPECT_EQ(q.z, 0);
    }
    // Tiny angles: the result is ~ [1, a/2 n] with the vector part relatively
    // accurate. w = cos(a/2) rounds to 1 (1 ulp: the C library's cos).
    // Vector part, README derivation made relative: sin(a/2)/|n| 5.5u, the
    // product by n_i 0.5u: 6u relative, <= 6 ulp.
    struct Case {
        vec3 axis;
        double angle;
    };
    const Case cases[] = {
        {{1, 0, 0}, 1e-20},   {{1, 0, 0}, 1e-200},    {{0, 1, 0}, -1e-20},    {{1, 2, 2}, 1e-20},
        {{1, 2, 2}, 1e-200},  {{1e-200, 2e-200, -2e-200}, 1e-200}, {{1e300, 1e300, 0}, 3e-300}, {{0, 0, 5}, 1e-300},
    };
    for (const Case& c : cases) {
        const quat q = fq::from_axis_angle(c.axis, c.angle);
        const lq x = axis_angle_q(L(c.axis), c.angle);
        EXPECT_LE(ulps(q.w, x.w), 1) << str(c.axis) << " " << c.angle;
        const double comps[] = {q.x, q.y, q.z};
        const ld xs[] = {x.x, x.y, x.z};
        for (int i = 0; i < 3; ++i) {
            if (xs[i] == 0) {
                EXPECT_EQ(comps[i], 0);
            } else {
                EXPECT_LE(rel_u(comps[i], xs[i]), 6) << str(c.axis) << " " << c.angle << " component " << i + 1;
            }
        }
    }
}

// For small angles: angle = 2 atan2(|v|, |w|): atan2 2u relative (1 ulp) plus
// |v|'s 1.25u (d atan(r)/dr = 1 near 0 carries it 1:1); doubling is exact.
constexpr double kSmallAngleRelU = 3.25;

TEST(ToAxisAngle, SmallAnglesAreRelativelyAccurate) {
    // acos(w) would give 0 for all of these (w rounds to 1).
    const quat cases[] = {{1, 1e-20, 0, 0},      {1, 1e-20, 2e-20, 2e-20}, {1, 0, 1e-200, 0},  {5, 1e-20, 0, 0},
                          {1, 1e-170, 0, 1e-170}, {1e300, 0, 0, 1e280},     {1e-300, 1e-320, 0, 0}};
    for (const quat& q : cases) {
        const fq::axis_angle aa = fq::to_axis_angle(q);
        const lv v{q.x, q.y, q.z};
        const ld angle = 2 * std::atan2(norm(v), static_cast<ld>(q.w));
        EXPECT_LE(rel_u(aa.angle, angle), kSmallAngleRelU) << str(q);
        const ld n = norm(v);
        EXPECT_LE(normwise_u(aa.axis, {v.x / n, v.y / n, v.z / n}, 1), kToAxisAngleU) << str(q);
    }
    // [1, 1e-20, 0, 0]: axis (1, 0, 0) exactly, angle 2e-20 (2 atan(1e-20) =
    // 2e-20 (1 - 3e-41)).
    const fq::axis_angle a = fq::to_axis_angle({1, 1e-20, 0, 0});
    EXPECT_EQ(a.axis.x, 1);
    EXPECT_EQ(a.axis.y, 0);
    EXPECT_EQ(a.axis.z, 0);
    EXPECT_LE(rel_u(a.angle, 2 * static_cast<ld>(1e-20)), kSmallAngleRelU);
    // The canonical sign: [-1, 1e-20, 0, 0] is [1, -1e-20, 0, 0]: axis -x.
    const fq::axis_angle b = fq::to_axis_angle({-1, 1e-20, 0, 0});
    EXPECT_EQ(b.axis.x, -1);
    EXPECT_LE(rel_u(b.angle, 2 * static_cast<ld>(1e-20)), kSmallAngleRelU);
    // A subnormal angle: 2 atan(5 2^-1074) = 10 2^-1074; atan2's 1 ulp doubles
    // to 2 subnormal ulps (the spacing is constant there), plus rounding: 3 ulp.
    const fq::axis_angle c = fq::to_axis_angle({1, 3 * kDenormMin, 4 * kDenormMin, 0});
    EXPECT_LE(ulps(c.angle, 10 * static_cast<ld>(kDenormMin)), 3);
    EXPECT_LE(normwise_u(c.axis, {0.6L, 0.8L, 0}, 1), kToAxisAngleU);
}

TEST(ToAxisAngle, ZeroAngleGivesAxisX) {
    // v = 0: angle 0 exactly (atan2(0, w > 0) = +0), axis defined as (1, 0, 0).
    for (const quat& q : {quat{1, 0, 0, 0}, quat{-3, 0, 0, 0}, quat{kDenormMin, 0, 0, 0}, quat{1e308, 0, -0.0, 0}}) {
        const fq::axis_angle a = fq::to_axis_angle(q);
        EXPECT_EQ(a.angle, 0) << str(q);
        EXPECT_EQ(a.axis.x, 1) << str(q);
        EXPECT_EQ(a.axis.y, 0) << str(q);
        EXPECT_EQ(a.axis.z, 0) << str(q);
    }
}

TEST(ToAxisAngle, NearAndExactlyPiWithCanonicalAxis) {
    // Budget 12u normwise (scale 1) on axis and angle; the axis is that of the
    // canonical q, checked by its sign against the hand-derived value.
    struct Case {
        quat q;
        lv axis;
    };
    const Case cases[] = {
        {{1e-17, 1, 0, 0}, {1, 0, 0}},        // pi - 2e-17
        {{-1e-17, 0, 0, 1}, {0, 0, -1}},      // canonical: (1e-17, 0, 0, -1)
        {{0, 0, 1, 0}, {0, 1, 0}},            // exactly pi
        {{0, 0, -1, 0}, {0, 1, 0}},           // w = 0: first non-zero made positive
        {{-0.0, -3, 4, 0}, {0.6L, -0.8L, 0}}, // -0 is zero: x decides
        {{0, 0, -3, -4}, {0, 0.6L, 0.8L}},
        {{0, 0, 0, -2}, {0, 0, 1}},
        {{0, -1e-300, 0, 1e300}, {1e-600L, 0, -1}},  // x is non-zero and decides: negated
    };
    for (const Case& c : cases) {
        const fq::axis_angle a = fq::to_axis_angle(c.q);
        const ld angle = 2 * std::atan2(norm(lv{c.q.x, c.q.y, c.q.z}), std::fabs(static_cast<ld>(c.q.w)));
        EXPECT_LE(normwise_u(a.axis, c.axis, 1), kToAxisAngleU) << str(c.q) << " axis " << str(a.axis);
        EXPECT_LE(std::fabs(a.angle - angle) / u, kToAxisAngleU) << str(c.q);
    }
}

TEST(ToAxisAngle, TinyScalarPartKeepsItsSign) {
    // w 2^-1000 (or more) below the largest component still decides the
    // canonical sign: q = (-2^-1000, 0, 1, 0) is canonically (2^-1000, 0, -1, 0),
    // axis (0, -1, 0), angle pi - 2^-999; with w > 0 the axis is (0, 1, 0).
    struct Case {
        quat q;
        double axis_y;
    };
    const Case cases[] = {
        {{-0x1p-1000, 0, 1, 0}, -1},   {{0x1p-1000, 0, 1, 0}, 1},        {{-1, 0, 0x1p1000, 0}, -1},
        {{-kDenormMin, 0, 0x1p-74, 0}, -1}, {{-kDenormMin, 0, 0x1p1000, 0}, -1},  // 2^-2074 below
        {{kDenormMin, 0, -0x1p1000, 0}, -1},
    };
    for (const Case& c : cases) {
        const fq::axis_angle a = fq::to_axis_angle(c.q);
        EXPECT_EQ(a.axis.y, c.axis_y) << str(c.q);
        EXPECT_EQ(a.axis.x, 0) << str(c.q);
        EXPECT_LE(std::fabs(a.angle - kPi) / u, kToAxisAngleU) << str(c.q);
        const vec3 r = fq::to_rotation_vector(c.q);
        EXPECT_LE(normwise_u(r, {0, c.axis_y * kPi, 0}, 1), kToRotationVectorU) << str(c.q);
    }
}

TEST(ToAxisAngle, ExtremeMagnitudes) {
    // q/|q| read as the rotation; budget 12u normwise, scale 1.
    const quat cases[] = {{0x1.8p1001, 0, 0, 0x1p1002},   {1e-300, 1e-300, 0, 0},           {0, 3 * kDenormMin, 4 * kDenormMin, 0},
                          {1e308, -1e308, 1e308, 1e308},  {-1e-310, 2e-310, 0, -3e-310},    {3e300, 1e-300, 0, 4e300}};
    for (const quat& q : cases) {
        const fq::axis_angle a = fq::to_axis_angle(q);
        const lq c = canonical(L(q));
        const lv v{c.x, c.y, c.z};
        const ld n = norm(v);
        EXPECT_LE(normwise_u(a.axis, {v.x / n, v.y / n, v.z / n}, 1), kToAxisAngleU) << str(q);
        EXPECT_LE(std::fabs(a.angle - 2 * std::atan2(n, c.w)) / u, kToAxisAngleU) << str(q);
    }
    // By hand: (3, 0, 0, 4) 2^1000 is the turn by 2 atan2(4, 3) about +z.
    const fq::axis_angle h = fq::to_axis_angle({0x1.8p1001, 0, 0, 0x1p1002});
    EXPECT_EQ(h.axis.z, 1);
    EXPECT_LE(std::fabs(h.angle - 2 * std::atan2(4.0L, 3.0L)) / u, kToAxisAngleU);
}

// ================================================================================
// Rotation vectors, exp, log.
// ================================================================================

TEST(ToRotationVector, SmallAnglesAreRelativelyAccurate) {
    // r = 2 atan2(|v|, w) v/|v| of canonical(q/|q|). Relative bound, from the
    // README's derivation: normalisation 4u + log's vector part 7u relative
    // (doubling exact): 11u.
    struct Case {
        quat q;
        lv r;
    };
    const ld a20 = 2 * std::atan(static_cast<ld>(1e-20)), a200 = 2 * std::atan(static_cast<ld>(1e-200));
    const Case cases[] = {
        {{1, 1e-20, 0, 0}, {a20, 0, 0}},
        {{-1, 1e-20, 0, 0}, {-a20, 0, 0}},  // canonical (1, -1e-20, 0, 0)
        {{1, 0, 1e-200, 0}, {0, a200, 0}},
        {{-1, 0, 0, -1e-200}, {0, 0, a200}},
    };
    for (const Case& c : cases) {
        const vec3 r = fq::to_rotation_vector(c.q);
        const double comps[] = {r.x, r.y, r.z};
        const ld xs[] = {c.r.x, c.r.y, c.r.z};
        for (int i = 0; i < 3; ++i) {
            if (xs[i] == 0) {
                EXPECT_EQ(comps[i], 0) << str(c.q);
            } else {
                EXPECT_LE(rel_u(comps[i], xs[i]), 11) << str(c.q) << " component " << i;
            }
        }
    }
    // The identity: r = 0 exactly (atan2(0, 1) = +0).
    const vec3 z = fq::to_rotation_vector({2, 0, 0, 0});
    EXPECT_EQ(z.x, 0);
    EXPECT_EQ(z.y, 0);
    EXPECT_EQ(z.z, 0);
}

TEST(ToRotationVector, NearPiAndExtremeMagnitudes) {
    // Budget 24u normwise, scale 1, against 2 atan2(|v|, w) v/|v| of canonical(q).
    const quat cases[] = {{0, 0, -1, 0},     {0, -0.6, 0, 0.8},          {1e-17, 0, 1, 0},   {-1e-17, 0, 1, 0},
                          {0x1.8p1001, 0x1p1002, 0, 0}, {0, 3 * kDenormMin, 0, 4 * kDenormMin}, {1e-300, 0, 0, -1e-300},
                          {1e308, 1e308, -1e308, 1e308}};
    for (const quat& q : cases) {
        const vec3 r = fq::to_rotation_vector(q);
        const lq c = canonical(L(q));
        const lv v{c.x, c.y, c.z};
        const ld n = norm(v), a = 2 * std::atan2(n, c.w);
        EXPECT_LE(normwise_u(r, {a * v.x / n, a * v.y / n, a * v.z / n}, 1), kToRotationVectorU) << str(q) << " " << str(r);
    }
    // By hand: (0, 0, -1, 0) is the half turn about +y (canonical sign): (0, pi, 0).
    const vec3 h = fq::to_rotation_vector({0, 0, -1, 0});
    EXPECT_LE(normwise_u(h, {0, kPi, 0}, 1), kToRotationVectorU);
}

TEST(FromRotationVector, SmallAngleLimits) {
    // exp([0, r/2]) ~ [1, r/2]: relative bound for the vector part, README's
    // exp derivation without e^w: sin(h)/h 2u + 1u (its division), the two
    // products 1u: 4u. w = cos(|r|/2) rounds to 1: 1 ulp.
    const vec3 cases[] = {{1e-20, 0, 0}, {1e-200, 2e-200, -2e-200}, {0, 0, -1e-300}, {3e-20, 4e-20, 0}};
    for (const vec3& r : cases) {
        const quat q = fq::from_rotation_vector(r);
        const lq x = axis_angle_q(L(r), norm(L(r)));
        EXPECT_LE(ulps(q.w, x.w), 1) << str(r);
        const double comps[] = {q.x, q.y, q.z};
        const ld xs[] = {x.x, x.y, x.z};
        for (int i = 0; i < 3; ++i) {
            if (xs[i] == 0) {
                EXPECT_EQ(comps[i], 0) << str(r);
            } else {
                EXPECT_LE(rel_u(comps[i], xs[i]), 4) << str(r) << " component " << i;
            }
        }
    }
    // r = 0: exactly the identity, no 0/0.
    const quat one = fq::from_rotation_vector({0, 0, 0});
    EXPECT_EQ(one.w, 1);
    EXPECT_EQ(one.x, 0);
    EXPECT_EQ(one.y, 0);
    EXPECT_EQ(one.z, 0);
    // Subnormal: r/2 = (2^-1074, 0, 0) exactly representable; 4 (subnormal) ulp.
    const quat s = fq::from_rotation_vector({0x1p-1073, 0, 0});
    EXPECT_EQ(s.w, 1);
    EXPECT_LE(ulps(s.x, static_cast<ld>(kDenormMin)), 4);
    // Moderate vectors against the budget 16 + 3|r| u (rotation metric).
    for (const vec3& r : {vec3{0.3, -1.2, 2.0}, vec3{0, 0, 3.14159}, vec3{-5, 1, 0.5}}) {
        const quat q = fq::from_rotation_vector(r);
        const ld n = norm(L(r));
        EXPECT_LE(rotation_u(q, axis_angle_q(L(r), n)), from_rotation_vector_budget(static_cast<double>(n))) << str(r);
    }
}

TEST(Exp, SmallAngleLimits) {
    // exp([w, v]) = e^w [cos|v|, sin|v| v/|v|]. Vector part relative: e^w 2u,
    // sin|v|/|v| 2u + u, the two products u: 6u. w-part: e^w cos|v|, cos|v|
    // rounds to 1: e^w's 2u + the product's u/2, i.e. 3 ulp (1 ulp for e^0 = 1).
    const quat cases[] = {{0, 1e-20, 0, 0}, {0, 1e-200, -2e-200, 2e-200}, {-1, 1e-20, 0, 0}, {0.5, 0, 0, 1e-300}};
    for (const quat& a : cases) {
        const quat e = fq::exp(a);
        const lv v{a.x, a.y, a.z};
        const ld vn = norm(v), ew = std::exp(static_cast<ld>(a.w)), f = ew * std::sin(vn) / vn;
        EXPECT_LE(ulps(e.w, ew * std::cos(vn)), a.w == 0 ? 1 : 3) << str(a);
        const double comps[] = {e.x, e.y, e.z};
        const ld xs[] = {f * v.x, f * v.y, f * v.z};
        for (int i = 0; i < 3; ++i) {
            if (xs[i] == 0) {
                EXPECT_EQ(comps[i], 0) << str(a);
            } else {
                EXPECT_LE(rel_u(comps[i], xs[i]), 6) << str(a) << " component " << i;
            }
        }
    }
    // exp(0) = 1 exactly (no 0/0).
    const quat one = fq::exp({0, 0, 0, 0});
    EXPECT_EQ(one.w, 1);
    EXPECT_EQ(one.x, 0);
    EXPECT_EQ(one.y, 0);
    EXPECT_EQ(one.z, 0);
    // Subnormal vector part: sin(2^-1074)/2^-1074 = 1, so (1, 2^-1074, 0, 0).
    const quat s = fq::exp({0, kDenormMin, 0, 0});
    EXPECT_EQ(s.w, 1);
    EXPECT_LE(ulps(s.x, static_cast<ld>(kDenormMin)), 6);
    // Moderate inputs: budget 16 + 3|v| u, normwise, scale |exp a| = e^w.
    for (const quat& a : {quat{0.5, 1, -2, 2}, quat{-3, 0.1, 0.2, -0.3}, quat{0, 0, 4, 0}}) {
        const lv v{a.x, a.y, a.z};
        const ld vn = norm(v), ew = std::exp(static_cast<ld>(a.w)), f = ew * std::sin(vn) / vn;
        EXPECT_LE(normwise_u(fq::exp(a), {ew * std::cos(vn), f * v.x, f * v.y, f * v.z}, ew),
                  exp_budget(static_cast<double>(vn)))
            << str(a);
    }
}

// Regression from the level-2 run of exp_log (test 89131a6771fc650e): e^w
// overflows for w > ln(DBL_MAX) = 709.78, yet e^w cos|v| and e^w sin|v| v_i/|v|
// are finite when |cos|v||, |sin|v| v_i/|v|| < e^(709.78 - w). fast::exp gave inf.
TEST(Exp, ScalarPartBeyondTheOverflowOfEToTheW) {
    const quat cases[] = {
        {std::ldexp(0x1.62e4d07c5cdd8p+0, 9), -std::ldexp(0x1.a971085122654p+0, 10), std::ldexp(0x1.a96ff6fd36831p+0, 11),
         -std::ldexp(0x1.4ed0572a2e0acp+0, 10)},
        {709.8, 0.78539816339744828, 0, 0},  // |v| ~ pi/4: both parts ~0.707 e^w < DBL_MAX
    };
    for (const quat& a : cases) {
        const lv v{a.x, a.y, a.z};
        const ld vn = norm(v), ew = std::exp(static_cast<ld>(a.w)), f = ew * std::sin(vn) / vn;
        const lq want{ew * std::cos(vn), f * v.x, f * v.y, f * v.z};
        ASSERT_LT(std::fabs(want.w), static_cast<ld>(std::numeric_limits<double>::max())) << str(a);
        const quat e = fq::exp(a);
        EXPECT_TRUE(std::isfinite(e.w) && std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z)) << str(a);
        EXPECT_LE(normwise_u(e, want, ew), exp_budget(static_cast<double>(vn))) << str(a);
    }
}

TEST(Log, SmallAnglesAndNegativeReals) {
    // log q = [ln|q|, atan2(|v|, w) v/|v|] (principal value, no canonical
    // sign); for a negative real q the axis (1, 0, 0). Budget 10u normwise,
    // scale max(1, |log q|); for the tiny vector parts also relative: 7u (the
    // README's figure for log's vector part).
    struct Case {
        quat q;
        lq expected;
    };
    const ld t20 = std::atan(static_cast<ld>(1e-20));
    const Case cases[] = {
        {{1, 1e-20, 0, 0}, {std::log1p(static_cast<ld>(1e-20) * static_cast<ld>(1e-20)) / 2, t20, 0, 0}},
        {{-1, 1e-20, 0, 0}, {std::log1p(static_cast<ld>(1e-20) * static_cast<ld>(1e-20)) / 2, kPi - t20, 0, 0}},
        {{-2, 0, 0, 0}, {std::log(2.0L), kPi, 0, 0}},
        {{-1, 0, 0, 0}, {0, kPi, 0, 0}},
        {{kDenormMin, 0, 0, 0}, {-1074 * std::log(2.0L), 0, 0, 0}},
        {{1, 0, -1e-200, 0}, {0, 0, -std::atan(static_cast<ld>(1e-200)), 0}},
    };
    for (const Case& c : cases) {
        const quat l = fq::log(c.q);
        EXPECT_LE(normwise_u(l, c.expected, std::max(1.0L, norm(c.expected))), kLogU) << str(c.q) << " " << str(l);
    }
    const quat a = fq::log({1, 1e-20, 0, 0});
    EXPECT_LE(rel_u(a.x, t20), 7);
    EXPECT_EQ(a.y, 0);
    const quat b = fq::log({1, 0, -1e-200, 0});
    EXPECT_LE(rel_u(b.y, -std::atan(static_cast<ld>(1e-200))), 7);
    // log 1 = 0 exactly: ln 1 = 0, atan2(0, 1) = 0.
    const quat z = fq::log(kIdentity);
    EXPECT_EQ(z.w, 0);
    EXPECT_EQ(z.x, 0);
    EXPECT_EQ(z.y, 0);
    EXPECT_EQ(z.z, 0);
}

TEST(Log, ExtremeMagnitudes) {
    // Budget 10u normwise, scale max(1, |log q|) (|ln|q|| up to ~745 here).
    const quat cases[] = {{3e300, 4e300, 0, 0},   {0, 3 * kDenormMin, 4 * kDenormMin, 0}, {1e-300, 1e-300, 1e-300, 1e-300},
                          {1e308, 0, 0, 1e308},   {-1e308, 1e-308, 0, 0},                  {1e-320, 0, -1e-320, 0}};
    for (const quat& q : cases) {
        const quat l = fq::log(q);
        const lv v{q.x, q.y, q.z};
        const ld vn = norm(v), th = std::atan2(vn, static_cast<ld>(q.w));
        const lq x = vn == 0 ? lq{std::log(norm(L(q))), th, 0, 0}
                             : lq{std::log(norm(L(q))), th * v.x / vn, th * v.y / vn, th * v.z / vn};
        EXPECT_LE(normwise_u(l, x, std::max(1.0L, norm(x))), kLogU) << str(q) << " " << str(l);
    }
}

// ================================================================================
// Kinematics.
// ================================================================================

TEST(Propagate, SmallAngleLimits) {
    // q (.) [cos h, sin h w/|w|], h = |w| dt / 2. For tiny h: ~ q (.) [1, w dt/2].
    // With q = 1 or j the product has one non-zero term per component (exact),
    // so the step's psi is seen directly: README's 6.5u for c and psi, taken
    // relative (every term is proportional to h): 6.5u.
    struct Case {
        quat q;
        vec3 w;
        double dt;
    };
    const Case cases[] = {
        {{1, 0, 0, 0}, {1e-20, 0, 0}, 1},  {{1, 0, 0, 0}, {1e-200, 0, 0}, 1},    {{1, 0, 0, 0}, {1, 2, 2}, 1e-200},
        {{0, 0, 1, 0}, {1e-20, 0, 0}, 1},  {{1, 0, 0, 0}, {0, -3e-20, 4e-20}, 2}, {{1, 0, 0, 0}, {1e300, 0, 0}, 1e-320},
        {{1, 0, 0, 0}, {kDenormMin, 0, 0}, 2},
    };
    for (const Case& c : cases) {
        const quat p = fq::propagate(c.q, c.w, c.dt);
        const ld h = norm(L(c.w)) * c.dt / 2;
        const ld f = std::sin(h) / norm(L(c.w));
        const lq x = mul(L(c.q), lq{std::cos(h), f * c.w.x, f * c.w.y, f * c.w.z});
        const double comps[] = {p.w, p.x, p.y, p.z};
        const ld xs[] = {x.w, x.x, x.y, x.z};
        for (int i = 0; i < 4; ++i) {
            if (xs[i] == 0) {
                EXPECT_EQ(comps[i], 0) << str(c.q) << " " << str(c.w) << " " << c.dt;
            } else if (std::fabs(xs[i]) < 0x1p-1022L) {
                EXPECT_LE(ulps(comps[i], xs[i]), 6.5) << str(c.w);  // subnormal: ulp-floored
            } else {
                EXPECT_LE(rel_u(comps[i], xs[i]), 6.5) << str(c.q) << " " << str(c.w) << " " << c.dt << " i=" << i;
            }
        }
    }
    // w = 0 or dt = 0: q exactly (cos 0 = 1, no 0/0; q (.) 1 = q exactly).
    const quat q{0.6, 0, -0.8, 0.0};
    for (const quat& p : {fq::propagate(q, {0, 0, 0}, 1), fq::propagate(q, {1, 2, 3}, 0)}) {
        EXPECT_EQ(p.w, q.w);
        EXPECT_EQ(p.x, q.x);
        EXPECT_EQ(p.y, q.y);
        EXPECT_EQ(p.z, q.z);
    }
}

TEST(Propagate, ModerateStepsWithinBudget) {
    // Budget 16 + 2 |w| dt u, normwise, scale |q|.
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 200; ++n) {
        const quat q = rng.in_ball();
        const vec3 w = {3 * rng.uniform(), 3 * rng.uniform(), 3 * rng.uniform()};
        const double dt = rng.uniform();
        const ld wn = norm(L(w)), h = wn * dt / 2, f = std::sin(h) / wn;
        const lq x = mul(L(q), lq{std::cos(h), f * w.x, f * w.y, f * w.z});
        EXPECT_LE(normwise_u(fq::propagate(q, w, dt), x, norm(L(q))), propagate_budget(static_cast<double>(wn * dt)))
            << str(q) << " " << str(w) << " " << dt;
    }
}

TEST(Propagate, HugeRatesAndTinyRatesOverLongSteps) {
    // |w| of (1e200, 1e200, 0) overflows if squared unscaled, of (3e-300, 0,
    // 4e-300) underflows; with dt chosen so that |w| dt is moderate the step is
    // an ordinary rotation. Budget 16 + 2 |w| dt u, normwise, scale |q|.
    struct Case {
        quat q;
        vec3 w;
        double dt;
    };
    const Case cases[] = {
        {{1, 0, 0, 0}, {1e200, 1e200, 0}, 1e-200},   {{0.5, -0.5, 0.5, 0.5}, {3e-300, 0, 4e-300}, 1e300},
        {{0, 0.6, 0, 0.8}, {-1e307, 2e307, 2e307}, 1e-307}, {{1, 2, 3, 4}, {0, kDenormMin, 0}, 1e300},
    };
    for (const Case& c : cases) {
        const ld wn = norm(L(c.w)), h = wn * c.dt / 2, f = std::sin(h) / wn;
        const lq x = mul(L(c.q), lq{std::cos(h), f * c.w.x, f * c.w.y, f * c.w.z});
        EXPECT_LE(normwise_u(fq::propagate(c.q, c.w, c.dt), x, norm(L(c.q))),
                  propagate_budget(static_cast<double>(wn * c.dt)))
            << str(c.q) << " " << str(c.w) << " " << c.dt;
    }
}

// ================================================================================
// Rotation operator and matrices.
// ================================================================================

TEST(Rotate, ExtremeMagnitudes) {
    // R(q/|q|) v; budget 15u normwise, scale |v|.
    struct Case {
        quat q;
        vec3 v;
    };
    const Case cases[] = {
        {{0x1.8p1001, 0, 0, 0x1p1002}, {1e308, 0, 0}},   // (-7/25, 24/25, 0) 1e308
        {{kDenormMin, 0, 0, kDenormMin}, {1, 2, 3}},     // quarter turn about z: (-2, 1, 3)
        {{1, 0, 0, 1}, {1e308, 1e308, 0}},               // (-1e308, 1e308, 0): 2 u x v would overflow unscaled
        {{1e-300, 2e-300, -3e-300, 4e-300}, {1e-300, -2e-300, 5e-301}},
        {{1e300, -1e300, 1e300, 1e300}, {1e-310, 1e-311, 0}},
        {{0.5, 0.5, 0.5, 0.5}, {1e-320, 2e-320, 3e-320}},
    };
    for (const Case& c : cases) {
        const vec3 r = fq::rotate(c.q, c.v);
        const lv x = mul(matrix(L(c.q)), L(c.v));
        const ld vn = norm(L(c.v));
        // Subnormal results also carry the final rounding to the subnormal grid
        // (half its spacing, 2^-1075), which 15u |v| cannot express.
        const ld tol = kRotateU * u * vn + 0x1p-1075L;
        EXPECT_LE(std::fabs(r.x - x.x), tol) << str(c.q) << " " << str(c.v) << " -> " << str(r);
        EXPECT_LE(std::fabs(r.y - x.y), tol) << str(c.q) << " " << str(c.v) << " -> " << str(r);
        EXPECT_LE(std::fabs(r.z - x.z), tol) << str(c.q) << " " << str(c.v) << " -> " << str(r);
    }
    // Subnormal vector, quarter turn about z: (3, 4, 0) 2^-1074 -> (-4, 3, 0) 2^-1074.
    // The error before the last rounding is below 15u |v| << 2^-1075, so the
    // grid point is hit exactly.
    const vec3 s = fq::rotate({1, 0, 0, 1}, {3 * kDenormMin, 4 * kDenormMin, 0});
    EXPECT_EQ(s.x, -4 * kDenormMin);
    EXPECT_EQ(s.y, 3 * kDenormMin);
    EXPECT_EQ(s.z, 0);
    // The zero vector is fixed exactly.
    const vec3 z = fq::rotate({0.3, -0.4, 0.5, 0.1}, {0, 0, 0});
    EXPECT_EQ(z.x, 0);
    EXPECT_EQ(z.y, 0);
    EXPECT_EQ(z.z, 0);
}

TEST(ToMatrix, ExtremeMagnitudes) {
    // Budget 12u normwise, scale 1, against R(q/|q|).
    const quat cases[] = {{0x1.8p1001, 0, 0, 0x1p1002}, {0, 3 * kDenormMin, 4 * kDenormMin, 0}, {1e-300, 1e-300, 1e-300, 1e-300},
                          {1e308, 1e308, -1e308, 1e308}, {1e-160, 0, 2e-160, 0},                  {1e300, 1e-300, 0, 0}};
    for (const quat& q : cases) EXPECT_LE(normwise_u(fq::to_matrix(q), matrix(L(q)), 1), kToMatrixU) << str(q);
    // By hand: (3, 0, 0, 4) 2^1000: cos = (9 - 16)/25, sin = 24/25 about z.
    const lm rz = {{{-7 / 25.0L, -24 / 25.0L, 0}, {24 / 25.0L, -7 / 25.0L, 0}, {0, 0, 1}}};
    EXPECT_LE(normwise_u(fq::to_matrix({0x1.8p1001, 0, 0, 0x1p1002}), rz, 1), kToMatrixU);
    // (0, 3, 4, 0) 2^-1074: the half turn about (0.6, 0.8, 0), 2 n n^T - I.
    const lm rh = {{{-7 / 25.0L, 24 / 25.0L, 0}, {24 / 25.0L, 7 / 25.0L, 0}, {0, 0, -1}}};
    EXPECT_LE(normwise_u(fq::to_matrix({0, 3 * kDenormMin, 4 * kDenormMin, 0}), rh, 1), kToMatrixU);
    // (1, 1, 1, 1) 1e-300: x -> y -> z -> x.
    const lm rc = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}};
    EXPECT_LE(normwise_u(fq::to_matrix({1e-300, 1e-300, 1e-300, 1e-300}), rc, 1), kToMatrixU);
}

// ================================================================================
// Matrix to quaternion (Shepperd after projection).
// ================================================================================

/// from_matrix(m) is within `tol` u (rotation metric) of the rotation of x and
/// is the canonical representative (the same sign as canonical(x)).
void expect_from_matrix(const mat3& m, const lq& x, double tol, const std::string& what,
                        quat (*f)(const mat3&) = fq::from_matrix) {
    const quat c = f(m);
    const lq xc = canonical(unit(x));
    EXPECT_LE(rotation_u(c, xc), tol) << what << " -> " << str(c);
    EXPECT_TRUE(is_canonical(c)) << what << " -> " << str(c);
    EXPECT_GT(dot(L(c), xc), 0) << what << " -> " << str(c) << " (not the canonical sign)";
}

TEST(FromMatrix, ExactHalfTurnsOneForEachPivot) {
    // diag(1,-1,-1), diag(-1,1,-1), diag(-1,-1,1) are the half turns about x,
    // y, z: q = (0,1,0,0), (0,0,1,0), (0,0,0,1) (canonical: first non-zero > 0);
    // each has a different largest Shepperd pivot (4 q_i^2 = 4), the identity the
    // fourth. Exact input: budget 16u; the components here are in fact exact.
    const mat3 mx = {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}}, my = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}},
               mz = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}, mi = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    expect_from_matrix(mx, {0, 1, 0, 0}, kFromMatrixU, "diag(1,-1,-1)");
    expect_from_matrix(my, {0, 0, 1, 0}, kFromMatrixU, "diag(-1,1,-1)");
    expect_from_matrix(mz, {0, 0, 0, 1}, kFromMatrixU, "diag(-1,-1,1)");
    expect_from_matrix(mi, {1, 0, 0, 0}, kFromMatrixU, "I");
    const quat qx = fq::from_matrix(mx);
    EXPECT_EQ(qx.w, 0);
    EXPECT_EQ(qx.x, 1);
    EXPECT_EQ(qx.y, 0);
    EXPECT_EQ(qx.z, 0);
}

TEST(FromMatrix, EachShepperdPivot) {
    // Rotations whose largest |component| is w, x, y, z in turn, moderately
    // (4 of (4, 1, 2, 3)) and strongly dominant (others 1e-9: the wrong pivot
    // would divide by a root of a cancelled 1 +- tr). The exact matrix is
    // rounded to doubles: budget 16u + 2u for that rounding.
    std::vector<quat> qs;
    for (int p = 0; p < 4; ++p) {
        for (int sign = -1; sign <= 1; sign += 2) {
            double c1[4], c2[4], c3[4];
            const double others1[3] = {1, -2, 3}, others2[3] = {1e-9, -2e-9, 3e-9}, others3[3] = {-0.25, 1 - 0x1p-30, 0.5};
            for (int i = 0, o = 0; i < 4; ++i) {
                if (i == p) {
                    c1[i] = 4 * sign;
                    c2[i] = 1 * sign;
                    c3[i] = 1 * sign;
                } else {
                    c1[i] = others1[o];
                    c2[i] = others2[o];
                    c3[i] = others3[o];  // a near tie with the pivot: 1 vs 1 - 2^-30
                    ++o;
                }
            }
            qs.push_back({c1[0], c1[1], c1[2], c1[3]});
            qs.push_back({c2[0], c2[1], c2[2], c2[3]});
            qs.push_back({c3[0], c3[1], c3[2], c3[3]});
        }
    }
    for (const quat& q : qs) {
        expect_from_matrix(rounded(matrix(L(q))), L(q), kFromMatrixU + kMatrixRoundingU, "R" + str(q));
    }
}

TEST(FromMatrix, ExactTies) {
    // (+-1, +-1, +-1, +-1)/2: all four pivots 4 q_i^2 = 1 tie; the matrices are
    // signed permutations (entries 0, +-1, exact). (+-1, +-1, 0, 0)/sqrt2 in
    // every pair of places: two pivots tie; entries 0, +-1 again. Exact
    // input: budget 16u, and the canonical sign.
    std::vector<quat> qs;
    for (int s = 0; s < 8; ++s) qs.push_back({1, s & 1 ? -1.0 : 1.0, s & 2 ? -1.0 : 1.0, s & 4 ? -1.0 : 1.0});
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            for (int s = -1; s <= 1; s += 2) {
                double c[4] = {0, 0, 0, 0};
                c[i] = 1;
                c[j] = s;
                qs.push_back({c[0], c[1], c[2], c[3]});
            }
    for (const quat& q : qs) {
        const lm r = matrix(L(q));
        const mat3 m = rounded(r);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) ASSERT_EQ(static_cast<ld>(m.m[i][j]), r.m[i][j]) << "entries must be exact";
        expect_from_matrix(m, L(q), kFromMatrixU, "R" + str(q));
    }
    // By hand: (1,1,1,1)/2 is [[0,0,1],[1,0,0],[0,1,0]] (x -> y -> z -> x).
    expect_from_matrix({{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}}, {0.5L, 0.5L, 0.5L, 0.5L}, kFromMatrixU, "cyclic");
}

TEST(FromMatrix, NearAndExactlyPi) {
    // Rotations by pi - 1e-8 and by pi about several axes; the exact matrix
    // (long double) rounded to doubles: 16u + 2u. The canonical sign has
    // w = cos((pi - 1e-8)/2) > 0, and at exactly pi (symmetric matrix) w = 0
    // and the first non-zero component positive.
    const lv axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 2}, {-1, 2, -2}, {0.3L, -0.1L, 0.9L}};
    for (const lv& n : axes) {
        for (const ld angle : {kPi - 1e-8L, kPi - 1e-4L, kPi}) {
            const lq q = axis_angle_q(n, angle);
            const lq q_exact_pi = angle == kPi ? lq{0, q.x, q.y, q.z} : q;  // cos(pi/2) in long double is not 0
            expect_from_matrix(rounded(matrix(q_exact_pi)), q_exact_pi, kFromMatrixU + kMatrixRoundingU,
                               "axis " + std::to_string(static_cast<double>(n.x)) + "," +
                                   std::to_string(static_cast<double>(n.y)) + "," +
                                   std::to_string(static_cast<double>(n.z)) +
                                   " angle " + std::to_string(static_cast<double>(angle)));
        }
    }
}

TEST(FromMatrix, RoundTripOfRandomQuaternions) {
    // from_matrix(to_matrix(q)) = canonical(q/|q|): to_matrix's 12u per entry
    // turns the nearest rotation by <= 26u, from_matrix adds 16u: 42u.
    SplitMix64 rng{quatref::test::test_seed()};
    int pivots[4] = {0, 0, 0, 0};
    for (int n = 0; n < 4000; ++n) {
        quat q = rng.in_ball();
        if (n % 4 == 1) q = ldexp(q, static_cast<int>(rng.next() % 2001) - 1000);  // any scale
        const lq x = canonical(unit(L(q)));
        const ld a[4] = {std::fabs(x.w), std::fabs(x.x), std::fabs(x.y), std::fabs(x.z)};
        ++pivots[std::max_element(a, a + 4) - a];
        const quat c = fq::from_matrix(fq::to_matrix(q));
        ASSERT_LE(rotation_u(c, x), kToMatrixPropagatedU + kFromMatrixU) << str(q) << " -> " << str(c);
        // c turns x's rotation by <= 42u, so c is within 2 sin(42u/4) < 21u of +-x, plus
        // its distance from the unit sphere (normalize's 4 ulp, <= 4u): 25u. Where |x.w|
        // exceeds that, the canonical c must take x's sign (otherwise it is not
        // determined by a 42u-accurate result).
        if (std::fabs(x.w) > 25 * static_cast<ld>(u)) {
            ASSERT_GT(c.w, 0) << str(q) << " -> " << str(c);
            ASSERT_GT(dot(L(c), x), 0) << str(q);
        }
    }
    for (int p = 0; p < 4; ++p) EXPECT_GT(pivots[p], 500) << "pivot " << p << " under-sampled";
}

TEST(FromMatrix, ScaledRotationGivesTheQuaternionOfR) {
    // c R (c > 0) has the polar factor R exactly. Powers of two scale exactly
    // (budget 16u + 2u for rounding R); 3 R rounds once more (each entry u/2
    // relative, |R_ij| <= 1, so another ||E||_F <= 1.5u: 1.06u): 16 + 2 + 2.
    const quat qs[] = {{4, 1, 2, 3}, {1, -4, 2, 3}, {0.1, 1, -2, 3}, {1e-9, 1, 2, 2}};
    for (const quat& q : qs) {
        const mat3 r = rounded(matrix(L(q)));
        const lq x = L(q);
        expect_from_matrix(scaled(r, 3), x, kFromMatrixU + 2 * kMatrixRoundingU, "3 R" + str(q));
        expect_from_matrix(scaled(r, 0.5), x, kFromMatrixU + kMatrixRoundingU, "R/2" + str(q));
        expect_from_matrix(scaled(r, 1024), x, kFromMatrixU + kMatrixRoundingU, "1024 R" + str(q));
        expect_from_matrix(scaled(r, 0x1p-300), x, kFromMatrixU + kMatrixRoundingU, "2^-300 R" + str(q));
        expect_from_matrix(scaled(r, 0x1p300), x, kFromMatrixU + kMatrixRoundingU, "2^300 R" + str(q));
    }
    // 3 times an exact signed permutation: exact input, budget 16u.
    expect_from_matrix({{{0, 0, 3}, {3, 0, 0}, {0, 3, 0}}}, {0.5L, 0.5L, 0.5L, 0.5L}, kFromMatrixU, "3 cyclic");
    expect_from_matrix({{{3, 0, 0}, {0, -3, 0}, {0, 0, -3}}}, {0, 1, 0, 0}, kFromMatrixU, "3 diag(1,-1,-1)");
}

TEST(FromMatrix, ScaledRotationOfExtremeScaleGivesTheQuaternionOfR) {
    // 2^k R for |k| >= 342: det = 2^(3k) over- or underflows double although
    // the matrix is a non-singular positive multiple of a rotation (CONVENTIONS
    // section 11: its quaternion is that of R; section 12 refuses det = 0
    // only). Exact scaling: budget 16u + 2u for rounding R.
    const quat qs[] = {{4, 1, 2, 3}, {0.1, 1, -2, 3}};
    for (const quat& q : qs) {
        const mat3 r = rounded(matrix(L(q)));
        for (const double s : {0x1p400, 0x1p-400, 0x1p1000, 0x1p-1000}) {
            char what[64];
            std::snprintf(what, sizeof what, "%a R", s);
            try {
                expect_from_matrix(scaled(r, s), L(q), kFromMatrixU + kMatrixRoundingU, what + str(q));
            } catch (const std::exception& e) {
                ADD_FAILURE() << what << str(q) << " refused: " << e.what();
            }
        }
    }
}

TEST(FromMatrix, PerturbedRotationGivesTheNearestRotation) {
    // Exact identities for the nearest rotation (orthogonal polar factor):
    //  * M = R S and M = S R with S symmetric positive definite: the polar
    //    factor is R (M = R S is a polar decomposition; S R = R (R^T S R)).
    //  * M = R (I + e K), K = [k x]: I + e K = Rot(k, atan(e|k|)) H with H
    //    symmetric positive definite commuting with it (scale sqrt(1 + e^2
    //    |k|^2) across k, 1 along k), so the factor is R Rot(k, atan(e|k|)).
    // M computed in long double and rounded (entries <= 1 + O(e)): 16u + 2u.
    // README's NonOrthogonal budget is 16 + d/u, d = ||M^T M - I||_F, which
    // also admits a method that does not project. The plan asks for the
    // nearest rotation, so the d/u term is granted only while d < 2^-40 (at
    // most 2^13 u: M is then a rotation up to accumulated rounding, where a
    // method may treat it as one); beyond that the nearest rotation itself is
    // required within 16u + 2u — still within the README's budget.
    const lm sym = {{{1, 2, -1}, {2, -3, 0.5L}, {-1, 0.5L, 2}}};
    const lv k{1, -2, 3};
    const lm kx = {{{0, -k.z, k.y}, {k.z, 0, -k.x}, {-k.y, k.x, 0}}};
    const quat qs[] = {{4, 1, 2, 3}, {1e-3, 1, -2, 3}, {1, 0.5, 0.25, -0.125}};
    for (const quat& q : qs) {
        const lm r = matrix(L(q));
        for (const ld e : {1e-3L, 1e-6L, 1e-9L, 1e-12L, 2e-16L}) {
            lm s, sk;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    s.m[i][j] = (i == j ? 1 : 0) + e * sym.m[i][j];
                    sk.m[i][j] = (i == j ? 1 : 0) + e * kx.m[i][j];
                }
            const mat3 mrs = rounded(mul(r, s)), msr = rounded(mul(s, r)), mrk = rounded(mul(r, sk));
            const lq xk = mul(L(q), axis_angle_q(k, std::atan(e * norm(k))));
            for (const auto& [m, x, name] : {std::tuple{mrs, L(q), "R S"}, std::tuple{msr, L(q), "S R"},
                                             std::tuple{mrk, xk, "R (I + e K)"}}) {
                const double d = static_cast<double>(orthogonality_defect(m));
                const double tol = kFromMatrixU + kMatrixRoundingU + (d < 0x1p-40 ? d / u : 0);
                expect_from_matrix(m, x, tol,
                                   std::string(name) + " e=" + std::to_string(static_cast<double>(e)) + " q=" + str(q));
            }
        }
    }
}

TEST(FromMatrix, ReflectionsAndSingularMatricesAreRefused) {
    const mat3 bad_det_negative[] = {
        {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
        {{{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}}},
        {{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}},
        {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}},
        scaled(rounded(matrix({4, 1, 2, 3})), -1),
        scaled(rounded(matrix({4, 1, 2, 3})), -3),
    };
    for (const mat3& m : bad_det_negative) {
        EXPECT_TRUE(refuses([&] { return fq::from_matrix(m); }, "from_matrix"));
    }
    const mat3 singular[] = {
        {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}},
        {{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}},
        {{{1, 2, 3}, {2, 4, 6}, {0, 0, 1}}},  // det = 1(4 - 0) - 2(2 - 0) + 3(0) = 0 exactly
        {{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}},
    };
    for (const mat3& m : singular) {
        EXPECT_TRUE(refuses([&] { return fq::from_matrix(m); }, "from_matrix"));
    }
    for (const double bad : {kNaN, kInf, -kInf}) {
        mat3 m = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
        m.m[1][2] = bad;
        EXPECT_TRUE(refuses([&] { return fq::from_matrix(m); }, "from_matrix"));
    }
    // The passive form refuses the same matrices (whatever the message; its
    // name is checked in FromMatrixPassive.RefusesInItsOwnName).
    for (const mat3& m : bad_det_negative) EXPECT_TRUE(refuses_any([&] { return fq::from_matrix_passive(m); }));
    for (const mat3& m : singular) EXPECT_TRUE(refuses_any([&] { return fq::from_matrix_passive(m); }));
}

// ================================================================================
// Passive forms.
// ================================================================================

TEST(Passive, AgreeWithTransposesAndConjugates) {
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 500; ++n) {
        const quat q = ldexp(rng.in_ball(), static_cast<int>(rng.next() % 1201) - 600);
        const vec3 v = rng.vector();
        const lm a = transpose(matrix(L(q)));  // A(q) = R(q)^T = R(q*)
        // to_matrix_passive = R^T: 12u (as to_matrix).
        EXPECT_LE(normwise_u(fq::to_matrix_passive(q), a, 1), kToMatrixU) << str(q);
        // rotate_passive = q^-1 v q = A v: 15u |v|.
        EXPECT_LE(normwise_u(fq::rotate_passive(q, v), mul(a, L(v)), norm(L(v))), kRotateU) << str(q);
        // Undoing the active rotation: two rotations, 15u each against |v| (the
        // first result's length is |v| within 15u): 30u.
        EXPECT_LE(normwise_u(fq::rotate_passive(q, fq::rotate(q, v)), L(v), norm(L(v))), 2 * kRotateU) << str(q);
        // from_matrix_passive(A(q)) = canonical(q/|q|): 26u + 16u as the round trip.
        expect_from_matrix(fq::to_matrix_passive(q), L(q), kToMatrixPropagatedU + kFromMatrixU,
                           "passive round trip " + str(q), fq::from_matrix_passive);
        // from_matrix_passive(M) is the quaternion of M^T read actively.
        const mat3 m = fq::to_matrix(q);
        expect_from_matrix(m, conj(L(q)), kToMatrixPropagatedU + kFromMatrixU, "passive of R " + str(q),
                           fq::from_matrix_passive);
        // ... which is from_matrix of the transpose.
        expect_from_matrix(transpose(m), conj(L(q)), kToMatrixPropagatedU + kFromMatrixU, "active of R^T " + str(q));
    }
    // By hand: q = (1, 0, 0, 1)/sqrt2 turns x to y actively; passively x -> -y.
    const vec3 p = fq::rotate_passive({1, 0, 0, 1}, {1, 0, 0});
    EXPECT_LE(normwise_u(p, {0, -1, 0}, 1), kRotateU);
    const lm rz = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};  // R of the quarter turn about z
    EXPECT_LE(normwise_u(fq::to_matrix_passive({1, 0, 0, 1}), transpose(rz), 1), kToMatrixU);
    // The passive reading of R_z(90) is the turn by -90 degrees: (1, 0, 0, -1)/sqrt2.
    expect_from_matrix(rounded(rz), {1, 0, 0, -1}, kFromMatrixU, "passive R_z(90)", fq::from_matrix_passive);
    expect_from_matrix(rounded(rz), {1, 0, 0, 1}, kFromMatrixU, "active R_z(90)");
}

// ================================================================================
// slerp and angle_between.
// ================================================================================

TEST(Slerp, TakesTheShorterArc) {
    // a = 1, b = -(1, 0, 0, 1): dot < 0, so b is replaced by -b, the quarter
    // turn about z; t = 1/2 is the eighth turn (cos(pi/8), 0, 0, sin(pi/8))
    // (the long way would give the 5/8 turn). Budget 36 + 11 t u, rotation.
    const lq eighth{std::cos(kPi / 8), 0, 0, std::sin(kPi / 8)};
    EXPECT_LE(rotation_u(fq::slerp(kIdentity, {-1, 0, 0, -1}, 0.5), eighth), slerp_budget(0.5));
    // Random pairs with dot < 0: slerp(a, b, t) and slerp(a, -b, t) are the
    // same rotations, both within budget of the conventions' formula.
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 300; ++n) {
        const quat a = rng.rotation();
        quat b = rng.rotation();
        if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z > 0) b = {-b.w, -b.x, -b.y, -b.z};
        const quat nb{-b.w, -b.x, -b.y, -b.z};
        for (const double t : {0.25, 0.5, 0.9}) {
            const lq x = slerp_ref(L(a), L(b), t);
            EXPECT_LE(rotation_u(fq::slerp(a, b, t), x), slerp_budget(t)) << str(a) << str(b) << t;
            EXPECT_LE(rotation_u(fq::slerp(a, nb, t), x), slerp_budget(t)) << str(a) << str(nb) << t;
        }
    }
}

TEST(Slerp, OrthogonalInputsKeepB) {
    // dot = 0: both arcs equally short and b is kept (CONVENTIONS section 7):
    // 1 to the half turn (0, 0, 0, 1) at t = 1/2 is +90 degrees about z.
    const lq quarter{std::cos(kPi / 4), 0, 0, std::sin(kPi / 4)};
    EXPECT_LE(rotation_u(fq::slerp(kIdentity, {0, 0, 0, 1}, 0.5), quarter), slerp_budget(0.5));
}

TEST(Slerp, EndpointsAndExtrapolation) {
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 300; ++n) {
        const quat a = rng.in_ball(), b = rng.in_ball();
        // t = 0 gives a/|a|, t = 1 the rotation of b (budget 36 + 11 t).
        EXPECT_LE(rotation_u(fq::slerp(a, b, 0), L(a)), slerp_budget(0)) << str(a) << str(b);
        EXPECT_LE(rotation_u(fq::slerp(a, b, 1), L(b)), slerp_budget(1)) << str(a) << str(b);
        for (const double t : {-1.0, -0.3, 1.5, 2.0, 7.0}) {
            EXPECT_LE(rotation_u(fq::slerp(a, b, t), slerp_ref(L(a), L(b), t)), slerp_budget(t)) << str(a) << str(b) << t;
        }
    }
    // By hand: from 1 towards the eighth turn about z, t = 2 is the quarter
    // turn, t = -1 the eighth turn back, t = 10 the 10/8 turn.
    const quat e{static_cast<double>(std::cos(kPi / 8)), 0, 0, static_cast<double>(std::sin(kPi / 8))};
    for (const double t : {2.0, -1.0, 10.0}) {
        const lq x{std::cos(t * kPi / 8), 0, 0, std::sin(t * kPi / 8)};
        // The input e is within u/2 per component of the exact eighth turn: its
        // angle is off by <= u, which t multiplies: + |t| u.
        EXPECT_LE(rotation_u(fq::slerp(kIdentity, e, t), x), slerp_budget(t) + std::fabs(t)) << t;
    }
}

TEST(Slerp, NearlyEqualInputsStillHonourT) {
    // b = a (.) (1, 0, 0, 5e-13): 1e-12 rad apart. With a = 1 or i every
    // product has one non-zero term per component (exact), so the interpolant
    // is accurate relatively: the README's log 7u relative + exp and the last
    // product 6u = 13u relative in the small component. A method that returns
    // an endpoint (or lerps badly) when the inputs are close fails this.
    const double e = 5e-13;
    const ld th = std::atan(static_cast<ld>(e));
    for (const double t : {0.5, 0.25, 2.0, -1.0}) {
        const quat r1 = fq::slerp(kIdentity, {1, 0, 0, e}, t);
        EXPECT_LE(rel_u(r1.z, std::sin(t * th)), 13) << t << " " << str(r1);
        EXPECT_LE(rotation_u(r1, slerp_ref(L(kIdentity), {1, 0, 0, e}, t)), slerp_budget(t));
        // a = i, b = i (.) (1, 0, 0, e) = (0, 1, -e, 0).
        const quat r2 = fq::slerp({0, 1, 0, 0}, {0, 1, -e, 0}, t);
        EXPECT_LE(rel_u(r2.y, -std::sin(t * th)), 13) << t << " " << str(r2);
    }
    // The interpolant at t = 1/2 is half the angle: z = sin(atan(e)/2) = e/2 (1 - O(e^2)),
    // and e = fl(5e-13) is within u/2 relative of 5e-13: 13u + 0.5u against 2.5e-13.
    EXPECT_LE(rel_u(fq::slerp(kIdentity, {1, 0, 0, e}, 0.5).z, 2.5e-13L), 13.5);
    // Random a: the rotation metric (absolute), budget 36 + 11 t.
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 200; ++n) {
        const quat a = rng.rotation();
        const lq bl = mul(L(a), axis_angle_q(L(rng.vector()), 1e-12L));
        const quat b{static_cast<double>(bl.w), static_cast<double>(bl.x), static_cast<double>(bl.y),
                     static_cast<double>(bl.z)};
        EXPECT_LE(rotation_u(fq::slerp(a, b, 0.5), slerp_ref(L(a), L(b), 0.5)), slerp_budget(0.5)) << str(a);
    }
}

TEST(Slerp, InputsFarBelowTheSquareRootOfTheUnderflowThresholdStillHonourT) {
    // As above with 2e-170 rad: b = (1, 0, 0, 1e-170). The vector part of
    // a^-1 b is exactly (0, 0, 1e-170); its length must not be taken as a sum
    // of squares (1e-340 underflows to 0, which would return a for every t).
    // Exact products again: 13u relative in z = sin(t atan(1e-170)).
    const double e = 1e-170;
    const ld th = std::atan(static_cast<ld>(e));
    for (const double t : {0.5, 2.0}) {
        const quat r = fq::slerp(kIdentity, {1, 0, 0, e}, t);
        EXPECT_LE(rel_u(r.z, std::sin(t * th)), 13) << "t = " << t << ": " << str(r);
    }
}

TEST(Slerp, ScaledInputs) {
    // Inputs are normalised: huge, tiny and subnormal a and b act as a/|a|,
    // b/|b|. Budget 36 + 11 t.
    struct Case {
        quat a, b;
    };
    const Case cases[] = {
        {{0x1p1000, 0, 0, 0}, {kDenormMin, 0, 0, kDenormMin}},
        {{1e308, 1e308, 0, 0}, {1e-308, 0, 1e-308, 0}},
        {{3e-320, 0, -4e-320, 0}, {0, 5e300, 0, 5e300}},
        {{1e-160, 2e-160, 3e-160, 4e-160}, {-4e160, 3e160, -2e160, 2e160}},  // dot < 0 (not 0: no tie of the arcs)
    };
    for (const Case& c : cases) {
        for (const double t : {0.0, 0.5, 1.0, 1.5}) {
            EXPECT_LE(rotation_u(fq::slerp(c.a, c.b, t), slerp_ref(L(c.a), L(c.b), t)), slerp_budget(t))
                << str(c.a) << str(c.b) << t;
        }
    }
    // By hand: 2^1000 and (1, 0, 0, 1) 2^-1074 at t = 1/2: the eighth turn about z.
    const lq eighth{std::cos(kPi / 8), 0, 0, std::sin(kPi / 8)};
    EXPECT_LE(rotation_u(fq::slerp({0x1p1000, 0, 0, 0}, {kDenormMin, 0, 0, kDenormMin}, 0.5), eighth), slerp_budget(0.5));
}

TEST(AngleBetween, ScaledInputsAndDoubleCover) {
    // Budget 24u, normwise, scale 1.
    struct Case {
        quat a, b;
        ld angle;
    };
    const Case cases[] = {
        {{3e300, 0, 0, 0}, {kDenormMin, 0, 0, kDenormMin}, kPi / 2},
        {{1e308, 1e308, 1e308, 1e308}, {1e-300, 1e-300, 1e-300, 1e-300}, 0},
        {{1, 0, 0, 0}, {0, 1, 0, 0}, kPi},
        {{1, 0, 0, 0}, {-1, 0, 0, 1}, kPi / 2},  // the same rotation as (1, 0, 0, -1): folded
        {{0, 0x1p-1000, 0, 0}, {0, -1e300, 0, 0}, 0},  // q and -q
        {{1e-310, 0, 0, 0}, {0x1p1000, 0x1p1000, 0x1p1000, 0x1p1000}, 2 * kPi / 3},
    };
    for (const Case& c : cases) {
        EXPECT_LE(std::fabs(fq::angle_between(c.a, c.b) - c.angle) / u, kAngleBetweenU) << str(c.a) << str(c.b);
    }
    SplitMix64 rng{quatref::test::test_seed()};
    for (int n = 0; n < 300; ++n) {
        const quat a = ldexp(rng.in_ball(), static_cast<int>(rng.next() % 1201) - 600);
        const quat b = ldexp(rng.in_ball(), static_cast<int>(rng.next() % 1201) - 600);
        const lq d = mul(conj(unit(L(a))), unit(L(b)));
        const ld x = 2 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::fabs(d.w));
        EXPECT_LE(std::fabs(fq::angle_between(a, b) - x) / u, kAngleBetweenU) << str(a) << str(b);
        EXPECT_LE(fq::angle_between(a, {-a.w, -a.x, -a.y, -a.z}) / u, kAngleBetweenU) << str(a);
    }
}

TEST(AngleBetween, SmallAnglesAreRelativelyAccurate) {
    // angle_between(1, (1, 0, 0, e)) = 2 atan(e): a* b is exact, so the
    // to_axis_angle small-angle bound applies: 3.25u relative.
    for (const double e : {1e-20, 5e-13, 1e-150}) {
        EXPECT_LE(rel_u(fq::angle_between(kIdentity, {1, 0, 0, e}), 2 * std::atan(static_cast<ld>(e))), kSmallAngleRelU)
            << e;
        EXPECT_LE(rel_u(fq::angle_between({0, 1, 0, 0}, {0, 1, -e, 0}), 2 * std::atan(static_cast<ld>(e))),
                  kSmallAngleRelU)
            << e;
    }
}

TEST(AngleBetween, TinyAnglesBelowTheSquareRootOfTheUnderflowThreshold) {
    // As above with e = 1e-170: the angle is 2e-170, not 0 (the length of the
    // vector part must be scaled; 1e-340 underflows).
    EXPECT_LE(rel_u(fq::angle_between(kIdentity, {1, 0, 0, 1e-170}), 2 * static_cast<ld>(1e-170)), kSmallAngleRelU);
    EXPECT_LE(rel_u(fq::angle_between({0, 0, 1, 0}, {1e-200, 0, 1, 0}), 2 * static_cast<ld>(1e-200)), kSmallAngleRelU);
}

// ================================================================================
// Error quaternion.
// ================================================================================

TEST(ErrorQuaternion, ValuesAndExtremeMagnitudes) {
    // q (.) q_d^-1 (README, Hamilton). By hand: i (.) j^-1 = i (.) (-j) = -k.
    const quat e = fq::error_quaternion({0, 1, 0, 0}, {0, 0, 1, 0});
    EXPECT_EQ(e.w, 0);
    EXPECT_EQ(e.x, 0);
    EXPECT_EQ(e.y, 0);
    EXPECT_EQ(e.z, -1);
    // Budget 9u normwise, scale |q|/|q_d|.
    struct Case {
        quat q, qd;
    };
    const Case cases[] = {
        {{0x1p500, 0x1p501, 0x1.8p501, 0x1p502}, {0x1p-498, -0x1.8p-499, 0x1p-499, 0x1p-500}},
        {{1, 0, 0, 0}, {3e300, 4e300, 0, 0}},
        {{1e-300, 0, 1e-300, 0}, {1e-300, 1e-300, 0, 0}},
        {{0x1p-1000, 0, 0, 0}, {0.5, 0.5, 0.5, 0.5}},
        {{0.3, -0.2, 0.5, 0.1}, {0.3, -0.2, 0.5, 0.1}},  // identity
    };
    for (const Case& c : cases) {
        const lq x = scaled(mul(L(c.q), conj(L(c.qd))), 1 / dot(L(c.qd), L(c.qd)));
        EXPECT_LE(normwise_u(fq::error_quaternion(c.q, c.qd), x, norm(L(c.q)) / norm(L(c.qd))), kErrorQuaternionU)
            << str(c.q) << str(c.qd);
    }
}

// ================================================================================
// Invalid input: quatref::fast::invalid_input (a std::domain_error) whose
// message starts with the operation's name.
// ================================================================================

const quat kZeros[] = {{0, 0, 0, 0}, {-0.0, 0, -0.0, 0}};
const quat kNonFiniteQ[] = {{kNaN, 0, 0, 0}, {1, kInf, 0, 0}, {0.5, 0.5, -kInf, kNaN}, {0, 0, 0, -kInf}};
const vec3 kNonFiniteV[] = {{kNaN, 0, 0}, {0, kInf, 0}, {1, 2, -kInf}};
const double kNonFiniteS[] = {kNaN, kInf, -kInf};

TEST(InvalidInput, IsADomainError) {
    try {
        (void)fq::normalize({0, 0, 0, 0});
        FAIL() << "did not throw";
    } catch (const std::domain_error& e) {
        EXPECT_NE(dynamic_cast<const fq::invalid_input*>(&e), nullptr);
        EXPECT_EQ(std::string(e.what()).rfind("normalize:", 0), 0u) << e.what();
    }
}

TEST(InvalidInput, ZeroQuaternion) {
    const vec3 v{1, 2, 3};
    for (const quat& z : kZeros) {
        EXPECT_TRUE(refuses([&] { return fq::normalize(z); }, "normalize"));
        EXPECT_TRUE(refuses([&] { return fq::inverse(z); }, "inverse"));
        EXPECT_TRUE(refuses([&] { return fq::rotate(z, v); }, "rotate"));
        EXPECT_TRUE(refuses([&] { return fq::to_matrix(z); }, "to_matrix"));
        EXPECT_TRUE(refuses([&] { return fq::to_axis_angle(z); }, "to_axis_angle"));
        EXPECT_TRUE(refuses([&] { return fq::to_rotation_vector(z); }, "to_rotation_vector"));
        EXPECT_TRUE(refuses([&] { return fq::log(z); }, "log"));
        EXPECT_TRUE(refuses([&] { return fq::slerp(z, kIdentity, 0.5); }, "slerp"));
        EXPECT_TRUE(refuses([&] { return fq::slerp(kIdentity, z, 0.5); }, "slerp"));
        EXPECT_TRUE(refuses([&] { return fq::angle_between(z, kIdentity); }, "angle_between"));
        EXPECT_TRUE(refuses([&] { return fq::angle_between(kIdentity, z); }, "angle_between"));
        // Passive forms refuse too (their own name is not part of the plan).
        EXPECT_TRUE(refuses_any([&] { return fq::rotate_passive(z, v); }));
        EXPECT_TRUE(refuses_any([&] { return fq::to_matrix_passive(z); }));
    }
}

TEST(InvalidInput, NonFiniteComponents) {
    const vec3 v{1, 2, 3};
    for (const quat& q : kNonFiniteQ) {
        EXPECT_TRUE(refuses([&] { return fq::normalize(q); }, "normalize"));
        EXPECT_TRUE(refuses([&] { return fq::inverse(q); }, "inverse"));
        EXPECT_TRUE(refuses([&] { return fq::rotate(q, v); }, "rotate"));
        EXPECT_TRUE(refuses([&] { return fq::to_matrix(q); }, "to_matrix"));
        EXPECT_TRUE(refuses([&] { return fq::to_axis_angle(q); }, "to_axis_angle"));
        EXPECT_TRUE(refuses([&] { return fq::to_rotation_vector(q); }, "to_rotation_vector"));
        EXPECT_TRUE(refuses([&] { return fq::log(q); }, "log"));
        EXPECT_TRUE(refuses([&] { return fq::slerp(q, kIdentity, 0.5); }, "slerp"));
        EXPECT_TRUE(refuses([&] { return fq::slerp(kIdentity, q, 0.5); }, "slerp"));
        EXPECT_TRUE(refuses([&] { return fq::angle_between(q, kIdentity); }, "angle_between"));
        EXPECT_TRUE(refuses([&] { return fq::angle_between(kIdentity, q); }, "angle_between"));
        EXPECT_TRUE(refuses([&] { return fq::error_quaternion(q, kIdentity); }, "error_quaternion"));
        EXPECT_TRUE(refuses([&] { return fq::propagate(q, v, 0.1); }, "propagate"));
    }
    for (const vec3& w : kNonFiniteV) {
        EXPECT_TRUE(refuses([&] { return fq::rotate(kIdentity, w); }, "rotate"));
        EXPECT_TRUE(refuses([&] { return fq::propagate(kIdentity, w, 0.1); }, "propagate"));
        EXPECT_TRUE(refuses([&] { return fq::from_rotation_vector(w); }, "from_rotation_vector"));
        EXPECT_TRUE(refuses([&] { return fq::from_axis_angle(w, 1.0); }, "from_axis_angle"));
    }
    for (const double s : kNonFiniteS) {
        EXPECT_TRUE(refuses([&] { return fq::propagate(kIdentity, v, s); }, "propagate"));
        EXPECT_TRUE(refuses([&] { return fq::from_axis_angle(v, s); }, "from_axis_angle"));
        EXPECT_TRUE(refuses([&] { return fq::slerp(kIdentity, {0, 1, 0, 0}, s); }, "slerp"));
    }
}

TEST(InvalidInput, ZeroAxis) {
    for (const vec3& z : {vec3{0, 0, 0}, vec3{-0.0, 0, -0.0}}) {
        EXPECT_TRUE(refuses([&] { return fq::from_axis_angle(z, 1.0); }, "from_axis_angle"));
        EXPECT_TRUE(refuses([&] { return fq::from_axis_angle(z, 0.0); }, "from_axis_angle"));
    }
}

TEST(ErrorQuaternion, InvalidDesiredIsRefusedInItsOwnName) {
    // error_quaternion's q_desired: the zero quaternion (no inverse) and
    // non-finite components are refused by error_quaternion, and the message
    // names it (as the reference's "error_quaternion: inverse: ...").
    for (const quat& z : kZeros) {
        EXPECT_TRUE(refuses_any([&] { return fq::error_quaternion(kIdentity, z); }));
        EXPECT_TRUE(refuses([&] { return fq::error_quaternion(kIdentity, z); }, "error_quaternion"));
    }
    for (const quat& q : kNonFiniteQ) {
        EXPECT_TRUE(refuses_any([&] { return fq::error_quaternion(kIdentity, q); }));
        EXPECT_TRUE(refuses([&] { return fq::error_quaternion(kIdentity, q); }, "error_quaternion"));
    }
}

TEST(FromMatrixPassive, RefusesInItsOwnName) {
    // from_matrix_passive refuses reflections, singular and non-finite
    // matrices, with a message starting with its own name.
    mat3 nan_m = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    nan_m.m[0][2] = kNaN;
    const mat3 bad[] = {{{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}}, nan_m};
    for (const mat3& m : bad) EXPECT_TRUE(refuses([&] { return fq::from_matrix_passive(m); }, "from_matrix_passive"));
}

TEST(Exp, NonFiniteInputIsRefused) {
    // CONVENTIONS.md section 12 lists exp among the operations that refuse NaN
    // and infinity (types.hpp and impl/README.md: every operation with a
    // domain; exp is not among the polynomial operations listed there as
    // domain-free). The level-1 vectors have no non-finite exp case, so this
    // is checked here only.
    for (const quat& q : kNonFiniteQ) EXPECT_TRUE(refuses([&] { return fq::exp(q); }, "exp")) << str(q);
}

}  // namespace

// Unit tests for quatref::fast's Euler angles, Rodrigues parameters and
// modified Rodrigues parameters (impl/include/quatref/fast/parameterizations.hpp),
// against reference/CONVENTIONS.md sections 13 and 14.
//
// Oracles are computed here, independently of the code under test, in long
// double (64-bit significand on x86-64: relative rounding 2^-64 = 2^-11 u,
// neglected in the tolerances unless stated): Euler angles through the
// rotation-matrix formulas of section 13 (R_i(a) R_j(b) R_k(c) as a product
// of elementary matrices, and the angles read back from matrix entries),
// Rodrigues and MRP through their defining formulas, and their rates through
// the quaternion kinematics q' = 1/2 q (.) [0, w] (quotient rule) and a
// central finite difference of q(t) = q0 (.) exp([0, w t / 2]).
//
// u = 2^-53. Every tolerance is derived next to its use, from the standard
// model (each rounding within u relative) and libm's sin, cos, atan2 and
// hypot within 1 ulp (glibc's documented bound; an ulp of x is at most 2u |x|).
// Randomised tests draw from SplitMix64 seeded by test_seed(); replay with
// QUATREF_SEED=<printed seed>.
#include <quatref/fast/parameterizations.hpp>

#include "splitmix64.hpp"
#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace fq = quatref::fast;
using fq::euler_sequence;
using fq::quat;
using fq::vec3;

namespace {

using ld = long double;
static_assert(std::numeric_limits<ld>::digits >= 64, "the oracles need an extended long double");

constexpr double u = 0x1p-53;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const ld kPiL = 3.141592653589793238462643383279502884L;

// ---- random inputs ----------------------------------------------------------------
struct rng {
    quatref::test::splitmix64_core core;
    double uniform() { return static_cast<double>(core.next() >> 11) * 0x1p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    quat unit_quat() {
        for (;;) {
            const quat q{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
            const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
            if (n2 > 0.01 && n2 <= 1) return fq::normalize(q);
        }
    }
    vec3 vec(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
};

// ---- long-double matrices and the Euler formulas of section 13 ---------------------
struct lm {
    ld m[3][3];
};
lm mul(const lm& a, const lm& b) {
    lm r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
    return r;
}
lm transpose(const lm& a) {
    lm t{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
    return t;
}
/// R_axis(angle), the active rotation by +angle about the axis (section 3).
lm elementary(int axis, ld angle) {
    const ld c = std::cos(angle), s = std::sin(angle);
    lm r{};
    const int m = (axis + 1) % 3, n = (axis + 2) % 3;  // (axis, m, n) cyclic
    r.m[axis][axis] = 1;
    r.m[m][m] = c, r.m[m][n] = -s;
    r.m[n][m] = s, r.m[n][n] = c;
    return r;
}
/// Section 13: intrinsic R_i(a) R_j(b) R_k(c), extrinsic R_k(c) R_j(b) R_i(a).
lm euler_matrix(const euler_sequence& s, ld a, ld b, ld c) {
    if (s.extrinsic) return mul(mul(elementary(s.k, c), elementary(s.j, b)), elementary(s.i, a));
    return mul(mul(elementary(s.i, a), elementary(s.j, b)), elementary(s.k, c));
}
lm euler_matrix(const euler_sequence& s, const vec3& e) { return euler_matrix(s, e.x, e.y, e.z); }
/// R(q/|q|) = ((w^2 - |v|^2) I + 2 w [v x] + 2 v v^T) / |q|^2 (section 3), exact
/// inputs, long-double arithmetic.
lm quat_matrix(const quat& q) {
    const ld w = q.w, x = q.x, y = q.y, z = q.z;
    const ld n2 = w * w + x * x + y * y + z * z, d = w * w - x * x - y * y - z * z;
    lm r{};
    r.m[0][0] = (d + 2 * x * x) / n2, r.m[0][1] = 2 * (x * y - w * z) / n2, r.m[0][2] = 2 * (x * z + w * y) / n2;
    r.m[1][0] = 2 * (x * y + w * z) / n2, r.m[1][1] = (d + 2 * y * y) / n2, r.m[1][2] = 2 * (y * z - w * x) / n2;
    r.m[2][0] = 2 * (x * z - w * y) / n2, r.m[2][1] = 2 * (y * z + w * x) / n2, r.m[2][2] = (d + 2 * z * z) / n2;
    return r;
}
/// The angle of the rotation A^T B: atan2(|skew part|, (tr - 1)/2) (accurate at
/// small angles, unlike acos).
ld rotation_angle(const lm& a, const lm& b) {
    const lm m = mul(transpose(a), b);
    const ld sx = (m.m[2][1] - m.m[1][2]) / 2, sy = (m.m[0][2] - m.m[2][0]) / 2, sz = (m.m[1][0] - m.m[0][1]) / 2;
    return std::atan2(std::sqrt(sx * sx + sy * sy + sz * sz), (m.m[0][0] + m.m[1][1] + m.m[2][2] - 1) / 2);
}
/// Parity s of (i, j, l): +1 when cyclic.
int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }
struct langles {
    ld a, b, c;
};
/// Section 13's second route: the angles read from the matrix entries (the
/// oracle; ill-conditioned near gimbal lock, so used only away from it).
/// Intrinsic Tait-Bryan (i, j, l): R_il = s sin b, R_jl = -s sin a cos b,
/// R_ll = cos a cos b, R_ij = -s cos b sin c, R_ii = cos b cos c; proper
/// (i, j, i): R_ii = cos b, R_ij = sin b sin c, R_il = s sin b cos c,
/// R_ji = sin b sin a, R_li = -s sin b cos a. Extrinsic (i, j, k) (a, b, c) is
/// intrinsic (k, j, i) (c, b, a).
langles matrix_angles(const euler_sequence& seq, const lm& r) {
    const int i = seq.extrinsic ? seq.k : seq.i, j = seq.j, k = seq.extrinsic ? seq.i : seq.k;
    const int l = 3 - i - j;
    const ld s = parity(i, j);
    const auto& R = r.m;
    langles e;
    if (k == i) {
        e.b = std::atan2(std::hypot(R[i][j], R[i][l]), R[i][i]);
        e.a = std::atan2(R[j][i], -s * R[l][i]);
        e.c = std::atan2(R[i][j], s * R[i][l]);
    } else {
        e.b = std::atan2(s * R[i][l], std::hypot(R[j][l], R[l][l]));
        e.a = std::atan2(-s * R[j][l], R[l][l]);
        e.c = std::atan2(-s * R[i][j], R[i][i]);
    }
    if (seq.extrinsic) std::swap(e.a, e.c);
    return e;
}
/// |x - y| modulo 2 pi, in [0, pi].
ld angle_diff(ld x, ld y) { return std::fabs(std::remainder(x - y, 2 * kPiL)); }
/// The conditioning of a and c (section 13): |cos b| (Tait-Bryan), |sin b| (proper).
ld lock_distance(const euler_sequence& s, ld b) { return s.i == s.k ? std::fabs(std::sin(b)) : std::fabs(std::cos(b)); }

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
std::string name(const euler_sequence& s) { return fq::euler_sequence_name(s); }

/// The canonical ranges of section 13, as doubles: a, c in (-M_PI, M_PI], b in
/// [-M_PI/2, M_PI/2] (Tait-Bryan) or [0, M_PI] (proper).
::testing::AssertionResult in_canonical_range(const euler_sequence& s, const vec3& e) {
    const bool ac = e.x > -M_PI && e.x <= M_PI && e.z > -M_PI && e.z <= M_PI;
    const bool b = s.i == s.k ? (e.y >= 0 && e.y <= M_PI) : (e.y >= -M_PI / 2 && e.y <= M_PI / 2);
    if (ac && b) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << name(s) << " angles " << str(e) << " outside the canonical ranges";
}

/// Refused with fq::invalid_input whose message starts with "<op>:".
template <class F>
::testing::AssertionResult refuses(F&& f, const std::string& op) {
    try {
        (void)f();
    } catch (const fq::invalid_input& e) {
        const std::string m = e.what();
        if (m.rfind(op + ":", 0) == 0) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "message \"" << m << "\" does not start with \"" << op << ":\"";
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "threw another exception: " << e.what();
    }
    return ::testing::AssertionFailure() << "did not throw (" << op << ")";
}

/// Worst value seen, printed at the end of a test (the figures impl/README.md quotes).
struct worst {
    const char* what;
    double v = 0;
    void see(double x) { v = std::fmax(v, x); }
    ~worst() { std::printf("[ worst    ] %s: %.3g\n", what, v); }
};

// ---- tolerances: section 13 --------------------------------------------------------
// Below, "1-ulp libm" is glibc's documented bound for sin, cos and atan2 (an
// ulp of x is at most 2u |x|); "half-ulp libm" is what glibc's functions
// achieve in practice (correctly rounded but for rare cases). Where the
// half-ulp figure is needed to stay within the golden vectors' budget, the
// comment says so: the test then also checks that premise.
//
// from_euler: each factor [cos h, sin h e] (h = x/2, exact) with cos and sin
// within (1 + e1), (1 + e2) is turned by |cos h sin h| |e1 - e2| <= |e|max in
// quaternion angle, twice that in rotation: 4u each with a 1-ulp libm, 2u with
// a half-ulp one. The first product's components are single products (u
// each: 2u in rotation), the second's two products and a sum (gamma_2 of
// |a| + |b|, at most 2 sqrt2 u normwise: 5.7u in rotation). A priori: 12u +
// 7.7u (1-ulp libm), 6u + 7.7u = 13.7u (half-ulp); these worst cases need all
// errors aligned, which the rounding of independent operations does not give
// (measured: under 4u). The test holds the 1-ulp figure, 19.7u, inside the
// golden vectors' budget, 40u: no premise needed.
constexpr double kFromEulerU = 19.7;
// | |q| - 1 | for from_euler: each factor's norm within max|e| of 1 (2u, 1-ulp
// libm), the products' roundings u and 2 sqrt2 u normwise: 6u + u + 2.9u = 9.9u.
constexpr double kFromEulerNormU = 9.9;
// to_euler, the angles against the exact angles of the (exact) input: sigma =
// atan2 of two sums with one rounding each (relative u each, which moves the
// angle by at most |sin cos| 2u <= u) plus atan2's 1 ulp (<= 4u at |sigma| in
// [2, pi]): 5u; delta the same; a = sigma + delta wrapped with one rounding
// (detail::wrap_sum: half an ulp, <= 2u): 12u, c the same. Tait-Bryan b =
// 2 atan2(S - C, S + C), S and C square roots of sums of squares of sums (u
// from the sums, 2u from the root: 3u relative each, which moves beta =
// atan2(S, C) by |sin cos| 6u <= 3u), the difference and the sum of S and C one
// rounding each (u more), atan2's 1 ulp of at most pi/4 (2u): b/2 <= 6u, b <= 12u;
// proper b = 2 atan2(h1, h0), h's 2u relative each (2u on the angle) and atan2's
// 1 ulp (2u below pi/2): b <= 8u. All of it everywhere, gimbal lock included
// (the sums are of the exact input), but the oracle (matrix route) is accurate
// only away from lock. Its long-double error (e = 2^-64 = u/2048): quat_matrix's
// entries within 17e (diagonal: seven roundings in d and n2 each, the sum, the
// quotient) and 11e (off-diagonal); a and c are atan2s of an entry pair of radius
// distance to lock (|cos b| or |sin b|), turned by sqrt(17^2 + 11^2) e / distance
// = 20.2e / distance, 1.26u at the distance 2^-7 below which a and c are not
// compared, plus atan2l's ulp (0.002u): kOracleAngleU = 1.3, added to their
// tolerance; b's pair has radius 1 (0.02u, neglected).
constexpr double kToEulerAngleU = 12, kToEulerBU = 12, kOracleAngleU = 1.3;
constexpr ld kOracleLockDistance = 0x1p-7L;
// to_euler, the rotation of the returned angles against the input's: in the
// orthonormal parameterisation of section 13 (for proper sequences q = [cos
// b/2 cos sigma, cos b/2 sin sigma, sin b/2 cos delta, sin b/2 sin delta] on the
// sequence's axes; Tait-Bryan alike on the sums and differences) the quaternion
// moves by sqrt(max(d sigma', d delta')^2 + (d b/2)^2), where sigma' = (a + c)/2
// carries sigma's error plus half of the two wraps' 2u each: 7u with a 1-ulp
// libm, 5u with a half-ulp one (sigma 3u); b/2 6u (1-ulp) or 5u (half-ulp).
// Rotation: 2 sqrt(7^2 + 6^2) = 18.4u (1-ulp), 2 sqrt(5^2 + 5^2) = 14.1u
// (half-ulp); the test holds the 1-ulp figure (the golden vectors' budget is 80u).
constexpr double kToEulerRotationU = 18.4;

// ---- section 13: names -------------------------------------------------------------

TEST(FastEulerNames, TwentyFourSequencesInOrderWithTheirNames) {
    const char* expected[24] = {"intrinsic_xyz", "intrinsic_xzy", "intrinsic_yxz", "intrinsic_yzx", "intrinsic_zxy",
                                "intrinsic_zyx", "intrinsic_xyx", "intrinsic_xzx", "intrinsic_yxy", "intrinsic_yzy",
                                "intrinsic_zxz", "intrinsic_zyz", "extrinsic_xyz", "extrinsic_xzy", "extrinsic_yxz",
                                "extrinsic_yzx", "extrinsic_zxy", "extrinsic_zyx", "extrinsic_xyx", "extrinsic_xzx",
                                "extrinsic_yxy", "extrinsic_yzy", "extrinsic_zxz", "extrinsic_zyz"};
    const auto& all = fq::all_euler_sequences();
    for (int n = 0; n < 24; ++n) {
        const euler_sequence& s = all[n];
        EXPECT_EQ(fq::euler_sequence_name(s), expected[n]);
        EXPECT_EQ(s.extrinsic, n >= 12);
        EXPECT_NE(s.i, s.j);
        EXPECT_NE(s.j, s.k);
        EXPECT_EQ(s.i == s.k, n % 12 >= 6) << expected[n];  // the last six of each half are proper
        const euler_sequence p = fq::euler_sequence_from_name(expected[n]);
        EXPECT_EQ(p.i, s.i);
        EXPECT_EQ(p.j, s.j);
        EXPECT_EQ(p.k, s.k);
        EXPECT_EQ(p.extrinsic, s.extrinsic);
    }
    const euler_sequence zyx = fq::euler_sequence_from_name("intrinsic_zyx");
    EXPECT_EQ(zyx.i, 2);
    EXPECT_EQ(zyx.j, 1);
    EXPECT_EQ(zyx.k, 0);
    EXPECT_FALSE(zyx.extrinsic);
}

TEST(FastEulerNames, AnythingElseIsRefused) {
    for (const char* bad : {"", "intrinsic_", "intrinsic_zy", "intrinsic_zyxx", "intrinsic_xxy", "intrinsic_xyy",
                            "intrinsic_zzz", "intrinsic_xya", "Intrinsic_zyx", "extrinsic-zyx", "zyx", "intrinsic_ZYX",
                            "extrinsic_wxy", "intrinsic zyx"})
        EXPECT_TRUE(refuses([&] { return fq::euler_sequence_from_name(bad); }, "euler_sequence_from_name")) << bad;
    for (const euler_sequence bad : {euler_sequence{0, 0, 1, false}, euler_sequence{0, 1, 1, true},
                                     euler_sequence{3, 1, 0, false}, euler_sequence{-1, 1, 0, false}}) {
        EXPECT_TRUE(refuses([&] { return fq::euler_sequence_name(bad); }, "euler_sequence_name"));
        EXPECT_TRUE(refuses([&] { return fq::from_euler(bad, {0.1, 0.2, 0.3}); }, "from_euler"));
        EXPECT_TRUE(refuses([&] { return fq::to_euler(bad, {1, 0, 0, 0}); }, "to_euler"));
    }
}

// ---- section 13: the oracle itself --------------------------------------------------

TEST(FastEulerOracle, MatrixFormulasInvertTheMatrixProduct) {
    // The test's own oracle: angles -> R (long double) -> angles, away from lock.
    // In e = 2^-64: cosl and sinl within 1 ulp (2e), the first product's entries
    // single products (5e), the second's two-term sums (8e sqrt2 + e = 12.3e); a
    // and c are atan2ls of a pair of radius distance, turned by 12.3 sqrt2 e /
    // distance = 17.4e / distance, plus atan2l's ulp (4e at most); b's pair has
    // radius 1 (12.3e, and hypotl's 12.3 sqrt2 e + 2e: the pair within 23e, plus
    // atan2l's 2e).
    rng r{quatref::test::test_seed()};
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (int n = 0; n < 200; ++n) {
            const ld a = r.uniform(-M_PI, M_PI), c = r.uniform(-M_PI, M_PI);
            const ld b = s.i == s.k ? r.uniform(0, M_PI) : r.uniform(-M_PI / 2, M_PI / 2);
            if (lock_distance(s, b) < kOracleLockDistance) continue;
            const langles e = matrix_angles(s, euler_matrix(s, a, b, c));
            const ld ac = 17.4L * 0x1p-64L / lock_distance(s, b) + 4 * 0x1p-64L, bt = 25 * 0x1p-64L;
            EXPECT_LE(angle_diff(e.a, a), ac) << name(s);
            EXPECT_LE(std::fabs(e.b - b), bt) << name(s);
            EXPECT_LE(angle_diff(e.c, c), ac) << name(s);
        }
}

// ---- section 13: from_euler ---------------------------------------------------------

TEST(FastFromEuler, WithinItsBudgetOfTheMatrixProduct) {
    rng r{quatref::test::test_seed()};
    worst rot{"from_euler rotation error (u)"}, nrm{"from_euler | |q| - 1 | (u)"};
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (int n = 0; n < 400; ++n) {
            // Canonical ranges, and every fourth case any angles in [-20, 20].
            const double span = n % 4 == 3 ? 20 : M_PI;
            const vec3 e = {r.uniform(-span, span), r.uniform(-span, span), r.uniform(-span, span)};
            const quat q = fq::from_euler(s, e);
            const double err = static_cast<double>(rotation_angle(euler_matrix(s, e), quat_matrix(q))) / u;
            rot.see(err);
            EXPECT_LE(err, kFromEulerU) << name(s) << " " << str(e);
            const ld n2 = (ld)q.w * q.w + (ld)q.x * q.x + (ld)q.y * q.y + (ld)q.z * q.z;
            const double dn = static_cast<double>(std::fabs(std::sqrt(n2) - 1)) / u;
            nrm.see(dn);
            EXPECT_LE(dn, kFromEulerNormU) << name(s) << " " << str(e);
        }
}

TEST(FastFromEuler, IntrinsicIsReversedExtrinsicBitForBit) {
    // Section 13: extrinsic (i, j, k) with (a, b, c) is intrinsic (k, j, i) with
    // (c, b, a); the implementation evaluates the very same operations, so the
    // equality is exact.
    rng r{quatref::test::test_seed()};
    for (int n = 0; n < 12; ++n) {
        const euler_sequence in = fq::all_euler_sequences()[n];
        const euler_sequence ex{in.k, in.j, in.i, true};
        for (int m = 0; m < 50; ++m) {
            const vec3 e = r.vec(-M_PI, M_PI);
            const quat p = fq::from_euler(in, e), q = fq::from_euler(ex, {e.z, e.y, e.x});
            EXPECT_EQ(p.w, q.w);
            EXPECT_EQ(p.x, q.x);
            EXPECT_EQ(p.y, q.y);
            EXPECT_EQ(p.z, q.z);
            // ... and to_euler reverses the same way away from lock.
            const vec3 a = fq::to_euler(in, p), b = fq::to_euler(ex, p);
            EXPECT_EQ(a.x, b.z);
            EXPECT_EQ(a.y, b.y);
            EXPECT_EQ(a.z, b.x);
        }
    }
    // The aerospace sequence: yaw-pitch-roll intrinsic zyx is extrinsic xyz reversed.
    const quat a = fq::from_euler(fq::euler_sequence_from_name("intrinsic_zyx"), {0.3, -0.2, 0.1});
    const quat b = fq::from_euler(fq::euler_sequence_from_name("extrinsic_xyz"), {0.1, -0.2, 0.3});
    EXPECT_EQ(a.w, b.w);
    EXPECT_EQ(a.z, b.z);
}

TEST(FastFromEuler, ElementaryRotationsAreTheAxisQuaternions) {
    // (a, 0, 0) is q_i(a) = [cos(a/2), sin(a/2) e_i] exactly: the other factors are
    // the identity [1, 0] and multiply exactly.
    for (const euler_sequence& s : fq::all_euler_sequences()) {
        const int first = s.i;  // a turns about i in both readings (intrinsic: the first; extrinsic: the fixed i)
        const quat q = fq::from_euler(s, {0.75, 0, 0});
        const double v[3] = {q.x, q.y, q.z};
        EXPECT_EQ(q.w, std::cos(0.375)) << name(s);
        EXPECT_EQ(v[first], std::sin(0.375)) << name(s);
        EXPECT_EQ(v[(first + 1) % 3], 0) << name(s);
        EXPECT_EQ(v[(first + 2) % 3], 0) << name(s);
    }
}

TEST(FastFromEuler, RefusesNonFiniteAngles) {
    const euler_sequence s = fq::euler_sequence_from_name("intrinsic_zyx");
    for (const vec3 e : {vec3{kNaN, 0, 0}, vec3{0, kInf, 0}, vec3{0, 0, -kInf}})
        EXPECT_TRUE(refuses([&] { return fq::from_euler(s, e); }, "from_euler")) << str(e);
}

// ---- section 13: to_euler ----------------------------------------------------------

/// Checks to_euler(s, q): canonical ranges; the rotation of the angles within
/// kToEulerRotationU of q's; b within kToEulerBU of the oracle's b (b is
/// well conditioned everywhere); away from lock, a and c within
/// kToEulerAngleU of the oracle's.
void check_to_euler(const euler_sequence& s, const quat& q, worst* rot = nullptr, worst* ang = nullptr) {
    const vec3 e = fq::to_euler(s, q);
    EXPECT_TRUE(in_canonical_range(s, e)) << str(q);
    const lm rq = quat_matrix(q);
    const double err = static_cast<double>(rotation_angle(euler_matrix(s, e), rq)) / u;
    if (rot) rot->see(err);
    EXPECT_LE(err, kToEulerRotationU) << name(s) << " q = " << str(q) << " angles " << str(e);
    const langles o = matrix_angles(s, rq);
    const double db = static_cast<double>(std::fabs(e.y - o.b)) / u;
    EXPECT_LE(db, kToEulerBU) << name(s) << " q = " << str(q);
    if (lock_distance(s, o.b) >= kOracleLockDistance) {
        const double da = static_cast<double>(angle_diff(e.x, o.a)) / u;
        const double dc = static_cast<double>(angle_diff(e.z, o.c)) / u;
        if (ang) ang->see(std::fmax(db, std::fmax(da, dc)));
        EXPECT_LE(da, kToEulerAngleU + kOracleAngleU) << name(s) << " q = " << str(q);
        EXPECT_LE(dc, kToEulerAngleU + kOracleAngleU) << name(s) << " q = " << str(q);
    }
}

TEST(FastToEuler, RandomRotationsAgainstTheMatrixRoute) {
    rng r{quatref::test::test_seed()};
    worst rot{"to_euler rotation error, random (u)"}, ang{"to_euler angle error away from lock (u)"};
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (int n = 0; n < 1000; ++n) {
            quat q = r.unit_quat();
            if (n % 3 == 1) q = fq::scale(r.uniform(0.01, 100), q);  // non-unit: the angles of q/|q|
            check_to_euler(s, q, &rot, &ang);
        }
}

TEST(FastToEuler, RoundTripFromCanonicalAngles) {
    // angles -> from_euler -> to_euler: the quaternion is within kFromEulerU of the
    // angles' rotation, the returned angles' rotation within kToEulerRotationU of
    // the quaternion's, so the two angle triples' rotations are within 38.1u; a
    // rotation moved by d moves b by at most d and a, c by at most sqrt2 d /
    // distance (the Euler-rate equations: e.g. for zyx, a' = (w_y sin c + w_z cos c)
    // / cos b, bounded by |w| / cos b, c' = w_x + (...) tan b, by sqrt2 |w| / cos
    // b), to first order (distance >= 2^-7 keeps the second order below 0.01 u).
    rng r{quatref::test::test_seed()};
    worst ang{"round trip angle error x distance to lock (u)"};
    const double d = kFromEulerU + kToEulerRotationU;
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (int n = 0; n < 1000; ++n) {
            const double a = r.uniform(-M_PI, M_PI), c = r.uniform(-M_PI, M_PI);
            const double b = s.i == s.k ? r.uniform(0, M_PI) : r.uniform(-M_PI / 2, M_PI / 2);
            const ld dist = lock_distance(s, b);
            if (dist < kOracleLockDistance) continue;
            const vec3 e = fq::to_euler(s, fq::from_euler(s, {a, b, c}));
            EXPECT_TRUE(in_canonical_range(s, e));
            EXPECT_LE(std::fabs(e.y - b) / u, d) << name(s);
            const double da = static_cast<double>(angle_diff(e.x, a) * dist) / u;
            const double dc = static_cast<double>(angle_diff(e.z, c) * dist) / u;
            ang.see(std::fmax(da, dc));
            EXPECT_LE(da, std::sqrt(2.0) * d) << name(s) << " " << a << " " << b << " " << c;
            EXPECT_LE(dc, std::sqrt(2.0) * d) << name(s) << " " << a << " " << b << " " << c;
        }
}

/// The lock value(s) of b for the sequence: +-pi/2 (Tait-Bryan), 0 and pi (proper).
std::vector<double> lock_angles(const euler_sequence& s) {
    return s.i == s.k ? std::vector<double>{0, M_PI} : std::vector<double>{M_PI / 2, -M_PI / 2};
}

TEST(FastToEuler, NearGimbalLockTheRotationIsRight) {
    // b = lock -+ 10^-k (k = 3 ... 15) and exactly M_PI/2 (a double 6e-17 off the
    // exact lock): a and c are ill-conditioned there, the rotation is not.
    rng r{quatref::test::test_seed()};
    worst rot{"to_euler rotation error near lock (u)"};
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (const double lock : lock_angles(s))
            for (int k = 3; k <= 16; ++k)
                for (int n = 0; n < 20; ++n) {
                    const double eps = k == 16 ? 0.0 : std::pow(10.0, -k);
                    const double b = lock == 0 ? eps : lock == M_PI ? M_PI - eps : lock > 0 ? lock - eps : lock + eps;
                    const quat q = fq::from_euler(s, {r.uniform(-M_PI, M_PI), b, r.uniform(-M_PI, M_PI)});
                    check_to_euler(s, q, &rot);
                }
}

TEST(FastToEuler, ExactGimbalLockSetsTheThirdAngleToZero) {
    // Exactly locked quaternions, built on the axes of the sequence (for extrinsic
    // (i, j, k), those of intrinsic (k, j, i)): with ql' = s ql, Tait-Bryan b = pi/2
    // is q0 = qj, qi = ql'; b = -pi/2 is q0 = -qj, qi = -ql'; proper b = 0 is
    // qj = ql = 0, b = pi is q0 = qi = 0. Section 13: c = 0 exactly (the last
    // rotation applied, for extrinsic too), b the exact lock double, and the
    // rotation right (the whole turn in a).
    rng r{quatref::test::test_seed()};
    worst rot{"to_euler rotation error at exact lock (u)"};
    for (const euler_sequence& s : fq::all_euler_sequences()) {
        const int i = s.extrinsic ? s.k : s.i, j = s.j, l = 3 - i - j;
        const double par = parity(i, j);
        const bool proper = s.i == s.k;
        for (int kind = 0; kind < 2; ++kind)
            for (int n = 0; n < 50; ++n) {
                double c[4] = {0, 0, 0, 0};
                const double x = r.uniform(-1, 1), y = n == 0 ? 0.0 : r.uniform(-1, 1);
                double expected_b;
                if (proper) {
                    if (kind == 0) c[0] = x, c[1 + i] = y, expected_b = 0;          // b = 0
                    else c[1 + j] = x, c[1 + l] = y, expected_b = M_PI;             // b = pi
                } else {
                    const double sg = kind == 0 ? 1 : -1;                           // b = +-pi/2
                    c[0] = x, c[1 + j] = sg * x, c[1 + i] = y, c[1 + l] = sg * par * y;
                    expected_b = sg * M_PI / 2;
                }
                if (x == 0 && y == 0) continue;
                const quat q{c[0], c[1], c[2], c[3]};
                const vec3 e = fq::to_euler(s, q);
                EXPECT_EQ(e.z, 0.0) << name(s) << " " << str(q) << " -> " << str(e);
                EXPECT_EQ(e.y, expected_b) << name(s) << " " << str(q);
                check_to_euler(s, q, &rot);
            }
    }
    // The example of the brief: a quarter turn about y, intrinsic zyx.
    const vec3 e = fq::to_euler(fq::euler_sequence_from_name("intrinsic_zyx"), {1, 0, 1, 0});
    EXPECT_EQ(e.x, 0.0);
    EXPECT_EQ(e.y, M_PI / 2);
    EXPECT_EQ(e.z, 0.0);
    // Locked with a turn: R_z(0.5) R_y(pi/2) = intrinsic zyx (0.5, pi/2, 0); its
    // quaternion q_z(0.5) (.) q_y(pi/2) = (c, 0, 0, s) (.) (1, 0, 1, 0)/sqrt2, up to
    // scale (c, -s, c, s) with c = cos 0.25, s = sin 0.25: locked exactly as doubles.
    const double cq = std::cos(0.25), sq = std::sin(0.25);
    const vec3 t = fq::to_euler(fq::euler_sequence_from_name("intrinsic_zyx"), {cq, -sq, cq, sq});
    EXPECT_EQ(t.z, 0.0);
    EXPECT_EQ(t.y, M_PI / 2);
    // a = 2 atan2(s + s, c + c) (the sums exact): the 1-ulp cq, sq (1.03u and 1.01u
    // relative) turn the pair by at most |sin cos| 2.04u = 0.49u, atan2 adds 1 ulp of a
    // value near 0.25 (u/2), doubled exactly: 1.98u.
    EXPECT_NEAR(t.x, 0.5, 2 * u);
}

/// The 24 rotations of the cube as exact (non-unit) integer quaternions.
std::vector<quat> cube_group() {
    std::vector<quat> g = {{1, 0, 0, 0}};
    for (int a = 0; a < 3; ++a)
        for (const double sg : {1.0, -1.0}) {  // quarter turns
            double c[4] = {1, 0, 0, 0};
            c[1 + a] = sg;
            g.push_back({c[0], c[1], c[2], c[3]});
        }
    g.push_back({0, 1, 0, 0}), g.push_back({0, 0, 1, 0}), g.push_back({0, 0, 0, 1});  // half turns about axes
    for (int a = 0; a < 3; ++a)
        for (const double sg : {1.0, -1.0}) {  // half turns about edge diagonals
            double c[4] = {0, 0, 0, 0};
            c[1 + a] = 1, c[1 + (a + 1) % 3] = sg;
            g.push_back({c[0], c[1], c[2], c[3]});
        }
    for (const double x : {1.0, -1.0})
        for (const double y : {1.0, -1.0})
            for (const double z : {1.0, -1.0}) g.push_back({1, x, y, z});  // third turns
    return g;
}

TEST(FastToEuler, CubeGroupGivesExactMultiplesOfHalfPi) {
    // Every angle is a multiple of pi/2, returned as the double nearest to it
    // (0, +-M_PI/2, M_PI), and the angles' rotation is the input's exactly (the
    // elementary matrices of multiples of pi/2 have entries 0, +-1; compared after
    // rounding the long-double cos/sin of the doubles to the nearest integer).
    const std::vector<quat> g = cube_group();
    ASSERT_EQ(g.size(), 24u);
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (const quat& q0 : g)
            for (const double sign : {1.0, -1.0})
                for (const int k : {0, 700, -700}) {
                    const quat q = fq::scale(sign * std::ldexp(1.0, k), q0);
                    const vec3 e = fq::to_euler(s, q);
                    for (const double x : {e.x, e.y, e.z})
                        EXPECT_TRUE(x == 0 || x == M_PI / 2 || x == -M_PI / 2 || x == M_PI)
                            << name(s) << " " << str(q) << " -> " << str(e);
                    EXPECT_TRUE(in_canonical_range(s, e));
                    const auto turns = [](double x) { return std::nearbyint(x / (M_PI / 2)) * (kPiL / 2); };
                    const lm re = euler_matrix(s, turns(e.x), turns(e.y), turns(e.z));
                    const lm rq = quat_matrix(q);
                    for (int a = 0; a < 3; ++a)
                        for (int b = 0; b < 3; ++b)
                            EXPECT_EQ(std::nearbyint(re.m[a][b]), rq.m[a][b]) << name(s) << " " << str(q);
                }
}

TEST(FastToEuler, HalfTurnsComeBackAsPlusPi) {
    // A half turn about the first axis: a = pi, whether read from q or -q (where
    // sigma and delta come out as -pi/2 and the sum -pi, which the range clamps).
    for (const euler_sequence& s : fq::all_euler_sequences()) {
        const int first = s.i;
        double c[4] = {0, 0, 0, 0};
        c[1 + first] = 1;
        for (const double sg : {1.0, -1.0}) {
            const vec3 e = fq::to_euler(s, {sg * c[0], sg * c[1], sg * c[2], sg * c[3]});
            EXPECT_TRUE(in_canonical_range(s, e)) << name(s);
            // Extrinsic at proper lock puts the turn in a as well; Tait-Bryan (pi, 0, 0).
            EXPECT_EQ(e.x, M_PI) << name(s) << " sign " << sg << " -> " << str(e);
        }
    }
}

TEST(FastToEuler, ExtremeMagnitudesAreScaledAway) {
    // q 2^k for k up to +-1070 (subnormal components included) gives the angles of
    // q (the scaling is by a power of two, exact): the same angles as the unit q,
    // to each one's error (2 x kToEulerAngleU apart at most; a, c compared away
    // from lock), and the rotation check.
    rng r{quatref::test::test_seed()};
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (int n = 0; n < 40; ++n) {
            const quat q = r.unit_quat();
            const vec3 e0 = fq::to_euler(s, q);
            for (const int k : {-1070, -1030, -600, -300, 300, 600, 1000, 1023}) {
                const quat big = {std::ldexp(q.w, k), std::ldexp(q.x, k), std::ldexp(q.y, k), std::ldexp(q.z, k)};
                const vec3 e = fq::to_euler(s, big);
                EXPECT_TRUE(in_canonical_range(s, e));
                // Subnormal components (k <= -1022) lose their low bits: q 2^k is then
                // another quaternion, within 2^-1074 / 2^-1070 ~ 2^-4 of q 2^k relative to
                // its largest component; compare only where it is exact.
                if (k >= -1000) {
                    EXPECT_LE(std::fabs(e.y - e0.y), 2 * kToEulerBU * u) << name(s) << " k " << k;
                    if (lock_distance(s, e0.y) > 0.01) {
                        EXPECT_LE(static_cast<double>(angle_diff(e.x, e0.x)), 2 * kToEulerAngleU * u) << name(s);
                        EXPECT_LE(static_cast<double>(angle_diff(e.z, e0.z)), 2 * kToEulerAngleU * u) << name(s);
                    }
                }
                check_to_euler(s, big);
            }
            // The smallest quaternions: one or two subnormal components.
            check_to_euler(s, {0x1p-1074, 0, 0, 0});
            check_to_euler(s, {0, 0x1p-1074, 0x1p-1073, 0});
            check_to_euler(s, {0x1.8p-1070, 0, 0, -0x1p-1072});
        }
}

TEST(FastToEuler, RefusesNonFiniteAndZeroQuaternions) {
    for (const euler_sequence& s : fq::all_euler_sequences())
        for (const quat q : {quat{0, 0, 0, 0}, quat{-0.0, 0, -0.0, 0}, quat{kNaN, 0, 0, 0}, quat{1, kInf, 0, 0},
                             quat{1, 0, 0, -kInf}, quat{1e300, 1e300, 1e300, kNaN}})
            EXPECT_TRUE(refuses([&] { return fq::to_euler(s, q); }, "to_euler")) << name(s) << " " << str(q);
}

// ---- section 14: Rodrigues parameters ------------------------------------------------

struct lv {
    ld x, y, z;
};
lv L(const vec3& v) { return {v.x, v.y, v.z}; }
lv cross(const lv& a, const lv& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
ld dot(const lv& a, const lv& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// max_i |got_i - want_i| / tol_i (the componentwise error in units of its tolerance).
double ratio(const vec3& got, const lv& want, const lv& tol) {
    const auto one = [](double g, ld w, ld t) {
        if (std::isinf(g) || std::isinf(static_cast<double>(w))) return g == static_cast<double>(w) ? 0.0 : kInf;
        const ld d = std::fabs(g - w);
        return d == 0 ? 0.0 : static_cast<double>(d / t);
    };
    return std::fmax(one(got.x, want.x, tol.x), std::fmax(one(got.y, want.y, tol.y), one(got.z, want.z, tol.z)));
}
/// Relative componentwise tolerance r |want_i|, and an absolute floor of the
/// smallest subnormal (a result that is itself subnormal is granular).
lv rel_tol(const lv& want, ld r) {
    const ld floor = 0x1p-1074L;
    return {r * std::fabs(want.x) + floor, r * std::fabs(want.y) + floor, r * std::fabs(want.z) + floor};
}

TEST(FastRodrigues, ToRodriguesIsTheCorrectlyRoundedQuotient) {
    // g_i = q_i / q0: one division, correctly rounded: within u |g_i| (half an ulp).
    rng r{quatref::test::test_seed()};
    for (int n = 0; n < 5000; ++n) {
        quat q = r.unit_quat();
        if (n % 4 == 1) q = fq::scale(std::ldexp(1.0, static_cast<int>(r.uniform(-1000, 1000))), q);
        const vec3 g = fq::to_rodrigues(q), gm = fq::to_rodrigues({-q.w, -q.x, -q.y, -q.z});
        const lv want = {(ld)q.x / q.w, (ld)q.y / q.w, (ld)q.z / q.w};
        EXPECT_LE(ratio(g, want, rel_tol(want, u)), 1) << str(q);
        EXPECT_EQ(g.x, gm.x);  // the double cover: -q the same (the signs cancel exactly)
        EXPECT_EQ(g.y, gm.y);
        EXPECT_EQ(g.z, gm.z);
    }
    const vec3 g = fq::to_rodrigues({1, 1, 0, -2});  // quarter turn about x and more: exact
    EXPECT_EQ(g.x, 1);
    EXPECT_EQ(g.y, 0);
    EXPECT_EQ(g.z, -2);
}

TEST(FastRodrigues, FromRodriguesAgainstTheFormula) {
    // [1, g] / sqrt(1 + |g|^2): |g|^2 left to right gamma_3 (3u), 1 + |g|^2 one
    // rounding (u, and the 3u scaled by |g|^2/(1 + |g|^2) <= 1: 4u), sqrt halves
    // the relative error and adds u (3u), the division u: 4u relative per
    // component. The scaled path (|g|^2 > 2^900) the same with t^2 + |g'|^2.
    rng r{quatref::test::test_seed()};
    worst w{"from_rodrigues componentwise (u)"};
    for (int n = 0; n < 5000; ++n) {
        const int k = n % 5 == 0 ? static_cast<int>(r.uniform(-1070, 1020)) : static_cast<int>(r.uniform(-8, 8));
        const vec3 g = {std::ldexp(r.uniform(-1, 1), k), std::ldexp(r.uniform(-1, 1), k), std::ldexp(r.uniform(-1, 1), k)};
        const quat q = fq::from_rodrigues(g);
        const lv lg = L(g);
        const ld den = std::sqrt(1 + dot(lg, lg));
        const lv want = {lg.x / den, lg.y / den, lg.z / den};
        const ld ww = 1 / den;
        const double e = std::fmax(ratio({q.x, q.y, q.z}, want, rel_tol(want, u)),
                                   ratio({q.w, 0, 0}, {ww, 0, 0}, rel_tol({ww, 0, 0}, u)));
        w.see(e);
        EXPECT_LE(e, 4) << str(g);
        EXPECT_GT(q.w, 0) << str(g);  // scalar part positive (2^-k / r with k <= 1023: never 0)
    }
    const quat id = fq::from_rodrigues({0, 0, 0});
    EXPECT_EQ(id.w, 1);
    EXPECT_EQ(id.x, 0);
    const quat huge = fq::from_rodrigues({0x1p1023, 0, 0});  // a turn 2^-1023 short of pi
    EXPECT_EQ(huge.x, 1);
    EXPECT_EQ(huge.w, 0x1p-1023);
    EXPECT_TRUE(refuses([] { return fq::from_rodrigues({kNaN, 0, 0}); }, "from_rodrigues"));
    EXPECT_TRUE(refuses([] { return fq::from_rodrigues({0, kInf, 0}); }, "from_rodrigues"));
}

TEST(FastRodrigues, ToRodriguesRefusesHalfTurnsAndBadInput) {
    for (const quat q : {quat{0, 1, 0, 0}, quat{-0.0, 0.5, 0.5, 0}, quat{0, 0, 0, 0}, quat{kNaN, 1, 0, 0},
                         quat{1, 0, kInf, 0}})
        EXPECT_TRUE(refuses([&] { return fq::to_rodrigues(q); }, "to_rodrigues")) << str(q);
}

/// (g1 + g2 + g2 x g1)/(1 - g2.g1) and its tolerance for the compensated
/// evaluation: numerator n_i and denominator d each within u |exact| +
/// 64 u^2 (sum of its terms' magnitudes) (Sum2/Dot2 with at most 7 terms:
/// gamma_6^2 < 37 u^2, rounded up), the quotient one rounding more (u).
/// The exact value in binary128 (__float128: every product of two doubles
/// exact, each sum within 2^-113 of its terms, so d within 2^-111 even where
/// it cancels to 2^-60: long double's 2^-64 would not do there).
void compose_oracle(const vec3& g2, const vec3& g1, lv& want, lv& tol) {
    using xq = __float128;
    const xq ax = g2.x, ay = g2.y, az = g2.z, bx = g1.x, by = g1.y, bz = g1.z;
    const xq d = 1 - (ax * bx + ay * by + az * bz);
    want = {static_cast<ld>((ax + bx + (ay * bz - az * by)) / d), static_cast<ld>((ay + by + (az * bx - ax * bz)) / d),
            static_cast<ld>((az + bz + (ax * by - ay * bx)) / d)};
    const lv a = L(g2), b = L(g1);
    const ld D = 1 + std::fabs(a.x * b.x) + std::fabs(a.y * b.y) + std::fabs(a.z * b.z);
    const lv N = {std::fabs(a.x) + std::fabs(b.x) + std::fabs(a.y * b.z) + std::fabs(a.z * b.y),
                  std::fabs(a.y) + std::fabs(b.y) + std::fabs(a.z * b.x) + std::fabs(a.x * b.z),
                  std::fabs(a.z) + std::fabs(b.z) + std::fabs(a.x * b.y) + std::fabs(a.y * b.x)};
    const ld ad = std::fabs(static_cast<ld>(d));
    const ld e2 = 64.0L * u * u, rd = u + e2 * D / ad;
    const auto t = [&](ld w, ld n) { return std::fabs(w) * (rd + 2 * u) + e2 * n / ad + 0x1p-1074L; };
    tol = {t(want.x, N.x), t(want.y, N.y), t(want.z, N.z)};
}

TEST(FastRodrigues, ComposeAgainstTheFormulaEvenNearItsSingularity) {
    rng r{quatref::test::test_seed()};
    worst w{"compose_rodrigues, in units of its derived tolerance"};
    for (int n = 0; n < 5000; ++n) {
        vec3 g1 = r.vec(-3, 3), g2 = r.vec(-3, 3);
        if (n % 3 == 1) {
            // Near the singularity g2.g1 = 1: g2 = g1 / |g1|^2 (rounded), nudged.
            const double n2 = g1.x * g1.x + g1.y * g1.y + g1.z * g1.z;
            const double f = (1 + std::ldexp(r.uniform(-1, 1), -static_cast<int>(r.uniform(10, 50)))) / n2;
            g2 = {g1.x * f + r.uniform(-1e-3, 1e-3), g1.y * f, g1.z * f};
        }
        lv want, tol;
        if ((__float128)1 - ((__float128)g2.x * g1.x + (__float128)g2.y * g1.y + (__float128)g2.z * g1.z) == 0) continue;
        compose_oracle(g2, g1, want, tol);
        const vec3 g = fq::compose_rodrigues(g2, g1);
        const double e = ratio(g, want, tol);
        w.see(e);
        EXPECT_LE(e, 1) << str(g2) << " then " << str(g1);
    }
    // Composition is the quaternion product (section 14): first g1, then g2. Both
    // against the exact G = vec(P)/P0, P = Q2 (.) Q1 (Q_k = from_rodrigues(g_k) exact,
    // unit): g within compose's own tolerance above; via = to_rodrigues(p) with p the
    // product of the rounded q_k (4u relative per component each, FromRodrigues
    // above: |q_k - Q_k| <= 4u, which moves each component of the product by at most
    // 4u + 4u) and its rounding (4.03125u |q2||q1|, the product's budget): p within
    // E = 12.04u of P per component, so p_i / p0 within E (1 + |G_i|) / (|P0| - E) of
    // G_i, and the division u |via_i| more. |P0| = |1 - g2.g1| / sqrt((1 + |g2|^2)(1 +
    // |g1|^2)) (in binary128, as the oracle's d). A reversed cross product errs by O(1).
    for (int n = 0; n < 200; ++n) {
        const vec3 g1 = r.vec(-1, 1), g2 = r.vec(-1, 1);
        const quat p = fq::product(fq::from_rodrigues(g2), fq::from_rodrigues(g1));
        const vec3 via = fq::to_rodrigues(p), g = fq::compose_rodrigues(g2, g1);
        lv want, tol;
        compose_oracle(g2, g1, want, tol);
        using xq = __float128;
        const xq d = 1 - ((xq)g2.x * g1.x + (xq)g2.y * g1.y + (xq)g2.z * g1.z);
        const ld P0 = std::fabs(static_cast<ld>(d)) / std::sqrt((1 + dot(L(g2), L(g2))) * (1 + dot(L(g1), L(g1))));
        const ld E = 12.04L * u;
        ASSERT_GT(P0, E) << str(g2) << " then " << str(g1);
        const auto t = [&](ld ti, ld wi, double vi) { return ti + E * (1 + std::fabs(wi)) / (P0 - E) + u * std::fabs(vi); };
        EXPECT_LE(std::fabs(g.x - via.x), t(tol.x, want.x, via.x)) << str(g2) << " then " << str(g1);
        EXPECT_LE(std::fabs(g.y - via.y), t(tol.y, want.y, via.y)) << str(g2) << " then " << str(g1);
        EXPECT_LE(std::fabs(g.z - via.z), t(tol.z, want.z, via.z)) << str(g2) << " then " << str(g1);
    }
}

TEST(FastRodrigues, ComposeExtremeOperandsAndRefusals) {
    // Operands beyond 2^300 take the wide path; each check against the formula in
    // long double (exponent range 2^+-16382) with the plain-rounding tolerance of
    // that path: numerator and denominator sums of up to four terms (gamma_3 of
    // their magnitudes), the division u: 4u of the terms' magnitudes / |d|.
    const vec3 cases[][2] = {
        {{1e300, 0, 0}, {0, 1e300, 0}},        // 1 - g2.g1 = 1 exactly; z = 1e600 overflows
        {{1e200, -1, 0}, {1e200, 1, 0}},       // the 1 is negligible: ~ -(g1 + g2 + cross) / 1e400
        {{1e-300, 2e-300, 0}, {3e-300, 0, 1e-310}},  // tiny: plain sums
        {{1e305, 1e305, 0}, {-1e-305, 1e-305, 0}},   // g2.g1 = 0: den 1, cross 2
        {{0x1p1000, 0, 0}, {0x1p-1000, 0, 0}},       // g2.g1 = 1: singular
    };
    for (int n = 0; n < 4; ++n) {
        const vec3 g2 = cases[n][0], g1 = cases[n][1];
        const lv a = L(g2), b = L(g1), c = cross(a, b);
        const ld d = 1 - dot(a, b);
        const ld D = 1 + std::fabs(a.x * b.x) + std::fabs(a.y * b.y) + std::fabs(a.z * b.z);
        const lv want = {(a.x + b.x + c.x) / d, (a.y + b.y + c.y) / d, (a.z + b.z + c.z) / d};
        const lv N = {std::fabs(a.x) + std::fabs(b.x) + std::fabs(a.y * b.z) + std::fabs(a.z * b.y),
                      std::fabs(a.y) + std::fabs(b.y) + std::fabs(a.z * b.x) + std::fabs(a.x * b.z),
                      std::fabs(a.z) + std::fabs(b.z) + std::fabs(a.x * b.y) + std::fabs(a.y * b.x)};
        const auto t = [&](ld w, ld nn) { return 4 * u * (nn / std::fabs(d) + std::fabs(w) * D / std::fabs(d)) + 0x1p-1074L; };
        const lv tol = {t(want.x, N.x), t(want.y, N.y), t(want.z, N.z)};
        const vec3 g = fq::compose_rodrigues(g2, g1);
        EXPECT_LE(ratio(g, want, tol), 1) << n << ": " << str(g);
    }
    const vec3 over = fq::compose_rodrigues({1e300, 0, 0}, {0, 1e300, 0});
    EXPECT_EQ(over.x, 1e300);
    EXPECT_EQ(over.y, 1e300);
    EXPECT_EQ(over.z, kInf);  // (g2 x g1)_z = +1e600: beyond the doubles
    EXPECT_TRUE(refuses([&] { return fq::compose_rodrigues(cases[4][0], cases[4][1]); }, "compose_rodrigues"));
    EXPECT_TRUE(refuses([] { return fq::compose_rodrigues({1, 0, 0}, {1, 0, 0}); }, "compose_rodrigues"));
    EXPECT_TRUE(refuses([] { return fq::compose_rodrigues({0.5, 0.5, 0}, {1, 1, 0}); }, "compose_rodrigues"));
    EXPECT_TRUE(refuses([] { return fq::compose_rodrigues({kNaN, 0, 0}, {1, 0, 0}); }, "compose_rodrigues"));
    EXPECT_TRUE(refuses([] { return fq::compose_rodrigues({0, 0, 0}, {0, -kInf, 0}); }, "compose_rodrigues"));
}

// ---- section 14: modified Rodrigues parameters -----------------------------------------

TEST(FastMrp, ToMrpAgainstTheFormula) {
    // p = v_c / (|q| + q0_c) (canonical sign): |q| from the pairwise sum of squares
    // (gamma_3: 1.5u after the square root, + u), + q0 (no cancellation: u, and
    // the 2.5u scaled by |q|/(|q| + q0) <= 1), the division u: 4.5u relative per
    // component.
    rng r{quatref::test::test_seed()};
    worst w{"to_mrp componentwise (u)"};
    for (int n = 0; n < 5000; ++n) {
        quat q = r.unit_quat();
        if (n % 5 == 1) q.w = 0;  // half turns: |p| = 1, the canonical sign of v
        if (n % 4 == 2) q = fq::scale(std::ldexp(1.0, static_cast<int>(r.uniform(-1000, 1000))), q);
        const vec3 p = fq::to_mrp(q), pm = fq::to_mrp({-q.w, -q.x, -q.y, -q.z});
        const ld nq = std::sqrt((ld)q.w * q.w + (ld)q.x * q.x + (ld)q.y * q.y + (ld)q.z * q.z);
        const ld first = q.w != 0 ? q.w : q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
        const ld sg = first < 0 ? -1 : 1, den = nq + std::fabs((ld)q.w);
        const lv want = {sg * q.x / den, sg * q.y / den, sg * q.z / den};
        const double e = ratio(p, want, rel_tol(want, u));
        w.see(e);
        EXPECT_LE(e, 4.5) << str(q);
        EXPECT_EQ(p.x, pm.x);  // q and -q: the same canonical quaternion, bit for bit
        EXPECT_EQ(p.y, pm.y);
        EXPECT_EQ(p.z, pm.z);
        // |p| <= 1 (section 14) to rounding: 4.5u per component, |p|^2 <= 1 + 9u + 3u.
        EXPECT_LE(p.x * p.x + p.y * p.y + p.z * p.z, 1 + 12 * u) << str(q);
    }
    const vec3 h = fq::to_mrp({0, -3, 4, 0});  // half turn: v / |v|, first non-zero positive
    EXPECT_EQ(h.x, 0.6);
    EXPECT_EQ(h.y, -0.8);
    EXPECT_EQ(h.z, 0);
    const vec3 s = fq::to_mrp({0x1p-1074, 0, 0x1p-1074, 0});  // subnormal: scaled, exact quarter turn's tan(pi/8)
    EXPECT_EQ(s.x, 0);
    const ld t8 = std::sqrt(2.0L) - 1;  // tan(pi/8) = sqrt2 - 1 = 1 / (sqrt2 + 1): 4.5u relative, as above
    EXPECT_LE(std::fabs(s.y - t8), 4.5L * u * t8);
    for (const quat q : {quat{0, 0, 0, 0}, quat{kNaN, 0, 0, 0}, quat{1, 0, kInf, 0}})
        EXPECT_TRUE(refuses([&] { return fq::to_mrp(q); }, "to_mrp")) << str(q);
}

/// [1 - |p|^2, 2p] / (1 + |p|^2), and its per-component tolerance for the
/// implementation's evaluation (section 14's inverse): compensated path
/// (|p|^2 in [1/4, 4]): m = 1 - |p|^2 within u |m| + 64 u^2 (1 + |p|^2) (Sum2
/// over 7 terms), d = 2 - m one rounding (u d) plus m's error; plain path: m
/// and d within 3u |p|^2 (the left-to-right squares, gamma_3) + u of
/// themselves. Then w = m/d and x_i = 2 p_i / d (2 p_i exact): the relative
/// errors add, + u each.
void from_mrp_oracle(const vec3& p, ld& ww, lv& want, ld& tolw, lv& tol) {
    // The exact value in binary128: |p|^2 within 2^-112 of itself, so 1 - |p|^2
    // accurate where it cancels to 2^-52 (long double's 2^-64 would not do).
    using xq = __float128;
    const xq px = p.x, py = p.y, pz = p.z, q2 = px * px + py * py + pz * pz;
    const ld n2 = static_cast<ld>(q2), m = static_cast<ld>(1 - q2), d = static_cast<ld>(1 + q2);
    ww = static_cast<ld>((1 - q2) / (1 + q2));
    want = {static_cast<ld>(2 * px / (1 + q2)), static_cast<ld>(2 * py / (1 + q2)), static_cast<ld>(2 * pz / (1 + q2))};
    ld em, ed;  // absolute errors of m and d
    if (n2 >= 0.25L && n2 <= 4) {
        em = u * std::fabs(m) + 64.0L * u * u * (1 + n2);
        ed = u * d + em;
    } else {
        em = 3 * u * n2 + u * std::fabs(m);
        ed = 3 * u * n2 + u * d;
    }
    const ld rd = ed / d;
    tolw = em / d + std::fabs(ww) * (rd + u) + 0x1p-1074L;
    tol = rel_tol(want, rd + u);
}

TEST(FastMrp, FromMrpAgainstTheFormulaNearTheUnitSphereAndAtExtremes) {
    rng r{quatref::test::test_seed()};
    worst w{"from_mrp, in units of its derived tolerance"};
    for (int n = 0; n < 6000; ++n) {
        vec3 p = r.vec(-1, 1);
        const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        if (n % 3 == 0) {
            // |p| = 1 + 2^-k, k in [1, 52]: the plain 1 - |p|^2 would lose k bits.
            const double f = (1 + std::ldexp(r.uniform(-1, 1), -static_cast<int>(r.uniform(1, 52)))) / len;
            p = {p.x * f, p.y * f, p.z * f};
        } else if (n % 3 == 1) {
            const double f = std::ldexp(1.0, static_cast<int>(r.uniform(-1070, 1020)));
            p = {p.x * f, p.y * f, p.z * f};
        }
        ld ww, tw;
        lv want, tol;
        from_mrp_oracle(p, ww, want, tw, tol);
        const quat q = fq::from_mrp(p);
        const double e = std::fmax(ratio({q.x, q.y, q.z}, want, tol), ratio({q.w, 0, 0}, {ww, 0, 0}, {tw, 1, 1}));
        w.see(e);
        EXPECT_LE(e, 1) << str(p);
    }
    // Exact cases: the identity, a half turn (|p| = 1: w = 0 exactly), a huge shadow.
    const quat id = fq::from_mrp({0, 0, 0}), half = fq::from_mrp({0, 1, 0}), big = fq::from_mrp({0, 0, 0x1p1000});
    EXPECT_EQ(id.w, 1);
    EXPECT_EQ(half.w, 0);
    EXPECT_EQ(half.y, 1);
    EXPECT_EQ(big.w, -1);
    EXPECT_EQ(big.z, 0x1p-999);
    EXPECT_TRUE(refuses([] { return fq::from_mrp({kNaN, 0, 0}); }, "from_mrp"));
    EXPECT_TRUE(refuses([] { return fq::from_mrp({0, 0, -kInf}); }, "from_mrp"));
}

TEST(FastMrp, ShadowSetIsTheSameRotation) {
    // mrp_shadow(p) = -p / |p|^2 within 4u relative per component (|p|^2 gamma_3,
    // the division u; the scaled path the same plus an exact power of two); and from_mrp(p) = -from_mrp(p_s) as quaternions,
    // both within their own tolerances of the exact from_mrp(p) (whose negation
    // is the exact from_mrp of the exact shadow).
    rng r{quatref::test::test_seed()};
    worst w{"mrp_shadow componentwise (u)"};
    for (int n = 0; n < 5000; ++n) {
        vec3 p = r.vec(-1, 1);
        if (n % 2 == 1) {
            const double f = std::ldexp(1.0, static_cast<int>(r.uniform(-1000, 1000)));
            p = {p.x * f, p.y * f, p.z * f};
        }
        const vec3 s = fq::mrp_shadow(p);
        const lv lp = L(p);
        const ld n2 = dot(lp, lp);
        const lv want = {-lp.x / n2, -lp.y / n2, -lp.z / n2};
        const double e = ratio(s, want, rel_tol(want, 4 * u));
        w.see(e * 4);
        EXPECT_LE(e, 1) << str(p);
        if (n % 2 == 0) {
            // The shadow identity (section 14), in the range where neither side is extreme.
            ld ww, tw, ws, tws;
            lv wv, tv, wsv, tsv;
            from_mrp_oracle(p, ww, wv, tw, tv);
            const quat q = fq::from_mrp(p), qs = fq::from_mrp(s);
            from_mrp_oracle(s, ws, wsv, tws, tsv);
            // qs is within its tolerance of the exact from_mrp(s), which is within
            // (its sensitivity to s's 4u relative error: |d q / d p| |p| <= 2 |p|/(1 + |p|^2)
            // <= 1 per component, i.e. 4u) of -from_mrp(p).
            const ld extra = 4 * u;
            EXPECT_LE(std::fabs(-qs.w - ww), tws + tw + extra) << str(p);
            EXPECT_LE(std::fabs(-qs.x - wv.x), tsv.x + tv.x + extra) << str(p);
            EXPECT_LE(std::fabs(-qs.y - wv.y), tsv.y + tv.y + extra) << str(p);
            EXPECT_LE(std::fabs(-qs.z - wv.z), tsv.z + tv.z + extra) << str(p);
            EXPECT_LE(std::fabs(q.w - ww), tw) << str(p);
        }
    }
    // Extremes: no overflow or underflow in |p|^2. Against -p/|p|^2 of the doubles in
    // long double (no overflow there), within the 4u relative above.
    const auto shadow_ld = [](const vec3& p) {
        const lv lp = L(p);
        const ld n2 = dot(lp, lp);
        return lv{-lp.x / n2, -lp.y / n2, -lp.z / n2};
    };
    const vec3 a = fq::mrp_shadow({1e-300, 0, 0}), b = fq::mrp_shadow({1e300, -1e300, 0});
    EXPECT_EQ(a.x, -1e300);
    EXPECT_LE(ratio(b, shadow_ld({1e300, -1e300, 0}), rel_tol(shadow_ld({1e300, -1e300, 0}), 4 * u)), 1) << str(b);
    const vec3 c = fq::mrp_shadow({1e-160, 1e-160, 1e-160});  // |p|^2 subnormal
    EXPECT_LE(ratio(c, shadow_ld({1e-160, 1e-160, 1e-160}), rel_tol(shadow_ld({1e-160, 1e-160, 1e-160}), 4 * u)), 1)
        << str(c);
    EXPECT_EQ(fq::mrp_shadow({0x1p-1074, 0, 0}).x, -kInf);  // -2^1074: beyond the doubles
    EXPECT_TRUE(refuses([] { return fq::mrp_shadow({0, 0, 0}); }, "mrp_shadow"));
    EXPECT_TRUE(refuses([] { return fq::mrp_shadow({-0.0, 0, 0}); }, "mrp_shadow"));
    EXPECT_TRUE(refuses([] { return fq::mrp_shadow({kNaN, 1, 0}); }, "mrp_shadow"));
}

TEST(FastMrp, RoundTripKeepsTheShadowConvention) {
    // to_mrp(from_mrp(p)) = p for |p| < 1 and the shadow for |p| > 1 (to_mrp
    // returns |p| <= 1), relative per component. to_mrp is scale-invariant, so
    // from_mrp's common factor 1/d drops out: what it sees is [m (1 + a), 2 p_i (1 +
    // b_i)] with |b_i| <= u (the division) and |a| <= em/|m| + u (from_mrp_oracle:
    // plain path 3u n2/|m| + 2u, compensated 2u + O(u^2)). Its denominator |q| + |q0|
    // (exactly 2, or 2 n2 for the shadow) then moves by the relative |m| a/d + 2 n2 b/d
    // (resp. |m| a/d + 2b/d), the numerator by b_i, and to_mrp adds its own 4.5u.
    // |p| <= 0.9 (n2 <= 0.81): plain path (n2 < 1/4) u + (2 + n2)/(1 + n2) u + 0.4u +
    // 4.5u <= 7.9u, compensated u + 1.2u + 0.9u + 4.5u. |p| >= 1.1 (n2 in [1.21, 12]):
    // plain (n2 > 4) u + (5 n2 - 2)/(n2 + 1) u + 0.4u + 4.5u <= 10.4u, compensated u +
    // 1.2u + 0.9u + 4.5u; and the computed shadow compared with is itself within 4u:
    // 14.4u. (Only |p| <= 0.9 or >= 1.1 is drawn: nearer |p| = 1 the map is
    // ill-conditioned.)
    rng r{quatref::test::test_seed()};
    for (int n = 0; n < 2000; ++n) {
        const vec3 p = r.vec(-2, 2);
        const double len = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        if (len > 0.9 && len < 1.1) continue;
        const vec3 back = fq::to_mrp(fq::from_mrp(p)), want = len < 1 ? p : fq::mrp_shadow(p);
        const double k = (len < 1 ? 7.9 : 14.4) * u;
        EXPECT_LE(std::fabs(back.x - want.x), k * std::fabs(want.x)) << str(p);
        EXPECT_LE(std::fabs(back.y - want.y), k * std::fabs(want.y)) << str(p);
        EXPECT_LE(std::fabs(back.z - want.z), k * std::fabs(want.z)) << str(p);
    }
}

// ---- section 14: kinematics ---------------------------------------------------------------

struct lq {
    ld w, x, y, z;
};
lq mul(const lq& a, const lq& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
/// q' = 1/2 q (.) [0, w] (section 9), exact inputs, long double.
lq qdot(const lq& q, const lv& w) {
    const lq d = mul(q, {0, w.x, w.y, w.z});
    return {d.w / 2, d.x / 2, d.y / 2, d.z / 2};
}
/// Analytic oracle: g = v / q0 with q = [1, g] (any scale), so g' = v' - g q0'
/// (the quotient rule at q0 = 1).
lv rodrigues_rate_oracle(const vec3& g, const vec3& w) {
    const lq q{1, g.x, g.y, g.z};
    const lq d = qdot(q, L(w));
    return {d.x - g.x * d.w, d.y - g.y * d.w, d.z - g.z * d.w};
}
/// Analytic oracle: p = v / (1 + q0) for the unit q = [1 - |p|^2, 2p]/(1 + |p|^2):
/// p' = (v' (1 + q0) - v q0') / (1 + q0)^2, with 1 + q0 = 2 / (1 + |p|^2) (not
/// formed as 1 + q0, which cancels for the shadow sets, where q0 ~ -1).
lv mrp_rate_oracle(const vec3& p, const vec3& w) {
    const lv lp = L(p);
    const ld n2 = dot(lp, lp), den = 1 + n2;
    const lq q{(1 - n2) / den, 2 * lp.x / den, 2 * lp.y / den, 2 * lp.z / den};
    const lq d = qdot(q, L(w));
    const ld s = 2 / den;
    return {(d.x * s - q.x * d.w) / (s * s), (d.y * s - q.y * d.w) / (s * s), (d.z * s - q.z * d.w) / (s * s)};
}
/// The rate formula's rounding: 1/2 (w + (g x w + g (g.w))): each component's
/// terms are |w_i|, |g_j w_k| + |g_k w_j| and |g_i| sum |g_j w_j|; the dot
/// product gamma_3, its product with g_i u more, the cross product's two
/// products and difference gamma_2, the two sums u each: within gamma_6 (6u,
/// rounded up) of the terms' magnitude, halved exactly. MRP: (1 - |p|^2) w_i
/// adds |1 - |p|^2| |w_i| (compensated m: u, the product u) and the 2 (...)
/// term the same 6u: in both cases 6u of the magnitude, times the factor.
lv rate_tol(const vec3& x, const vec3& w, ld m, ld factor) {
    const lv a = L(x), b = L(w);
    const ld dm = std::fabs(a.x * b.x) + std::fabs(a.y * b.y) + std::fabs(a.z * b.z);
    const ld B = factor == 0.5L ? 1 : 2;
    const auto t = [&](ld wi, ld c1, ld c2, ld xi) {
        return factor * 6 * u * (std::fabs(m * wi) + B * (std::fabs(c1) + std::fabs(c2) + std::fabs(xi) * dm)) + 0x1p-1074L;
    };
    return {t(b.x, a.y * b.z, a.z * b.y, a.x), t(b.y, a.z * b.x, a.x * b.z, a.y), t(b.z, a.x * b.y, a.y * b.x, a.z)};
}

TEST(FastRates, RatesAgainstTheQuaternionKinematics) {
    rng r{quatref::test::test_seed()};
    worst wg{"rodrigues_rate, in units of its derived tolerance"}, wp{"mrp_rate, in units of its derived tolerance"};
    for (int n = 0; n < 5000; ++n) {
        vec3 x = r.vec(-2, 2), w = r.vec(-3, 3);
        if (n % 4 == 1) {
            const double f = std::ldexp(1.0, static_cast<int>(r.uniform(-400, 400)));
            w = {w.x * f, w.y * f, w.z * f};  // the wide path when |w| leaves [2^-300, 2^300]
        }
        if (n % 4 == 2) {
            const double f = std::ldexp(1.0, static_cast<int>(r.uniform(-400, 400)));
            x = {x.x * f, x.y * f, x.z * f};
        }
        if (n % 4 == 3) {  // near |p| = 1, where 1 - |p|^2 cancels
            const double len = std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z);
            const double f = (1 + std::ldexp(r.uniform(-1, 1), -static_cast<int>(r.uniform(1, 52)))) / len;
            x = {x.x * f, x.y * f, x.z * f};
        }
        const double eg = ratio(fq::rodrigues_rate(x, w), rodrigues_rate_oracle(x, w), rate_tol(x, w, 1, 0.5L));
        wg.see(eg);
        EXPECT_LE(eg, 1) << "g " << str(x) << " w " << str(w);
        const ld m = 1 - dot(L(x), L(x));
        const double ep = ratio(fq::mrp_rate(x, w), mrp_rate_oracle(x, w), rate_tol(x, w, m, 0.25L));
        wp.see(ep);
        EXPECT_LE(ep, 1) << "p " << str(x) << " w " << str(w);
    }
}

TEST(FastRates, RatesAgainstACentralFiniteDifference) {
    // The parameters of q(t) = q0 (.) exp([0, w t / 2]) (section 9's closed form),
    // in long double, differentiated at t = 0 by the sixth-order central difference
    // D(h) = (45 (f1 - f-1) - 9 (f2 - f-2) + (f3 - f-3)) / (60 h), h = 2^-12.
    // Its error: rounding of the f's (each within 32 eps_ld |f|-ish: sinl, cosl,
    // a product and a quotient, eps_ld = 2^-64), times 110/60 / h; truncation
    // estimated by |D(h) - D(2h)| (which is about 63 times the truncation error of
    // D(h)), counted twice. Tolerance: that, plus the double formula's rate_tol.
    rng r{quatref::test::test_seed()};
    const ld h = 0x1p-12L, eps = 0x1p-64L;
    for (int n = 0; n < 300; ++n) {
        const quat q0 = r.unit_quat();
        const vec3 w = r.vec(-2, 2);
        const lq lq0{q0.w, q0.x, q0.y, q0.z};
        const lv lw = L(w);
        const ld wn = std::sqrt(dot(lw, lw));
        const auto q_at = [&](ld t) {
            const ld a = wn * t / 2, s = wn == 0 ? t / 2 : std::sin(a) / wn;
            return mul(lq0, {std::cos(a), s * lw.x, s * lw.y, s * lw.z});
        };
        for (int kind = 0; kind < 2; ++kind) {
            const auto f = [&](ld t) {
                lq q = q_at(t);
                if (kind == 1 && lq0.w < 0) q = {-q.w, -q.x, -q.y, -q.z};  // MRP of the canonical sign at t = 0
                const ld den = kind == 0 ? q.w : 1 + q.w;                    // g = v/q0, p = v/(1 + q0)
                return lv{q.x / den, q.y / den, q.z / den};
            };
            if (kind == 0 && std::fabs(q0.w) < 0.2) continue;  // g large and steep near q0 = 0
            const auto D = [&](ld hh) {
                lv d[7];
                for (int k = -3; k <= 3; ++k) d[k + 3] = f(k * hh);
                const auto c = [&](ld lv::*m) {
                    return (45 * (d[4].*m - d[2].*m) - 9 * (d[5].*m - d[1].*m) + (d[6].*m - d[0].*m)) / (60 * hh);
                };
                return lv{c(&lv::x), c(&lv::y), c(&lv::z)};
            };
            const lv d1 = D(h), d2 = D(2 * h), f0 = f(0);
            const vec3 x = {static_cast<double>(f0.x), static_cast<double>(f0.y), static_cast<double>(f0.z)};
            const vec3 got = kind == 0 ? fq::rodrigues_rate(x, w) : fq::mrp_rate(x, w);
            const lv base = kind == 0 ? rate_tol(x, w, 1, 0.5L) : rate_tol(x, w, 1 - dot(L(x), L(x)), 0.25L);
            // x is f(0) rounded to doubles (u relative per component): the rate moves by at
            // most |d rate / d x| u |x|, bounded by (|w| (1 + 3|x|)) u |x| (the formula's
            // derivative, with the 1/2 or 1/4 factor rounded up to 1).
            const ld fmag = std::sqrt(dot(f0, f0));
            const ld input = wn * (1 + 3 * fmag) * u * fmag;
            const ld roundoff = 110.0L / 60 * 32 * eps * (1 + fmag) / h;
            const auto tol = [&](ld b, ld a1, ld a2) { return b + input + roundoff + 2 * std::fabs(a1 - a2); };
            const lv t = {tol(base.x, d1.x, d2.x), tol(base.y, d1.y, d2.y), tol(base.z, d1.z, d2.z)};
            EXPECT_LE(ratio(got, d1, t), 1) << (kind ? "mrp" : "rodrigues") << " q0 " << str(q0) << " w " << str(w);
        }
    }
}

TEST(FastRates, ExtremeOperandsNoSpuriousOverflowOrUnderflow) {
    // g huge, w of order 1: the g (g.w) term is zero here, and the w term (1/2)
    // must survive next to the g x w term of 1e300.
    const vec3 a = fq::rodrigues_rate({1e300, 0, 0}, {0, 0, 1});
    EXPECT_EQ(a.x, 0);
    EXPECT_EQ(a.y, -5e299);
    EXPECT_EQ(a.z, 0.5);
    // g.w overflows (1e310) but g_y (g.w) = 1e10 does not: y = 5e9, z = -5e-291, x = inf (the
    // exact 5e609 is beyond the doubles).
    // Each against its long-double oracle (exponent range 2^+-16382: no overflow)
    // within rate_tol, the formula's 6u of the terms' magnitude times 1/2 or 1/4 (an
    // infinite result must be the oracle's, beyond the doubles, exactly).
    const vec3 bg{1e300, 1e-300, 0}, bw{1e10, 0, 0};
    const vec3 b = fq::rodrigues_rate(bg, bw);
    EXPECT_TRUE(std::isinf(b.x) && b.x > 0);
    EXPECT_LE(ratio(b, rodrigues_rate_oracle(bg, bw), rate_tol(bg, bw, 1, 0.5L)), 1) << str(b);  // y 5e9, z -5e-291
    // Tiny rate, huge MRP: 1/4 ((1 - |p|^2) w + ...) with |p|^2 = 1e400: y = (1 - 1e400)
    // 1e-200 / 4, z = 2 (p x w)_z / 4 = 2 (1e200 1e-200) / 4.
    const vec3 cp{1e200, 0, 0}, cw{0, 1e-200, 0};
    const vec3 c = fq::mrp_rate(cp, cw);
    EXPECT_LE(ratio(c, mrp_rate_oracle(cp, cw), rate_tol(cp, cw, 1 - dot(L(cp), L(cp)), 0.25L)), 1) << str(c);
    EXPECT_EQ(c.x, 0);
    // Zero operands.
    const vec3 z = fq::rodrigues_rate({1e300, 1, 1}, {0, 0, 0}), y = fq::mrp_rate({0, 0, 0}, {1e-310, 0, 4e300});
    EXPECT_EQ(z.x, 0);
    EXPECT_EQ(y.z, 1e300);
    EXPECT_EQ(y.x, 1e-310 / 4);
    for (const vec3 bad : {vec3{kNaN, 0, 0}, vec3{0, kInf, 0}}) {
        EXPECT_TRUE(refuses([&] { return fq::rodrigues_rate(bad, {1, 0, 0}); }, "rodrigues_rate"));
        EXPECT_TRUE(refuses([&] { return fq::rodrigues_rate({1, 0, 0}, bad); }, "rodrigues_rate"));
        EXPECT_TRUE(refuses([&] { return fq::mrp_rate(bad, {1, 0, 0}); }, "mrp_rate"));
        EXPECT_TRUE(refuses([&] { return fq::mrp_rate({1, 0, 0}, bad); }, "mrp_rate"));
    }
}

}  // namespace

// Regression, found by the golden vectors (rodrigues.json test 2f15c9e16509be52):
// a q0 of 2^-551 beside a vector part of 2^994 flushed to 0 when to_mrp scaled
// q by a power of two before choosing the canonical sign, so the sign came
// from the vector part and p came back as -p (|p| = 1 - 2^-1545: p and -p are
// not the same parameters; only p has the canonical quaternion's sign).
TEST(FastMrp, RegressionTinyScalarPartKeepsTheCanonicalSign) {
    const quatref::fast::quat q{0x1.50c884cc36079p-551, 0x1.aa59343a78da6p-703, -0x1.3ea398e9c1545p-407,
                                -0x1.42bce6230225bp+994};
    const quatref::fast::vec3 p = quatref::fast::to_mrp(q);
    EXPECT_EQ(p.z, -1.0);  // v/(|q| + q0) with q0 > 0: -1 to within 2^-1545, i.e. exactly -1 in double
    EXPECT_EQ(p.x, 0.0);   // 2^-703 / 2^994 underflows to 0 (below 2^-1074)
}

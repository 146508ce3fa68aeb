// quatref::fast::from_two_vectors (impl/include/quatref/fast/operations.hpp)
// against the reference (reference/include/quatref/reference/two_vectors.hpp,
// CONVENTIONS.md section 15) in MPFR at 201 bits, on random and hard inputs:
// parallel, antiparallel, one ulp and 1e-8 from either, orthogonal, magnitudes
// from 2^-1074 to DBL_MAX, non-normalised. Error in the rotation metric of
// vectors/README.md: max(angle between the rotations, | |c| - 1 |) / u,
// u = 2^-53.
//
// The bound asserted is the one proved beside fast's from_two_vectors:
// 12.6u + 2^-1015 u / sin(phi/2), phi the angle between -a and b (the second
// term from underflow only), and for exactly antiparallel inputs the rule's
// half turn within 4u. The oracle: the reference at 201 bits on the exact
// double inputs is within 13.6 u_201 of the exact rotation (two_vectors.hpp,
// bound (i): every product of two doubles is exact at 201 bits), the
// metric's angle_between within 32 u_201 (VERIFICATION.md) and its norm within
// 3 u_201: together below 2^-195 rad = 2^-142 u; kOracleU = 2^-140 u covers it.
//
// The same inputs also measure the reference instantiated at double against
// the bound derived for it (two_vectors.hpp, bound (ii)), 15.6u + 2.25u /
// sin(phi/2) at every angle: the vectors' budget (16 + 2.25 / sin(phi/2)).
//
// Randomised tests draw from the reference's SplitMix64 seeded by
// quatref::test::test_seed(); replay with QUATREF_SEED=<printed seed>.
#include <quatref/fast/operations.hpp>
#include <quatref/reference.hpp>
#include <quatref/reference/splitmix64.hpp>
#include <quatref/reference/two_vectors.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fq = quatref::fast;
namespace ref = quatref::ref;
using fq::quat;
using fq::vec3;
using M = ref::mpfr_real;

constexpr double u = 0x1p-53;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kDenormMin = 0x1p-1074;

// ---- bounds (derivations: operations.hpp, two_vectors.hpp) ------------------------
// fast: 2 (5.30 + 1) u = 12.595u to first order; the O(u^2) terms (products of
// at most a dozen relative errors of u) are below 1e-13 u.
constexpr double kFastU = 12.6;
// fast's underflow term, in u per 1/sin(phi/2) (products below 2^-968, scaled
// components below 2^-1022: 13.2 2^-1073 < 2^-1068 rad).
constexpr double kUnderflowU = 0x1p-1015;
// An exactly antiparallel pair: the half turn's axis components are copies of
// a's, only unit() rounds: 2u in angle, | |q| - 1 | within 4u.
constexpr double kHalfTurnU = 4;
constexpr double kOracleU = 0x1p-140;
// The reference at double, bound (ii): 2 (6.79 + 1) u = 15.57u, and sqrt2 u / 2
// of backward error in the directions made 1.4142u / sin(phi/2) by the
// conditioning to first order, pi/sqrt2 = 2.22u / sin(phi/2) (2.25) at every
// angle (two_vectors.hpp: at one ulp from antiparallel the plain cross product
// can vanish, and the rule's half turn be off by up to pi rad); the O(u^2)
// terms again below 1e-13 u.
constexpr double kRefDoubleU = 15.6, kRefDoubleConditionedU = 2.25;

// ---- reference arithmetic ------------------------------------------------------------
ref::vec3<M> m(const vec3& v) { return {M(v.x), M(v.y), M(v.z)}; }
ref::quat<M> m(const quat& q) { return {M(q.w), M(q.x), M(q.y), M(q.z)}; }

/// sin(phi/2) = cos(theta/2) = |X| / (2 |a||b|) at 201 bits (X the accurate
/// unnormalised arc: within 14u_201 relative; in MPFR's exponent range, since
/// it can be far below the doubles', 2^-2000 and less), and 0 (1) for exactly
/// antiparallel (parallel) inputs.
M sin_half_phi(const vec3& a, const vec3& b) {
    const ref::vec3<M> am = m(a), bm = m(b);
    if (ref::cross(am, bm) == ref::vec3<M>{}) return M(ref::dot(am, bm) > 0 ? 1 : 0);
    return ref::norm(ref::detail::shortest_arc(am, bm)) / (M(2) * sqrt(ref::dot(am, am) * ref::dot(bm, bm)));
}
std::string sigma_text(const vec3& a, const vec3& b) {
    std::ostringstream o;
    o.precision(3);
    o << sin_half_phi(a, b);
    return o.str();
}
/// C0 + C1 / sin(phi/2) + kOracleU in u (computed in MPFR: C1 / sin(phi/2) may
/// exceed the doubles), or kHalfTurnU + kOracleU for exactly antiparallel inputs.
M bound_u(const M& sigma, double c0, double c1) {
    return (sigma == 0 ? M(kHalfTurnU) : M(c0) + M(c1) / sigma) + M(kOracleU);
}

/// The rotation metric of c against the exact x, in u.
double rotation_error_u(const quat& c, const ref::quat<M>& x) {
    if (!std::isfinite(c.w) || !std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return kInf;
    const ref::quat<M> cm = m(c);
    const M angle = ref::angle_between(x, cm), off = abs(ref::norm(cm) - M(1));
    return static_cast<double>((angle > off ? angle : off) / M(u));
}

/// Equal component by component (+0 == -0).
bool same(const quat& p, const quat& q) { return p.w == q.w && p.x == q.x && p.y == q.y && p.z == q.z; }
bool is_canonical(const quat& q) {
    const double first = q.w != 0 ? q.w : q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
    return first > 0;
}

std::string str(const vec3& v) {
    char b[120];
    std::snprintf(b, sizeof b, "(%a, %a, %a)", v.x, v.y, v.z);
    return b;
}
std::string str(const quat& q) {
    char b[160];
    std::snprintf(b, sizeof b, "(%a, %a, %a, %a)", q.w, q.x, q.y, q.z);
    return b;
}

/// The worst error of a family, and where (printed at the end of the test):
/// apart, the inputs whose conditioned term (the part of the bound beyond its
/// constant c0) exceeds c0, and of those, the ones whose bound exceeds 4/u (a
/// pair within about 2^-1070, fast, or 0.7u, the reference at double, of
/// antiparallel): no answer can fail those, as an error cannot exceed pi/u.
struct worst {
    worst(std::string w, double constant) : what(std::move(w)), c0(constant) {}
    std::string what;
    double c0;
    double err = 0, err_conditioned = 0, ratio = 0;
    std::string where, where_conditioned;
    int vacuous = 0;
    void see(double e, const M& bound, const vec3& a, const vec3& b) {
        if (bound > M(4) / M(u)) {
            ++vacuous;
            return;
        }
        ratio = std::fmax(ratio, e / static_cast<double>(bound));
        const bool conditioned = bound > M(2 * c0 + kOracleU);
        double& worst_err = conditioned ? err_conditioned : err;
        if (e > worst_err) {
            worst_err = e;
            (conditioned ? where_conditioned : where) =
                "a = " + str(a) + ", b = " + str(b) + ", sin(phi/2) = " + sigma_text(a, b);
        }
    }
    ~worst() {
        std::printf("[ worst    ] %s:", what.c_str());
        if (!where.empty()) std::printf(" %.3g u at %s;", err, where.c_str());
        if (!where_conditioned.empty())
            std::printf(" where the conditioned term exceeds the constant: %.3g u at %s;", err_conditioned,
                        where_conditioned.c_str());
        if (vacuous) std::printf(" %d inputs with a bound beyond 4/u;", vacuous);
        std::printf(" largest error / bound %.2g\n", ratio);
    }
};

/// fast against the reference: the proven bound, the canonical sign; returns the error in u.
double check_fast(const vec3& a, const vec3& b, worst& w) {
    const quat c = fq::from_two_vectors(a, b);
    const M sigma = sin_half_phi(a, b), bound = bound_u(sigma, kFastU, kUnderflowU);
    const double e = rotation_error_u(c, ref::from_two_vectors(m(a), m(b)));
    EXPECT_LE(M(e), bound) << "a = " << str(a) << ", b = " << str(b) << ", fast = " << str(c) << ", sin(phi/2) = " << sigma;
    EXPECT_TRUE(is_canonical(c)) << str(c);
    w.see(e, bound, a, b);
    return e;
}
/// The reference at double against bound (ii).
void check_reference_double(const vec3& a, const vec3& b, worst& w) {
    const ref::quat<double> r = ref::from_two_vectors(ref::vec3<double>{a.x, a.y, a.z}, ref::vec3<double>{b.x, b.y, b.z});
    const M sigma = sin_half_phi(a, b), bound = bound_u(sigma, kRefDoubleU, kRefDoubleConditionedU);
    const double e = rotation_error_u({r.w, r.x, r.y, r.z}, ref::from_two_vectors(m(a), m(b)));
    EXPECT_LE(M(e), bound) << "a = " << str(a) << ", b = " << str(b) << ", sin(phi/2) = " << sigma;
    w.see(e, bound, a, b);
}

// ---- inputs ---------------------------------------------------------------------------
double uniform(ref::splitmix64& g) { return static_cast<double>(g.next() >> 11) * 0x1p-52 - 1; }  // [-1, 1)
vec3 uniform_vec(ref::splitmix64& g) { return {uniform(g), uniform(g), uniform(g)}; }
/// 52 random fraction bits, a random sign, exponent in [lo, hi].
double with_exponent(ref::splitmix64& g, int lo, int hi) {
    const std::uint64_t r = g.next();
    const double mant = 1 + static_cast<double>(r >> 12) * 0x1p-52;
    return (r & 1 ? -1 : 1) * std::ldexp(mant, lo + static_cast<int>(g.below(static_cast<std::uint64_t>(hi - lo + 1))));
}
/// A double with at most 26 significant bits (so that a product with another is exact).
double short_double(ref::splitmix64& g) {
    return static_cast<double>(static_cast<std::int64_t>(g.below(1 << 26)) - (1 << 25)) * 0x1p-25;
}
vec3 scaled(const vec3& v, int k) { return {std::ldexp(v.x, k), std::ldexp(v.y, k), std::ldexp(v.z, k)}; }
vec3 negated(const vec3& v) { return {-v.x, -v.y, -v.z}; }
double& component(vec3& v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }
/// v with component i moved by k ulps (towards +inf or -inf).
vec3 nudged(vec3 v, int i, int k, bool up) {
    for (int j = 0; j < k; ++j) component(v, i) = std::nextafter(component(v, i), up ? kInf : -kInf);
    return v;
}

// ---- tests ------------------------------------------------------------------------------

// Random directions in the unit cube, non-normalised; swapping the inputs
// conjugates bitwise (the correctly rounded product gives RN(-t.s) = RN(-s.t)
// and RN(t x s) = -RN(s x t); |t|^2 |s|^2 = |s|^2 |t|^2), and the reference at
// double stays within its budget.
TEST(FastTwoVectors, RandomDirections) {
    ref::splitmix64 g(quatref::test::test_seed());
    worst w{"random directions", kFastU}, wr{"reference at double, random directions", kRefDoubleU};
    for (int n = 0; n < 6000; ++n) {
        const vec3 a = uniform_vec(g), b = uniform_vec(g);
        check_fast(a, b, w);
        check_reference_double(a, b, wr);
        const quat p = fq::from_two_vectors(a, b), q = fq::from_two_vectors(b, a);
        ASSERT_TRUE(same(q, fq::conjugate(p))) << "a = " << str(a) << ", b = " << str(b);
    }
}

// Components with random exponents: each vector's spread up to 2^80 and its
// overall magnitude from 2^-1000 to 2^1000 (fast scales each by a power of
// two), and vectors whose components span 2^-1000 .. 2^1000 (products of
// scaled components underflow: the 2^-1015 / sin(phi/2) term, negligible here but for pairs within about 2^-1000 of antiparallel).
TEST(FastTwoVectors, MagnitudesFromTinyToHuge) {
    ref::splitmix64 g(quatref::test::test_seed());
    worst w{"random magnitudes 2^-1000 .. 2^1000", kFastU}, wide{"components spanning 2^-1000 .. 2^1000", kFastU};
    for (int n = 0; n < 3000; ++n) {
        const int ea = static_cast<int>(g.below(1921)) - 960, eb = static_cast<int>(g.below(1921)) - 960;
        const vec3 a = {with_exponent(g, ea, ea + 40), with_exponent(g, ea - 40, ea), with_exponent(g, ea - 20, ea + 20)};
        const vec3 b = {with_exponent(g, eb - 40, eb), with_exponent(g, eb, eb + 40), with_exponent(g, eb - 20, eb + 20)};
        check_fast(a, b, w);
        const vec3 c = {with_exponent(g, -1000, 1000), with_exponent(g, -1000, 1000), with_exponent(g, -1000, 1000)};
        const vec3 d = {with_exponent(g, -1000, 1000), with_exponent(g, -1000, 1000), with_exponent(g, -1000, 1000)};
        check_fast(c, d, wide);
    }
}

// Exactly antiparallel: b = -lambda a with exact products (a's and lambda's
// significands of <= 26 bits, or lambda a power of two). fast gives the rule's
// half turn (w = 0, canonical), the same as the reference's within 4u, the
// same bits whatever the length of b and after scaling a by a power of two.
TEST(FastTwoVectors, AntiparallelGivesTheRulesHalfTurn) {
    ref::splitmix64 g(quatref::test::test_seed());
    worst w{"exactly antiparallel (half turn)", kFastU};
    std::vector<vec3> as = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {1, 1, 1}, {3, 4, 3}, {4, 3, -3}, {3, -3, 4},
                            {0, 3, 4}, {kDenormMin, 0, 0}, {kMax, kMax, -kMax}, {0x1p-1060, 0x1p-1070, kDenormMin}};
    for (int n = 0; n < 500; ++n) as.push_back({short_double(g), short_double(g), short_double(g)});
    for (std::size_t n = 0; n < as.size(); ++n) {
        const vec3& a = as[n];
        if (a.x == 0 && a.y == 0 && a.z == 0) continue;
        // b = -lambda a exactly: lambda in [1, 3) with 26 bits for the short
        // random vectors; 1/2 (huge) or 2 (tiny) for the listed ones
        const double big = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
        const double lambda = n >= 12 ? short_double(g) + 2 : big >= 1 ? 0.5 : 2;
        const vec3 b = {-lambda * a.x, -lambda * a.y, -lambda * a.z};
        const quat q = fq::from_two_vectors(a, b);
        EXPECT_EQ(q.w, 0) << str(a);
        check_fast(a, b, w);
        EXPECT_TRUE(same(fq::from_two_vectors(a, negated(a)), q)) << str(a);
        if (big < 0x1p1000 && big > 0x1p-1000) {
            EXPECT_TRUE(same(fq::from_two_vectors(scaled(a, -3), scaled(negated(a), 7)), q)) << str(a);
        }
    }
    // the basis vectors' half turns are exact: +-e_x, +-e_y about z, +-e_z about y
    EXPECT_TRUE(same(fq::from_two_vectors({2, 0, 0}, {-5, 0, 0}), quat{0, 0, 0, 1}));
    EXPECT_TRUE(same(fq::from_two_vectors({0, -1, 0}, {0, 3, 0}), quat{0, 0, 0, 1}));
    EXPECT_TRUE(same(fq::from_two_vectors({0, 0, 1e300}, {0, 0, -1e-300}), quat{0, 0, 1, 0}));
}

// Exactly parallel: the identity, bit for bit.
TEST(FastTwoVectors, ParallelGivesTheIdentity) {
    ref::splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < 500; ++n) {
        const vec3 a = {short_double(g), short_double(g), short_double(g)};
        if (a.x == 0 && a.y == 0 && a.z == 0) continue;
        const double lambda = short_double(g) + 2;
        EXPECT_EQ(str(fq::from_two_vectors(a, {lambda * a.x, lambda * a.y, lambda * a.z})), str(quat{1, 0, 0, 0}));
        EXPECT_EQ(str(fq::from_two_vectors(scaled(a, 600), scaled(a, -600))), str(quat{1, 0, 0, 0})) << str(a);
    }
}

// Nearly antiparallel and nearly parallel: b = +-lambda a with one component
// moved by 1 or 2 ulps, lambda in {1, 2^k, a random double} (a random lambda
// rounds lambda a: another ulp); and b = -a moved by 1e-8 or 2^-40 in one
// component relative to |a|. Magnitudes 1, 2^500 and 2^-500 (a) against
// 2^-500 and 2^500 (b). The bound stays 12.6u: nothing grows near -a.
TEST(FastTwoVectors, NearlyAntiparallelAndNearlyParallel) {
    ref::splitmix64 g(quatref::test::test_seed());
    worst ulp{"one or two ulps from antiparallel", kFastU}, e8{"1e-8 and 2^-40 from antiparallel", kFastU},
        par{"one or two ulps from parallel", kFastU}, wr{"reference at double, near antiparallel", kRefDoubleU};
    for (int n = 0; n < 3000; ++n) {
        const vec3 a0 = uniform_vec(g);
        const int ka = n % 3 == 0 ? 0 : n % 3 == 1 ? 500 : -500, kb = -ka;
        const double lambda = n % 4 == 0 ? 1 : n % 4 == 1 ? 0x1p-7 : 1 + std::fabs(uniform(g));
        const vec3 lb = {lambda * a0.x, lambda * a0.y, lambda * a0.z};
        const int i = static_cast<int>(g.below(3)), k = 1 + static_cast<int>(g.below(2));
        const bool up = g.next() & 1;
        const vec3 a = scaled(a0, ka);
        // one or two ulps from -a, and from +a
        const vec3 bm = scaled(nudged(negated(lb), i, k, up), kb), bp = scaled(nudged(lb, i, k, up), kb);
        check_fast(a, bm, ulp);
        check_fast(a, bp, par);
        // 1e-8 and 2^-40 of |a| added to one component of -a
        const double len = std::sqrt(a0.x * a0.x + a0.y * a0.y + a0.z * a0.z);
        vec3 bn = negated(a0);
        component(bn, i) += (up ? 1 : -1) * (n % 2 ? 1e-8 : 0x1p-40) * len;
        check_fast(a, scaled(bn, kb), e8);
        if (ka == 0) {
            check_reference_double(a, bm, wr);
            check_reference_double(a, bn, wr);
        }
    }
}

// a . b = 0 exactly (integer vectors, b = a x r): the scalar part is |a||b|.
TEST(FastTwoVectors, OrthogonalPairs) {
    ref::splitmix64 g(quatref::test::test_seed());
    worst w{"orthogonal", kFastU};
    const auto small = [&] { return static_cast<double>(static_cast<int>(g.below(2001)) - 1000); };
    for (int n = 0; n < 1000; ++n) {
        const vec3 a = {small(), small(), small()}, r = {small(), small(), small()};
        const vec3 b = {a.y * r.z - a.z * r.y, a.z * r.x - a.x * r.z, a.x * r.y - a.y * r.x};  // exact integers
        if ((a.x == 0 && a.y == 0 && a.z == 0) || (b.x == 0 && b.y == 0 && b.z == 0)) continue;
        ASSERT_EQ(a.x * b.x + a.y * b.y + a.z * b.z, 0);
        check_fast(scaled(a, n % 7 - 3), b, w);
    }
}

// Scaling by powers of two changes no bit (fast scales each vector to max
// |component| in [1, 2) first, exactly while no component becomes subnormal),
// from 2^-500 to 2^500 and for the extremes of the doubles.
TEST(FastTwoVectors, PowerOfTwoScalingChangesNoBit) {
    ref::splitmix64 g(quatref::test::test_seed());
    worst w{"extreme vectors", kFastU};
    for (int n = 0; n < 1000; ++n) {
        const vec3 a = uniform_vec(g), b = uniform_vec(g);
        const int i = static_cast<int>(g.below(1001)) - 500, j = static_cast<int>(g.below(1001)) - 500;
        ASSERT_EQ(str(fq::from_two_vectors(scaled(a, i), scaled(b, j))), str(fq::from_two_vectors(a, b)))
            << "a = " << str(a) << ", b = " << str(b) << ", 2^" << i << ", 2^" << j;
    }
    const vec3 extremes[] = {{kMax, kMax, kMax},     {kMax, -kMax, 0},         {kDenormMin, 0, 0},
                             {kDenormMin, 3 * kDenormMin, -kDenormMin}, {0x1p-1022, -0x1p-1050, 5 * kDenormMin},
                             {kMax, kDenormMin, 1},  {-1e300, 1e-300, 3},     {1, 2, 3}};
    for (const vec3& a : extremes)
        for (const vec3& b : extremes)
            check_fast(a, b, w);
    EXPECT_EQ(str(fq::from_two_vectors({kMax, kMax, kMax}, {1, 1, 1})), str(quat{1, 0, 0, 0}));
}

// ---- invalid input ---------------------------------------------------------------------

::testing::AssertionResult refuses(const vec3& a, const vec3& b) {
    try {
        const quat q = fq::from_two_vectors(a, b);
        return ::testing::AssertionFailure() << "accepted a = " << str(a) << ", b = " << str(b) << ": " << str(q);
    } catch (const fq::invalid_input& e) {
        if (std::string(e.what()).rfind("from_two_vectors: ", 0) != 0)
            return ::testing::AssertionFailure() << "message: " << e.what();
        return ::testing::AssertionSuccess();
    }
}

TEST(FastTwoVectors, RefusesZeroAndNonFiniteInputAsTheReferenceDoes) {
    const vec3 v = {1, 2, 3}, zero = {0, 0, 0}, neg_zero = {-0.0, 0, -0.0};
    for (const vec3& z : {zero, neg_zero}) {
        EXPECT_TRUE(refuses(z, v));
        EXPECT_TRUE(refuses(v, z));
        EXPECT_THROW((void)ref::from_two_vectors(m(z), m(v)), ref::invalid_input);
        EXPECT_THROW((void)ref::from_two_vectors(m(v), m(z)), ref::invalid_input);
    }
    for (int i = 0; i < 3; ++i)
        for (double bad : {kNaN, kInf, -kInf}) {
            vec3 w = v;
            component(w, i) = bad;
            EXPECT_TRUE(refuses(w, v));
            EXPECT_TRUE(refuses(v, w));
            EXPECT_TRUE(refuses(w, zero));
            EXPECT_THROW((void)ref::from_two_vectors(m(w), m(v)), ref::invalid_input);
        }
    // the smallest non-zero vectors are directions, not zero
    EXPECT_EQ(str(fq::from_two_vectors({kDenormMin, 0, 0}, {0, kDenormMin, 0})),
              str(fq::from_two_vectors({1, 0, 0}, {0, 1, 0})));
}

}  // namespace

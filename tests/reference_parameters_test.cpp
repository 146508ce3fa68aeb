// Rodrigues parameters and modified Rodrigues parameters in the reference
// (reference/CONVENTIONS.md section 14). Every defining relation is rational,
// so most checks are exact (exact_rational, unit quaternions with rational
// components); the kinematics are also checked against the closed-form
// attitude q(t) = q0 (.) exp([0, w t / 2]) by central differences in MPFR.
#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>
#include <quatref/reference/strict_scalar.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

namespace {

using namespace quatref::ref;
using Q = exact_rational;
using M = mpfr_real;
constexpr int cases = 200;

quat<Q> rational_unit(splitmix64& g) { return random_rational_unit<Q>(g, 9); }

// §14: g = v / q0 of any non-zero q, and back to the canonical unit quaternion.
TEST(Rodrigues, DefinitionAndInverseExactly) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < cases; ++n) {
        const quat<Q> q = rational_unit(g);
        if (q.w == Q(0)) continue;
        const vec3<Q> r = to_rodrigues(q);
        ASSERT_EQ(q.w * r, q.vec());
        ASSERT_EQ(to_rodrigues(negate(q)), r);             // the same for -q
        ASSERT_EQ(to_rodrigues(scale(Q(7) / Q(3), q)), r);  // and any c q
        // from_rodrigues needs sqrt(1 + |g|^2) = 1/|q0|: exact for rational unit q.
        ASSERT_EQ(from_rodrigues(r), canonical(q.w > Q(0) ? q : negate(q)));
    }
}

// §14: composition of Gibbs vectors is the quaternion product, exactly (on
// the non-unit [1, g], which has the same parameters).
TEST(Rodrigues, CompositionIsTheProduct) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < cases; ++n) {
        const vec3<Q> g1 = random_vec3<Q>(g, 1), g2 = random_vec3<Q>(g, 1);
        const quat<Q> q = hamilton(quat<Q>::from_parts(Q(1), g2), quat<Q>::from_parts(Q(1), g1));
        ASSERT_EQ(compose_rodrigues(g2, g1), to_rodrigues(q));
    }
    // g2 . g1 = 1: the composition turns by pi.
    EXPECT_THROW(compose_rodrigues(vec3<Q>{Q(1), Q(0), Q(0)}, vec3<Q>{Q(1), Q(0), Q(0)}), invalid_input);
}

// §14: modified Rodrigues parameters, |p| <= 1, inverse, and the shadow set
// as the parameters of -q, all exactly on rational unit quaternions.
TEST(Mrp, DefinitionInverseAndShadowExactly) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < cases; ++n) {
        const quat<Q> q = rational_unit(g);
        const quat<Q> c = canonical(q);
        const vec3<Q> p = to_mrp(q);
        ASSERT_EQ((Q(1) + c.w) * p, c.vec());
        ASSERT_LE(dot(p, p), Q(1));
        ASSERT_EQ(to_mrp(negate(q)), p);
        ASSERT_EQ(from_mrp(p), c);
        if (dot(p, p) == Q(0)) continue;
        const vec3<Q> ps = mrp_shadow(p);
        ASSERT_GE(dot(ps, ps), Q(1));
        ASSERT_EQ(from_mrp(ps), negate(c));            // the MRP of -q
        ASSERT_EQ(mrp_shadow(ps), p);                  // an involution
        if (c.w != Q(1)) {
            ASSERT_EQ((c.w - Q(1)) * ps, c.vec());  // p_s = v / (q0 - 1)
        }
    }
}

// §14: at a half turn both p and -p = p_s have |p| = 1; the canonical
// quaternion's is returned (first non-zero component of the axis positive).
TEST(Mrp, HalfTurnIsOnTheUnitSphereWithTheCanonicalSign) {
    const quat<Q> q{Q(0), Q(0), Q(-3) / Q(5), Q(4) / Q(5)};
    const vec3<Q> p = to_mrp(q);
    EXPECT_EQ(dot(p, p), Q(1));
    EXPECT_EQ(p, (vec3<Q>{Q(0), Q(3) / Q(5), Q(-4) / Q(5)}));
    EXPECT_EQ(mrp_shadow(p), -p);
}

// §14 kinematics, exactly: the chain rule on g = v / q0 and p = v / (1 + q0)
// (unit q, so d|q|/dt = 0) with q' = 1/2 q (.) [0, w].
TEST(Parameters, KinematicsIsTheChainRuleExactly) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < cases; ++n) {
        const quat<Q> q = canonical(rational_unit(g));
        const vec3<Q> w = random_vec3<Q>(g, 1);
        const quat<Q> qd = scale(Q(1) / Q(2), hamilton(q, quat<Q>::pure(w)));
        ASSERT_EQ(squared_norm(q), Q(1));
        ASSERT_EQ(dot4(q, qd), Q(0));
        if (q.w != Q(0)) {
            const vec3<Q> gd = (Q(1) / q.w) * qd.vec() - (qd.w / (q.w * q.w)) * q.vec();
            ASSERT_EQ(rodrigues_rate(to_rodrigues(q), w), gd);
        }
        const Q d = Q(1) + q.w;
        const vec3<Q> pd = (Q(1) / d) * qd.vec() - (qd.w / (d * d)) * q.vec();
        ASSERT_EQ(mrp_rate(to_mrp(q), w), pd);
        // The shadow set obeys the same equation: it is the MRP of -q.
        if (q.w != Q(1)) {
            const Q e = Q(1) - q.w;  // p_s = -v / (1 - q0)
            const vec3<Q> psd = (Q(-1) / e) * qd.vec() - (qd.w / (e * e)) * q.vec();
            ASSERT_EQ(mrp_rate(mrp_shadow(to_mrp(q)), w), psd);
        }
    }
}

// The rates against the closed-form attitude q(t) = q0 (.) exp([0, w t/2])
// (CONVENTIONS.md §9), by central differences with h = 2^-80 in MPFR.
// Truncation: h^2/6 |x'''|. Along the path every derivative of q is at most
// (|w|/2)^k <= 1 per component (|w| <= sqrt3), and g = v / q0 is kept where
// |g| <= 8, i.e. q0 >= 1/sqrt65 > 1/8: the third derivative of v / q0 is, by
// Leibniz's rule, a sum of terms whose coefficients add to 1 + 3 + 3 x 3 + 13 = 26,
// each <= 1/q0^4 < 2^12, so |g'''| < 26 2^12 < 2^17 and the truncation
// < 2^-160 2^17 / 6 < 2^-145 (p = v/(1 + q0), 1 + q0 >= 1, is milder). Rounding:
// each evaluation of g within a few hundred u = 2^-201 of |g| <= 8, i.e.
// < 2^-189 absolutely, divided by 2h: < 2^-110. Bound 2^-100.
TEST(Parameters, RatesMatchTheClosedFormByCentralDifferences) {
    splitmix64 g(quatref::test::test_seed());
    const M h = M(1) / pow(M(2), 80), bound = M(1) / pow(M(2), 100);
    auto at = [](const quat<M>& q0, const vec3<M>& w, const M& t) {
        return hamilton(q0, exp(quat<M>::pure((t / M(2)) * w)));
    };
    auto diff = [](const vec3<M>& a, const vec3<M>& b) {
        const vec3<M> d = a - b;
        using std::abs;
        return std::max({abs(d.x), abs(d.y), abs(d.z)});
    };
    int checked = 0;
    for (int n = 0; n < 50; ++n) {
        const quat<M> q0 = canonical(normalize(random_quat<M>(g)));
        const vec3<M> w = random_vec3<M>(g);
        const vec3<M> gq = to_rodrigues(q0);
        if (dot(gq, gq) < M(64)) {
            const vec3<M> fd = (M(1) / (M(2) * h)) * (to_rodrigues(at(q0, w, h)) - to_rodrigues(at(q0, w, -h)));
            ASSERT_LE(diff(fd, rodrigues_rate(gq, w)), bound) << q0;
            ++checked;
        }
        const vec3<M> pq = to_mrp(q0);
        // to_mrp is smooth where the canonical sign does not flip (q0 > 0 here).
        const vec3<M> fd = (M(1) / (M(2) * h)) * (to_mrp(at(q0, w, h)) - to_mrp(at(q0, w, -h)));
        ASSERT_LE(diff(fd, mrp_rate(pq, w)), bound) << q0;
    }
    EXPECT_GT(checked, 20);
}

TEST(Parameters, SingularitiesAndBadInputAreRefused) {
    auto kind_of = [](auto f) {
        try {
            f();
        } catch (const invalid_input& e) {
            return e.which();
        }
        ADD_FAILURE() << "not refused";
        return invalid_input::kind::non_finite;
    };
    const M nan = std::numeric_limits<M>::quiet_NaN();
    using k = invalid_input::kind;
    EXPECT_EQ(kind_of([] { to_rodrigues(quat<M>{M(0), M(1), M(2), M(3)}); }), k::parameter_singularity);
    EXPECT_EQ(kind_of([] { mrp_shadow(vec3<M>{}); }), k::parameter_singularity);
    EXPECT_EQ(kind_of([] { to_rodrigues(quat<M>{}); }), k::zero_quaternion);
    EXPECT_EQ(kind_of([] { to_mrp(quat<M>{}); }), k::zero_quaternion);
    EXPECT_EQ(kind_of([&] { from_mrp(vec3<M>{nan, M(0), M(0)}); }), k::non_finite);
    EXPECT_EQ(kind_of([&] { from_rodrigues(vec3<M>{M(0), nan, M(0)}); }), k::non_finite);
    EXPECT_EQ(kind_of([&] { rodrigues_rate(vec3<M>{}, vec3<M>{M(0), M(0), nan}); }), k::non_finite);
    EXPECT_EQ(kind_of([&] { mrp_rate(vec3<M>{nan, M(0), M(0)}, vec3<M>{}); }), k::non_finite);
}

}  // namespace

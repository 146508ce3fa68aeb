// from_two_vectors in the reference (reference/CONVENTIONS.md section 15,
// reference/include/quatref/reference/two_vectors.hpp): the shortest-arc
// rotation between two directions.
//
// Exactly first: for rational a, b with rational |a||b| the unnormalised arc
// X = [|a||b| + a.b, a x b] (detail::shortest_arc) is rational, and so are
// R(X) (active_matrix divides by |X|^2) and the cosine of its rotation angle;
// for a rational unit quaternion q = [c, s n] with n perpendicular to a
// rational unit a, the pair (a, R(q) a) has q itself as its exact answer
// (|X| = 2 |a||b| c is rational). So the defining property, the shortest-arc
// property, both branches of the scalar part, the half-turn rule, scale
// invariance, the inverse and the conjugation law hold with ==.
// Then in MPFR (mpfr_real, u = eps/2 = 2^-201), on 192-bit random inputs and on
// double-valued ones near antiparallel, against the bounds derived in
// two_vectors.hpp: (i) 13.6u in rotation angle when the products a_i b_j are
// exact (doubles at 201 bits), (ii) 15.6u + 1.42u / sin(phi/2) in general, phi
// the angle between -a and b (first order: every pair below has sin(phi/2) >
// 2^-184, so the conditioned term is below 2^-18 rad and the nonlinear factor
// arcsin(x)/x - 1 < 2^-38 is inside the rounding of sqrt2 to 1.42). Further
// figures used below (standard model,
// first order; the neglected terms are O(u^2), 60 orders of magnitude smaller):
// rotate(q, a) within 21u |a| normwise (VERIFICATION.md, the sandwich row:
// 8u + 5u + 8u), angle_between within 32u (VERIFICATION.md: "each < 32u").
//
// Randomised tests draw from the reference's SplitMix64 seeded by
// quatref::test::test_seed(); replay with QUATREF_SEED=<printed seed>.
#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>
#include <quatref/reference/strict_scalar.hpp>
#include <quatref/reference/two_vectors.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

using namespace quatref::ref;
using Q = exact_rational;
using M = mpfr_real;
/// sin(phi/2) of the inputs at 500 bits (inputs of <= 192 bits are exact in it),
/// from the accurate unnormalised arc: within 2^-400 relative for every sin(phi/2)
/// >= 2^-190 met below, so the tolerances that divide by it are unaffected.
using H = mpfr_real_t<150>;

const M u = std::numeric_limits<M>::epsilon() / 2;

// ---- exact inputs --------------------------------------------------------------
Q small_rational(splitmix64& g) { return random_small_int<Q>(g, 12) / Q(1 + static_cast<int>(g.below(9))); }
Q positive_rational(splitmix64& g) {
    return Q(1 + static_cast<int>(g.below(40))) / Q(1 + static_cast<int>(g.below(9)));
}
/// A rational unit vector: the inverse stereographic projection (2s, 2t, s^2 + t^2 - 1) / (1 + s^2 + t^2).
vec3<Q> rational_unit_vector(splitmix64& g) {
    const Q s = small_rational(g), t = small_rational(g), d = Q(1) + s * s + t * t;
    return {Q(2) * s / d, Q(2) * t / d, (s * s + t * t - Q(1)) / d};
}
vec3<Q> basis(int i, int sign) {
    vec3<Q> e;
    (i == 0 ? e.x : i == 1 ? e.y : e.z) = Q(sign);
    return e;
}
bool is_zero_vec(const vec3<Q>& v) { return v == vec3<Q>{}; }
Q qabs(const Q& x) { return x < Q(0) ? -x : x; }

/// The cosine of the rotation angle of X: (w^2 - |v|^2) / (w^2 + |v|^2).
Q cos_of_rotation(const quat<Q>& X) {
    const Q w2 = X.w * X.w, v2 = dot(X.vec(), X.vec());
    return (w2 - v2) / (w2 + v2);
}

// ---- section 15 exactly --------------------------------------------------------

// R(X) a/|a| = b/|b|, w > 0, and the rotation angle is the angle between a and
// b (cos of one = cos of the other): among the rotations taking a/|a| to b/|b|
// the one by the least angle is unique (its axis is perpendicular to both), so
// the two equalities characterise the shortest arc. Both branches of the
// scalar part (a.b >= 0: |a||b| + a.b; a.b < 0: |a x b|^2 / (|a||b| - a.b))
// give |a||b| + a.b exactly (Lagrange's identity).
TEST(TwoVectors, DefiningAndShortestArcPropertiesExactly) {
    splitmix64 g(quatref::test::test_seed());
    int obtuse = 0, acute = 0;
    for (int n = 0; n < 400; ++n) {
        const vec3<Q> ua = rational_unit_vector(g), ub = rational_unit_vector(g);
        const Q la = positive_rational(g), lb = positive_rational(g);
        const vec3<Q> a = la * ua, b = lb * ub;  // |a| = la, |b| = lb
        if (is_zero_vec(cross(a, b))) continue;
        const quat<Q> X = detail::shortest_arc(a, b);
        ASSERT_GT(X.w, Q(0));
        ASSERT_EQ(X.w, la * lb + dot(a, b));  // the same number in both branches
        ASSERT_EQ(active_matrix(X) * ua, ub) << "a = " << a << ", b = " << b;
        ASSERT_EQ(cos_of_rotation(X), dot(ua, ub));
        (dot(a, b) < Q(0) ? obtuse : acute) += 1;
    }
    EXPECT_GT(obtuse, 50);  // both branches are exercised (about half each)
    EXPECT_GT(acute, 50);
}

// For a rational unit quaternion q = [c, s n] (c > 0) whose axis n is
// perpendicular to a rational unit a, q is the shortest arc from a to R(q) a
// (it turns by its own angle, the angle between them): from_two_vectors must
// return q exactly, for any positive lengths, and its conjugate for the
// swapped pair. Built from a rational unit p: a = R(p) e_x, n = R(p) e_z;
// (c, s) = ((1 - t^2), 2t) / (1 + t^2), 0 < t < 1 (t > sqrt2 - 1: a.b < 0).
struct rational_arc {
    vec3<Q> a, b;
    quat<Q> q;
};
rational_arc random_rational_arc(splitmix64& g) {
    const quat<Q> p = random_rational_unit<Q>(g, 9);
    const vec3<Q> ua = rotate(p, basis(0, 1)), n = rotate(p, basis(2, 1));
    const int m = 2 + static_cast<int>(g.below(30));
    const Q t = Q(1 + static_cast<int>(g.below(static_cast<std::uint64_t>(m - 1)))) / Q(m);  // in (0, 1)
    const Q c = (Q(1) - t * t) / (Q(1) + t * t), s = Q(2) * t / (Q(1) + t * t);
    const quat<Q> q = quat<Q>::from_parts(c, s * n);
    return {positive_rational(g) * ua, positive_rational(g) * rotate(q, ua), q};
}

TEST(TwoVectors, RationalShortestArcsExactlyWithScaleAndInverse) {
    splitmix64 g(quatref::test::test_seed());
    int obtuse = 0;
    for (int n = 0; n < 300; ++n) {
        const rational_arc r = random_rational_arc(g);
        ASSERT_EQ(from_two_vectors(r.a, r.b), r.q) << "a = " << r.a << ", b = " << r.b;
        const Q s = positive_rational(g), t = positive_rational(g);
        ASSERT_EQ(from_two_vectors(s * r.a, t * r.b), r.q);
        ASSERT_EQ(from_two_vectors(r.b, r.a), conjugate(r.q));
        obtuse += dot(r.a, r.b) < Q(0);
    }
    EXPECT_GT(obtuse, 50);  // t > sqrt2 - 1 for about 59% of the draws
}

// from_two_vectors(R(r) a, R(r) b) = r (.) q (.) r^-1: R(r) keeps |a||b| and
// a.b, maps a x b to R(r) a x R(r) b, and r [w, v] r^-1 = [w, R(r) v], so the
// unnormalised arcs agree too, for any rational inputs (not antiparallel).
TEST(TwoVectors, ConjugationByARotationExactly) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < 200; ++n) {
        const quat<Q> r = random_rational_unit<Q>(g, 9);
        const rational_arc c = random_rational_arc(g);
        const auto conj = [&](const quat<Q>& q) { return hamilton(hamilton(r, q), inverse(r)); };
        ASSERT_EQ(from_two_vectors(rotate(r, c.a), rotate(r, c.b)), conj(c.q));
        const vec3<Q> a = positive_rational(g) * rational_unit_vector(g);
        const vec3<Q> b = positive_rational(g) * rational_unit_vector(g);
        if (is_zero_vec(cross(a, b))) continue;
        ASSERT_EQ(detail::shortest_arc(rotate(r, a), rotate(r, b)), conj(detail::shortest_arc(a, b)));
    }
}

// The six signed basis vectors, every pair: the same direction gives the
// identity, the opposite one the documented half turn (+-e_x, +-e_y about z,
// +-e_z about y), a perpendicular one a quarter turn about e_i x e_j: X = [1,
// e_i x e_j], whose squared components over |X|^2 = 2 are the exact rationals
// 1/2, 0, 0, 1/2 in some order, and R(X) e_i = e_j.
TEST(TwoVectors, BasisVectorsExactly) {
    for (int i = 0; i < 3; ++i)
        for (int si : {1, -1})
            for (int j = 0; j < 3; ++j)
                for (int sj : {1, -1}) {
                    const vec3<Q> a = basis(i, si), b = basis(j, sj);
                    const std::string where = "e" + std::to_string(i) + "*" + std::to_string(si) + " -> e" +
                                              std::to_string(j) + "*" + std::to_string(sj);
                    if (i == j && si == sj) {
                        EXPECT_EQ(from_two_vectors(a, b), quat<Q>::identity()) << where;
                    } else if (i == j) {
                        const quat<Q> expect = i == 2 ? quat<Q>{Q(0), Q(0), Q(1), Q(0)} : quat<Q>{Q(0), Q(0), Q(0), Q(1)};
                        EXPECT_EQ(from_two_vectors(a, b), expect) << where;
                    } else {
                        const quat<Q> X = detail::shortest_arc(a, b);
                        EXPECT_EQ(X, quat<Q>::from_parts(Q(1), cross(a, b))) << where;
                        const Q n2 = squared_norm(X);
                        EXPECT_EQ(n2, Q(2));
                        EXPECT_EQ(X.w * X.w / n2, Q(1) / Q(2)) << where;
                        EXPECT_EQ(dot(X.vec(), X.vec()) / n2, Q(1) / Q(2)) << where;
                        EXPECT_EQ(active_matrix(X) * a, b) << where;
                    }
                }
}

// The half-turn rule on inputs with a rational |a x e_k|: k is a's component
// of smallest magnitude, the first of ties; the answer is canonical (first
// non-zero component positive), takes a to -a, and depends neither on |a|
// nor on |b|.
TEST(TwoVectors, AntiparallelHalfTurnRuleExactly) {
    struct row {
        vec3<Q> a;
        quat<Q> q;
    };
    const Q f3 = Q(3) / Q(5), f4 = Q(4) / Q(5);
    const row rows[] = {
        {{Q(3), Q(4), Q(0)}, {Q(0), f4, -f3, Q(0)}},     // k = z: a x e_z = (4, -3, 0)
        {{Q(-3), Q(-4), Q(0)}, {Q(0), f4, -f3, Q(0)}},   // (-4, 3, 0), canonical sign flipped
        {{Q(0), Q(3), Q(4)}, {Q(0), Q(0), f4, -f3}},     // k = x: a x e_x = (0, 4, -3)
        {{Q(3), Q(0), Q(4)}, {Q(0), f4, Q(0), -f3}},     // k = y: (-4, 0, 3), flipped
        {{Q(3), Q(4), Q(3)}, {Q(0), Q(0), f3, -f4}},     // tie x, z: x, (0, 3, -4) (z would give (4, -3, 0))
        {{Q(4), Q(3), Q(-3)}, {Q(0), f3, Q(0), f4}},     // tie y, z: y, (3, 0, 4)
        {{Q(-3), Q(-4), Q(3)}, {Q(0), Q(0), f3, f4}},    // tie x, z: x, (0, 3, 4)
        {{Q(3), Q(-3), Q(4)}, {Q(0), Q(0), f4, f3}},     // tie x, y: x, (0, 4, 3) (y would give (4, 0, -3))
        {{Q(12), Q(5), Q(1)}, {Q(0), Q(5) / Q(13), Q(-12) / Q(13), Q(0)}},  // k = z: (5, -12, 0)
    };
    splitmix64 g(quatref::test::test_seed());
    for (const row& r : rows) {
        for (int n = 0; n < 5; ++n) {
            const vec3<Q> a = positive_rational(g) * r.a, b = (-positive_rational(g)) * r.a;
            const quat<Q> q = from_two_vectors(a, b);
            EXPECT_EQ(q, r.q) << "a = " << a;
            EXPECT_EQ(rotate(q, a), -a);
            EXPECT_EQ(dot(q.vec(), a), Q(0));
        }
    }
    // Any rational a (|a x e_k| need not be rational): the unnormalised arc is [0, a x e_k].
    for (int n = 0; n < 200; ++n) {
        const vec3<Q> a = random_vec3<Q>(g, 1);
        if (is_zero_vec(a)) continue;
        const quat<Q> X = detail::shortest_arc(a, (-positive_rational(g)) * a);
        ASSERT_EQ(X.w, Q(0));
        ASSERT_EQ(active_matrix(X) * a, -a);
        const Q ax = qabs(a.x), ay = qabs(a.y), az = qabs(a.z);
        const int k = ax <= ay && ax <= az ? 0 : ay <= az ? 1 : 2;
        ASSERT_EQ(X.vec(), cross(a, basis(k, 1))) << "a = " << a;
    }
}

TEST(TwoVectors, ParallelIsTheIdentityExactly) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < 200; ++n) {
        const vec3<Q> a = random_vec3<Q>(g, 1);
        if (is_zero_vec(a)) continue;
        ASSERT_EQ(from_two_vectors(a, positive_rational(g) * a), quat<Q>::identity()) << "a = " << a;
    }
}

// ---- section 15 in MPFR ---------------------------------------------------------

vec3<H> to_h(const vec3<M>& v) { return {H(v.x), H(v.y), H(v.z)}; }

/// sin(phi/2) = |X| / (2 |a||b|), phi the angle between -a and b (at 500 bits).
M sin_half_phi(const vec3<M>& a, const vec3<M>& b) {
    const vec3<H> ah = to_h(a), bh = to_h(b);
    const quat<H> X = detail::shortest_arc(ah, bh);
    return M(norm(X) / (H(2) * sqrt(dot(ah, ah) * dot(bh, bh))));
}
/// The angle between two vectors, atan2(|x cross y|, x.y).
M angle_of(const vec3<M>& x, const vec3<M>& y) { return atan2(length(cross(x, y)), dot(x, y)); }

/// A double in [-1, 1) with 53 random bits: products of two are exact at 201 bits.
double random_double(splitmix64& g) {
    return static_cast<double>(static_cast<std::int64_t>(g.next() >> 11) - (std::int64_t(1) << 52)) * 0x1p-52;
}
vec3<M> to_m(double x, double y, double z) { return {M(x), M(y), M(z)}; }

// Inputs for the MPFR tests: random 192-bit vectors, and pairs near -a and +a
// at distances 2^-8 ... 2^-180 (relative), with random lengths.
struct pair_m {
    vec3<M> a, b;
};
std::vector<pair_m> mpfr_pairs(splitmix64& g) {
    std::vector<pair_m> out;
    for (int n = 0; n < 300; ++n) out.push_back({random_vec3<M>(g), random_vec3<M>(g)});
    for (int e : {8, 30, 60, 100, 140, 180})
        for (int sign : {-1, 1})
            for (int n = 0; n < 20; ++n) {
                const vec3<M> a = random_vec3<M>(g);
                const M len = M(1) + abs(uniform_signed<M>(g));
                out.push_back({a, M(sign) * len * a + pow(M(2), -e) * random_vec3<M>(g)});
            }
    return out;
}

// R(q) a/|a| = b/|b|, checked as the angle between rotate(q, a) and b (no
// normalisation needed): q within (ii) 15.6u + 1.42u/sin(phi/2) of the exact
// rotation, which turns a/|a| by at most that angle; rotate's 21u |a|
// normwise turns it by at most 21u more; the test's angle: |x cross y| within
// sqrt2 u |x||y| (plain products) and atan2's own relative roundings on an
// angle below 2^-140: 1.5u. Bound 38.1u + 1.42u / sin(phi/2).
TEST(TwoVectors, DefiningPropertyAtHighPrecision) {
    splitmix64 g(quatref::test::test_seed());
    M worst_ratio(0);
    for (const pair_m& p : mpfr_pairs(g)) {
        const quat<M> q = from_two_vectors(p.a, p.b);
        const M sigma = sin_half_phi(p.a, p.b);
        const M bound = (M(381) / M(10) + M(142) / M(100) / sigma) * u;
        const M e = angle_of(rotate(q, p.a), p.b);
        ASSERT_LE(e, bound) << "a = " << p.a << ", b = " << p.b;
        worst_ratio = std::max(worst_ratio, e / bound);
    }
    std::printf("[ worst    ] defining property, 192-bit inputs: %.3g of the bound\n", static_cast<double>(worst_ratio));
}

// Double-valued inputs: every product a_i b_j is exact at 201 bits, so bound
// (i) applies: 13.6u, not growing near antiparallel (down to one ulp of a
// double from -a, and exactly opposite directions give the half turn); with
// rotate's 21u and the test's 1.5u: 36.1u at every angle.
TEST(TwoVectors, DefiningPropertyForDoubleInputsDoesNotDegradeNearAntiparallel) {
    splitmix64 g(quatref::test::test_seed());
    const M bound = M(361) / M(10) * u;
    M worst(0);
    for (int n = 0; n < 600; ++n) {
        double a[3] = {random_double(g), random_double(g), random_double(g)};
        double b[3] = {random_double(g), random_double(g), random_double(g)};
        if (n >= 200) {
            // -a with one component moved by one or two ulps (n < 400) or by
            // 2^-27 relative (phi about 1e-8); b then differs from -a by that.
            for (int i = 0; i < 3; ++i) b[i] = -a[i];
            double& c = b[n % 3];
            const double to = g.next() & 1 ? 2.0 : -2.0;
            if (n < 400) {
                for (int k = 0; k <= n % 2; ++k) c = std::nextafter(c, to);
            } else {
                c += std::ldexp(c, -27);
            }
            ASSERT_NE(c, -a[n % 3]);
        }
        const vec3<M> am = to_m(a[0], a[1], a[2]), bm = to_m(b[0], b[1], b[2]);
        const quat<M> q = from_two_vectors(am, bm);
        const M e = angle_of(rotate(q, am), bm);
        ASSERT_LE(e, bound) << "a = " << am << ", b = " << bm;
        worst = std::max(worst, e / u);
    }
    std::printf("[ worst    ] defining property, double inputs incl. one ulp from antiparallel: %.3g u (bound 36.1)\n",
                static_cast<double>(worst));
}

// |q| = 1 and w >= 0 (w > 0 but for the half turn): normalize leaves | |q| - 1 |
// <= 4u; the test's |q|^2 (four squares, gamma_4) adds 4u to 2 x 4u: 12u.
TEST(TwoVectors, UnitAndCanonical) {
    splitmix64 g(quatref::test::test_seed());
    for (const pair_m& p : mpfr_pairs(g)) {
        const quat<M> q = from_two_vectors(p.a, p.b);
        ASSERT_LE(abs(squared_norm(q) - M(1)), M(12) * u);
        ASSERT_GT(q.w, M(0));
    }
    const vec3<M> a{M(1), M(1), M(1)};  // all three tie: k = x, axis (0, 1, -1)/sqrt2
    const quat<M> h = from_two_vectors(a, M(-3) * a);
    EXPECT_EQ(h.w, M(0));
    EXPECT_EQ(h.x, M(0));
    EXPECT_GT(h.y, M(0));
    EXPECT_EQ(h.z, -h.y);
    EXPECT_LE(abs(squared_norm(h) - M(1)), M(12) * u);
}

// Quarter turns between basis vectors in MPFR: X = [1, +-e_k] exactly (and
// [32, 32 e_k] for lengths 4 and 8: a power of two, which the rounding of
// sqrt(2048) = 32 sqrt2 and of the quotients does not see), |X| = fl(sqrt2) =
// sqrt2 (1 + d1), w = fl(1/|X|) = (1 + d2) / (sqrt2 (1 + d1)), the axis
// component the same number, the other two exactly 0. fl(w^2) = (1/2)(1 + 2 d2
// - 2 d1 + d3): |fl(w^2) - 1/2| <= (2u + 2u + u)/2 = 2.5u.
TEST(TwoVectors, QuarterTurnsInMpfr) {
    const vec3<M> ex{M(1), M(0), M(0)}, ey{M(0), M(1), M(0)}, ez{M(0), M(0), M(1)};
    const quat<M> xy = from_two_vectors(ex, ey), zx = from_two_vectors(ez, ex), yz = from_two_vectors(M(4) * ey, M(8) * ez);
    EXPECT_LE(abs(xy.w * xy.w - M(1) / M(2)), M(5) / M(2) * u);
    EXPECT_EQ(xy, (quat<M>{xy.w, M(0), M(0), xy.w}));
    EXPECT_EQ(zx, (quat<M>{xy.w, M(0), xy.w, M(0)}));
    EXPECT_EQ(yz, (quat<M>{xy.w, xy.w, M(0), M(0)}));
    EXPECT_EQ(from_two_vectors(ey, ex), (quat<M>{xy.w, M(0), M(0), -xy.w}));
}

// from_two_vectors(R(r) a, R(r) b) = r (.) q (.) r^-1 up to rounding. The
// rotated inputs are within 21u |a| of exact (rotate): their directions turn
// by <= 21u each, which moves the exact answer by <= 42u / sin(phi/2) (the
// conditioning, CONVENTIONS.md section 15); the two evaluations (ii) 15.6u +
// 1.42u / sin(phi/2) each; the conjugation r (.) q (.) r^-1: inverse(r) 5u per
// component (a rotation of 10u) and two products 8u normwise each (16u each);
// angle_between 32u. Bound 105.2u + 44.84u / sin(phi/2).
TEST(TwoVectors, ConjugationByARotationAtHighPrecision) {
    splitmix64 g(quatref::test::test_seed());
    M worst_ratio(0);
    for (const pair_m& p : mpfr_pairs(g)) {
        const quat<M> r = normalize(random_quat<M>(g));
        const quat<M> lhs = from_two_vectors(rotate(r, p.a), rotate(r, p.b));
        const quat<M> rhs = hamilton(hamilton(r, from_two_vectors(p.a, p.b)), inverse(r));
        const M bound = (M(1052) / M(10) + M(4484) / M(100) / sin_half_phi(p.a, p.b)) * u;
        const M e = angle_between(lhs, rhs);
        ASSERT_LE(e, bound) << "a = " << p.a << ", b = " << p.b << ", r = " << r;
        worst_ratio = std::max(worst_ratio, e / bound);
    }
    std::printf("[ worst    ] conjugation: %.3g of the bound\n", static_cast<double>(worst_ratio));
}

// Scale invariance. By powers of two, bitwise: every operation of the
// evaluation scales exactly (|a||b| = sqrt(4^k x) = 2^k sqrt(x), the branch
// test keeps its sign) and normalisation removes the common power. By any
// positive 192-bit s, t: s a and t b carry u per component (their directions
// turn by <= u each: 2u / sin(phi/2) in the answer), two evaluations (ii),
// angle_between 32u: 63.2u + 4.84u / sin(phi/2).
TEST(TwoVectors, ScaleInvariance) {
    splitmix64 g(quatref::test::test_seed());
    M worst_ratio(0);
    for (const pair_m& p : mpfr_pairs(g)) {
        const quat<M> q = from_two_vectors(p.a, p.b);
        const int i = static_cast<int>(g.below(2001)) - 1000, j = static_cast<int>(g.below(2001)) - 1000;
        ASSERT_EQ(from_two_vectors(pow(M(2), i) * p.a, pow(M(2), j) * p.b), q);
        const M s = M(1) / M(8) + abs(uniform_signed<M>(g)), t = M(1) / M(8) + abs(uniform_signed<M>(g));
        const M bound = (M(632) / M(10) + M(484) / M(100) / sin_half_phi(p.a, p.b)) * u;
        const M e = angle_between(from_two_vectors(s * p.a, t * p.b), q);
        ASSERT_LE(e, bound) << "a = " << p.a << ", b = " << p.b;
        worst_ratio = std::max(worst_ratio, e / bound);
    }
    std::printf("[ worst    ] scale invariance: %.3g of the bound\n", static_cast<double>(worst_ratio));
}

// from_two_vectors(b, a) = conjugate(from_two_vectors(a, b)) bitwise: b.a has
// the same products in the same order as a.b, b x a is the exact negation of
// a x b, |b|^2 |a|^2 = |a|^2 |b|^2 (one commutative product), and normalising
// a negated component gives the negated quotient.
TEST(TwoVectors, SwappingTheInputsConjugatesBitwise) {
    splitmix64 g(quatref::test::test_seed());
    for (const pair_m& p : mpfr_pairs(g)) ASSERT_EQ(from_two_vectors(p.b, p.a), conjugate(from_two_vectors(p.a, p.b)));
}

// The whole computation on a scalar that cannot be built from a double
// (strict_real): it compiles, so no constant passes through double, and it
// gives bitwise the results of plain MPFR (strict_real forwards every
// operation to the same MPFR one).
TEST(TwoVectors, NoDoubleConstantsStrictScalarIsBitwiseMpfr) {
    using S = strict_real<M>;
    splitmix64 g(quatref::test::test_seed());
    const auto to_s = [](const vec3<M>& v) { return vec3<S>{S(v.x), S(v.y), S(v.z)}; };
    for (const pair_m& p : mpfr_pairs(g)) {
        const quat<S> s = from_two_vectors(to_s(p.a), to_s(p.b));
        ASSERT_EQ((quat<M>{s.w.base(), s.x.base(), s.y.base(), s.z.base()}), from_two_vectors(p.a, p.b));
    }
}

// ---- invalid input ---------------------------------------------------------------

template <class T>
void expect_refused(const vec3<T>& a, const vec3<T>& b, invalid_input::kind kind, const std::string& what) {
    try {
        (void)from_two_vectors(a, b);
        ADD_FAILURE() << "accepted " << what;
    } catch (const invalid_input& e) {
        EXPECT_EQ(e.which(), kind) << what;
        EXPECT_EQ(std::string(e.what()).rfind("from_two_vectors: ", 0), 0u) << e.what();
    }
}

template <class T>
void refusals(const T& nan, const T& inf) {
    using K = invalid_input::kind;
    const vec3<T> zero{}, v{T(1), T(2), T(3)};
    expect_refused(zero, v, K::zero_axis, "a = 0");
    expect_refused(v, zero, K::zero_axis, "b = 0");
    expect_refused(zero, zero, K::zero_axis, "a = b = 0");
    for (int i = 0; i < 3; ++i)
        for (const T& bad : {nan, inf, T(-inf)}) {
            vec3<T> w = v;
            (i == 0 ? w.x : i == 1 ? w.y : w.z) = bad;
            expect_refused(w, v, K::non_finite, "a non-finite");
            expect_refused(v, w, K::non_finite, "b non-finite");
            expect_refused(w, zero, K::non_finite, "a non-finite, b = 0 (the finiteness of a is checked first)");
        }
}

TEST(TwoVectors, RefusesZeroAndNonFiniteInput) {
    refusals<M>(std::numeric_limits<M>::quiet_NaN(), std::numeric_limits<M>::infinity());
    refusals<double>(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity());
    try {
        (void)from_two_vectors(vec3<Q>{Q(1), Q(0), Q(0)}, vec3<Q>{});
        ADD_FAILURE() << "accepted b = 0";
    } catch (const invalid_input& e) {
        EXPECT_EQ(e.which(), invalid_input::kind::zero_axis);
        EXPECT_EQ(std::string(e.what()), "from_two_vectors: b is the zero vector (it has no direction)");
    }
}

}  // namespace

// Every relation between conventions claimed in reference/CONVENTIONS.md,
// each test named after the section it checks. Exact rational arithmetic
// wherever the relation is polynomial; otherwise MPFR with a derived bound.
#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>
#include <quatref/reference/strict_scalar.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

namespace {

using namespace quatref::ref;
using Q = exact_rational;
using M = mpfr_real;

const M u = std::numeric_limits<M>::epsilon() / 2;

quat<Q> rational_unit(splitmix64& g) { return random_rational_unit<Q>(g, 9); }

template <class T>
T max_abs_diff(const vec3<T>& a, const vec3<T>& b) {
    auto ab = [](const T& x) { return x < T(0) ? -x : x; };
    return std::max({ab(a.x - b.x), ab(a.y - b.y), ab(a.z - b.z)});
}

constexpr int cases = 200;

// CONVENTIONS.md §2: a (x) b = b (.) a.
TEST(Conventions, ShusterProductIsReversedHamiltonProduct) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1);
        ASSERT_EQ(shuster(a, b), hamilton(b, a));
        ASSERT_EQ(hamilton(a, b), shuster(b, a));
    }
}

// §2: the products differ exactly by twice the cross product; they agree iff va x vb = 0.
TEST(Conventions, ProductsDifferByTwiceTheCrossProduct) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1);
        const vec3<Q> d = subtract(hamilton(a, b), shuster(a, b)).vec();
        ASSERT_EQ(d, Q(2) * cross(a.vec(), b.vec()));
        ASSERT_EQ(subtract(hamilton(a, b), shuster(a, b)).w, Q(0));
    }
    const quat<Q> a{Q(1), Q(2), Q(4), Q(6)}, b{Q(3), Q(1), Q(2), Q(3)};  // va parallel to vb
    EXPECT_EQ(hamilton(a, b), shuster(a, b));
    EXPECT_EQ(hamilton(a, b), hamilton(b, a));
}

// §3: active matrix = sandwich; §4: passive = transpose = matrix of the conjugate.
TEST(Conventions, ActiveMatrixIsSandwichAndPassiveIsItsTranspose) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> q = rational_unit(g);
        const vec3<Q> v = random_vec3<Q>(g, 1);
        const mat3<Q> R = active_matrix(q), A = passive_matrix(q);
        ASSERT_EQ(R * v, hamilton(hamilton(q, quat<Q>::pure(v)), conjugate(q)).vec());
        ASSERT_EQ(A, transpose(R));
        ASSERT_EQ(A, active_matrix(conjugate(q)));
        ASSERT_EQ(A * v, rotate_passive(q, v));
        ASSERT_EQ(A * v, hamilton(hamilton(conjugate(q), quat<Q>::pure(v)), q).vec());
        // §5: with Shuster's product the same sandwich q (x) v (x) q* is the passive rotation.
        ASSERT_EQ(A * v, shuster(shuster(q, quat<Q>::pure(v)), conjugate(q)).vec());
        // ... and the active one is q* (x) v (x) q.
        ASSERT_EQ(R * v, shuster(shuster(conjugate(q), quat<Q>::pure(v)), q).vec());
    }
}

// §3: q = [cos(psi/2), sin(psi/2) n] rotates by +psi about n, right-handed:
// a quarter turn about z takes x to y (active) and x to -y (passive).
TEST(Conventions, AxisAngleIsRightHandedActive) {
    const quat<M> q = from_axis_angle(vec3<M>{M(0), M(0), M(1)}, pi<M>() / M(2));
    const vec3<M> x{M(1), M(0), M(0)};
    // q = (c, 0, 0, s), c and s correctly rounded cos and sin of fl(pi/2)/2 (within
    // u/2 of pi/4; each within u/2): the pair's angle phi is within u/2 + 0.71u of
    // pi/4, so cos 2 phi within 2.42u of 0 and sin 2 phi = 1 - O(u^2). rotate: t = q (.)
    // [0, x] = (0, c, s, 0) exactly; q^-1's two divisions (their n2 is a common factor)
    // turn it by <= u; the x component c (c/n2) + s (-s/n2) is two products of size 1/2
    // (u each) and a cancelling sum: <= 2.42u + u + 2u; y two terms 4u relative and the
    // sum: 5u; z exactly 0. rotate_passive = rotate(q^-1): q^-1 itself turned by u more
    // (2u of rotation): 7.42u. The matrix column ((c^2 - s^2), 2cs)/n2: 3.5u and 5u.
    // Bound 8u.
    EXPECT_LT(max_abs_diff(rotate(q, x), vec3<M>{M(0), M(1), M(0)}), M(8) * u);
    EXPECT_LT(max_abs_diff(rotate_passive(q, x), vec3<M>{M(0), M(-1), M(0)}), M(8) * u);
    EXPECT_LT(max_abs_diff(active_matrix(q) * x, vec3<M>{M(0), M(1), M(0)}), M(8) * u);
}

// §6: composition "first p, then q" in each of the four product/sense pairs.
TEST(Conventions, CompositionTableForAllFourConventions) {
    splitmix64 g(quatref::test::test_seed());
    const convention all[4] = {
        {product_rule::hamilton, storage_order::scalar_first, rotation_sense::active},
        {product_rule::hamilton, storage_order::scalar_first, rotation_sense::passive},
        {product_rule::shuster, storage_order::scalar_first, rotation_sense::active},
        {product_rule::shuster, storage_order::scalar_first, rotation_sense::passive},
    };
    for (int k = 0; k < cases; ++k) {
        const quat<Q> q = rational_unit(g), p = rational_unit(g);
        const vec3<Q> v = random_vec3<Q>(g, 1);
        for (const convention& c : all) {
            const quat<Q> qp = compose(c, q, p);
            ASSERT_EQ(matrix(c.sense, qp), matrix(c.sense, q) * matrix(c.sense, p));
            ASSERT_EQ(rotate(c.sense, qp, v), rotate(c.sense, q, rotate(c.sense, p, v)));
        }
    }
    // In the two "natural" conventions composition is the plain product in order.
    const quat<Q> q{Q(1), Q(2), Q(3), Q(4)}, p{Q(2), Q(-1), Q(0), Q(5)};
    EXPECT_EQ(compose(hamilton_convention, q, p), hamilton(q, p));
    EXPECT_EQ(compose(jpl_convention, q, p), shuster(q, p));
}

// §1: scalar-last storage is a permutation, nothing else.
TEST(Conventions, ScalarLastStorageIsAPermutation) {
    const quat<Q> q{Q(1), Q(2), Q(3), Q(4)};
    const std::array<Q, 4> last = to_storage(storage_order::scalar_last, q);
    EXPECT_EQ(last, (std::array<Q, 4>{Q(2), Q(3), Q(4), Q(1)}));
    EXPECT_EQ(from_storage(storage_order::scalar_last, last), q);
    EXPECT_EQ(from_storage(storage_order::scalar_first, to_storage(storage_order::scalar_first, q)), q);
}

// §7: the double cover and the canonical representative.
TEST(Conventions, CanonicalSignRule) {
    EXPECT_EQ(canonical(quat<Q>{Q(-1), Q(2), Q(3), Q(4)}), (quat<Q>{Q(1), Q(-2), Q(-3), Q(-4)}));
    EXPECT_EQ(canonical(quat<Q>{Q(0), Q(-2), Q(3), Q(4)}), (quat<Q>{Q(0), Q(2), Q(-3), Q(-4)}));
    EXPECT_EQ(canonical(quat<Q>{Q(0), Q(0), Q(0), Q(-4)}), (quat<Q>{Q(0), Q(0), Q(0), Q(4)}));
    EXPECT_EQ(canonical(quat<Q>{Q(2), Q(-1), Q(0), Q(0)}), (quat<Q>{Q(2), Q(-1), Q(0), Q(0)}));
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> q = rational_unit(g);
        ASSERT_EQ(canonical(q), canonical(negate(q)));
        ASSERT_EQ(active_matrix(q), active_matrix(negate(q)));
        ASSERT_TRUE(same_rotation(q, negate(q)));
        ASSERT_TRUE(same_rotation(q, scale(Q(3), q)));
    }
}

// §7: angle range [0, pi], axis (1,0,0) at angle 0, canonical axis at pi.
TEST(Conventions, AxisAngleRangeAndDegenerateAxes) {
    const axis_angle<M> zero = to_axis_angle(quat<M>::identity());
    EXPECT_EQ(zero.angle, M(0));
    EXPECT_EQ(zero.axis, (vec3<M>{M(1), M(0), M(0)}));
    const axis_angle<M> neg = to_axis_angle(quat<M>{M(-1), M(0), M(0), M(0)});  // -1 is the identity too
    EXPECT_EQ(neg.angle, M(0));
    const axis_angle<M> half = to_axis_angle(quat<M>{M(0), M(0), M(-3), M(4)});  // angle pi
    EXPECT_EQ(half.angle, pi<M>());
    EXPECT_EQ(half.axis, (vec3<M>{M(0), M(3) / M(5), M(-4) / M(5)}));
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<M> q = random_quat<M>(g);
        const axis_angle<M> aa = to_axis_angle(q);
        ASSERT_GE(aa.angle, M(0));
        ASSERT_LE(aa.angle, pi<M>());
        ASSERT_EQ(to_axis_angle(negate(q)).angle, aa.angle);
    }
}

// §8: the error quaternion in the Hamilton convention, and its meaning.
TEST(Conventions, ErrorQuaternionIsInverseDesiredTimesCurrent) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> q = rational_unit(g), qd = rational_unit(g);
        const quat<Q> dq = error_quaternion(product_rule::shuster, q, qd);
        ASSERT_EQ(dq, hamilton(inverse(qd), q));
        // q = qd (.) dq: the current attitude is the desired one followed (in the
        // body frame) by dq; A(q) = A(dq) A(qd) in the attitude-matrix reading.
        ASSERT_EQ(hamilton(qd, dq), q);
        ASSERT_EQ(passive_matrix(q), passive_matrix(dq) * passive_matrix(qd));
    }
}

// §8: the same operation in the Hamilton convention (eq. 23 read with eq. 5):
// the error in the reference frame, q = dq (.) qd and R(q) = R(dq) R(qd); and
// the exact relation the checker derives Shuster tests from Hamilton ones by
// (every quaternion conjugated: vectors/README.md, "Which tests a subject gets").
// Exact rationals, non-unit inputs included: the identities are polynomial.
TEST(Conventions, ErrorQuaternionPerConventionAndTheConjugationBetweenThem) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> q = rational_unit(g), qd = rational_unit(g);
        const quat<Q> dq = error_quaternion(product_rule::hamilton, q, qd);
        ASSERT_EQ(dq, hamilton(q, inverse(qd)));
        ASSERT_EQ(hamilton(dq, qd), q);
        ASSERT_EQ(active_matrix(q), active_matrix(dq) * active_matrix(qd));
        const quat<Q> a = random_quat<Q>(g, 3), b = random_quat<Q>(g, 3);
        if (b == quat<Q>{}) continue;
        ASSERT_EQ(error_quaternion(product_rule::shuster, a, b),
                  conjugate(error_quaternion(product_rule::hamilton, conjugate(a), conjugate(b))));
        // The two frames differ unless q and qd commute.
        if (!(hamilton(a, b) == hamilton(b, a))) {
            ASSERT_FALSE(error_quaternion(product_rule::shuster, a, b) == error_quaternion(product_rule::hamilton, a, b));
        }
    }
}

// §9: kinematics with body rates, in both product notations.
TEST(Conventions, KinematicsIsHalfQTimesBodyRate) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> q = random_quat<Q>(g, 1);
        const vec3<Q> w = random_vec3<Q>(g, 1);
        const quat<Q> expect = scale(Q(1) / Q(2), hamilton(q, quat<Q>::pure(w)));
        ASSERT_EQ(derivative_eq24(q, w), expect);
        ASSERT_EQ(derivative_eq25(q, w), expect);
        ASSERT_EQ(scale(Q(1) / Q(2), shuster(quat<Q>::pure(w), q)), expect);
        ASSERT_EQ(omega_matrix(w), right_matrix(quat<Q>::pure(w)));
        ASSERT_EQ(xi_matrix(q), left_matrix(q));
    }
}

// §9: q(t) = q0 (.) exp([0, w t / 2]) solves q' = 1/2 q (.) [0, w]: central
// difference of the closed form at t = 0 against eq. 25. With h = 2^-70 the
// truncation error is |q'''| h^2 / 6 <= (|w|/2)^3 |q| h^2 / 6 < 2e-43 (|w| < sqrt3,
// |q| < 2). Rounding: exp([0, +-h w/2]) has the same c = cos(h|w|/2) in both (|-h w| =
// |h w|), so the products c q_i are the same doubles in plus and minus; what differs
// are the three roundings of each component's sum (<= u |q_i| < u each, the other
// terms being 2^-70 small) and the roundings of those small terms (2^-270): the
// difference within 6u per component, 3u / h = 1.1e-39 after dividing by 2h (exact,
// a power of two); eq. 25's own rounding is 2^-200 |q||w|. Bound 3u/h + 2e-43.
TEST(Conventions, ClosedFormSolvesTheKinematics) {
    splitmix64 g(quatref::test::test_seed());
    const M h = M(1) / pow(M(2), 70);
    for (int k = 0; k < 50; ++k) {
        const quat<M> q = random_quat<M>(g);
        const vec3<M> w = random_vec3<M>(g);
        const quat<M> plus = hamilton(q, from_rotation_vector(h * w));
        const quat<M> minus = hamilton(q, from_rotation_vector(M(-1) * h * w));
        const quat<M> fd = scale(M(1) / (M(2) * h), subtract(plus, minus));
        const quat<M> d = derivative_eq25(q, w);
        for (std::size_t i = 0; i < 4; ++i)
            ASSERT_LT(abs(component(fd, i) - component(d, i)), M(3) * u / h + M("2e-43")) << "component " << i;
    }
}

// §10: the transition matrix is right multiplication by exp([0, w dt / 2]).
// Entry error: c and psi each within 16 u of the exact values (VERIFICATION.md,
// kinematics rows), the same for exp's components; bound 32 u.
TEST(Conventions, TransitionMatrixIsRightMultiplicationByTheStepRotation) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const vec3<M> w = random_vec3<M>(g);
        const M dt = uniform_signed<M>(g) + M(1);
        const mat4<M> T1 = transition_matrix(w, dt), T2 = right_matrix(from_rotation_vector(dt * w));
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) ASSERT_LT(abs(T1.m[i][j] - T2.m[i][j]), M(32) * u);
    }
    EXPECT_EQ(transition_matrix(vec3<M>{}, M(5)), right_matrix(quat<M>::identity()));  // zero-rate limit
}

// §11: Davenport's K: q^T K(M) q = tr(R(q)^T M) for unit q and any M.
TEST(Conventions, DavenportMatrixIsTheTraceQuadraticForm) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < cases; ++k) {
        const quat<Q> q = rational_unit(g);
        mat3<Q> Mx;
        for (auto& r : Mx.m)
            for (auto& e : r) e = uniform_signed<Q>(g, 1);
        const mat4<Q> K = davenport_matrix(Mx);
        Q form(0);
        for (std::size_t i = 0; i < 4; ++i)
            for (std::size_t j = 0; j < 4; ++j) form += component(q, i) * K.m[i][j] * component(q, j);
        ASSERT_EQ(form, trace(transpose(active_matrix(q)) * Mx));
    }
}

}  // namespace

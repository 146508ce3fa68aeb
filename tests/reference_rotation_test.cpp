// Edge behaviour of the rotation operations beyond the document (exp/log,
// slerp, angle_between, propagation limits) at high precision. Bounds in
// units of u = eps/2 of mpfr_real, derived as in reference/VERIFICATION.md.
#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

namespace {

using namespace quatref::ref;
using M = mpfr_real;

const M u = std::numeric_limits<M>::epsilon() / 2;

M max_diff(const quat<M>& a, const quat<M>& b) {
    M m(0);
    for (std::size_t i = 0; i < 4; ++i) m = std::max(m, M(abs(component(a, i) - component(b, i))));
    return m;
}
M up_to_sign(const quat<M>& a, const quat<M>& b) { return std::min(max_diff(a, b), max_diff(a, negate(b))); }

// slerp moves at constant angular speed along one great circle, also outside
// [0, 1]: angle(slerp(t1), slerp(t2)) = |t1 - t2| angle(q0, q1). Each slerp
// carries < 96 u (VERIFICATION.md), each angle_between < 32 u, and the angle
// of a difference of two points within e of exact moves by < 2e per point:
// bound 2 (2 x 96) + 2 x 32 + 64 (the |t1-t2| times angle product) = 512 u.
TEST(ReferenceSlerp, ConstantAngularSpeedIncludingExtrapolation) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < 100; ++k) {
        const quat<M> q0 = normalize(random_quat<M>(g)), q1 = normalize(random_quat<M>(g));
        const M t1 = M(2) * uniform_signed<M>(g), t2 = M(2) * uniform_signed<M>(g);  // in [-2, 2)
        const M theta = angle_between(q0, q1);
        const M d = angle_between(slerp(q0, q1, t1), slerp(q0, q1, t2));
        // the path is periodic in the rotation group with period pi/theta in t:
        // compare with the folded angle |t1 - t2| theta reduced into [0, pi].
        M expect = abs(t1 - t2) * theta;
        const M two_pi = M(2) * pi<M>();
        while (expect > two_pi) expect -= two_pi;
        if (expect > pi<M>()) expect = two_pi - expect;
        ASSERT_LT(abs(d - expect), M(512) * u) << "t1=" << t1 << " t2=" << t2;
    }
}

// Shortest path: the midpoint is at rotation angle theta/2 from both ends
// (on the longer arc it would be at pi - theta/2). Bound: two slerps' 96 u
// and two angles' 32 u, doubled for the doubled angle: 256 u.
TEST(ReferenceSlerp, TakesTheShorterArc) {
    splitmix64 g(quatref::test::test_seed());
    for (int k = 0; k < 100; ++k) {
        const quat<M> q0 = normalize(random_quat<M>(g)), q1 = normalize(random_quat<M>(g));
        const quat<M> mid = slerp(q0, q1, M(1) / M(2));
        const M theta = angle_between(q0, q1);
        ASSERT_LT(abs(angle_between(q0, mid) - theta / M(2)), M(256) * u);
        ASSERT_LT(abs(angle_between(mid, q1) - theta / M(2)), M(256) * u);
        // slerp(q0, -q1) is the same path: q1 and -q1 are one rotation. Bitwise:
        // normalize(-q1) = -normalize(q1) and the dot product changes sign exactly
        // (negation is exact), so both calls take the same b and compute the same
        // operations (unless a . b = 0 exactly, which random inputs do not meet).
        ASSERT_EQ(up_to_sign(slerp(q0, negate(q1), M(1) / M(3)), slerp(q0, q1, M(1) / M(3))), M(0));
    }
}

// At q0.q1 = 0 (rotations pi apart) both arcs are equally short: q1 is kept.
TEST(ReferenceSlerp, OrthogonalEndpointsKeepTheSecondQuaternion) {
    const quat<M> q0 = quat<M>::identity(), q1{M(0), M(1), M(0), M(0)};  // pi about x
    const quat<M> half = slerp(q0, q1, M(1) / M(2));
    const M s = sqrt(M(2)) / M(2);
    // Every rounding within u relative (MPFR, correctly rounded): the normalisations
    // and both products are exact (components 0 and 1); log(i) = [0, fl(pi/2), 0, 0],
    // halved exactly: x within u/2 of pi/4 (half an ulp of pi/2); exp: |v| = sqrt(fl(x^2))
    // = x exactly (the square root of a rounded square); cos x and sin x within
    // 0.71 u/2 + u/2 = 0.85u; (sin x / x) x two roundings more, 1.41u: 2.3u; s = sqrt2 / 2
    // within 0.71u. Bound 3u.
    EXPECT_LT(max_diff(half, quat<M>{s, s, M(0), M(0)}), M(3) * u);
}

TEST(ReferenceExpLog, PrincipalLogarithmOfNegativeRealsAndFullTurns) {
    const quat<M> l = log(quat<M>{M(-2), M(0), M(0), M(0)});
    // |q| = sqrt(4) = 2 exactly, so l.w is the same correctly rounded log(2).
    EXPECT_EQ(l.w, log(M(2)));
    EXPECT_EQ(l.x, pi<M>());
    EXPECT_EQ(l.y, M(0));
    EXPECT_EQ(l.z, M(0));
    // exp of a pure quaternion of length pi is -1 (a full turn of the rotation).
    const quat<M> e = exp(quat<M>{M(0), M(0), pi<M>(), M(0)});
    // |v| = sqrt(fl(fl(pi)^2)) = fl(pi) exactly (the square root of a rounded square);
    // fl(pi) - pi = -0.367u at 201 bits, so cos rounds to -1 exactly and the y
    // component is sin(fl(pi)) = 0.367u times (1 + 3u): below 0.5u.
    EXPECT_LT(max_diff(e, quat<M>{M(-1), M(0), M(0), M(0)}), M(0.5) * u);
    EXPECT_EQ(log(quat<M>::identity()), (quat<M>{M(0), M(0), M(0), M(0)}));
}

// The rotation vector's length is the rotation angle, in [0, pi], also for
// tiny angles where 1 - w^2 would have cancelled.
TEST(ReferenceExpLog, RotationVectorOfTinyAndHalfTurnRotations) {
    const M tiny = M(1) / pow(M(2), 150);
    const vec3<M> r{tiny, M(0), M(0)};
    const vec3<M> back = to_rotation_vector(from_rotation_vector(r));
    // Exactly, with no cancellation anywhere: r/2 = 2^-151 and its length are exact;
    // cos 2^-151 = 1 - 2^-303 rounds to 1, sin 2^-151 and atan2(2^-151, 1) are 2^-151
    // less a relative 2^-302 / 6 (resp. / 3), which rounds back to 2^-151; |q| =
    // sqrt(1 + 2^-302) rounds to 1; the quotients are 1 and the doubling exact.
    EXPECT_EQ(back.x, tiny);
    const vec3<M> half = to_rotation_vector(quat<M>{M(0), M(0), M(-1), M(0)});
    EXPECT_EQ(half.y, pi<M>());  // the canonical sign makes the axis +y
}

// Propagation over a tiny rate: psi = sin(|w| dt/2)/|w| w has no 0/0 and is
// relatively accurate; the step equals q (.) [c, psi] to working precision.
TEST(ReferencePropagation, TinyRateHasNoCancellation) {
    const M small = M(1) / pow(M(10), 40);
    const vec3<M> w{small, M(-2) * small, small};
    const quat<M> q = normalize(quat<M>{M(1), M(2), M(3), M(4)});
    const quat<M> next = propagate(q, w, M(1));
    const quat<M> delta = subtract(next, q);  // ~ 1/2 q (.) [0, w]: size 1e-40
    const quat<M> expect = scale(M(1) / M(2), hamilton(q, quat<M>::pure(w)));
    // next - q = 1/2 q (.) [0, w] + O(|w|^2): the second-order terms are
    // (1 - cos h) |q_i| <= |w|^2/8 < 1e-80; c = cos h rounds to 1 exactly (1 - 7e-81),
    // so each component of next is q_i plus three products of size 1e-40 (each
    // rounded: 1e-100), summed with three roundings: <= 3u |q_i| < 3u; the
    // subtraction is exact (Sterbenz) and expect's own roundings are 1e-100.
    // Bound 3u + 1e-80 = 9.2e-61: delta is right to 20 digits although it is
    // 1e-40 small.
    EXPECT_LT(max_diff(delta, expect), M(3) * u + M("1e-80"));
    EXPECT_EQ(propagate(q, vec3<M>{}, M(7)), q);  // the zero-rate limit is exactly the identity
}

}  // namespace

// Euler angles in the reference (reference/CONVENTIONS.md section 13): the 24
// conventions round-trip, intrinsic is reversed extrinsic, the quaternion
// route agrees with the matrix route, the formulas of the derivation hold
// exactly in rational arithmetic, gimbal lock follows the documented rule.
//
// Bounds, in u = 2^-201 (MPFR at 60 digits, VERIFICATION.md's standard model,
// kappa = 4 ulps for sin, cos, atan2):
//  * from_euler: three (cos, sin) pairs (kappa u each) and two products
//    (4u each, section "Bounds"): every component within 20u.
//  * to_euler from such q: the sums q0 +- qj, qi +- ql' carry 2 x 20u
//    absolutely; an atan2 of a pair of radius r turns by (40u)/r + kappa u;
//    the draws below keep r >= 1/8 (|cos b| >= 1/4 Tait-Bryan, |sin b| >= 1/4
//    proper), so sigma and delta are within 324u, a = sigma + delta within
//    650u: bound 1024u on every angle.
//  * matrix entries: elementary matrices kappa u per entry, two 3x3 products
//    (3 terms each, 3u plus the factors' errors): within 64u per entry; the
//    quaternion route's active_matrix: 20u per component, gradient norm <= 4,
//    plus 12u: 92u; bound 256u.
#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>
#include <quatref/reference/strict_scalar.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

namespace {

using namespace quatref::ref;
using M = mpfr_real;
using Q = exact_rational;

const M u = std::numeric_limits<M>::epsilon() / 2;
constexpr int cases = 60;

template <class T>
T abs_diff(const T& a, const T& b) {
    return a < b ? b - a : a - b;
}
template <class T>
T max_abs_diff(const vec3<T>& a, const vec3<T>& b) {
    return std::max({abs_diff(a.x, b.x), abs_diff(a.y, b.y), abs_diff(a.z, b.z)});
}
template <class T>
T max_abs_diff(const mat3<T>& a, const mat3<T>& b) {
    T m(0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m = std::max(m, abs_diff(a(r, c), b(r, c)));
    return m;
}

/// Angles in the canonical ranges with |cos b| >= 1/4 (Tait-Bryan) or
/// |sin b| >= 1/4 (proper): away from gimbal lock, so the angles are unique.
vec3<M> draw_angles(const euler_sequence& s, splitmix64& g) {
    const M a = pi<M>() * uniform_signed<M>(g), c = pi<M>() * uniform_signed<M>(g);
    for (;;) {
        const M t = uniform_signed<M>(g);  // [-1, 1)
        const M b = s.proper() ? pi<M>() * (t + M(1)) / M(2) : pi<M>() * t / M(2);
        using std::cos;
        using std::sin;
        if ((s.proper() ? abs_diff(sin(b), M(0)) : abs_diff(cos(b), M(0))) >= M(1) / M(4)) return {a, b, c};
    }
}

// §13: for all 24 conventions, angles in the canonical ranges come back.
TEST(Euler, TwentyFourConventionsRoundTrip) {
    splitmix64 g(quatref::test::test_seed());
    EXPECT_EQ(all_euler_sequences().size(), 24u);
    for (const euler_sequence& s : all_euler_sequences()) {
        EXPECT_EQ(parse_euler_sequence(name_of(s)), s);
        for (int n = 0; n < cases; ++n) {
            const vec3<M> angles = draw_angles(s, g);
            const vec3<M> back = to_euler(s, from_euler(s, angles));
            ASSERT_LE(max_abs_diff(back, angles), 1024 * u) << name_of(s) << " angles " << angles << " back " << back;
        }
    }
}

// §13: extrinsic (i, j, k) with (a, b, c) is intrinsic (k, j, i) with (c, b, a),
// bitwise for from_euler (the same products in the same order) and for
// to_euler away from gimbal lock (the same steps).
TEST(Euler, IntrinsicIsReversedExtrinsic) {
    splitmix64 g(quatref::test::test_seed());
    for (const euler_sequence& s : all_euler_sequences()) {
        if (!s.extrinsic) continue;
        const euler_sequence r = s.reversed();
        ASSERT_FALSE(r.extrinsic);
        ASSERT_EQ(r.i, s.k);
        for (int n = 0; n < cases; ++n) {
            const vec3<M> a = draw_angles(s, g);
            ASSERT_EQ(from_euler(s, a), from_euler(r, vec3<M>{a.z, a.y, a.x})) << name_of(s);
            const quat<M> q = random_quat<M>(g);
            const vec3<M> e = to_euler(s, q), i = to_euler(r, q);
            ASSERT_EQ(e, (vec3<M>{i.z, i.y, i.x})) << name_of(s) << " " << q;
        }
    }
    // The named example: yaw-pitch-roll (intrinsic zyx) = extrinsic xyz reversed.
    const vec3<M> ypr{M(1) / M(3), M(-1) / M(5), M(2)};
    EXPECT_EQ(from_euler(parse_euler_sequence("intrinsic_zyx"), ypr),
              from_euler(parse_euler_sequence("extrinsic_xyz"), vec3<M>{ypr.z, ypr.y, ypr.x}));
}

// §13, "Angles from a matrix": the matrix of the quaternion route is the
// product of elementary matrices, and the angles read off its entries are
// those of the quaternion-direct inverse.
TEST(Euler, QuaternionRouteAgreesWithMatrixRoute) {
    splitmix64 g(quatref::test::test_seed());
    for (const euler_sequence& s : all_euler_sequences()) {
        for (int n = 0; n < cases; ++n) {
            const vec3<M> a = draw_angles(s, g);
            const mat3<M> rq = active_matrix(from_euler(s, a)), rm = active_matrix_from_euler(s, a);
            ASSERT_LE(max_abs_diff(rq, rm), 256 * u) << name_of(s) << " " << a;
            // Angles of that matrix, by entries and by the quaternion route
            // (both at least 1/4 away from lock in the sense of the draw).
            // By entries: rm's entries within 64u of R(a) (above); a and c are atan2s
            // of entry pairs of radius |cos b| (Tait-Bryan) or |sin b| (proper) >= 1/4,
            // turned by at most 64 sqrt2 u / (1/4) = 362u, plus atan2's kappa u: 366u;
            // b an atan2 of radius 1 (an entry, and hypot of two: 64 sqrt2 u + 3u):
            // < 120u. Bound 384u.
            ASSERT_LE(max_abs_diff(euler_from_matrix_entries(s, rm), a), 384 * u) << name_of(s) << " " << a;
            // By the quaternion route (polar factor, Shepperd, to_euler): the
            // Euler angles move with the rotation by at most |db| <= t and |da|, |dc|
            // <= sqrt2 t / distance <= 4 sqrt2 t (distance |cos b| or |sin b| >= 1/4;
            // the Euler-rate equations) for a rotation error t. t: rm's exact polar
            // factor is turned from R(a) by at most ||E||_F / sqrt2 (first order:
            // the skew part of R^T E), E entries within 21u (kappa u per elementary
            // entry; each entry of ra rb a single product, of (ra rb) rc a two-term
            // sum: 9u sqrt2 + 4u sqrt2 + 2u), 3 x 21u / sqrt2 = 45u; the polar steps'
            // roundings (<= 24u per entry, VERIFICATION.md) 3 x 24u / sqrt2 = 51u;
            // Shepperd's and the normalisation's roundings on an orthogonal matrix
            // (pivot sum and sqrt 5u, quotients 3u: 8u per component, 16u of
            // rotation): t <= 112u, angles <= 634u; to_euler's own roundings on the
            // rounded q (each atan2 3u / (1/8) + kappa u, two of them in a): 56u.
            // 690u; bound 1024u.
            ASSERT_LE(max_abs_diff(euler_from_active_matrix(s, rm), a), 1024 * u) << name_of(s) << " " << a;
        }
    }
}

// The derivation itself, exactly: with rational half-angle pairs
// (cos, sin) = ((1 - t^2), 2t) / (1 + t^2), the product q_i(a) q_j(b) q_k(c)
// is rational and every relation of §13 between its components and the
// half-angle pairs holds with equality, for all 12 axis sequences.
TEST(Euler, DerivationHoldsExactlyWithRationalAngles) {
    splitmix64 g(quatref::test::test_seed());
    auto half_pair = [&](std::pair<Q, Q>& cs) {  // (cos(x/2), sin(x/2)) rational
        const Q t = random_small_int<Q>(g, 7) / (random_small_int<Q>(g, 5) + Q(6));
        cs = {(Q(1) - t * t) / (Q(1) + t * t), Q(2) * t / (Q(1) + t * t)};
    };
    auto axis_q = [](int axis, const std::pair<Q, Q>& cs) {
        vec3<Q> v{};
        (axis == 0 ? v.x : axis == 1 ? v.y : v.z) = cs.second;
        return quat<Q>::from_parts(cs.first, v);
    };
    auto comp = [](const quat<Q>& q, int axis) { return axis == 0 ? q.x : axis == 1 ? q.y : q.z; };
    for (const euler_sequence& s : all_euler_sequences()) {
        if (s.extrinsic) continue;
        const Q sg = Q(s.parity());
        for (int n = 0; n < 20; ++n) {
            std::pair<Q, Q> ha, hb, hc;
            half_pair(ha), half_pair(hb), half_pair(hc);
            const auto [ca, sa] = ha;
            const auto [cb, sb] = hb;
            const auto [cc, sc] = hc;
            const quat<Q> q = hamilton(hamilton(axis_q(s.i, ha), axis_q(s.j, hb)), axis_q(s.k, hc));
            const Q q0 = q.w, qi = comp(q, s.i), qj = comp(q, s.j), ql = sg * comp(q, s.other());
            if (s.proper()) {
                // cos(sigma), sin(sigma) of sigma = (a + c)/2, delta = (a - c)/2.
                const Q cs = ca * cc - sa * sc, ss = sa * cc + ca * sc, cd = ca * cc + sa * sc, sd = sa * cc - ca * sc;
                ASSERT_EQ(q0, cb * cs) << name_of(s);
                ASSERT_EQ(qi, cb * ss) << name_of(s);
                ASSERT_EQ(qj, sb * cd) << name_of(s);
                ASSERT_EQ(ql, sb * sd) << name_of(s);
            } else {
                // sigma = (a + s c)/2, delta = (a - s c)/2; sqrt2 sin(beta) = cb + sb,
                // sqrt2 cos(beta) = cb - sb.
                const Q scc = sg * sc;  // sin(s c / 2)
                const Q cs = ca * cc - sa * scc, ss = sa * cc + ca * scc, cd = ca * cc + sa * scc,
                        sd = sa * cc - ca * scc;
                ASSERT_EQ(q0 + qj, (cb + sb) * cs) << name_of(s);
                ASSERT_EQ(qi + ql, (cb + sb) * ss) << name_of(s);
                ASSERT_EQ(q0 - qj, (cb - sb) * cd) << name_of(s);
                ASSERT_EQ(qi - ql, (cb - sb) * sd) << name_of(s);
                // b's own formula: sin b = 2 (q0 qj + qi ql'), cos b = sig_r del_r
                // (squared, as the radii are not rational: |sig|^2 |del|^2 = cos^2 b).
                ASSERT_EQ(Q(2) * (q0 * qj + qi * ql), Q(2) * cb * sb) << name_of(s);
                const Q sig2 = (q0 + qj) * (q0 + qj) + (qi + ql) * (qi + ql), del2 = (q0 - qj) * (q0 - qj) + (qi - ql) * (qi - ql);
                ASSERT_EQ(sig2 * del2, (cb * cb - sb * sb) * (cb * cb - sb * sb)) << name_of(s);
            }
            // The matrix entries of §13 ("Angles from a matrix"), with
            // cos x = c^2 - s^2 and sin x = 2 c s of the half-angle pairs.
            const mat3<Q> r = active_matrix(q);
            auto cosf = [](const std::pair<Q, Q>& h) { return h.first * h.first - h.second * h.second; };
            auto sinf = [](const std::pair<Q, Q>& h) { return Q(2) * h.first * h.second; };
            const int i = s.i, j = s.j, l = s.other();
            if (s.proper()) {
                ASSERT_EQ(r(i, i), cosf(hb)) << name_of(s);
                ASSERT_EQ(r(i, j), sinf(hb) * sinf(hc)) << name_of(s);
                ASSERT_EQ(r(i, l), sg * sinf(hb) * cosf(hc)) << name_of(s);
                ASSERT_EQ(r(j, i), sinf(hb) * sinf(ha)) << name_of(s);
                ASSERT_EQ(r(l, i), -sg * sinf(hb) * cosf(ha)) << name_of(s);
            } else {
                ASSERT_EQ(r(i, l), sg * sinf(hb)) << name_of(s);
                ASSERT_EQ(r(j, l), -sg * sinf(ha) * cosf(hb)) << name_of(s);
                ASSERT_EQ(r(l, l), cosf(ha) * cosf(hb)) << name_of(s);
                ASSERT_EQ(r(i, j), -sg * cosf(hb) * sinf(hc)) << name_of(s);
                ASSERT_EQ(r(i, i), cosf(hb) * cosf(hc)) << name_of(s);
            }
        }
    }
}

/// A quaternion exactly at gimbal lock for sequence s (its intrinsic reading
/// for extrinsic s), with the free pair (x, y): Tait-Bryan b = +pi/2 when
/// upper (q0 = qj, qi = ql'), b = -pi/2 otherwise; proper b = 0 when upper
/// (qj = ql = 0), b = pi otherwise (q0 = qi = 0).
quat<M> locked(const euler_sequence& seq, bool upper, const M& x, const M& y) {
    const euler_sequence s = seq.extrinsic ? seq.reversed() : seq;
    vec3<M> v{};
    auto at = [&](int a) -> M& { return a == 0 ? v.x : a == 1 ? v.y : v.z; };
    M q0;
    const M sg = M(s.parity());
    if (s.proper()) {
        if (upper) q0 = x, at(s.i) = y;
        else at(s.j) = x, at(s.other()) = sg * y, q0 = M(0);
    } else {
        const M k = upper ? M(1) : M(-1);
        q0 = x, at(s.j) = k * x, at(s.i) = y, at(s.other()) = sg * k * y;
    }
    return quat<M>::from_parts(q0, v);
}

M angle_between_rotations(const quat<M>& a, const quat<M>& b) { return angle_between(a, b); }

// §13, gimbal lock: exactly locked rotations get b exactly at the lock, the
// third angle exactly 0, and angles that make the same rotation (within the
// round-trip bound: from_euler 20u, the input's own rounding none, the angle
// between 2 x 32u); the first angle is continuous along the locked set.
TEST(Euler, GimbalLockSetsTheThirdAngleToZero) {
    splitmix64 g(quatref::test::test_seed());
    for (const euler_sequence& s : all_euler_sequences()) {
        for (bool upper : {true, false}) {
            for (int n = 0; n < cases; ++n) {
                const M x = uniform_signed<M>(g), y = uniform_signed<M>(g);
                if (x == M(0) && y == M(0)) continue;
                const quat<M> q = locked(s, upper, x, y);
                ASSERT_TRUE(at_gimbal_lock(s, q)) << name_of(s) << " " << q;
                const vec3<M> e = to_euler(s, q);
                const M lock_b = s.proper() ? (upper ? M(0) : pi<M>()) : (upper ? pi<M>() / M(2) : -pi<M>() / M(2));
                ASSERT_EQ(e.y, lock_b) << name_of(s) << " " << q;
                ASSERT_EQ(e.z, M(0)) << name_of(s) << " " << q;
                ASSERT_LE(angle_between_rotations(from_euler(s, e), q), 128 * u) << name_of(s) << " " << q << e;
            }
            // Continuity along the locked set: (x, y) = (cos t, sin t) turns
            // the first angle by 2t (or -2t); it stays within the bound of the
            // continuous function wrap(+-2 t + const). Per angle: t = pi n / 64
            // within 3u pi of exact (pi, the product, the quotient; 19u on 2t);
            // (cos t, sin t) within kappa u each, a pair of radius 1 turned by
            // sqrt2 kappa u, atan2's kappa u: sigma within 9.7u, 2 sigma (exact
            // doubling) 19.4u; the wrap by fl(2 pi) (6.3u) and its rounding (4u): 49u.
            // A step: two angles 98u, the difference and 2 pi - step roundings (4u +
            // 8u), pi/32 (u): < 112u. Bound 128u.
            M prev(0);
            for (int n = 0; n <= 64; ++n) {
                const M t = pi<M>() * M(n) / M(64);
                using std::cos;
                using std::sin;
                const vec3<M> e = to_euler(s, locked(s, upper, cos(t), sin(t)));
                if (n > 0) {
                    M step = abs_diff(e.x, prev);
                    if (step > pi<M>()) step = M(2) * pi<M>() - step;  // across the wrap at pi
                    ASSERT_LE(abs_diff(step, pi<M>() / M(32)), 128 * u) << name_of(s) << " t = " << t;
                }
                prev = e.x;
            }
        }
    }
}

// Away from lock, at_gimbal_lock is false (the draws keep 1/4 away).
TEST(Euler, NotLockedAwayFromLock) {
    splitmix64 g(quatref::test::test_seed());
    for (const euler_sequence& s : all_euler_sequences())
        for (int n = 0; n < 10; ++n) ASSERT_FALSE(at_gimbal_lock(s, from_euler(s, draw_angles(s, g)))) << name_of(s);
}

// §13, canonical ranges: random rotations (not just the drawn angles) give
// angles in range, and the boundary pi (not -pi) is the one returned for a
// half turn about the first axis.
TEST(Euler, AnglesAreInTheCanonicalRanges) {
    splitmix64 g(quatref::test::test_seed());
    const M p = pi<M>(), h = pi<M>() / M(2);
    for (const euler_sequence& s : all_euler_sequences()) {
        for (int n = 0; n < cases; ++n) {
            const vec3<M> e = to_euler(s, random_quat<M>(g));
            ASSERT_TRUE(e.x > -p && e.x <= p) << name_of(s) << e;
            ASSERT_TRUE(e.z > -p && e.z <= p) << name_of(s) << e;
            if (s.proper()) ASSERT_TRUE(e.y >= M(0) && e.y <= p) << name_of(s) << e;
            else ASSERT_TRUE(e.y >= -h && e.y <= h) << name_of(s) << e;
        }
        // A half turn about the first axis: (pi, 0, 0) for Tait-Bryan.
        if (!s.proper()) {
            vec3<M> v{};
            (s.i == 0 ? v.x : s.i == 1 ? v.y : v.z) = M(1);
            const vec3<M> e = to_euler(s, quat<M>::from_parts(M(0), v));
            EXPECT_EQ(e.x, p) << name_of(s) << e;
            EXPECT_EQ(e.y, M(0)) << name_of(s) << e;
            EXPECT_EQ(e.z, M(0)) << name_of(s) << e;
        }
    }
}

// The 24 rotations of the cube group (quaternions with components in
// {0, +-1} up to scale) have angles that are multiples of pi/2 in every
// sequence, to within the atan2 sums' rounding (a few u x pi): the sums of
// integers are exact, each atan2 of them (a multiple of pi/4) correctly rounded
// by MPFR (half an ulp of a value <= pi: 2u); a = sigma + delta 4u and its
// rounding (<= 2 pi: 4u); the wrap by fl(2 pi) 4u plus its rounding 2u: 14u;
// the comparison's k fl(pi)/2 (|k| <= 2) 2u: 16u (b less: 2 atan2 of square
// roots, 6u). And the rotation of those angles within the round trip's 128u.
TEST(Euler, CubeGroupGivesMultiplesOfHalfPi) {
    std::vector<quat<M>> cube;
    for (int w = -1; w <= 1; ++w)
        for (int x = -1; x <= 1; ++x)
            for (int y = -1; y <= 1; ++y)
                for (int z = -1; z <= 1; ++z) {
                    const int nz = (w != 0) + (x != 0) + (y != 0) + (z != 0);
                    if (nz == 1 || nz == 2 || nz == 4) cube.push_back({M(w), M(x), M(y), M(z)});
                }
    ASSERT_EQ(cube.size(), 8u + 24u + 16u);  // each of the 24 rotations twice (q and -q)
    const M h = pi<M>() / M(2);
    for (const euler_sequence& s : all_euler_sequences()) {
        for (const quat<M>& q : cube) {
            const vec3<M> e = to_euler(s, q);
            for (const M& a : {e.x, e.y, e.z}) {
                using std::round;
                const M k = round(a / h);
                ASSERT_LE(abs_diff(a, k * h), 16 * u) << name_of(s) << " " << q << " -> " << e;
            }
            ASSERT_LE(angle_between(from_euler(s, e), q), 128 * u) << name_of(s) << " " << q;
        }
    }
}

TEST(Euler, BadInputIsRefused) {
    const euler_sequence s = parse_euler_sequence("intrinsic_zyx");
    const M nan = std::numeric_limits<M>::quiet_NaN(), inf = std::numeric_limits<M>::infinity();
    EXPECT_THROW(to_euler(s, quat<M>{}), invalid_input);
    EXPECT_THROW(to_euler(s, quat<M>{nan, M(1), M(0), M(0)}), invalid_input);
    EXPECT_THROW(from_euler(s, vec3<M>{M(0), inf, M(0)}), invalid_input);
    EXPECT_THROW(parse_euler_sequence("intrinsic_zzx"), std::invalid_argument);
    EXPECT_THROW(parse_euler_sequence("zyx"), std::invalid_argument);
    try {
        to_euler(s, quat<M>{});
    } catch (const invalid_input& e) {
        EXPECT_EQ(e.which(), invalid_input::kind::zero_quaternion);
        EXPECT_NE(std::string(e.what()).find("to_euler"), std::string::npos) << e.what();
    }
}

}  // namespace

// Exact tests of the reference with exact_rational (strict_real<rational>):
// every comparison is ==, there is no tolerance anywhere in this file.
//
// Expected values come from the design document (eq. 2's unit table, eq. 5's
// bilinear structure, the geometry of simple rotations, the algebraic laws of
// section 2) or are computed here from first principles; none is copied from
// the reference. Unit quaternions with rational components are either integer
// quadruples with a^2 + b^2 + c^2 + d^2 = n^2 divided by n, or
// "Pythagorean" quaternions u = p (.) p / |p|^2 for integer p (every rational
// unit quaternion except -1 is of this form, with p = 1 + u), so eq. 19,
// Shepperd's square root and normalisation are all exact.
#include "quatref/reference.hpp"
#include "quatref/reference/random.hpp"
#include "quatref/reference/strict_scalar.hpp"

#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <vector>

namespace quatref::ref {
// Readable failure messages (found by GoogleTest through ADL).
template <class T>
void PrintTo(const quat<T>& q, std::ostream* os) {
    *os << "[" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << "]";
}
template <class T>
void PrintTo(const vec3<T>& v, std::ostream* os) {
    *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
template <class T>
void PrintTo(const mat3<T>& a, std::ostream* os) {
    *os << "[";
    for (std::size_t r = 0; r < 3; ++r)
        *os << (r ? "; " : "") << a.m[r][0] << ", " << a.m[r][1] << ", " << a.m[r][2];
    *os << "]";
}
template <class T>
void PrintTo(const mat4<T>& a, std::ostream* os) {
    *os << "[";
    for (std::size_t r = 0; r < 4; ++r)
        *os << (r ? "; " : "") << a.m[r][0] << ", " << a.m[r][1] << ", " << a.m[r][2] << ", " << a.m[r][3];
    *os << "]";
}
inline void PrintTo(shepperd_branch b, std::ostream* os) { *os << "q" << static_cast<int>(b); }
}  // namespace quatref::ref

namespace {

using namespace quatref::ref;
using R = exact_rational;
using Q = quat<R>;
using V = vec3<R>;
using M3 = mat3<R>;
using M4 = mat4<R>;

// ---- construction helpers ------------------------------------------------------

R rat(long long n, long long d = 1) { return R(n) / R(d); }

Q qi(long long w, long long x, long long y, long long z) { return {R(w), R(x), R(y), R(z)}; }

V vi(long long x, long long y, long long z) { return {R(x), R(y), R(z)}; }

M3 mi(std::array<std::array<long long, 3>, 3> e) {
    M3 a;
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) a.m[r][c] = R(e[r][c]);
    return a;
}

/// Sum of squares, written here (not the reference's squared_norm).
R sum_sq(const Q& q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }

/// Component-wise negation and scaling, written here.
Q neg(const Q& q) { return {-q.w, -q.x, -q.y, -q.z}; }
Q times(const R& s, const Q& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }

/// (w, x, y, z) / n for an integer quadruple with w^2 + x^2 + y^2 + z^2 = n^2.
Q unit_quad(long long w, long long x, long long y, long long z, long long n) {
    EXPECT_EQ(w * w + x * x + y * y + z * z, n * n) << "test input is not a Pythagorean quadruple";
    return {rat(w, n), rat(x, n), rat(y, n), rat(z, n)};
}

/// u = p (.) p / |p|^2 = [p0^2 - |v|^2, 2 p0 v] / |p|^2, written out here.
Q pythagorean(const Q& p) {
    const R n2 = sum_sq(p);
    const R two_w = R(2) * p.w;
    return {(p.w * p.w - p.x * p.x - p.y * p.y - p.z * p.z) / n2, two_w * p.x / n2, two_w * p.y / n2,
            two_w * p.z / n2};
}

/// The basis units e_0 = 1, e_1 = i, e_2 = j, e_3 = k.
Q basis(std::size_t r) {
    Q e = qi(0, 0, 0, 0);
    component(e, r) = R(1);
    return e;
}

M4 identity4() {
    M4 a;
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t c = 0; c < 4; ++c) a.m[r][c] = R(r == c ? 1 : 0);
    return a;
}

M3 id3() { return mi({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}); }

/// The first index whose |component| is maximal (the documented tie rule).
std::size_t first_largest(const Q& q) {
    auto sq = [&](std::size_t i) { return component(q, i) * component(q, i); };
    std::size_t best = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (sq(i) > sq(best)) best = i;
    return best;
}

/// The documented canonical sign: w > 0, or w = 0 and the first non-zero of (x, y, z) > 0.
Q expected_canonical(const Q& q) {
    for (std::size_t i = 0; i < 4; ++i) {
        if (component(q, i) > R(0)) return q;
        if (component(q, i) < R(0)) return neg(q);
    }
    ADD_FAILURE() << "expected_canonical of the zero quaternion";
    return q;
}

/// The active rotation matrix of q/|q| in the unit form
///   R = I + 2 w [v x] + 2 [v x]^2,
/// whose entries need only the products u_i u_j = q_i q_j / |q|^2, which are
/// rational even when |q| is not. Written here from the textbook formula.
M3 unit_form_active(const Q& q) {
    const R n2 = sum_sq(q);
    auto u = [&](const R& a, const R& b) { return a * b / n2; };
    const R xx = u(q.x, q.x), yy = u(q.y, q.y), zz = u(q.z, q.z);
    const R xy = u(q.x, q.y), xz = u(q.x, q.z), yz = u(q.y, q.z);
    const R wx = u(q.w, q.x), wy = u(q.w, q.y), wz = u(q.w, q.z);
    M3 a;
    a.m = {{{R(1) - R(2) * (yy + zz), R(2) * (xy - wz), R(2) * (xz + wy)},
            {R(2) * (xy + wz), R(1) - R(2) * (xx + zz), R(2) * (yz - wx)},
            {R(2) * (xz - wy), R(2) * (yz + wx), R(1) - R(2) * (xx + yy)}}};
    return a;
}

// ---- random inputs ---------------------------------------------------------------

/// A random rational: a 192-bit dyadic in [-1, 1), a small fraction with a
/// non-dyadic denominator, or a small integer (zero included).
R random_rational(splitmix64& g) {
    switch (g.below(3)) {
        case 0: return uniform_signed<R>(g);
        case 1: return rat(static_cast<long long>(g.below(201)) - 100, static_cast<long long>(g.below(97)) + 1);
        default: return R(static_cast<long long>(g.below(41)) - 20);
    }
}

Q random_rational_quat(splitmix64& g) {
    const R a = random_rational(g), b = random_rational(g), c = random_rational(g), d = random_rational(g);
    return {a, b, c, d};
}

Q random_nonzero_quat(splitmix64& g) {
    for (;;) {
        const Q q = random_rational_quat(g);
        if (sum_sq(q) != R(0)) return q;
    }
}

V random_rational_vec(splitmix64& g) {
    const R a = random_rational(g), b = random_rational(g), c = random_rational(g);
    return {a, b, c};
}

/// Non-zero quaternion with integer components in [-r, r].
Q random_int_quat(splitmix64& g, long long r) {
    for (;;) {
        auto c = [&] { return static_cast<long long>(g.below(static_cast<std::uint64_t>(2 * r + 1))) - r; };
        const long long w = c(), x = c(), y = c(), z = c();
        if (w != 0 || x != 0 || y != 0 || z != 0) return qi(w, x, y, z);
    }
}

/// A random unit quaternion with rational components.
Q random_unit(splitmix64& g) { return pythagorean(random_int_quat(g, 12)); }

/// Unit quaternions with rational components covering: each component
/// strictly largest, negative components, zero components, w = 0, w < 0.
std::vector<Q> fixed_units() {
    return {Q::identity(),
            unit_quad(1, 2, 2, 4, 5),  unit_quad(4, -1, 2, 2, 5),  unit_quad(-2, 3, 6, 0, 7),
            unit_quad(2, 3, 0, -6, 7), unit_quad(0, 0, 3, 4, 5),   unit_quad(0, -4, 0, 3, 5),
            unit_quad(2, 4, 5, 6, 9),  unit_quad(-8, 1, -4, 0, 9), unit_quad(1, 1, 1, 1, 2),
            unit_quad(0, 0, 0, -1, 1), unit_quad(0, 1, 0, 0, 1),   unit_quad(-1, 0, 0, 0, 1),
            unit_quad(1, 4, 4, 4, 7),  unit_quad(0, 2, -2, 1, 3)};
}

// The multiplication table of the basis units, eq. 2:
//   i^2 = j^2 = k^2 = ijk = -1, ij = k, ji = -k,
// and the consequences jk = i, kj = -i, ki = j, ik = -j.
// kTable[r][s] = e_r e_s = sign * e_index.
struct unit_product {
    int sign;
    std::size_t index;
};
constexpr unit_product kTable[4][4] = {
    /* 1 * (1, i, j, k) */ {{+1, 0}, {+1, 1}, {+1, 2}, {+1, 3}},
    /* i * (1, i, j, k) */ {{+1, 1}, {-1, 0}, {+1, 3}, {-1, 2}},  // i, -1, k, -j
    /* j * (1, i, j, k) */ {{+1, 2}, {-1, 3}, {-1, 0}, {+1, 1}},  // j, -k, -1, i
    /* k * (1, i, j, k) */ {{+1, 3}, {+1, 2}, {-1, 1}, {-1, 0}},  // k, j, -i, -1
};

Q table_product(std::size_t r, std::size_t s) {
    Q e = qi(0, 0, 0, 0);
    component(e, kTable[r][s].index) = R(kTable[r][s].sign);
    return e;
}

/// sum_{r,s} a_r b_s (e_r e_s) with the products from kTable; with
/// reversed = true, sum a_r b_s (e_s e_r) (the product of eq. 6).
Q bilinear(const Q& a, const Q& b, bool reversed) {
    Q out = qi(0, 0, 0, 0);
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t s = 0; s < 4; ++s) {
            const unit_product& t = reversed ? kTable[s][r] : kTable[r][s];
            component(out, t.index) += R(t.sign) * component(a, r) * component(b, s);
        }
    return out;
}

constexpr int kRandomCases = 120;

// =================================================================================
// Eq. 2: the unit table.
// =================================================================================

TEST(ReferenceExactEq2, HamiltonProductsOfBasisUnitsMatchTable) {
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t s = 0; s < 4; ++s)
            EXPECT_EQ(hamilton(basis(r), basis(s)), table_product(r, s)) << "e" << r << " e" << s;
    // The two facts of eq. 2 not in the 16 entries: ijk = -1 and i^2 = j^2 = k^2.
    const Q minus_one = qi(-1, 0, 0, 0);
    EXPECT_EQ(hamilton(hamilton(basis(1), basis(2)), basis(3)), minus_one);
    EXPECT_EQ(hamilton(basis(1), hamilton(basis(2), basis(3))), minus_one);
    EXPECT_EQ(hamilton(basis(1), basis(1)), minus_one);
    EXPECT_EQ(hamilton(basis(2), basis(2)), minus_one);
    EXPECT_EQ(hamilton(basis(3), basis(3)), minus_one);
    // A few entries spelled out literally (i = (0,1,0,0), ...).
    EXPECT_EQ(hamilton(qi(0, 1, 0, 0), qi(0, 0, 1, 0)), qi(0, 0, 0, 1));   // ij = k
    EXPECT_EQ(hamilton(qi(0, 0, 1, 0), qi(0, 1, 0, 0)), qi(0, 0, 0, -1));  // ji = -k
    EXPECT_EQ(hamilton(qi(0, 0, 1, 0), qi(0, 0, 0, 1)), qi(0, 1, 0, 0));   // jk = i
    EXPECT_EQ(hamilton(qi(0, 0, 0, 1), qi(0, 1, 0, 0)), qi(0, 0, 1, 0));   // ki = j
}

TEST(ReferenceExactEq2, ShusterProductsOfBasisUnitsAreTheReversedTable) {
    // Eq. 6 flips the cross product: e_r (x) e_s = e_s e_r.
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t s = 0; s < 4; ++s)
            EXPECT_EQ(shuster(basis(r), basis(s)), table_product(s, r)) << "e" << r << " (x) e" << s;
    EXPECT_EQ(shuster(qi(0, 1, 0, 0), qi(0, 0, 1, 0)), qi(0, 0, 0, -1));  // i (x) j = -k
}

// =================================================================================
// Eqs. 5, 6 and the algebraic laws of section 2.
// =================================================================================

TEST(ReferenceExactAlgebra, HamiltonEqualsBilinearExpansionOfEq2Table) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q a = random_rational_quat(g), b = random_rational_quat(g);
        EXPECT_EQ(hamilton(a, b), bilinear(a, b, false)) << "case " << n;
    }
}

TEST(ReferenceExactAlgebra, ShusterEqualsReversedBilinearExpansion) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q a = random_rational_quat(g), b = random_rational_quat(g);
        EXPECT_EQ(shuster(a, b), bilinear(a, b, true)) << "case " << n;
    }
}

TEST(ReferenceExactAlgebra, WorkedIntegerProducts) {
    // By hand from eq. 5: a0 b0 - va.vb = 1*5 - (2*6 + 3*7 + 4*8) = 5 - 65 = -60;
    // a0 vb + b0 va + va x vb = (6,7,8) + (10,15,20) + (-4,8,-4) = (12,30,24).
    EXPECT_EQ(hamilton(qi(1, 2, 3, 4), qi(5, 6, 7, 8)), qi(-60, 12, 30, 24));
    // Eq. 6: the cross product enters with a minus: (16,22,28) - (-4,8,-4).
    EXPECT_EQ(shuster(qi(1, 2, 3, 4), qi(5, 6, 7, 8)), qi(-60, 20, 14, 32));
    // |a|^2 |b|^2 = 30 * 174 = 5220 = 60^2 + 12^2 + 30^2 + 24^2 = 60^2 + 20^2 + 14^2 + 32^2.
    EXPECT_EQ(squared_norm(qi(1, 2, 3, 4)), R(30));
    EXPECT_EQ(squared_norm(qi(-60, 12, 30, 24)), R(5220));
    // Eq. 9: (1,2,3,4)^-1 = (1,-2,-3,-4)/30.
    EXPECT_EQ(inverse(qi(1, 2, 3, 4)), (Q{rat(1, 30), rat(-2, 30), rat(-3, 30), rat(-4, 30)}));
    EXPECT_EQ(conjugate(qi(1, 2, 3, 4)), qi(1, -2, -3, -4));
    // Eq. 4.
    EXPECT_EQ(add(qi(1, 2, 3, 4), qi(5, -6, 7, 0)), qi(6, -4, 10, 4));
    EXPECT_EQ(subtract(qi(1, 2, 3, 4), qi(5, -6, 7, 0)), qi(-4, 8, -4, 4));
    EXPECT_EQ(scale(rat(-3, 2), qi(2, 4, -6, 0)), qi(-3, -6, 9, 0));
    EXPECT_EQ(negate(qi(2, 0, -1, 3)), qi(-2, 0, 1, -3));
    EXPECT_EQ(dot4(qi(1, 2, 3, 4), qi(5, 6, 7, 8)), R(70));
    // Non-commutativity (eq. 7): ab != ba in general.
    EXPECT_NE(hamilton(qi(1, 2, 3, 4), qi(5, 6, 7, 8)), hamilton(qi(5, 6, 7, 8), qi(1, 2, 3, 4)));
}

TEST(ReferenceExactAlgebra, Associativity) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q a = random_rational_quat(g), b = random_rational_quat(g), c = random_rational_quat(g);
        EXPECT_EQ(hamilton(a, hamilton(b, c)), hamilton(hamilton(a, b), c)) << "case " << n;
        EXPECT_EQ(shuster(a, shuster(b, c)), shuster(shuster(a, b), c)) << "case " << n;
    }
}

TEST(ReferenceExactAlgebra, BothDistributiveLaws) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q a = random_rational_quat(g), b = random_rational_quat(g), c = random_rational_quat(g);
        EXPECT_EQ(hamilton(a, add(b, c)), add(hamilton(a, b), hamilton(a, c))) << "case " << n;
        EXPECT_EQ(hamilton(add(a, b), c), add(hamilton(a, c), hamilton(b, c))) << "case " << n;
        EXPECT_EQ(shuster(a, add(b, c)), add(shuster(a, b), shuster(a, c))) << "case " << n;
        EXPECT_EQ(shuster(add(a, b), c), add(shuster(a, c), shuster(b, c))) << "case " << n;
        // Scalars commute with both products (eq. 4 with eq. 5 / 6).
        const R s = random_rational(g);
        EXPECT_EQ(hamilton(scale(s, a), b), scale(s, hamilton(a, b))) << "case " << n;
        EXPECT_EQ(shuster(a, scale(s, b)), scale(s, shuster(a, b))) << "case " << n;
    }
}

TEST(ReferenceExactAlgebra, HamiltonIsShusterReversed) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q a = random_rational_quat(g), b = random_rational_quat(g);
        EXPECT_EQ(hamilton(a, b), shuster(b, a)) << "case " << n;
    }
}

TEST(ReferenceExactAlgebra, ConjugateOfProductReversesOrder) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q a = random_rational_quat(g), b = random_rational_quat(g);
        EXPECT_EQ(conjugate(hamilton(a, b)), hamilton(conjugate(b), conjugate(a))) << "case " << n;
        EXPECT_EQ(conjugate(shuster(a, b)), shuster(conjugate(b), conjugate(a))) << "case " << n;
        EXPECT_EQ(conjugate(conjugate(a)), a) << "case " << n;
    }
}

TEST(ReferenceExactAlgebra, EulerFourSquareIdentity) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q a = random_rational_quat(g), b = random_rational_quat(g);
        EXPECT_EQ(squared_norm(a), sum_sq(a)) << "case " << n;
        EXPECT_EQ(squared_norm(hamilton(a, b)), squared_norm(a) * squared_norm(b)) << "case " << n;
        EXPECT_EQ(squared_norm(shuster(a, b)), squared_norm(a) * squared_norm(b)) << "case " << n;
        // Eq. 11 corrected: q (.) q* = [|q|^2, 0].
        EXPECT_EQ(hamilton(a, conjugate(a)), (Q{sum_sq(a), R(0), R(0), R(0)})) << "case " << n;
    }
}

TEST(ReferenceExactAlgebra, InverseIsTwoSidedForBothProducts) {
    splitmix64 g(quatref::test::test_seed());
    const Q one = qi(1, 0, 0, 0);
    std::vector<Q> qs = {qi(1, 2, 3, 4), qi(0, 0, 0, -7), qi(0, 3, 0, 0), Q{rat(3, 7), rat(-5, 11), R(0), rat(1, 3)}};
    for (int n = 0; n < kRandomCases; ++n) qs.push_back(random_nonzero_quat(g));
    for (const Q& q : qs) {
        const Q qinv = inverse(q);
        EXPECT_EQ(hamilton(q, qinv), one) << testing::PrintToString(q);
        EXPECT_EQ(hamilton(qinv, q), one) << testing::PrintToString(q);
        EXPECT_EQ(shuster(q, qinv), one) << testing::PrintToString(q);
        EXPECT_EQ(shuster(qinv, q), one) << testing::PrintToString(q);
        EXPECT_EQ(inverse(qinv), q) << testing::PrintToString(q);
    }
}

TEST(ReferenceExactAlgebra, NormalizeIsExactOnRationalNorms) {
    // |(1,2,2,4)| = 5, |(2,3,6,0)| = 7: normalize is exact and unit.
    EXPECT_EQ(normalize(qi(1, 2, 2, 4)), unit_quad(1, 2, 2, 4, 5));
    EXPECT_EQ(normalize(qi(-2, 3, -6, 0)), unit_quad(-2, 3, -6, 0, 7));
    EXPECT_EQ(norm(qi(2, 4, 5, 6)), R(9));
    EXPECT_EQ(normalize(times(rat(3, 11), unit_quad(2, 4, 5, 6, 9))), unit_quad(2, 4, 5, 6, 9));
}

// =================================================================================
// Rotation: eqs. 14-20.
// =================================================================================

TEST(ReferenceExactRotation, QuarterAndHalfTurnsFromGeometry) {
    // Non-unit q = (1, 0, 0, 1) is +90 degrees about z (q/|q| = [cos 45, sin 45 z]):
    // x -> y, y -> -x, z -> z. Columns of R are the images of x, y, z.
    EXPECT_EQ(active_matrix(qi(1, 0, 0, 1)), mi({{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}));
    // +90 about x: y -> z, z -> -y.
    EXPECT_EQ(active_matrix(qi(1, 1, 0, 0)), mi({{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}}));
    // +90 about y: z -> x, x -> -z.
    EXPECT_EQ(active_matrix(qi(1, 0, 1, 0)), mi({{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}}));
    // -90 about z, written as w < 0 (same rotation as (1, 0, 0, -1)).
    EXPECT_EQ(active_matrix(qi(-1, 0, 0, 1)), mi({{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}}));
    // 180 about x.
    EXPECT_EQ(active_matrix(qi(0, 1, 0, 0)), mi({{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}}));
    // (1,1,1,1)/2: 120 degrees about (1,1,1), the cyclic permutation x -> y -> z -> x.
    EXPECT_EQ(active_matrix(unit_quad(1, 1, 1, 1, 2)), mi({{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}}));
    EXPECT_EQ(rotate(qi(1, 0, 0, 1), vi(1, 0, 0)), vi(0, 1, 0));
    EXPECT_EQ(rotate(qi(1, 0, 0, 1), vi(3, 4, 5)), vi(-4, 3, 5));
    EXPECT_EQ(rotate(unit_quad(1, 1, 1, 1, 2), vi(1, 2, 3)), vi(3, 1, 2));
    // Passive: the coordinates of a fixed vector in the frame turned +90 about z.
    EXPECT_EQ(rotate_passive(qi(1, 0, 0, 1), vi(1, 0, 0)), vi(0, -1, 0));
    EXPECT_EQ(passive_matrix(qi(1, 0, 0, 1)), mi({{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}}));
}

TEST(ReferenceExactRotation, ActiveMatrixIsExactlyOrthogonalWithUnitDeterminant) {
    splitmix64 g(quatref::test::test_seed());
    std::vector<Q> qs = fixed_units();
    for (int n = 0; n < kRandomCases; ++n) qs.push_back(random_unit(g));
    for (const Q& q : qs) {
        ASSERT_EQ(sum_sq(q), R(1)) << testing::PrintToString(q);
        const M3 a = active_matrix(q);
        EXPECT_EQ(transpose(a) * a, id3()) << testing::PrintToString(q);
        EXPECT_EQ(a * transpose(a), id3()) << testing::PrintToString(q);
        EXPECT_EQ(determinant(a), R(1)) << testing::PrintToString(q);
        EXPECT_EQ(a, unit_form_active(q)) << testing::PrintToString(q);
        // The rotation fixes its axis v and has trace 1 + 2 cos(psi) = 4 w^2 - 1.
        EXPECT_EQ(a * q.vec(), q.vec()) << testing::PrintToString(q);
        EXPECT_EQ(trace(a), R(4) * q.w * q.w - R(1)) << testing::PrintToString(q);
    }
}

TEST(ReferenceExactRotation, ActiveMatrixTimesVectorEqualsRotateAndEq18) {
    splitmix64 g(quatref::test::test_seed());
    std::vector<Q> qs = fixed_units();
    for (int n = 0; n < kRandomCases; ++n) qs.push_back(random_unit(g));
    for (const Q& q : qs) {
        const V v = random_rational_vec(g);
        const V rv = rotate(q, v);
        EXPECT_EQ(active_matrix(q) * v, rv) << testing::PrintToString(q);
        // Eq. 18 for unit q: b = q (.) [0, a] (.) q*.
        const Q b = hamilton(hamilton(q, Q{R(0), v.x, v.y, v.z}), conjugate(q));
        EXPECT_EQ(b.w, R(0)) << testing::PrintToString(q);
        EXPECT_EQ(rv, (V{b.x, b.y, b.z})) << testing::PrintToString(q);
        EXPECT_EQ(sandwich(q, v), rv) << testing::PrintToString(q);
        // Rotations preserve length.
        EXPECT_EQ(rv.x * rv.x + rv.y * rv.y + rv.z * rv.z, v.x * v.x + v.y * v.y + v.z * v.z);
    }
}

TEST(ReferenceExactRotation, PassiveMatrixIsTransposeOfActive) {
    splitmix64 g(quatref::test::test_seed());
    std::vector<Q> qs = fixed_units();
    for (int n = 0; n < kRandomCases; ++n) qs.push_back(random_unit(g));
    for (int n = 0; n < 20; ++n) qs.push_back(random_nonzero_quat(g));  // non-unit too
    for (const Q& q : qs) {
        const M3 p = passive_matrix(q);
        EXPECT_EQ(p, transpose(active_matrix(q))) << testing::PrintToString(q);
        const V v = random_rational_vec(g);
        EXPECT_EQ(p * v, rotate_passive(q, v)) << testing::PrintToString(q);
        // Passive undoes active.
        EXPECT_EQ(rotate_passive(q, rotate(q, v)), v) << testing::PrintToString(q);
    }
}

TEST(ReferenceExactRotation, MatrixOfProductIsProductOfMatrices) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        // Unit and non-unit alike (the matrices are of q/|q|).
        const Q q = n % 2 ? random_unit(g) : random_nonzero_quat(g);
        const Q p = n % 3 ? random_unit(g) : random_nonzero_quat(g);
        EXPECT_EQ(active_matrix(hamilton(q, p)), active_matrix(q) * active_matrix(p)) << "case " << n;
        EXPECT_EQ(passive_matrix(shuster(q, p)), passive_matrix(q) * passive_matrix(p)) << "case " << n;
        // compose(q_then, p_first): rotate by p, then by q (eq. 15 summary).
        const V v = random_rational_vec(g);
        EXPECT_EQ(rotate(compose(q, p), v), rotate(q, rotate(p, v))) << "case " << n;
    }
}

TEST(ReferenceExactRotation, DoubleCoverGivesSameMatrices) {
    splitmix64 g(quatref::test::test_seed());
    std::vector<Q> qs = fixed_units();
    for (int n = 0; n < kRandomCases; ++n) qs.push_back(n % 2 ? random_unit(g) : random_nonzero_quat(g));
    for (const Q& q : qs) {
        EXPECT_EQ(active_matrix(neg(q)), active_matrix(q)) << testing::PrintToString(q);
        EXPECT_EQ(passive_matrix(neg(q)), passive_matrix(q)) << testing::PrintToString(q);
        const V v = random_rational_vec(g);
        EXPECT_EQ(rotate(neg(q), v), rotate(q, v)) << testing::PrintToString(q);
    }
}

TEST(ReferenceExactRotation, NonUnitQuaternionGivesRotationOfItsNormalisation) {
    splitmix64 g(quatref::test::test_seed());
    // Rational multiples k u of rational units u: the matrix is that of u.
    const std::vector<R> ks = {R(3), R(-1), rat(-2, 7), rat(5, 3), R(100)};
    for (const Q& u : fixed_units())
        for (const R& k : ks) {
            const Q q = times(k, u);
            EXPECT_EQ(active_matrix(q), active_matrix(u)) << testing::PrintToString(q);
            EXPECT_EQ(passive_matrix(q), passive_matrix(u)) << testing::PrintToString(q);
            const V v = random_rational_vec(g);
            EXPECT_EQ(rotate(q, v), rotate(u, v)) << testing::PrintToString(q);
        }
    // Integer q, usually with an irrational norm: R(q) is still an exact
    // rotation, equal to the unit form in u_i u_j = q_i q_j / |q|^2, and
    // rotate(q, .) is the sandwich of eq. 18 divided by |q|^2.
    std::vector<Q> qs = {qi(1, 2, 3, 4), qi(1, 1, 0, 0), qi(0, 1, 1, 1), qi(-3, 0, 2, 0)};
    for (int n = 0; n < kRandomCases; ++n) qs.push_back(random_int_quat(g, 9));
    for (int n = 0; n < 20; ++n) qs.push_back(random_nonzero_quat(g));
    for (const Q& q : qs) {
        const M3 a = active_matrix(q);
        EXPECT_EQ(transpose(a) * a, id3()) << testing::PrintToString(q);
        EXPECT_EQ(determinant(a), R(1)) << testing::PrintToString(q);
        EXPECT_EQ(a, unit_form_active(q)) << testing::PrintToString(q);
        const V v = random_rational_vec(g);
        const Q b = hamilton(hamilton(q, Q{R(0), v.x, v.y, v.z}), conjugate(q));
        const R n2 = sum_sq(q);
        const V expected{b.x / n2, b.y / n2, b.z / n2};
        EXPECT_EQ(rotate(q, v), expected) << testing::PrintToString(q);
        EXPECT_EQ(a * v, expected) << testing::PrintToString(q);
        // The literal sandwich scales by |q|^2.
        EXPECT_EQ(sandwich(q, v), (V{b.x, b.y, b.z})) << testing::PrintToString(q);
    }
}

// =================================================================================
// Section 3.5: Shepperd's method, eqs. 21-22.
// =================================================================================

struct branch_case {
    Q q;
    shepperd_branch branch;
};

/// +q if the pivot component of q is positive, else -q (the documented
/// "pivot positive" output of Shepperd's method).
Q pivot_positive(const Q& q, shepperd_branch b) {
    return component(q, static_cast<std::size_t>(b)) > R(0) ? q : neg(q);
}

void check_shepperd(const Q& q, shepperd_branch expected_branch) {
    SCOPED_TRACE(testing::PrintToString(q));
    const Q expected = pivot_positive(q, expected_branch);
    ASSERT_NE(component(expected, static_cast<std::size_t>(expected_branch)), R(0));
    const auto act = shepperd_active(active_matrix(q));
    EXPECT_EQ(act.branch, expected_branch);
    EXPECT_EQ(act.q, expected);
    const auto pas = shepperd_passive(passive_matrix(q));
    EXPECT_EQ(pas.branch, expected_branch);
    EXPECT_EQ(pas.q, expected);
    // Active on the passive matrix is the inverse rotation: the conjugate.
    const auto inv = shepperd_active(passive_matrix(q));
    EXPECT_EQ(inv.branch, expected_branch);
    const Q conj_q = Q{q.w, -q.x, -q.y, -q.z};
    EXPECT_EQ(inv.q, pivot_positive(conj_q, expected_branch));
}

TEST(ReferenceExactShepperd, EachBranchWithStrictlyLargestComponent) {
    const std::vector<branch_case> cases = {
        // |w| strictly largest
        {unit_quad(4, 1, 2, 2, 5), shepperd_branch::q0},
        {unit_quad(-6, 2, 3, 0, 7), shepperd_branch::q0},
        {unit_quad(8, -1, 4, 0, 9), shepperd_branch::q0},
        {Q::identity(), shepperd_branch::q0},
        // |x|
        {unit_quad(1, 4, 2, 2, 5), shepperd_branch::q1},
        {unit_quad(2, -6, 3, 0, 7), shepperd_branch::q1},
        {unit_quad(0, 8, 4, 1, 9), shepperd_branch::q1},
        {unit_quad(0, -1, 0, 0, 1), shepperd_branch::q1},
        // |y|
        {unit_quad(2, 2, 4, 1, 5), shepperd_branch::q2},
        {unit_quad(-3, 2, -6, 0, 7), shepperd_branch::q2},
        {unit_quad(0, 4, -8, 1, 9), shepperd_branch::q2},
        {unit_quad(0, 0, 1, 0, 1), shepperd_branch::q2},
        // |z|
        {unit_quad(2, 1, 2, -4, 5), shepperd_branch::q3},
        {unit_quad(0, 0, 3, 4, 5), shepperd_branch::q3},
        {unit_quad(2, 3, 0, 6, 7), shepperd_branch::q3},
        {unit_quad(2, 4, 5, 6, 9), shepperd_branch::q3},
        {unit_quad(-1, 2, 2, -4, 5), shepperd_branch::q3},
    };
    for (const branch_case& c : cases) check_shepperd(c.q, c.branch);
}

TEST(ReferenceExactShepperd, TiesTakeTheFirstIndexAmongEqualMaxima) {
    const std::vector<branch_case> cases = {
        {unit_quad(1, 1, 1, 1, 2), shepperd_branch::q0},    // all four equal
        {unit_quad(-1, 1, -1, 1, 2), shepperd_branch::q0},  // all equal, pivot w < 0: -q
        {unit_quad(1, -1, 1, 1, 2), shepperd_branch::q0},
        {unit_quad(4, 4, 4, 1, 7), shepperd_branch::q0},    // w, x, y
        {unit_quad(2, 0, 1, 2, 3), shepperd_branch::q0},    // w, z
        {unit_quad(-2, 2, 1, 0, 3), shepperd_branch::q0},   // w, x; w < 0
        {unit_quad(1, 2, 2, 0, 3), shepperd_branch::q1},    // x, y
        {unit_quad(1, 2, 0, 2, 3), shepperd_branch::q1},    // x, z
        {unit_quad(1, 4, 4, 4, 7), shepperd_branch::q1},    // x, y, z
        {unit_quad(0, -2, 1, -2, 3), shepperd_branch::q1},  // x, z; x < 0
        {unit_quad(0, 2, -2, 1, 3), shepperd_branch::q1},   // x, y
        {unit_quad(0, 1, 2, 2, 3), shepperd_branch::q2},    // y, z
        {unit_quad(1, 0, -2, 2, 3), shepperd_branch::q2},   // y, z; y < 0
    };
    for (const branch_case& c : cases) {
        // The test's own tie rule agrees with the table above.
        EXPECT_EQ(first_largest(c.q), static_cast<std::size_t>(c.branch)) << testing::PrintToString(c.q);
        check_shepperd(c.q, c.branch);
    }
}

TEST(ReferenceExactShepperd, QuaternionFromMatrixIsCanonicalQuaternion) {
    struct canon_case {
        Q q, canonical;
    };
    const std::vector<canon_case> cases = {
        {unit_quad(1, 2, 2, 4, 5), unit_quad(1, 2, 2, 4, 5)},
        {unit_quad(-1, 2, 2, 4, 5), unit_quad(1, -2, -2, -4, 5)},    // w < 0: negate
        {unit_quad(0, 0, 3, 4, 5), unit_quad(0, 0, 3, 4, 5)},        // 180 degrees, first non-zero y > 0
        {unit_quad(0, 0, -3, 4, 5), unit_quad(0, 0, 3, -4, 5)},      // first non-zero y < 0
        {unit_quad(0, -4, 0, 3, 5), unit_quad(0, 4, 0, -3, 5)},      // first non-zero x < 0
        {unit_quad(0, 0, 0, -1, 1), unit_quad(0, 0, 0, 1, 1)},       // only z
        {unit_quad(-1, 0, 0, 0, 1), Q::identity()},                  // -1 is the identity rotation
        {unit_quad(-1, -1, 1, 1, 2), unit_quad(1, 1, -1, -1, 2)},    // tie, w < 0
        {unit_quad(-8, 1, -4, 0, 9), unit_quad(8, -1, 4, 0, 9)},
        {unit_quad(0, -2, 1, -2, 3), unit_quad(0, 2, -1, 2, 3)},
    };
    for (const canon_case& c : cases) {
        SCOPED_TRACE(testing::PrintToString(c.q));
        EXPECT_EQ(expected_canonical(c.q), c.canonical);
        EXPECT_EQ(quaternion_from_active_matrix(active_matrix(c.q)), c.canonical);
        EXPECT_EQ(quaternion_from_passive_matrix(passive_matrix(c.q)), c.canonical);
        EXPECT_EQ(quaternion_from_active_matrix(active_matrix(neg(c.q))), c.canonical);
        // Exact rotations come back unchanged from nearest_rotation.
        EXPECT_EQ(nearest_rotation(active_matrix(c.q)), active_matrix(c.q));
    }
    // Integer rotation matrices (from geometry, not from the reference).
    // +90 about z: q = (1, 0, 0, 1)/sqrt 2 is irrational, but 180 about x is not.
    EXPECT_EQ(quaternion_from_active_matrix(mi({{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}})), qi(0, 1, 0, 0));
    EXPECT_EQ(quaternion_from_active_matrix(mi({{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}})), qi(0, 0, 0, 1));
    EXPECT_EQ(quaternion_from_active_matrix(mi({{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}})), unit_quad(1, 1, 1, 1, 2));
    EXPECT_EQ(quaternion_from_passive_matrix(mi({{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}})), unit_quad(1, -1, -1, -1, 2));
    EXPECT_EQ(quaternion_from_active_matrix(id3()), Q::identity());
    // 180 about (0, 1, 1)/sqrt 2 ... has irrational q; 180 about (2,1,2)/3 does not:
    // R = 2 n n^T - I with n = (2, 1, 2)/3.
    M3 half_turn;
    const R n[3] = {rat(2, 3), rat(1, 3), rat(2, 3)};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) half_turn.m[r][c] = R(2) * n[r] * n[c] - R(r == c ? 1 : 0);
    EXPECT_EQ(quaternion_from_active_matrix(half_turn), (Q{R(0), n[0], n[1], n[2]}));
    EXPECT_EQ(shepperd_active(half_turn).branch, shepperd_branch::q1);  // x, z tie: first index
}

TEST(ReferenceExactShepperd, RandomPythagoreanQuaternionsAreRecoveredExactly) {
    splitmix64 g(quatref::test::test_seed());
    int seen[4] = {0, 0, 0, 0};
    for (int n = 0; n < 400; ++n) {
        const Q q = random_unit(g);
        ASSERT_EQ(sum_sq(q), R(1));
        const std::size_t b = first_largest(q);
        ++seen[b];
        const auto act = shepperd_active(active_matrix(q));
        EXPECT_EQ(static_cast<std::size_t>(act.branch), b) << testing::PrintToString(q);
        EXPECT_EQ(act.q, pivot_positive(q, static_cast<shepperd_branch>(b))) << testing::PrintToString(q);
        const auto pas = shepperd_passive(passive_matrix(q));
        EXPECT_EQ(static_cast<std::size_t>(pas.branch), b) << testing::PrintToString(q);
        EXPECT_EQ(pas.q, act.q) << testing::PrintToString(q);
        EXPECT_EQ(quaternion_from_active_matrix(active_matrix(q)), expected_canonical(q))
            << testing::PrintToString(q);
        EXPECT_EQ(quaternion_from_passive_matrix(passive_matrix(q)), expected_canonical(q))
            << testing::PrintToString(q);
        // Composed rotations are rational units too.
        const Q p = random_unit(g);
        const Q qp = hamilton(q, p);
        EXPECT_EQ(quaternion_from_active_matrix(active_matrix(q) * active_matrix(p)), expected_canonical(qp))
            << testing::PrintToString(q) << " " << testing::PrintToString(p);
    }
    for (int b = 0; b < 4; ++b) EXPECT_GT(seen[b], 0) << "branch q" << b << " never exercised";
}

// =================================================================================
// Section 4: kinematics, and section 3.6: the error quaternion.
// =================================================================================

TEST(ReferenceExactKinematics, Eq24EqualsEq25) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q q = random_rational_quat(g);
        const V w = random_rational_vec(g);
        const Q d24 = derivative_eq24(q, w);
        EXPECT_EQ(d24, derivative_eq25(q, w)) << "case " << n;
        // Both are q' = 1/2 q (.) [0, w] (body rate, Hamilton).
        EXPECT_EQ(d24, times(rat(1, 2), hamilton(q, Q{R(0), w.x, w.y, w.z}))) << "case " << n;
        // Xi(q) is the matrix of left multiplication by q.
        const Q p = random_rational_quat(g);
        EXPECT_EQ(xi_matrix(q) * p, hamilton(q, p)) << "case " << n;
    }
    // Hand-worked: q = 1, w = (2, 4, 6): q' = [0, (1, 2, 3)].
    EXPECT_EQ(derivative_eq24(Q::identity(), vi(2, 4, 6)), qi(0, 1, 2, 3));
    EXPECT_EQ(derivative_eq25(Q::identity(), vi(2, 4, 6)), qi(0, 1, 2, 3));
}

TEST(ReferenceExactKinematics, OmegaMatrixIsSkewSymmetric) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const V w = random_rational_vec(g);
        const M4 om = omega_matrix(w);
        for (std::size_t r = 0; r < 4; ++r)
            for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(om.m[r][c], -om.m[c][r]) << r << "," << c;
        // Omega(w) is right multiplication by [0, w], whose square is -|w|^2.
        const R w2 = w.x * w.x + w.y * w.y + w.z * w.z;
        M4 expected = identity4();
        for (auto& row : expected.m)
            for (auto& e : row) e = -w2 * e;
        EXPECT_EQ(om * om, expected) << "case " << n;
        const Q q = random_rational_quat(g);
        EXPECT_EQ(om * q, hamilton(q, Q{R(0), w.x, w.y, w.z})) << "case " << n;
    }
}

TEST(ReferenceExactKinematics, TransitionAtZeroRateIsIdentity) {
    // At w = 0 the limit c = 1, psi = 0 needs no transcendental function.
    const V zero = vi(0, 0, 0);
    EXPECT_EQ(transition_matrix(zero, rat(1, 10)), identity4());
    EXPECT_EQ(propagate(unit_quad(1, 2, 2, 4, 5), zero, R(3)), unit_quad(1, 2, 2, 4, 5));
}

TEST(ReferenceExactErrorQuaternion, OfItselfIsTheIdentity) {
    splitmix64 g(quatref::test::test_seed());
    std::vector<Q> qs = fixed_units();
    qs.push_back(qi(1, 2, 3, 4));
    qs.push_back(qi(0, 0, -5, 0));
    for (int n = 0; n < kRandomCases; ++n) qs.push_back(random_nonzero_quat(g));
    for (const Q& q : qs) {
        EXPECT_EQ(error_quaternion(product_rule::shuster, q, q), Q::identity()) << testing::PrintToString(q);
        // Same rotation with a different scale/sign: identity up to that scale.
        EXPECT_EQ(error_quaternion(product_rule::shuster, q, times(R(-2), q)), (Q{rat(-1, 2), R(0), R(0), R(0)}))
            << testing::PrintToString(q);
    }
}

TEST(ReferenceExactErrorQuaternion, IsInverseDesiredTimesCurrent) {
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q q = random_rational_quat(g), p = random_nonzero_quat(g);
        const Q dq = error_quaternion(product_rule::shuster, q, p);
        EXPECT_EQ(dq, hamilton(inverse(p), q)) << "case " << n;
        // Eq. 23: q (x) p^-1 = |p|^-2 q (x) p*.
        EXPECT_EQ(dq, times(R(1) / sum_sq(p), shuster(q, conjugate(p)))) << "case " << n;
        // The error is the rotation taking the desired attitude to the current one.
        EXPECT_EQ(hamilton(p, dq), q) << "case " << n;
    }
    EXPECT_EQ(error_quaternion(product_rule::shuster, qi(1, 2, 3, 4), Q::identity()), qi(1, 2, 3, 4));
    // i relative to j: j^-1 i = -j i = k.
    EXPECT_EQ(error_quaternion(product_rule::shuster, qi(0, 1, 0, 0), qi(0, 0, 1, 0)), qi(0, 0, 0, 1));
}

// =================================================================================
// Section 3.4: double cover — same_rotation and canonical.
// =================================================================================

TEST(ReferenceExactDoubleCover, SameRotationUpToScaleAndSign) {
    splitmix64 g(quatref::test::test_seed());
    std::vector<Q> qs = fixed_units();
    qs.push_back(qi(1, 2, 3, 4));
    for (int n = 0; n < 40; ++n) qs.push_back(random_nonzero_quat(g));
    for (const Q& q : qs) {
        SCOPED_TRACE(testing::PrintToString(q));
        EXPECT_TRUE(same_rotation(q, q));
        EXPECT_TRUE(same_rotation(q, neg(q)));
        EXPECT_TRUE(same_rotation(q, times(R(3), q)));
        EXPECT_TRUE(same_rotation(times(rat(-5, 7), q), q));
        // The conjugate is the inverse rotation: the same only for 0 or 180 degrees.
        const bool self_inverse = q.w == R(0) || (q.x == R(0) && q.y == R(0) && q.z == R(0));
        EXPECT_EQ(same_rotation(q, conjugate(q)), self_inverse);
        // Changing one component changes the rotation (unless q is along j).
        if (q.w != R(0) || q.x != R(0) || q.z != R(0)) {
            Q p = q;
            p.y += R(1);
            EXPECT_FALSE(same_rotation(q, p));
        }
    }
    EXPECT_TRUE(same_rotation(qi(0, 0, 0, 2), qi(0, 0, 0, -7)));
    EXPECT_FALSE(same_rotation(qi(1, 0, 0, 0), qi(0, 1, 0, 0)));
    EXPECT_FALSE(same_rotation(qi(1, 1, 0, 0), qi(1, -1, 0, 0)));
    EXPECT_FALSE(same_rotation(qi(1, 2, 3, 4), qi(2, 4, 6, 9)));
    EXPECT_TRUE(same_rotation(qi(1, 2, 3, 4), Q{rat(-1, 3), rat(-2, 3), R(-1), rat(-4, 3)}));
}

TEST(ReferenceExactDoubleCover, CanonicalCases) {
    EXPECT_EQ(canonical(qi(1, -2, 3, -4)), qi(1, -2, 3, -4));
    EXPECT_EQ(canonical(qi(-1, -2, 3, -4)), qi(1, 2, -3, 4));
    EXPECT_EQ(canonical(qi(-3, 0, 0, 0)), qi(3, 0, 0, 0));  // does not normalise
    // w = 0: the first non-zero of x, y, z decides.
    EXPECT_EQ(canonical(qi(0, -1, 2, 3)), qi(0, 1, -2, -3));
    EXPECT_EQ(canonical(qi(0, 1, -2, -3)), qi(0, 1, -2, -3));
    EXPECT_EQ(canonical(qi(0, 0, -2, 1)), qi(0, 0, 2, -1));
    EXPECT_EQ(canonical(qi(0, 0, 2, -1)), qi(0, 0, 2, -1));
    EXPECT_EQ(canonical(qi(0, 0, 0, -5)), qi(0, 0, 0, 5));
    EXPECT_EQ(canonical(qi(0, 0, 0, 5)), qi(0, 0, 0, 5));
    EXPECT_EQ(canonical(Q{R(0), rat(-1, 3), R(0), rat(7, 2)}), (Q{R(0), rat(1, 3), R(0), rat(-7, 2)}));
    splitmix64 g(quatref::test::test_seed());
    for (int n = 0; n < kRandomCases; ++n) {
        const Q q = random_nonzero_quat(g);
        const Q c = canonical(q);
        EXPECT_EQ(c, expected_canonical(q)) << testing::PrintToString(q);
        EXPECT_EQ(canonical(neg(q)), c) << testing::PrintToString(q);
        EXPECT_EQ(canonical(c), c) << testing::PrintToString(q);
        EXPECT_EQ(canonical(times(R(3), q)), times(R(3), c)) << testing::PrintToString(q);
    }
}

}  // namespace

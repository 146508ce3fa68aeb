// The misprints of the design document, one test (or more) each: the formula
// AS PRINTED fails and the CORRECTED formula holds. reference/ERRATA.md lists
// every erratum with its derivation and the name of the test that shows it;
// the `DocumentCorrect` suite records the equations that were checked and
// found right.
//
// Arithmetic. Wherever a formula is polynomial in its inputs the test uses
// exact_rational and compares with ==: no tolerance at all. Rational inputs
// with the constraints the document assumes are built exactly:
//   * cos/sin of a half angle: the rational point on the unit circle
//     (c, s) = ((1 - t^2) / (1 + t^2), 2t / (1 + t^2));
//   * a unit axis: the inverse stereographic projection of a rational (u, v),
//     (2u, 2v, u^2 + v^2 - 1) / (1 + u^2 + v^2);
//   * a unit quaternion: [c, s n] from the two above.
// Only eqs. 13 and 26-27 are stated for real angles; for them a second test
// uses mpfr_real (201-bit significand, eps = 2^-200) with a tolerance derived
// from epsilon in a comment at each use.
//
// Independence. Every "printed" formula is transcribed below from the document
// entry by entry; every "corrected" formula is transcribed from ERRATA.md.
// The reference implementation is then compared with the corrected one; no
// expected value is taken from the reference itself.

#include "quatref/reference.hpp"
#include "quatref/reference/random.hpp"
#include "quatref/reference/strict_scalar.hpp"
#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <limits>
#include <ostream>
#include <utility>

// GoogleTest printer for mat4 (found by argument-dependent lookup); vec3,
// quat and mat3 have operator<< in types.hpp.
namespace quatref::ref {
template <class T>
void PrintTo(const mat4<T>& a, std::ostream* os) {
    for (const auto& row : a.m) *os << "[" << row[0] << ", " << row[1] << ", " << row[2] << ", " << row[3] << "]";
}
}  // namespace quatref::ref

namespace {

using namespace quatref::ref;
using Q = exact_rational;
using R = mpfr_real;

constexpr int kTrials = 40;

// ---------------------------------------------------------------------------
// Exact random inputs
// ---------------------------------------------------------------------------

/// A dyadic rational in [-1, 1) with 64 random bits.
Q rnd(splitmix64& g) { return uniform_signed<Q>(g, 1); }

/// A rational point (c, s) on the unit circle, c^2 + s^2 = 1 exactly.
std::pair<Q, Q> rational_cos_sin(splitmix64& g) {
    const Q t = Q(4) * rnd(g);
    const Q d = Q(1) + t * t;
    return {(Q(1) - t * t) / d, Q(2) * t / d};
}

/// A rational point on the unit sphere, |n|^2 = 1 exactly.
vec3<Q> rational_unit_vec(splitmix64& g) {
    const Q u = Q(2) * rnd(g), v = Q(2) * rnd(g);
    const Q d = Q(1) + u * u + v * v;
    return {Q(2) * u / d, Q(2) * v / d, (u * u + v * v - Q(1)) / d};
}

/// A rational unit quaternion [c, s n], |q|^2 = 1 exactly.
quat<Q> rational_unit_quat(splitmix64& g) {
    const auto [c, s] = rational_cos_sin(g);
    quat<Q> q = quat<Q>::from_parts(c, s * rational_unit_vec(g));
    if (g.next() & 1) q = {-q.w, -q.x, -q.y, -q.z};
    return q;
}

/// q0^2 + q1^2 + q2^2 + q3^2, written out (eq. 10 squared).
template <class T>
T sum_of_squares(const quat<T>& q) {
    return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
}

template <class T>
bool plus_or_minus(const quat<T>& a, const quat<T>& b) {
    return a == b || a == quat<T>{-b.w, -b.x, -b.y, -b.z};
}

// ---------------------------------------------------------------------------
// Small matrix helpers (4x4 and scalar-last storage)
// ---------------------------------------------------------------------------

template <class T>
mat3<T> m3(const std::array<std::array<T, 3>, 3>& rows) {
    mat3<T> a;
    a.m = rows;
    return a;
}
template <class T>
mat4<T> m4(const std::array<std::array<T, 4>, 4>& rows) {
    mat4<T> a;
    a.m = rows;
    return a;
}
template <class T>
mat4<T> identity4() {
    mat4<T> a;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) a.m[i][j] = T(i == j ? 1 : 0);
    return a;
}
template <class T>
mat4<T> transpose4(const mat4<T>& a) {
    mat4<T> r;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) r.m[i][j] = a.m[j][i];
    return r;
}
template <class T>
mat4<T> add4(const mat4<T>& a, const mat4<T>& b) {
    mat4<T> r;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) r.m[i][j] = a.m[i][j] + b.m[i][j];
    return r;
}
template <class T>
mat4<T> scale4(const T& s, const mat4<T>& a) {
    mat4<T> r;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) r.m[i][j] = s * a.m[i][j];
    return r;
}
template <class T>
std::array<T, 4> apply4(const mat4<T>& a, const std::array<T, 4>& x) {
    std::array<T, 4> r{};
    for (std::size_t i = 0; i < 4; ++i) {
        T s(0);
        for (std::size_t k = 0; k < 4; ++k) s += a.m[i][k] * x[k];
        r[i] = s;
    }
    return r;
}
template <class T>
T dot4v(const std::array<T, 4>& a, const std::array<T, 4>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

/// Scalar-last storage (q1, q2, q3, q0), the layout of Crassidis & Junkins [2].
template <class T>
std::array<T, 4> to_last(const quat<T>& q) { return {q.x, q.y, q.z, q.w}; }
template <class T>
quat<T> from_last(const std::array<T, 4>& a) { return {a[3], a[0], a[1], a[2]}; }

/// A 4x4 matrix in scalar-last layout re-indexed for scalar-first storage.
template <class T>
mat4<T> last_to_first(const mat4<T>& a) {
    mat4<T> r;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) r.m[i][j] = a.m[(i + 3) % 4][(j + 3) % 4];
    return r;
}

/// [[B, u], [r^T, d]] in scalar-last layout (indices 0-2 vector, 3 scalar).
template <class T>
mat4<T> blocks_scalar_last(const mat3<T>& B, const vec3<T>& u, const vec3<T>& r, const T& d) {
    return m4<T>({{{B.m[0][0], B.m[0][1], B.m[0][2], u.x},
                   {B.m[1][0], B.m[1][1], B.m[1][2], u.y},
                   {B.m[2][0], B.m[2][1], B.m[2][2], u.z},
                   {r.x, r.y, r.z, d}}});
}
/// [[d, r^T], [u, B]] in scalar-first layout (eq. 3).
template <class T>
mat4<T> blocks_scalar_first(const T& d, const vec3<T>& r, const vec3<T>& u, const mat3<T>& B) {
    return m4<T>({{{d, r.x, r.y, r.z},
                   {u.x, B.m[0][0], B.m[0][1], B.m[0][2]},
                   {u.y, B.m[1][0], B.m[1][1], B.m[1][2]},
                   {u.z, B.m[2][0], B.m[2][1], B.m[2][2]}}});
}

template <class T>
T abs_value(const T& x) { return x < T(0) ? -x : x; }

template <class T>
T max_abs_diff(const quat<T>& a, const quat<T>& b) {
    T m(0);
    for (std::size_t i = 0; i < 4; ++i) {
        const T d = abs_value(component(a, i) - component(b, i));
        if (d > m) m = d;
    }
    return m;
}
template <class T>
T max_abs_diff(const mat4<T>& a, const mat4<T>& b) {
    T m(0);
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            const T d = abs_value(a.m[i][j] - b.m[i][j]);
            if (d > m) m = d;
        }
    return m;
}

// ---------------------------------------------------------------------------
// The document's formulas, transcribed (printed and corrected)
// ---------------------------------------------------------------------------

/// The cross-product matrix [v x] as defined after eq. 20.
template <class T>
mat3<T> doc_skew(const vec3<T>& v) {
    return m3<T>({{{T(0), -v.z, v.y}, {v.z, T(0), -v.x}, {-v.y, v.x, T(0)}}});
}

/// Eq. 19 exactly as printed (quadratic in q, no normalisation).
template <class T>
mat3<T> eq19_printed(const quat<T>& q) {
    const T &q0 = q.w, &q1 = q.x, &q2 = q.y, &q3 = q.z;
    const T two(2);
    return m3<T>({{{q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, two * (q1 * q2 + q0 * q3), two * (q1 * q3 - q0 * q2)},
                   {two * (q1 * q2 - q3 * q2), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, two * (q2 * q3 + q0 * q1)},
                   {two * (q1 * q3 + q0 * q2), two * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3}}});
}

/// Eq. 19 corrected (ERRATA.md E5): entries (2,1) and (3,2) fixed.
template <class T>
mat3<T> eq19_corrected(const quat<T>& q) {
    const T &q0 = q.w, &q1 = q.x, &q2 = q.y, &q3 = q.z;
    const T two(2);
    return m3<T>({{{q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, two * (q1 * q2 + q0 * q3), two * (q1 * q3 - q0 * q2)},
                   {two * (q1 * q2 - q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, two * (q2 * q3 + q0 * q1)},
                   {two * (q1 * q3 + q0 * q2), two * (q2 * q3 - q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3}}});
}

/// Eq. 20 as printed: (q0^2 - |v|^2) I - 2 q0 [v x] + 2 v v^T.
template <class T>
mat3<T> eq20(const quat<T>& q) {
    const vec3<T> v = q.vec();
    mat3<T> vvT;
    const T vv[3] = {v.x, v.y, v.z};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) vvT.m[i][j] = vv[i] * vv[j];
    return (q.w * q.w - dot(v, v)) * identity3<T>() - (T(2) * q.w) * doc_skew(v) + T(2) * vvT;
}

/// The matrix of eq. 18: column j is q (.) [0, e_j] (.) q^-1 (the rotation
/// operator of section 3.2, built from the Hamilton product and nothing else).
template <class T>
mat3<T> eq18_matrix(const quat<T>& q) {
    mat3<T> a;
    const vec3<T> e[3] = {{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};
    for (int j = 0; j < 3; ++j) {
        const vec3<T> c = hamilton(hamilton(q, quat<T>::pure(e[j])), inverse(q)).vec();
        a.m[0][j] = c.x;
        a.m[1][j] = c.y;
        a.m[2][j] = c.z;
    }
    return a;
}

/// Eq. 24 exactly as printed: row 3 is (w3, -w3, 0, w1).
template <class T>
mat4<T> eq24_printed(const vec3<T>& w) {
    return m4<T>({{{T(0), -w.x, -w.y, -w.z},
                   {w.x, T(0), w.z, -w.y},
                   {w.z, -w.z, T(0), w.x},
                   {w.z, w.y, -w.x, T(0)}}});
}
/// Eq. 24 corrected (ERRATA.md E8): row 3 is (w2, -w3, 0, w1).
template <class T>
mat4<T> eq24_corrected(const vec3<T>& w) {
    return m4<T>({{{T(0), -w.x, -w.y, -w.z},
                   {w.x, T(0), w.z, -w.y},
                   {w.y, -w.z, T(0), w.x},
                   {w.z, w.y, -w.x, T(0)}}});
}
/// Eq. 25 as printed.
template <class T>
mat4<T> eq25(const quat<T>& q) {
    return m4<T>({{{q.w, -q.x, -q.y, -q.z},
                   {q.x, q.w, -q.z, q.y},
                   {q.y, q.z, q.w, -q.x},
                   {q.z, -q.y, q.x, q.w}}});
}

/// Eq. 26 as printed, [[c I, -psi], [-psi^T, c]] (scalar-last blocks), with psi
/// read as the vector it must be for the blocks to have the right shapes.
template <class T>
mat4<T> eq26_printed(const T& c, const vec3<T>& psi) {
    return blocks_scalar_last(c * identity3<T>(), -psi, -psi, c);
}
/// Eq. 26 corrected, Crassidis-Junkins scalar-last: [[c I - [psi x], psi], [-psi^T, c]].
template <class T>
mat4<T> eq26_corrected_scalar_last(const T& c, const vec3<T>& psi) {
    return blocks_scalar_last(c * identity3<T>() - doc_skew(psi), psi, -psi, c);
}
/// Eq. 26 corrected for the document's scalar-first storage: [[c, -psi^T], [psi, c I - [psi x]]].
template <class T>
mat4<T> eq26_corrected_scalar_first(const T& c, const vec3<T>& psi) {
    return blocks_scalar_first(c, -psi, psi, c * identity3<T>() - doc_skew(psi));
}

/// Shepperd's method transcribed from eqs. 21-22 (section 3.5): the four
/// right-hand sides of eq. 21, the largest (first on ties) as pivot with the
/// positive root, and the three eq. 22 rows that contain the pivot. Rows 4-6
/// of eq. 22 as printed (differences) or corrected (sums). Eq. 21's last line
/// is used by its right-hand side, which is printed correctly (E6 is in its
/// left-hand side only).
struct doc_shepperd_result {
    quat<Q> q;
    int branch;
};
doc_shepperd_result shepperd_doc(const mat3<Q>& A, bool printed_rows_4_to_6) {
    auto Qrc = [&](int r, int c) { return A.m[r - 1][c - 1]; };  // the document's 1-based Q_rc
    const Q tr = Qrc(1, 1) + Qrc(2, 2) + Qrc(3, 3);
    const Q d[4] = {Q(1) + tr, Q(1) - tr + Q(2) * Qrc(1, 1), Q(1) - tr + Q(2) * Qrc(2, 2),
                    Q(1) - tr + Q(2) * Qrc(3, 3)};
    int p = 0;
    for (int i = 1; i < 4; ++i)
        if (d[i] > d[p]) p = i;
    const Q f01 = Qrc(2, 3) - Qrc(3, 2);  // 4 q0 q1, row 1
    const Q f02 = Qrc(3, 1) - Qrc(1, 3);  // 4 q0 q2, row 2
    const Q f03 = Qrc(1, 2) - Qrc(2, 1);  // 4 q0 q3, row 3
    const Q f23 = printed_rows_4_to_6 ? Qrc(2, 3) - Qrc(3, 2) : Qrc(2, 3) + Qrc(3, 2);  // 4 q2 q3, row 4
    const Q f31 = printed_rows_4_to_6 ? Qrc(3, 1) - Qrc(1, 3) : Qrc(3, 1) + Qrc(1, 3);  // 4 q3 q1, row 5
    const Q f12 = printed_rows_4_to_6 ? Qrc(1, 2) - Qrc(2, 1) : Qrc(1, 2) + Qrc(2, 1);  // 4 q1 q2, row 6
    const Q qp = sqrt(d[p]) / Q(2);
    const Q k = Q(4) * qp;
    quat<Q> q;
    switch (p) {
        case 0: q = {qp, f01 / k, f02 / k, f03 / k}; break;
        case 1: q = {f01 / k, qp, f12 / k, f31 / k}; break;
        case 2: q = {f02 / k, f12 / k, qp, f23 / k}; break;
        default: q = {f03 / k, f31 / k, f23 / k, qp}; break;
    }
    return {q, p};
}

// ---------------------------------------------------------------------------
// Independent multiplication tables (eqs. 1 and 2)
// ---------------------------------------------------------------------------

/// The product of Hamilton's triplets a + b i + c j, eq. 1, expanded term by
/// term with the only rules the document has at that point: i^2 = j^2 = -1,
/// and ij, ji kept as symbols. Coefficients on the basis (1, i, j, ij, ji).
struct triplet_product {
    Q one, i, j, ij, ji;
};
triplet_product multiply_triplets(const std::array<Q, 3>& z1, const std::array<Q, 3>& z2) {
    enum { ONE, I, J, IJ, JI };
    struct entry {
        int sign, basis;
    };
    // table[p][r] = e_p e_r for e_0 = 1, e_1 = i, e_2 = j.
    constexpr entry table[3][3] = {{{1, ONE}, {1, I}, {1, J}},
                                   {{1, I}, {-1, ONE}, {1, IJ}},
                                   {{1, J}, {1, JI}, {-1, ONE}}};
    std::array<Q, 5> c{};
    for (std::size_t p = 0; p < 3; ++p)
        for (std::size_t r = 0; r < 3; ++r)
            c[static_cast<std::size_t>(table[p][r].basis)] += Q(table[p][r].sign) * z1[p] * z2[r];
    return {c[ONE], c[I], c[J], c[IJ], c[JI]};
}

/// Hamilton's table of the units 1, i, j, k: e_a e_b = sign * e_c. The entries
/// eq. 2 does not list follow from it with associativity (e.g. jk = -(ii)(jk)
/// = -i(ijk) = i); Eq2UnitTableSatisfiesEq2AndIsAssociative checks both.
struct unit_product {
    int sign;
    std::size_t unit;
};
constexpr unit_product kUnits[4][4] = {{{1, 0}, {1, 1}, {1, 2}, {1, 3}},
                                       {{1, 1}, {-1, 0}, {1, 3}, {-1, 2}},
                                       {{1, 2}, {-1, 3}, {-1, 0}, {1, 1}},
                                       {{1, 3}, {1, 2}, {-1, 1}, {-1, 0}}};
unit_product times(unit_product a, unit_product b) {
    const unit_product p = kUnits[a.unit][b.unit];
    return {a.sign * b.sign * p.sign, p.unit};
}
/// (a0 + a1 i + a2 j + a3 k)(b0 + b1 i + b2 j + b3 k), all 16 terms, by the table.
quat<Q> expand_with_unit_table(const quat<Q>& a, const quat<Q>& b) {
    quat<Q> r{Q(0), Q(0), Q(0), Q(0)};
    for (std::size_t p = 0; p < 4; ++p)
        for (std::size_t s = 0; s < 4; ++s)
            component(r, kUnits[p][s].unit) += Q(kUnits[p][s].sign) * component(a, p) * component(b, s);
    return r;
}

// ===========================================================================
// E1 — eq. 1, the product of triplets
// ===========================================================================

TEST(Errata, Eq1PrintedTripletProductHasWrongSignInICoefficient) {
    // Witness: z1 = i, z2 = 1. Obviously i * 1 = i; the printed i coefficient
    // a1 b2 - b1 a2 = 0*0 - 1*1 gives -i.
    {
        const Q a1(0), b1(1), a2(1), b2(0);
        const triplet_product p = multiply_triplets({a1, b1, Q(0)}, {a2, b2, Q(0)});
        EXPECT_EQ(p.i, Q(1));
        EXPECT_EQ(a1 * b2 - b1 * a2, Q(-1));  // the printed coefficient
        EXPECT_EQ(a1 * b2 + b1 * a2, Q(1));   // the corrected one
    }
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const std::array<Q, 3> z1{rnd(g), rnd(g), rnd(g)}, z2{rnd(g), rnd(g), rnd(g)};
        const auto [a1, b1, c1] = z1;
        const auto [a2, b2, c2] = z2;
        const triplet_product p = multiply_triplets(z1, z2);
        EXPECT_NE(p.i, a1 * b2 - b1 * a2);  // as printed
        EXPECT_EQ(p.i, a1 * b2 + b1 * a2);  // corrected
        // The other four terms of eq. 1 are printed correctly.
        EXPECT_EQ(p.one, a1 * a2 - b1 * b2 - c1 * c2);
        EXPECT_EQ(p.j, a1 * c2 + c1 * a2);
        EXPECT_EQ(p.ij, b1 * c2);
        EXPECT_EQ(p.ji, c1 * b2);
        // With eq. 2 (ij = k, ji = -k) the corrected eq. 1 is eq. 5 on [a, b, c, 0].
        EXPECT_EQ(hamilton(quat<Q>{a1, b1, c1, Q(0)}, quat<Q>{a2, b2, c2, Q(0)}),
                  (quat<Q>{p.one, p.i, p.j, p.ij - p.ji}));
    }
}

// ===========================================================================
// Eqs. 2, 4, 5, 6, 7 (associative, distributive) — checked, correct
// ===========================================================================

TEST(DocumentCorrect, Eq2UnitTableSatisfiesEq2AndIsAssociative) {
    const unit_product one{1, 0}, i{1, 1}, j{1, 2}, k{1, 3}, minus_one{-1, 0}, minus_k{-1, 3};
    auto same = [](unit_product a, unit_product b) { return a.sign == b.sign && a.unit == b.unit; };
    EXPECT_TRUE(same(times(i, i), minus_one));
    EXPECT_TRUE(same(times(j, j), minus_one));
    EXPECT_TRUE(same(times(k, k), minus_one));
    EXPECT_TRUE(same(times(times(i, j), k), minus_one));
    EXPECT_TRUE(same(times(i, j), k));
    EXPECT_TRUE(same(times(j, i), minus_k));
    EXPECT_TRUE(same(times(one, k), k));
    for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = 0; b < 4; ++b)
            for (std::size_t c = 0; c < 4; ++c) {
                const unit_product ea{1, a}, eb{1, b}, ec{1, c};
                EXPECT_TRUE(same(times(times(ea, eb), ec), times(ea, times(eb, ec))));
            }
    // The reference product on the units reproduces the table.
    for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = 0; b < 4; ++b) {
            quat<Q> ea{}, eb{}, want{};
            component(ea, a) = Q(1);
            component(eb, b) = Q(1);
            component(want, kUnits[a][b].unit) = Q(kUnits[a][b].sign);
            EXPECT_EQ(hamilton(ea, eb), want);
        }
}

TEST(DocumentCorrect, Eq4BasicOperationsAreComponentwise) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1);
        const Q lambda = rnd(g);
        EXPECT_EQ(add(a, b), (quat<Q>{a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}));
        EXPECT_EQ(subtract(a, b), (quat<Q>{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}));
        EXPECT_EQ(scale(lambda, a), (quat<Q>{lambda * a.w, lambda * a.x, lambda * a.y, lambda * a.z}));
    }
}

TEST(DocumentCorrect, Eq5And6ProductsMatchTheirFormulasAndTheUnitTable) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1);
        const vec3<Q> va = a.vec(), vb = b.vec();
        const quat<Q> eq5 = quat<Q>::from_parts(a.w * b.w - dot(va, vb), a.w * vb + b.w * va + cross(va, vb));
        const quat<Q> eq6 = quat<Q>::from_parts(a.w * b.w - dot(va, vb), a.w * vb + b.w * va - cross(va, vb));
        EXPECT_EQ(expand_with_unit_table(a, b), eq5);  // eq. 5 is Hamilton's product of eq. 2
        EXPECT_EQ(hamilton(a, b), eq5);
        EXPECT_EQ(shuster(a, b), eq6);
    }
}

TEST(DocumentCorrect, Eq7AssociativeAndDistributiveForBothProducts) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1), c = random_quat<Q>(g, 1);
        EXPECT_EQ(hamilton(a, hamilton(b, c)), hamilton(hamilton(a, b), c));
        EXPECT_EQ(hamilton(a, add(b, c)), add(hamilton(a, b), hamilton(a, c)));
        // "The above properties are same for (x)":
        EXPECT_EQ(shuster(a, shuster(b, c)), shuster(shuster(a, b), c));
        EXPECT_EQ(shuster(a, add(b, c)), add(shuster(a, b), shuster(a, c)));
    }
}

// ===========================================================================
// E2 — eq. 7, "Non-commutative: a (.) b != a (x) b"
// ===========================================================================

TEST(Errata, Eq7ShusterProductIsHamiltonProductWithOperandsSwapped) {
    // The identity that the printed line hides: a (x) b = b (.) a for all a, b
    // (eq. 6 differs from eq. 5 only in the sign of va x vb = -(vb x va)).
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1);
        EXPECT_EQ(shuster(a, b), hamilton(b, a));
        EXPECT_EQ(hamilton(a, b), shuster(b, a));
    }
}

TEST(Errata, Eq7PrintedInequalityComparesTwoProductsNotTwoOrders) {
    // What is tested, precisely. Non-commutativity of (.) is the statement
    // "a (.) b != b (.) a for some a, b"; the printed line instead compares two
    // different operations on the same ordered pair. Because a (x) b = b (.) a
    // (previous test), the two inequalities hold for exactly the same pairs:
    //     a (.) b - a (x) b = a (.) b - b (.) a = [0, 2 va x vb],
    // so no pair can tell them apart; the erratum is that the printed line
    // states a different relation, which becomes non-commutativity only through
    // an identity the document never states.
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> a = random_quat<Q>(g, 1), b = random_quat<Q>(g, 1);
        const quat<Q> twice_cross = quat<Q>::pure(Q(2) * cross(a.vec(), b.vec()));
        EXPECT_EQ(subtract(hamilton(a, b), shuster(a, b)), twice_cross);
        EXPECT_EQ(subtract(hamilton(a, b), hamilton(b, a)), twice_cross);
    }
    // The corrected statement, with a witness: ij = k but ji = -k (eq. 2), and
    // the same for (x) ("the above properties are same for (x)").
    const quat<Q> i{Q(0), Q(1), Q(0), Q(0)}, j{Q(0), Q(0), Q(1), Q(0)};
    EXPECT_NE(hamilton(i, j), hamilton(j, i));
    EXPECT_NE(shuster(i, j), shuster(j, i));
    // The special commuting cases the text mentions: parallel vector parts.
    const quat<Q> a{Q(2), Q(1), Q(-3), Q(5)}, b{Q(-7), Q(2), Q(-6), Q(10)};
    EXPECT_EQ(hamilton(a, b), hamilton(b, a));
    EXPECT_EQ(shuster(a, b), shuster(b, a));
    EXPECT_EQ(hamilton(a, b), shuster(a, b));  // the printed "!=" is false for such pairs too
}

// ===========================================================================
// E4 — eq. 11, |q| = q (.) q*;  eqs. 8, 9, 10 checked
// ===========================================================================

TEST(Errata, Eq11QTimesConjugateIsSquaredNormNotNorm) {
    const quat<Q> q{Q(1), Q(2), Q(2), Q(4)};  // |q| = sqrt(1 + 4 + 4 + 16) = 5 (eq. 10)
    const quat<Q> product = hamilton(q, conjugate(q));
    EXPECT_EQ(norm(q), Q(5));
    EXPECT_NE(product, (quat<Q>{Q(5), Q(0), Q(0), Q(0)}));   // as printed: [|q|, 0]
    EXPECT_EQ(product, (quat<Q>{Q(25), Q(0), Q(0), Q(0)}));  // corrected: [|q|^2, 0]
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> p = random_quat<Q>(g, 1);
        const quat<Q> sq{sum_of_squares(p), Q(0), Q(0), Q(0)};
        EXPECT_EQ(hamilton(p, conjugate(p)), sq);
        EXPECT_EQ(hamilton(conjugate(p), p), sq);
        EXPECT_EQ(squared_norm(p), sum_of_squares(p));
    }
}

TEST(DocumentCorrect, Eq8Eq9Eq10ConjugateInverseAndNorm) {
    // Eq. 10 on quaternions with integer norm: |q| = sqrt(s^2 + |v|^2).
    const std::array<std::pair<quat<Q>, int>, 4> cases{{{{Q(1), Q(2), Q(2), Q(4)}, 5},
                                                        {{Q(2), Q(3), Q(6), Q(0)}, 7},
                                                        {{Q(1), Q(1), Q(1), Q(1)}, 2},
                                                        {{Q(3), Q(4), Q(12), Q(84)}, 85}}};
    for (const auto& [q, n] : cases) EXPECT_EQ(norm(q), Q(n));
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1);
        EXPECT_EQ(conjugate(q), (quat<Q>{q.w, -q.x, -q.y, -q.z}));  // eq. 8
        const Q n2 = sum_of_squares(q);
        const quat<Q> inv{q.w / n2, -q.x / n2, -q.y / n2, -q.z / n2};  // eq. 9
        EXPECT_EQ(inverse(q), inv);
        EXPECT_EQ(hamilton(q, inv), quat<Q>::identity());
        EXPECT_EQ(hamilton(inv, q), quat<Q>::identity());
    }
}

// ===========================================================================
// E3 — eq. 13, Rodrigues' composition;  eqs. 12, 14, 15 checked
// ===========================================================================

TEST(Errata, Eq13PrintedCosineLacksDotProductExact) {
    // cos/sin of the half angles as rational points of the unit circle, unit
    // rational axes: eq. 13 is then a polynomial identity checked with ==.
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const auto [ca, sa] = rational_cos_sin(g);
        const auto [cb, sb] = rational_cos_sin(g);
        const vec3<Q> l = rational_unit_vec(g), m = rational_unit_vec(g);
        const quat<Q> qa = quat<Q>::from_parts(ca, sa * l), qb = quat<Q>::from_parts(cb, sb * m);  // eq. 14
        const quat<Q> qg = hamilton(qa, qb);  // eq. 15
        const Q printed_c = ca * cb - sa * sb;
        const Q corrected_c = ca * cb - sa * sb * dot(l, m);
        const vec3<Q> s = (sa * cb) * l + (ca * sb) * m + (sa * sb) * cross(l, m);  // eq. 13, 2nd line
        EXPECT_NE(qg.w, printed_c);
        EXPECT_EQ(qg.w, corrected_c);
        EXPECT_EQ(qg.vec(), s);  // the vector line of eq. 13 is printed correctly
        // [cos(gamma/2), sin(gamma/2) n] must be a unit quaternion; the printed
        // cosine with the (correct) vector line is not.
        EXPECT_NE(printed_c * printed_c + dot(s, s), Q(1));
        EXPECT_EQ(corrected_c * corrected_c + dot(s, s), Q(1));
        // Eq. 12: Q(alpha l) Q(beta m) = Q(gamma n), with Q the matrix of eq. 18.
        EXPECT_EQ(eq18_matrix(qg), eq18_matrix(qa) * eq18_matrix(qb));
        EXPECT_NE(eq18_matrix(quat<Q>::from_parts(printed_c, s)), eq18_matrix(qa) * eq18_matrix(qb));
    }
}

TEST(Errata, Eq13PrintedCosineFailsForRealAngles) {
    // Tolerance. u = eps/2 = 2^-201 is the unit roundoff of every correctly
    // rounded MPFR operation. All quantities are bounded by 1 in magnitude
    // (|l| = |m| = 1 + O(u) after the normalisation below, and both paths see
    // the same rounded l, m). rodrigues_compose: 4 sin/cos (1 u each), a dot
    // product (5 u), at most 4 more products and 2 sums per component: <= 15 u.
    // hamilton(from_axis_angle, from_axis_angle): the 4 sin/cos, |axis|
    // (sqrt of a 5-operation dot, <= 4 u), a division and 3 scalings (<= 5 u),
    // then eq. 5 (<= 6 u per component): <= 20 u. The two differ by <= 35 u.
    // The printed cosine's residual below: ca cb - sa sb (2u), want.w (20u) and
    // sa sb (1 - l.m) (the dot 5u, the difference and two products 3u): <= 30u.
    // Tolerance 35u.
    const R u = std::numeric_limits<R>::epsilon() / R(2);
    const R tol = R(35) * u;
    const R pi_r = pi<R>();
    splitmix64 g(quatref::test::test_seed());
    int done = 0;
    while (done < 20) {
        vec3<R> l = random_vec3<R>(g), m = random_vec3<R>(g);
        const R ll = length(l), lm = length(m);
        if (ll < R(1) / R(4) || lm < R(1) / R(4)) continue;
        l = (R(1) / ll) * l;
        m = (R(1) / lm) * m;
        if (R(1) - dot(l, m) < R(1) / R(100)) continue;  // l.m = 1 is the one case the misprint is harmless
        ++done;
        // Angles in [pi/4, 3pi/4): sin of the half angle >= sin(pi/8) > 0.38.
        const R alpha = pi_r * (R(1) / R(2) + uniform_signed<R>(g) / R(4));
        const R beta = pi_r * (R(1) / R(2) + uniform_signed<R>(g) / R(4));
        const quat<R> want = hamilton(from_axis_angle(l, alpha), from_axis_angle(m, beta));
        const R ca = cos(alpha / R(2)), sa = sin(alpha / R(2)), cb = cos(beta / R(2)), sb = sin(beta / R(2));
        const R printed_c = ca * cb - sa * sb;
        // Corrected formula (the reference's rodrigues_compose) agrees to working precision.
        EXPECT_LE(max_abs_diff(rodrigues_compose(alpha, l, beta, m), want), tol);
        // The printed cosine is off by exactly the missing term sa sb (1 - l.m),
        // which here is > 0.38^2 / 100 > 1/1000: a macroscopic error.
        EXPECT_GT(abs_value(printed_c - want.w), R(1) / R(1000));
        EXPECT_LE(abs_value((printed_c - want.w) + sa * sb * (R(1) - dot(l, m))), tol);
    }
}

TEST(DocumentCorrect, Eq14AxisAngleQuaternionRotatesByPsiAboutAxis) {
    // q = [c, s n] with c = cos(psi/2), s = sin(psi/2) rational, so cos psi =
    // c^2 - s^2 and sin psi = 2 c s exactly. Eq. 18 must give the right-handed
    // rotation by psi about n (Rodrigues' rotation formula):
    //     a cos psi + (n x a) sin psi + n (n . a)(1 - cos psi).
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const auto [c, s] = rational_cos_sin(g);
        const vec3<Q> n = rational_unit_vec(g), a = random_vec3<Q>(g, 1);
        const quat<Q> q = quat<Q>::from_parts(c, s * n);
        const Q cos_psi = c * c - s * s, sin_psi = Q(2) * c * s;
        const vec3<Q> want = cos_psi * a + sin_psi * cross(n, a) + ((Q(1) - cos_psi) * dot(n, a)) * n;
        EXPECT_EQ(hamilton(hamilton(q, quat<Q>::pure(a)), conjugate(q)).vec(), want);  // eq. 18
        EXPECT_EQ(rotate(q, a), want);
        EXPECT_EQ(active_matrix(q) * a, want);
    }
}

TEST(DocumentCorrect, Eq15SuccessiveRotationsComposeAsQ2TimesQ1) {
    // "Rotation resulting from two successive rotations q1 and q2 is q2 (.) q1",
    // with rotation by eq. 18 (b = q a q*).
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q1 = rational_unit_quat(g), q2 = rational_unit_quat(g);
        const vec3<Q> a = random_vec3<Q>(g, 1);
        auto eq18 = [](const quat<Q>& q, const vec3<Q>& v) {
            return hamilton(hamilton(q, quat<Q>::pure(v)), conjugate(q)).vec();
        };
        EXPECT_EQ(eq18(hamilton(q2, q1), a), eq18(q2, eq18(q1, a)));
        EXPECT_NE(eq18(hamilton(q1, q2), a), eq18(q2, eq18(q1, a)));  // the order matters
        EXPECT_EQ(compose(q2, q1), hamilton(q2, q1));
    }
}

// ===========================================================================
// Section 3.2 — eqs. 16-18;  E10 (eq. 18 needs a unit q);  E11 (orthogonal)
// ===========================================================================

TEST(DocumentCorrect, Eq17Eq18SandwichOfPureQuaternionIsPureAndRotates) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = rational_unit_quat(g);
        const vec3<Q> a = random_vec3<Q>(g, 1);
        const quat<Q> b = hamilton(hamilton(q, quat<Q>::pure(a)), conjugate(q));
        EXPECT_EQ(b.w, Q(0));                 // the result is again in H_0 (eq. 17)
        EXPECT_EQ(dot(b.vec(), b.vec()), dot(a, a));  // lengths are kept
        const mat3<Q> M = eq18_matrix(q);
        EXPECT_EQ(transpose(M) * M, identity3<Q>());  // eq. 16's Q is orthogonal ...
        EXPECT_EQ(determinant(M), Q(1));              // ... and proper
        EXPECT_EQ(M, active_matrix(q));
    }
}

TEST(Errata, Eq18SandwichWithConjugateScalesByNormSquaredForNonUnitQ) {
    // Section 3.2 applies b = q a q* to "q in H"; for |q| != 1 that is |q|^2
    // times a rotation. Corrected: q unit (as section 3.3 then assumes), or
    // q a q^-1 for any q != 0.
    const quat<Q> q{Q(1), Q(2), Q(2), Q(4)};  // |q|^2 = 25
    const quat<Q> unit{Q(1) / Q(5), Q(2) / Q(5), Q(2) / Q(5), Q(4) / Q(5)};
    const vec3<Q> a{Q(3), Q(-1), Q(2)};
    const vec3<Q> printed = hamilton(hamilton(q, quat<Q>::pure(a)), conjugate(q)).vec();
    const vec3<Q> rotated = hamilton(hamilton(unit, quat<Q>::pure(a)), conjugate(unit)).vec();
    EXPECT_NE(dot(printed, printed), dot(a, a));              // not a rotation
    EXPECT_EQ(dot(printed, printed), Q(625) * dot(a, a));     // |q|^4 |a|^2
    EXPECT_EQ(printed, Q(25) * rotated);                      // |q|^2 times the rotation of q/|q|
    EXPECT_EQ(dot(rotated, rotated), dot(a, a));
    EXPECT_EQ(hamilton(hamilton(q, quat<Q>::pure(a)), inverse(q)).vec(), rotated);  // q a q^-1
    EXPECT_EQ(rotate(q, a), rotated);
}

TEST(Errata, Sec32OrthogonalMatrixWithNegativeDeterminantIsNoQuaternionRotation) {
    // "Orthogonal matrix Q parameterizes rotation": only the proper ones do.
    // -I is orthogonal; eq. 21 would give 4 q0^2 = 1 + tr(-I) = -2 < 0, and every
    // matrix of eq. 19 has det = |q|^6 > 0.
    const mat3<Q> minus_i = Q(-1) * identity3<Q>();
    EXPECT_EQ(transpose(minus_i) * minus_i, identity3<Q>());
    EXPECT_EQ(determinant(minus_i), Q(-1));
    EXPECT_LT(Q(1) + trace(minus_i), Q(0));
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1);
        const Q n2 = sum_of_squares(q);
        EXPECT_EQ(determinant(eq19_corrected(q)), n2 * n2 * n2);
    }
}

TEST(DocumentCorrect, Theorem1AxisIsFixedByTheRotation) {
    // Q v = v for the axis v of the rotation, which is the vector part of q.
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = rational_unit_quat(g);
        EXPECT_EQ(eq18_matrix(q) * q.vec(), q.vec());
        EXPECT_EQ(eq19_corrected(q) * q.vec(), q.vec());
    }
}

// ===========================================================================
// E5 — eq. 19, quaternion to rotation matrix;  eq. 20 checked
// ===========================================================================

TEST(Errata, Eq19PrintedMatrixIsNotOrthogonal) {
    const quat<Q> fixed{Q(1) / Q(5), Q(2) / Q(5), Q(2) / Q(5), Q(4) / Q(5)};
    ASSERT_EQ(sum_of_squares(fixed), Q(1));
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t <= kTrials; ++t) {
        const quat<Q> q = t == 0 ? fixed : rational_unit_quat(g);
        const mat3<Q> P = eq19_printed(q), C = eq19_corrected(q);
        EXPECT_NE(transpose(P) * P, identity3<Q>());  // as printed
        EXPECT_EQ(transpose(C) * C, identity3<Q>());  // corrected
        EXPECT_EQ(determinant(C), Q(1));
    }
}

TEST(Errata, Eq19PrintedMatrixDiffersOnlyAtEntries21And32) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1);
        const mat3<Q> P = eq19_printed(q), C = eq19_corrected(q);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                const bool misprinted = (r == 1 && c == 0) || (r == 2 && c == 1);
                if (misprinted) EXPECT_NE(P.m[r][c], C.m[r][c]) << "entry (" << r + 1 << "," << c + 1 << ")";
                else EXPECT_EQ(P.m[r][c], C.m[r][c]) << "entry (" << r + 1 << "," << c + 1 << ")";
            }
    }
}

TEST(Errata, Eq19CorrectedMatrixEqualsEq20AndThePassiveMatrix) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1);  // any q: both sides are the same quadratic form
        EXPECT_EQ(eq19_corrected(q), eq20(q));
        EXPECT_NE(eq19_printed(q), eq20(q));
        EXPECT_EQ(passive_matrix(q), (Q(1) / sum_of_squares(q)) * eq19_corrected(q));
    }
}

TEST(Errata, Eq19CorrectedMatrixIsPassiveSoItContradictsEq18) {
    // With the Hamilton product, eq. 19/20 is A(q) = R(q)^T: A(q) a = q* a q
    // (= q (x) a (x) q* with the product of eq. 6), not q a q* (eq. 18).
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = rational_unit_quat(g);
        const vec3<Q> a = random_vec3<Q>(g, 1);
        const mat3<Q> A = eq19_corrected(q);
        const quat<Q> pa = quat<Q>::pure(a);
        EXPECT_EQ(A * a, hamilton(hamilton(conjugate(q), pa), q).vec());
        EXPECT_EQ(A * a, shuster(shuster(q, pa), conjugate(q)).vec());
        EXPECT_NE(A * a, hamilton(hamilton(q, pa), conjugate(q)).vec());  // eq. 18
        EXPECT_NE(A * a, rotate(q, a));
        EXPECT_EQ(A * a, rotate_passive(q, a));
        EXPECT_EQ(A, transpose(eq18_matrix(q)));
        EXPECT_EQ(A, transpose(active_matrix(q)));
    }
}

TEST(Errata, Eq19MatricesComposeInTheReverseOrderOfEq15) {
    // Eq. 12 with the matrices of eq. 19 and the product of eq. 15 disagree:
    // A(qa (.) qb) = A(qb) A(qa), not A(qa) A(qb). (With eq. 6's product the
    // order is right: A(qa (x) qb) = A(qa) A(qb).)
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> qa = rational_unit_quat(g), qb = rational_unit_quat(g);
        const mat3<Q> Aa = eq19_corrected(qa), Ab = eq19_corrected(qb);
        EXPECT_NE(eq19_corrected(hamilton(qa, qb)), Aa * Ab);
        EXPECT_EQ(eq19_corrected(hamilton(qa, qb)), Ab * Aa);
        EXPECT_EQ(eq19_corrected(shuster(qa, qb)), Aa * Ab);
    }
}

// ===========================================================================
// Section 3.4 — double cover, checked
// ===========================================================================

TEST(DocumentCorrect, Sec34NegatedQuaternionGivesTheSameMatrix) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1), minus_q{-q.w, -q.x, -q.y, -q.z};
        EXPECT_EQ(eq19_corrected(minus_q), eq19_corrected(q));
        EXPECT_EQ(eq18_matrix(minus_q), eq18_matrix(q));
    }
}

TEST(DocumentCorrect, Sec34RotationByTwoPiNegatesTheQuaternion) {
    // Tolerance: psi + 2 pi is rounded once (abs. error <= 4 pi u < 13 u), so the
    // half angle is off by < 7 u; cos/sin add 1 u each, the axis normalisation
    // and scaling inside from_axis_angle < 8 u: < 16 u per component in total.
    const R u = std::numeric_limits<R>::epsilon() / R(2);
    const R tol = R(16) * u;
    const R two_pi = R(2) * pi<R>();
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < 10; ++t) {
        const vec3<R> n = random_vec3<R>(g);
        const R psi = pi<R>() * uniform_signed<R>(g);
        const quat<R> q = from_axis_angle(n, psi), q2 = from_axis_angle(n, psi + two_pi);
        EXPECT_LE(max_abs_diff(q2, negate(q)), tol);
    }
}

// ===========================================================================
// E6 — eq. 21 last line;  E7 — eq. 22 rows 4-6;  section 3.5 checked
// ===========================================================================

TEST(Errata, Eq21LastLineIsFourQ3SquaredNotFourQ3Q4) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = rational_unit_quat(g);
        const mat3<Q> A = eq19_corrected(q);
        const Q tr = trace(A);
        // Lines 1-3 of eq. 21, as printed.
        EXPECT_EQ(Q(1) + tr, Q(4) * q.w * q.w);
        EXPECT_EQ(Q(1) - tr + Q(2) * A.m[0][0], Q(4) * q.x * q.x);
        EXPECT_EQ(Q(1) - tr + Q(2) * A.m[1][1], Q(4) * q.y * q.y);
        // Line 4: there is no q4 (eq. 3 numbers q0..q3). Reading it as any of
        // the existing components fails; 4 q3^2 holds.
        const Q rhs = Q(1) - tr + Q(2) * A.m[2][2];
        EXPECT_EQ(rhs, Q(4) * q.z * q.z);
        EXPECT_NE(rhs, Q(4) * q.z * q.w);
        EXPECT_NE(rhs, Q(4) * q.z * q.x);
        EXPECT_NE(rhs, Q(4) * q.z * q.y);
        EXPECT_EQ(passive_matrix(q), A);
    }
}

TEST(Errata, Eq22PrintedRows4To6AreDifferencesNotSums) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = rational_unit_quat(g);
        const mat3<Q> A = eq19_corrected(q);
        auto Qrc = [&](int r, int c) { return A.m[static_cast<std::size_t>(r - 1)][static_cast<std::size_t>(c - 1)]; };
        const Q q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z, four(4);
        // Rows 1-3, as printed.
        EXPECT_EQ(four * q0 * q1, Qrc(2, 3) - Qrc(3, 2));
        EXPECT_EQ(four * q0 * q2, Qrc(3, 1) - Qrc(1, 3));
        EXPECT_EQ(four * q0 * q3, Qrc(1, 2) - Qrc(2, 1));
        // Rows 4-6 as printed repeat the right-hand sides of rows 1-3 ...
        EXPECT_NE(four * q2 * q3, Qrc(2, 3) - Qrc(3, 2));
        EXPECT_NE(four * q3 * q1, Qrc(3, 1) - Qrc(1, 3));
        EXPECT_NE(four * q1 * q2, Qrc(1, 2) - Qrc(2, 1));
        // ... corrected, they are sums.
        EXPECT_EQ(four * q2 * q3, Qrc(2, 3) + Qrc(3, 2));
        EXPECT_EQ(four * q3 * q1, Qrc(3, 1) + Qrc(1, 3));
        EXPECT_EQ(four * q1 * q2, Qrc(1, 2) + Qrc(2, 1));
    }
}

TEST(Errata, Eq22PrintedRowsBreakShepperdOnBranches1To3) {
    splitmix64 g(quatref::test::test_seed());
    for (int branch = 0; branch < 4; ++branch) {
        for (int t = 0; t < kTrials / 4; ++t) {
            // A rational unit quaternion whose largest |component| is at `branch`.
            quat<Q> q = rational_unit_quat(g);
            std::size_t big = 0;
            for (std::size_t i = 1; i < 4; ++i)
                if (abs_value(component(q, i)) > abs_value(component(q, big))) big = i;
            std::swap(component(q, big), component(q, static_cast<std::size_t>(branch)));
            ASSERT_EQ(sum_of_squares(q), Q(1));
            const mat3<Q> A = eq19_corrected(q);
            const doc_shepperd_result corrected = shepperd_doc(A, false);
            const doc_shepperd_result printed = shepperd_doc(A, true);
            ASSERT_EQ(corrected.branch, branch);
            EXPECT_TRUE(plus_or_minus(corrected.q, q));
            // Branch 0 uses rows 1-3 only, which are right; the others use rows 4-6.
            if (branch == 0) EXPECT_TRUE(plus_or_minus(printed.q, q));
            else EXPECT_FALSE(plus_or_minus(printed.q, q)) << "branch " << branch;
            // The reference.
            const shepperd_result<Q> ref = shepperd_passive(A);
            EXPECT_EQ(static_cast<int>(ref.branch), branch);
            EXPECT_TRUE(plus_or_minus(ref.q, q));
            EXPECT_TRUE(plus_or_minus(shepperd_active(transpose(A)).q, q));
        }
    }
}

TEST(DocumentCorrect, Sec35ShepperdPivotIsAtLeastOne) {
    // "Singularity free": the four values of eq. 21 sum to 4 (for unit q), so the
    // largest is >= 1 and the divisor 4 q_p is >= 2 in magnitude.
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = rational_unit_quat(g);
        const mat3<Q> A = eq19_corrected(q);
        const Q tr = trace(A);
        const Q d[4] = {Q(1) + tr, Q(1) - tr + Q(2) * A.m[0][0], Q(1) - tr + Q(2) * A.m[1][1],
                        Q(1) - tr + Q(2) * A.m[2][2]};
        EXPECT_EQ(d[0] + d[1] + d[2] + d[3], Q(4));
        Q biggest = d[0];
        for (const Q& x : d)
            if (x > biggest) biggest = x;
        EXPECT_GE(biggest, Q(1));
    }
}

TEST(DocumentCorrect, Sec35ShepperdIsUnitOnlyForAnOrthogonalInput) {
    // "Shepperd's algorithm produces precisely normalized unit quaternion only
    // for precisely orthogonal Q": an off-diagonal perturbation keeps the pivot
    // 4 q0^2 = 1 + tr Q a perfect square (so the method runs exactly) and makes
    // the result non-unit.
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        quat<Q> q = rational_unit_quat(g);
        if (abs_value(q.w) < abs_value(q.x)) std::swap(q.w, q.x);
        if (abs_value(q.w) < abs_value(q.y)) std::swap(q.w, q.y);
        if (abs_value(q.w) < abs_value(q.z)) std::swap(q.w, q.z);  // pivot on q0
        const mat3<Q> A = eq19_corrected(q);
        mat3<Q> B = A;
        B.m[0][1] += Q(1) / Q(7);
        const doc_shepperd_result on_a = shepperd_doc(A, false), on_b = shepperd_doc(B, false);
        ASSERT_EQ(on_b.branch, 0);
        EXPECT_EQ(sum_of_squares(on_a.q), Q(1));
        EXPECT_NE(sum_of_squares(on_b.q), Q(1));
        EXPECT_NE(transpose(B) * B, identity3<Q>());
    }
}

// ===========================================================================
// Eq. 23 — error quaternion, checked
// ===========================================================================

TEST(DocumentCorrect, Eq23ErrorQuaternion) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1), qd = random_quat<Q>(g, 1);
        const Q n2 = sum_of_squares(qd);
        const quat<Q> printed_rhs = scale(Q(1) / n2, shuster(q, conjugate(qd)));
        EXPECT_EQ(shuster(q, inverse(qd)), printed_rhs);  // both forms of eq. 23 agree
        EXPECT_EQ(error_quaternion(product_rule::shuster, q, qd), printed_rhs);
        EXPECT_EQ(error_quaternion(product_rule::shuster, q, q), quat<Q>::identity());  // identity when q = q~
        // Its meaning in the attitude (eq. 19) picture: A(dq) = A(q) A(q~)^T.
        const quat<Q> qu = rational_unit_quat(g), qdu = rational_unit_quat(g);
        EXPECT_EQ(eq19_corrected(error_quaternion(product_rule::shuster, qu, qdu)), eq19_corrected(qu) * transpose(eq19_corrected(qdu)));
    }
}

// ===========================================================================
// E8 — eq. 24, Omega(w);  eq. 25 checked
// ===========================================================================

TEST(Errata, Eq24PrintedOmegaIsNotSkewSymmetric) {
    splitmix64 g(quatref::test::test_seed());
    const mat4<Q> zero{};
    for (int t = 0; t < kTrials; ++t) {
        const vec3<Q> w = random_vec3<Q>(g, 1);
        const mat4<Q> P = eq24_printed(w), C = eq24_corrected(w);
        EXPECT_NE(add4(P, transpose4(P)), zero);  // entry (3,1) + (1,3) = w3 - w2
        EXPECT_EQ(add4(C, transpose4(C)), zero);
        EXPECT_EQ(C, omega_matrix(w));
        // Skew-symmetry is what keeps |q| constant: d|q|^2/dt = q . (Omega q).
        const quat<Q> q = random_quat<Q>(g, 1);
        EXPECT_NE(dot4(q, P * q), Q(0));
        EXPECT_EQ(dot4(q, C * q), Q(0));
    }
}

TEST(Errata, Eq24PrintedOmegaDisagreesWithEq25) {
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1);
        const vec3<Q> w = random_vec3<Q>(g, 1);
        const quat<Q> by25 = eq25(q) * quat<Q>::pure(w);
        EXPECT_NE(eq24_printed(w) * q, by25);
        EXPECT_EQ(eq24_corrected(w) * q, by25);
        // Eq. 25 is q (.) [0, w] (checked) and both are the reference's.
        EXPECT_EQ(by25, hamilton(q, quat<Q>::pure(w)));
        EXPECT_EQ(eq25(q), xi_matrix(q));
        EXPECT_EQ(derivative_eq24(q, w), derivative_eq25(q, w));
        EXPECT_EQ(derivative_eq24(q, w), scale(Q(1) / Q(2), by25));
    }
}

TEST(Errata, Eq24PrintedOmegaViolatesAttitudeKinematics) {
    // A physical check independent of eq. 25: for the attitude matrix A(q) of
    // eq. 19 and the body rate w, A' = -[w x] A. A is quadratic in q, so its
    // derivative along q' is exactly DA(q)[q'] = A(q + q') - A(q) - A(q').
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const quat<Q> q = random_quat<Q>(g, 1);
        const vec3<Q> w = random_vec3<Q>(g, 1);
        auto dA = [&](const quat<Q>& qdot) {
            return eq19_corrected(add(q, qdot)) - eq19_corrected(q) - eq19_corrected(qdot);
        };
        const mat3<Q> want = Q(-1) * (doc_skew(w) * eq19_corrected(q));
        EXPECT_NE(dA(scale(Q(1) / Q(2), eq24_printed(w) * q)), want);
        EXPECT_EQ(dA(scale(Q(1) / Q(2), eq24_corrected(w) * q)), want);
    }
}

// ===========================================================================
// E9 — eqs. 26-27, the discrete transition matrix
// ===========================================================================

TEST(Errata, Eq26PrintedTransitionMatrixIsNotOrthogonalExact) {
    // c = cos(|w| dt / 2) and psi = sin(|w| dt / 2) w/|w| as a rational point of
    // the circle times a rational unit vector: c^2 + |psi|^2 = 1 exactly.
    splitmix64 g(quatref::test::test_seed());
    const mat4<Q> I4 = identity4<Q>();
    for (int t = 0; t < kTrials; ++t) {
        const auto [c, s] = rational_cos_sin(g);
        const vec3<Q> psi = s * rational_unit_vec(g);
        const mat4<Q> P = eq26_printed(c, psi);
        EXPECT_NE(transpose4(P) * P, I4);
        const std::array<Q, 4> x = to_last(random_quat<Q>(g, 1));
        EXPECT_NE(dot4v(apply4(P, x), apply4(P, x)), dot4v(x, x));  // |q_{k+1}| != |q_k|
        // Each of the three defects alone already breaks orthogonality:
        // the missing -[psi x] block, and the sign of the upper-right block.
        const mat4<Q> only_sign_fixed = blocks_scalar_last(c * identity3<Q>(), psi, -psi, c);
        const mat4<Q> only_cross_added = blocks_scalar_last(c * identity3<Q>() - doc_skew(psi), -psi, -psi, c);
        EXPECT_NE(transpose4(only_sign_fixed) * only_sign_fixed, I4);
        EXPECT_NE(transpose4(only_cross_added) * only_cross_added, I4);
        // Corrected (scalar-last and scalar-first) are orthogonal.
        const mat4<Q> C = eq26_corrected_scalar_last(c, psi), F = eq26_corrected_scalar_first(c, psi);
        EXPECT_EQ(transpose4(C) * C, I4);
        EXPECT_EQ(transpose4(F) * F, I4);
    }
}

TEST(Errata, Eq26CorrectedMatrixIsRightMultiplicationByTheStepQuaternionExact) {
    // exp(dt/2 Omega(w)) = c I + (s/|w|) Omega(w) = c I + Omega(psi), because
    // Omega(v)^2 = -|v|^2 I (corrected eq. 24); and Omega(psi) q = q (.) [0, psi],
    // so the exact step is q_{k+1} = q_k (.) [c, psi].
    splitmix64 g(quatref::test::test_seed());
    for (int t = 0; t < kTrials; ++t) {
        const auto [c, s] = rational_cos_sin(g);
        const vec3<Q> psi = s * rational_unit_vec(g);
        const quat<Q> q = random_quat<Q>(g, 1);
        const quat<Q> step = quat<Q>::from_parts(c, psi);
        const quat<Q> want = hamilton(q, step);
        EXPECT_EQ(eq24_corrected(psi) * eq24_corrected(psi), scale4(-dot(psi, psi), identity4<Q>()));
        EXPECT_EQ(eq26_corrected_scalar_first(c, psi), add4(scale4(c, identity4<Q>()), eq24_corrected(psi)));
        // Scalar-first (the document's storage, eq. 3) and scalar-last layouts.
        EXPECT_EQ(eq26_corrected_scalar_first(c, psi) * q, want);
        EXPECT_EQ(from_last(apply4(eq26_corrected_scalar_last(c, psi), to_last(q))), want);
        EXPECT_EQ(eq26_corrected_scalar_first(c, psi), last_to_first(eq26_corrected_scalar_last(c, psi)));
        // As printed (psi read as a vector): wrong in either storage.
        EXPECT_NE(from_last(apply4(eq26_printed(c, psi), to_last(q))), want);
        EXPECT_NE(eq26_printed(c, psi) * q, want);
        // The scalar-last block layout applied to the document's scalar-first storage is wrong too.
        EXPECT_NE(eq26_corrected_scalar_last(c, psi) * q, want);
    }
}

TEST(Errata, Eq26PrintedMatrixMissesTheConstantRateSolution) {
    // The exact solution of q' = 1/2 Omega(w) q (corrected eq. 24) for a rate
    // held over dt is Phi q with Phi = exp(X), X = dt/2 Omega(w), computed
    // here by its Taylor series, independently of every formula under test.
    //
    // Tolerance. u = eps/2 = 2^-201. |w_i| < 1 and dt < 1/2 give x = |X|_inf
    // <= 3/4. Truncation after 60 terms: x^61/61! < 1e-90, negligible. Term k
    // (X^{k-1} X / k, 4 products and 3 sums per entry, one division) carries a
    // relative error <= 5 k u, so the terms contribute <= 5 u x e^x < 8 u; the
    // running sum is rounded once per term that still changes it (about 45
    // terms exceed u), each time by <= u e^x < 2.2 u: <= 100 u. Applying Phi
    // to a unit q (sum |q_j| <= 2) doubles that and adds 7 u: <= 220 u. The
    // closed forms (transition_matrix, the scalar-last matrix, q (.) exp) use
    // |w| (<= 4 u), |w| dt / 2 (<= 6 u), one sin and cos, psi (<= 8 u) and a
    // 4-term product (<= 2 * 8 u + 7 u): <= 30 u. In total <= 250 u.
    const R u = std::numeric_limits<R>::epsilon() / R(2);
    const R tol = R(250) * u;
    splitmix64 g(quatref::test::test_seed());
    int done = 0;
    while (done < 12) {
        const vec3<R> w = random_vec3<R>(g);
        const R wn = length(w);
        if (wn < R(1) / R(4)) continue;  // keep the rotation per step macroscopic
        ++done;
        const R dt = (R(3) + uniform_signed<R>(g)) / R(8);  // in [1/4, 1/2)
        const quat<R> q = normalize(random_quat<R>(g));
        const mat4<R> X = scale4(dt / R(2), eq24_corrected(w));
        mat4<R> phi = identity4<R>(), term = identity4<R>();
        for (int k = 1; k <= 60; ++k) {
            term = scale4(R(1) / R(k), term * X);
            phi = add4(phi, term);
        }
        const quat<R> exact = phi * q;
        // The closed-form c and psi of eq. 27 (psi = the printed scalar times w).
        const R half = wn * dt / R(2);
        const R c = cos(half);
        const vec3<R> psi = (sin(half) / wn) * w;
        // Corrected, scalar-last (Crassidis-Junkins) and the reference's scalar-first.
        EXPECT_LE(max_abs_diff(from_last(apply4(eq26_corrected_scalar_last(c, psi), to_last(q))), exact), tol);
        EXPECT_LE(max_abs_diff(transition_matrix(w, dt), phi), tol);
        EXPECT_LE(max_abs_diff(propagate(q, w, dt), exact), tol);
        EXPECT_LE(max_abs_diff(hamilton(q, quatref::ref::exp(quat<R>::pure((dt / R(2)) * w))), exact), tol);
        // As printed: off by entries of size 2 |psi_i|, the largest >= 2 |psi| / sqrt 3,
        // and |psi| = sin(|w| dt / 2) > sin(1/32) > 1/33 here: > 1/100.
        const mat4<R> printed = last_to_first(eq26_printed(c, psi));
        EXPECT_GT(max_abs_diff(printed, phi), R(1) / R(100));
        // Nor is it orthogonal: (P^T P)_{i4} = -2 c psi_i with c > cos(0.44) > 0.9,
        // so some entry is >= 1.8 |psi| / sqrt 3 > 1/100.
        EXPECT_GT(max_abs_diff(transpose4(printed) * printed, identity4<R>()), R(1) / R(100));
    }
}

// ===========================================================================
// Section 1 — a historical claim that can be checked
// ===========================================================================

TEST(DocumentCorrect, History16October1843WasAMonday) {
    using namespace std::chrono;
    // Ireland had used the Gregorian calendar since 1752; std::chrono's civil
    // calendar is the proleptic Gregorian one.
    EXPECT_EQ(weekday{sys_days{year{1843} / October / 16}}, Monday);
}

}  // namespace

// ===========================================================================
// Section 5 — "Eqns. (24) and (25) do not contain 0/0 type singularities,
// which is common to all three-parameter attitude parameterizations" (ED6 for
// the wording): checked on the three sets of CONVENTIONS.md sections 13-14.
// ===========================================================================

namespace quatref::ref {
namespace {

TEST(DocumentCorrect, Sec5ThreeParameterSetsAreSingularTheQuaternionKinematicsIsNot) {
    using T = mpfr_real;
    const T eps = std::numeric_limits<T>::epsilon();
    // Euler angles: at b = pi/2 the angles are not a function of the rotation
    // (a one-parameter family makes the same rotation), so their rates need
    // 1/cos b: (a + t, b, c + t) is the rotation of (a, b, c) for intrinsic zyx
    // at b = pi/2 (sigma = (a + s c)/2 with s = -1 is fixed when c moves with a).
    const euler_sequence zyx = parse_euler_sequence("intrinsic_zyx");
    ASSERT_EQ(zyx.parity(), -1);
    const T h = pi<T>() / T(2), a = T(1) / T(3), c = T(-2) / T(7);
    for (const T& t : {T(1), T(-3) / T(2), T(5)}) {
        const quat<T> q1 = from_euler(zyx, vec3<T>{a, h, c}), q2 = from_euler(zyx, vec3<T>{a + t, h, c + t});
        // 201-bit rounding of pi/2 only: the two differ by O(eps), not O(t). In u =
        // eps/2 (MPFR, correctly rounded): each from_euler turns its rotation by <= 10.7u
        // (each (cos, sin) pair u, the first product's single products 2u, the second's
        // two-term sums 2 sqrt2 u normwise, 5.7u); a + t and c + t are rounded (|.| < 8:
        // 4u each, as much of rotation); at b = fl(pi/2), pi/2 - b <= u, the family
        // (a + t, b, c + t) is no longer one rotation but turns by <= 2 |sin(t/2)| u <= 2u;
        // angle_between of two nearly equal rotations: the vector part of p* (.) q, which
        // cancels, within 4u per component, doubled by 2 atan2: 16u. 2 x 10.7 + 8 + 2 +
        // 16 < 48u.
        EXPECT_LE(angle_between(q1, q2), T(24) * eps) << "t = " << t;
    }
    EXPECT_TRUE(at_gimbal_lock(zyx, quat<T>{T(1), T(0), T(1), T(0)}));
    // Rodrigues parameters: none for a half turn; |g| = tan(psi/2) grows without bound.
    EXPECT_THROW(to_rodrigues(quat<T>{T(0), T(0), T(1), T(0)}), invalid_input);
    const T tiny = T(1) / pow(T(2), 100);
    EXPECT_GT(length(to_rodrigues(quat<T>{tiny, T(0), T(1), T(0)})), pow(T(2), 99));
    // Modified Rodrigues parameters: p = v/(1 + q0) is 0/0 at q0 = -1 (a full
    // turn); the canonical sign (shadow switch) never evaluates it there.
    EXPECT_EQ(to_mrp(quat<T>{T(-1), T(0), T(0), T(0)}), (vec3<T>{T(0), T(0), T(0)}));
    // The quaternion kinematics (eqs. 24-25) is polynomial: finite and exact at
    // the identity, both half-turn signs and -1, where the sets above break.
    using Q = exact_rational;
    const vec3<Q> w{Q(1), Q(-2), Q(3)};
    for (const quat<Q>& q : {quat<Q>{Q(1), Q(0), Q(0), Q(0)}, quat<Q>{Q(-1), Q(0), Q(0), Q(0)},
                             quat<Q>{Q(0), Q(1), Q(0), Q(0)}, quat<Q>{Q(0), Q(0), Q(-1), Q(0)}}) {
        EXPECT_EQ(derivative_eq24(q, w), derivative_eq25(q, w));
        EXPECT_EQ(derivative_eq25(q, w), scale(Q(1) / Q(2), hamilton(q, quat<Q>::pure(w))));
    }
}

}  // namespace
}  // namespace quatref::ref

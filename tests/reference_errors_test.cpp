// Bad input to the reference (mpfr_real) must give a clear error:
// quatref::ref::invalid_input, with the right which() kind and a what() that
// names the operation and says what was wrong. The cases: the zero
// quaternion where a rotation or an inverse is needed, a zero axis, NaN or
// infinity in any input component, matrices that are reflections (det < 0) or
// singular (det = 0). A proper but non-orthogonal matrix is NOT bad input: it
// is projected to its nearest rotation.
//
// Polynomial operations (add, subtract, scale, negate, conjugate, hamilton,
// shuster, squared_norm, dot4) do not validate: like IEEE arithmetic they
// propagate NaN and infinity into their results and never throw. That is the
// tested contract (PolynomialOperationsPropagateNonFinite below).
#include "quatref/reference.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace quatref::ref;
using T = mpfr_real;
using Q = quat<T>;
using V = vec3<T>;
using M3 = mat3<T>;
using kind = invalid_input::kind;

const T kNaN = std::numeric_limits<T>::quiet_NaN();
const T kInf = std::numeric_limits<T>::infinity();
const std::vector<T> kNonFinite = {kNaN, kInf, -kInf};

static_assert(std::is_base_of_v<std::domain_error, invalid_input>);

const char* kind_name(kind k) {
    switch (k) {
        case kind::non_finite: return "non_finite";
        case kind::zero_quaternion: return "zero_quaternion";
        case kind::zero_axis: return "zero_axis";
        case kind::reflection: return "reflection";
        case kind::singular_matrix: return "singular_matrix";
        case kind::no_convergence: return "no_convergence";
        case kind::parameter_singularity: return "parameter_singularity";
    }
    return "?";
}

/// Words that a clear message for each kind contains (at least one of them).
std::vector<std::string> kind_words(kind k) {
    switch (k) {
        case kind::non_finite: return {"NaN", "infinite"};
        case kind::zero_quaternion: return {"zero"};
        case kind::zero_axis: return {"zero axis"};
        case kind::reflection: return {"reflection", "det < 0"};
        case kind::singular_matrix: return {"singular", "det = 0"};
        case kind::no_convergence: return {"converge"};
        case kind::parameter_singularity: return {"has no", "turns by pi"};
    }
    return {};
}

bool contains_any(const std::string& s, const std::vector<std::string>& words) {
    for (const auto& w : words)
        if (s.find(w) != std::string::npos) return true;
    return false;
}

/// Calls f, which must throw invalid_input of kind k whose message starts
/// with "<op>:" and says what is wrong.
void expect_invalid(const std::function<void()>& f, kind k, const std::string& op, const std::string& input) {
    SCOPED_TRACE(op + " on " + input);
    try {
        f();
        ADD_FAILURE() << op << " accepted bad input " << input << " (expected invalid_input::" << kind_name(k)
                      << ")";
    } catch (const invalid_input& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.which(), k) << "got invalid_input::" << kind_name(e.which()) << ", expected "
                                << kind_name(k) << "; what(): " << what;
        bool named = false;
        // Composite operations name themselves first and then the inner step
        // ("slerp: normalize: zero quaternion"), so every message starts with
        // the operation the caller called.
        if (what.rfind(op + ":", 0) == 0) named = true;
        EXPECT_TRUE(named) << "message does not name the operation " << op << ": " << what;
        EXPECT_TRUE(contains_any(what, kind_words(k))) << "message does not say what is wrong: " << what;
    } catch (const std::exception& e) {
        ADD_FAILURE() << op << " threw something other than invalid_input: " << e.what();
    } catch (...) {
        ADD_FAILURE() << op << " threw a non-std exception";
    }
}

std::string str(const T& x) { return x.str(); }
std::string str(const Q& q) { return "[" + str(q.w) + ", " + str(q.x) + ", " + str(q.y) + ", " + str(q.z) + "]"; }
std::string str(const V& v) { return "(" + str(v.x) + ", " + str(v.y) + ", " + str(v.z) + ")"; }
std::string str(const M3& a) {
    std::string s = "[";
    for (std::size_t r = 0; r < 3; ++r)
        s += (r ? "; " : "") + str(a.m[r][0]) + ", " + str(a.m[r][1]) + ", " + str(a.m[r][2]);
    return s + "]";
}

T num(int n, int d = 1) { return T(n) / T(d); }
Q qi(int w, int x, int y, int z) { return {T(w), T(x), T(y), T(z)}; }
V vi(int x, int y, int z) { return {T(x), T(y), T(z)}; }
M3 mi(std::array<std::array<int, 3>, 3> e) {
    M3 a;
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) a.m[r][c] = T(e[r][c]);
    return a;
}
M3 id3() { return mi({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}); }

/// A generic rotation: R of (1, 2, 2, 4)/5, entries k/25 (inexact in binary).
/// Written here: R = I + 2 w [v x] + 2 [v x]^2 for the unit quaternion.
M3 generic_rotation() {
    const T w = num(1, 5), x = num(2, 5), y = num(2, 5), z = num(4, 5);
    M3 a;
    a.m = {{{T(1) - T(2) * (y * y + z * z), T(2) * (x * y - w * z), T(2) * (x * z + w * y)},
            {T(2) * (x * y + w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z - w * x)},
            {T(2) * (x * z - w * y), T(2) * (y * z + w * x), T(1) - T(2) * (x * x + y * y)}}};
    return a;
}
const Q kGenericQ = {num(1, 5), num(2, 5), num(2, 5), num(4, 5)};

T abs_t(const T& x) { return x < T(0) ? -x : x; }
T max_abs_diff(const M3& a, const M3& b) {
    T m(0);
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c)
            if (abs_t(a.m[r][c] - b.m[r][c]) > m) m = abs_t(a.m[r][c] - b.m[r][c]);
    return m;
}
T max_abs_diff(const Q& a, const Q& b) {
    T m(0);
    for (const T& d : {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z})
        if (abs_t(d) > m) m = abs_t(d);
    return m;
}
/// The residuals of an accepted matrix below, first order in u = 2^-201 (every
/// MPFR operation correctly rounded). The matrices have entries <= 1000 and
/// singular values within a factor 3 of each other. nearest_rotation ends with
/// one Newton step from an X within 2^-100 of its orthogonal polar factor, so it
/// returns that factor to the step's own roundings (cofactors, the division by
/// det, the average: <= 8u per entry); the earlier steps' roundings move the
/// polar factor of X by at most 8u per entry times the condition (<= 3) each, at
/// most 12 steps from these inputs (quadratic convergence): near is within
/// 8u + 288u < 2^9 u per entry of the exact polar factor. Residuals of near alone
/// (near^T near - I, det - 1) and of the quaternion (Shepperd within 256u of a
/// matrix's quaternion per VERIFICATION.md, scaled by 2^9 / 60: < 2^12 u; |q|^2 - 1,
/// R(q) - near, the passive route) are sums of at most three products of entries
/// <= 1 carrying those errors: < 2^15 u. near^T m - (near^T m)^T multiplies near's
/// 2^9 u by rows of m (3 entries <= 1000): < 2 x 3 x 1000 x 2^9 u < 2^22 u, plus the
/// product's own roundings (3u x 3000). The largest, < 2^22 u + 2^14 u, is bounded
/// by kTight = 2^23 u = 2.6e-54; a wrong result is off by O(1).
const T kTight = boost::multiprecision::pow(T(2), 23) * (std::numeric_limits<T>::epsilon() / 2);

bool is_nan(const T& x) { return static_cast<bool>((boost::multiprecision::isnan)(x)); }
bool is_inf(const T& x) { return static_cast<bool>((boost::multiprecision::isinf)(x)); }

/// The ways of making a quaternion bad: each component replaced by each non-finite value.
std::vector<Q> bad_quaternions(const Q& base) {
    std::vector<Q> out;
    for (std::size_t i = 0; i < 4; ++i)
        for (const T& bad : kNonFinite) {
            Q q = base;
            component(q, i) = bad;
            out.push_back(q);
        }
    return out;
}
std::vector<V> bad_vectors(const V& base) {
    std::vector<V> out;
    for (int i = 0; i < 3; ++i)
        for (const T& bad : kNonFinite) {
            V v = base;
            (i == 0 ? v.x : i == 1 ? v.y : v.z) = bad;
            out.push_back(v);
        }
    return out;
}
std::vector<M3> bad_matrices(const M3& base) {
    std::vector<M3> out;
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c)
            for (const T& bad : kNonFinite) {
                M3 a = base;
                a.m[r][c] = bad;
                out.push_back(a);
            }
    return out;
}

const Q kGood = {num(1, 2), num(-1, 3), num(3, 4), num(2, 7)};
const V kGoodV = {num(1, 3), T(-2), num(5, 7)};

// =================================================================================
// The zero quaternion.
// =================================================================================

TEST(ReferenceErrors, ZeroQuaternionIsRejected) {
    const Q minus_zero = {-T(0), T(0), -T(0), -T(0)};
    for (const Q& z : {qi(0, 0, 0, 0), minus_zero}) {
        const std::string s = str(z);
        expect_invalid([&] { (void)inverse(z); }, kind::zero_quaternion, "inverse", s);
        expect_invalid([&] { (void)normalize(z); }, kind::zero_quaternion, "normalize", s);
        expect_invalid([&] { (void)canonical(z); }, kind::zero_quaternion, "canonical", s);
        expect_invalid([&] { (void)rotate(z, kGoodV); }, kind::zero_quaternion, "rotate", s);
        expect_invalid([&] { (void)rotate_passive(z, kGoodV); }, kind::zero_quaternion, "rotate_passive", s);
        expect_invalid([&] { (void)to_axis_angle(z); }, kind::zero_quaternion, "to_axis_angle", s);
        expect_invalid([&] { (void)log(z); }, kind::zero_quaternion, "log", s);
        expect_invalid([&] { (void)active_matrix(z); }, kind::zero_quaternion, "active_matrix", s);
        expect_invalid([&] { (void)passive_matrix(z); }, kind::zero_quaternion, "passive_matrix", s);
        expect_invalid([&] { (void)angle_between(z, kGood); }, kind::zero_quaternion, "angle_between", s);
        expect_invalid([&] { (void)angle_between(kGood, z); }, kind::zero_quaternion, "angle_between", s);
        expect_invalid([&] { (void)angle_between(z, z); }, kind::zero_quaternion, "angle_between", s);
        expect_invalid([&] { (void)slerp(z, kGood, num(1, 2)); }, kind::zero_quaternion, "slerp", s);
        expect_invalid([&] { (void)slerp(kGood, z, num(1, 2)); }, kind::zero_quaternion, "slerp", s);
        expect_invalid([&] { (void)same_rotation(z, kGood); }, kind::zero_quaternion, "same_rotation", s);
        expect_invalid([&] { (void)same_rotation(kGood, z); }, kind::zero_quaternion, "same_rotation", s);
        expect_invalid([&] { (void)error_quaternion(product_rule::shuster, kGood, z); }, kind::zero_quaternion, "error_quaternion", s);
        for (const euler_sequence& e : all_euler_sequences()) {
            expect_invalid([&] { (void)to_euler(e, z); }, kind::zero_quaternion, "to_euler", s + " " + name_of(e));
            expect_invalid([&] { (void)at_gimbal_lock(e, z); }, kind::zero_quaternion, "at_gimbal_lock", s);
        }
        expect_invalid([&] { (void)to_rodrigues(z); }, kind::zero_quaternion, "to_rodrigues", s);
        expect_invalid([&] { (void)to_mrp(z); }, kind::zero_quaternion, "to_mrp", s);
    }
}

// CONVENTIONS.md §14: the rotations a parameter set cannot represent.
TEST(ReferenceErrors, ParameterSingularitiesAreRejected) {
    for (const Q& half_turn : {qi(0, 1, 0, 0), qi(0, 0, -3, 4), Q{-T(0), T(1), T(1), T(0)}})
        expect_invalid([&] { (void)to_rodrigues(half_turn); }, kind::parameter_singularity, "to_rodrigues",
                       str(half_turn));
    for (const V& zero : {vi(0, 0, 0), V{-T(0), T(0), -T(0)}})
        expect_invalid([&] { (void)mrp_shadow(zero); }, kind::parameter_singularity, "mrp_shadow", str(zero));
    // g2 . g1 = (1/2, 1, 0) . (1, 1/2, 5) = 1/2 + 1/2 = 1 exactly.
    const V g2 = {num(1, 2), T(1), T(0)}, g1 = {T(1), num(1, 2), T(5)};
    expect_invalid([&] { (void)compose_rodrigues(g2, g1); }, kind::parameter_singularity, "compose_rodrigues",
                   str(g2) + " then " + str(g1));
}

TEST(ReferenceErrors, ZeroAxisIsRejected) {
    for (const V& axis : {vi(0, 0, 0), V{-T(0), T(0), -T(0)}})
        for (const T& angle : {T(0), T(1), -pi<T>(), T(7)})
            expect_invalid([&] { (void)from_axis_angle(axis, angle); }, kind::zero_axis, "from_axis_angle",
                           str(axis) + " angle " + str(angle));
}

// =================================================================================
// NaN and infinity.
// =================================================================================

TEST(ReferenceErrors, NonFiniteQuaternionComponentIsRejected) {
    // On a generic quaternion and on one that is otherwise zero (non-finite
    // must win over zero: a NaN quaternion is not "the zero quaternion").
    std::vector<Q> bad = bad_quaternions(kGood);
    const std::vector<Q> bad0 = bad_quaternions(qi(0, 0, 0, 0));
    bad.insert(bad.end(), bad0.begin(), bad0.end());
    for (const Q& q : bad) {
        const std::string s = str(q);
        expect_invalid([&] { (void)inverse(q); }, kind::non_finite, "inverse", s);
        expect_invalid([&] { (void)normalize(q); }, kind::non_finite, "normalize", s);
        expect_invalid([&] { (void)canonical(q); }, kind::non_finite, "canonical", s);
        expect_invalid([&] { (void)rotate(q, kGoodV); }, kind::non_finite, "rotate", s);
        expect_invalid([&] { (void)rotate_passive(q, kGoodV); }, kind::non_finite, "rotate_passive", s);
        expect_invalid([&] { (void)to_axis_angle(q); }, kind::non_finite, "to_axis_angle", s);
        expect_invalid([&] { (void)log(q); }, kind::non_finite, "log", s);
        expect_invalid([&] { (void)exp(q); }, kind::non_finite, "exp", s);
        expect_invalid([&] { (void)active_matrix(q); }, kind::non_finite, "active_matrix", s);
        expect_invalid([&] { (void)passive_matrix(q); }, kind::non_finite, "passive_matrix", s);
        expect_invalid([&] { (void)angle_between(q, kGood); }, kind::non_finite, "angle_between", s);
        expect_invalid([&] { (void)angle_between(kGood, q); }, kind::non_finite, "angle_between", s);
        expect_invalid([&] { (void)slerp(q, kGood, num(1, 3)); }, kind::non_finite, "slerp", s);
        expect_invalid([&] { (void)slerp(kGood, q, num(1, 3)); }, kind::non_finite, "slerp", s);
        expect_invalid([&] { (void)same_rotation(q, kGood); }, kind::non_finite, "same_rotation", s);
        expect_invalid([&] { (void)error_quaternion(product_rule::shuster, q, kGood); }, kind::non_finite, "error_quaternion", s);
        expect_invalid([&] { (void)error_quaternion(product_rule::shuster, kGood, q); }, kind::non_finite, "error_quaternion", s);
        expect_invalid([&] { (void)propagate(q, kGoodV, num(1, 100)); }, kind::non_finite, "propagate", s);
        for (const euler_sequence& e : all_euler_sequences())
            expect_invalid([&] { (void)to_euler(e, q); }, kind::non_finite, "to_euler", s + " " + name_of(e));
        expect_invalid([&] { (void)to_rodrigues(q); }, kind::non_finite, "to_rodrigues", s);
        expect_invalid([&] { (void)to_mrp(q); }, kind::non_finite, "to_mrp", s);
    }
}

TEST(ReferenceErrors, NonFiniteVectorOrScalarIsRejected) {
    for (const V& v : bad_vectors(kGoodV)) {
        const std::string s = str(v);
        expect_invalid([&] { (void)rotate(kGood, v); }, kind::non_finite, "rotate", s);
        expect_invalid([&] { (void)rotate_passive(kGood, v); }, kind::non_finite, "rotate_passive", s);
        expect_invalid([&] { (void)from_axis_angle(v, T(1)); }, kind::non_finite, "from_axis_angle", s);
        expect_invalid([&] { (void)transition_matrix(v, num(1, 100)); }, kind::non_finite, "transition_matrix", s);
        expect_invalid([&] { (void)propagate(kGood, v, num(1, 100)); }, kind::non_finite, "propagate", s);
        for (const euler_sequence& e : all_euler_sequences())
            expect_invalid([&] { (void)from_euler(e, v); }, kind::non_finite, "from_euler", s + " " + name_of(e));
        expect_invalid([&] { (void)active_matrix_from_euler(all_euler_sequences()[0], v); }, kind::non_finite,
                       "active_matrix_from_euler", s);
        expect_invalid([&] { (void)from_rodrigues(v); }, kind::non_finite, "from_rodrigues", s);
        expect_invalid([&] { (void)compose_rodrigues(v, kGoodV); }, kind::non_finite, "compose_rodrigues", s);
        expect_invalid([&] { (void)compose_rodrigues(kGoodV, v); }, kind::non_finite, "compose_rodrigues", s);
        expect_invalid([&] { (void)rodrigues_rate(v, kGoodV); }, kind::non_finite, "rodrigues_rate", s);
        expect_invalid([&] { (void)rodrigues_rate(kGoodV, v); }, kind::non_finite, "rodrigues_rate", s);
        expect_invalid([&] { (void)from_mrp(v); }, kind::non_finite, "from_mrp", s);
        expect_invalid([&] { (void)mrp_shadow(v); }, kind::non_finite, "mrp_shadow", s);
        expect_invalid([&] { (void)mrp_rate(v, kGoodV); }, kind::non_finite, "mrp_rate", s);
        expect_invalid([&] { (void)mrp_rate(kGoodV, v); }, kind::non_finite, "mrp_rate", s);
    }
    // A non-finite axis with all other components zero is non-finite, not zero_axis.
    for (const V& v : bad_vectors(vi(0, 0, 0)))
        expect_invalid([&] { (void)from_axis_angle(v, T(1)); }, kind::non_finite, "from_axis_angle", str(v));
    for (const T& x : kNonFinite) {
        const std::string s = str(x);
        expect_invalid([&] { (void)from_axis_angle(kGoodV, x); }, kind::non_finite, "from_axis_angle", "angle " + s);
        expect_invalid([&] { (void)from_axis_angle(vi(0, 0, 0), x); }, kind::non_finite, "from_axis_angle",
                       "zero axis, angle " + s);
        expect_invalid([&] { (void)slerp(kGood, qi(1, 0, 0, 0), x); }, kind::non_finite, "slerp", "t " + s);
        expect_invalid([&] { (void)transition_matrix(kGoodV, x); }, kind::non_finite, "transition_matrix", "dt " + s);
        expect_invalid([&] { (void)transition_matrix(vi(0, 0, 0), x); }, kind::non_finite, "transition_matrix",
                       "w = 0, dt " + s);
        expect_invalid([&] { (void)propagate(kGood, kGoodV, x); }, kind::non_finite, "propagate", "dt " + s);
        expect_invalid([&] { (void)propagate(kGood, vi(0, 0, 0), x); }, kind::non_finite, "propagate",
                       "w = 0, dt " + s);
    }
}

TEST(ReferenceErrors, NonFiniteMatrixEntryIsRejected) {
    for (const M3& base : {generic_rotation(), id3()})
        for (const M3& a : bad_matrices(base)) {
            const std::string s = str(a);
            expect_invalid([&] { (void)nearest_rotation(a); }, kind::non_finite, "nearest_rotation", s);
            expect_invalid([&] { (void)shepperd_active(a); }, kind::non_finite, "shepperd_active", s);
            expect_invalid([&] { (void)shepperd_passive(a); }, kind::non_finite, "shepperd_passive", s);
            expect_invalid([&] { (void)quaternion_from_active_matrix(a); }, kind::non_finite,
                           "quaternion_from_active_matrix", s);
            expect_invalid([&] { (void)quaternion_from_passive_matrix(a); }, kind::non_finite,
                           "quaternion_from_passive_matrix", s);
            expect_invalid([&] { (void)euler_from_active_matrix(all_euler_sequences()[5], a); }, kind::non_finite,
                           "euler_from_active_matrix", s);
        }
}

// =================================================================================
// Matrices that have no nearest rotation.
// =================================================================================

TEST(ReferenceErrors, ReflectionIsRejected) {
    const M3 r = generic_rotation();
    M3 reflected_column = r;  // R diag(1, 1, -1)
    for (std::size_t i = 0; i < 3; ++i) reflected_column.m[i][2] = -r.m[i][2];
    M3 swapped_rows = r;  // P R with P a transposition
    swapped_rows.m[0] = r.m[1];
    swapped_rows.m[1] = r.m[0];
    const std::vector<M3> reflections = {
        mi({{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}),   // diag(1, 1, -1)
        mi({{{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}}}), // -I (point reflection)
        mi({{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}}),    // swap x and y
        mi({{{0, 1, 0}, {-1, 0, 0}, {0, 0, -1}}}),  // -(90 degrees about z)
        T(-1) * r,
        reflected_column,
        swapped_rows,
        T(3) * reflected_column,                    // scaled reflection
        mi({{{2, 1, 0}, {1, 2, 0}, {0, 0, -1}}}),   // non-orthogonal, det -3
    };
    for (const M3& a : reflections) {
        ASSERT_LT(determinant(a), T(0)) << str(a);
        const std::string s = str(a);
        expect_invalid([&] { (void)nearest_rotation(a); }, kind::reflection, "nearest_rotation", s);
        expect_invalid([&] { (void)quaternion_from_active_matrix(a); }, kind::reflection,
                       "quaternion_from_active_matrix", s);
        expect_invalid([&] { (void)quaternion_from_passive_matrix(a); }, kind::reflection,
                       "quaternion_from_passive_matrix", s);
    }
}

TEST(ReferenceErrors, SingularMatrixIsRejected) {
    M3 zero_column = generic_rotation();
    for (std::size_t i = 0; i < 3; ++i) zero_column.m[i][1] = T(0);
    const std::vector<M3> singular = {
        mi({{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}}),  // rank 2
        mi({{{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}}),  // projection onto the xy plane, rank 2
        mi({{{1, 2, 3}, {2, 4, 6}, {3, 6, 9}}}),  // rank 1
        mi({{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}}),  // rank 0
        zero_column,                              // a rotation with a column zeroed
    };
    for (const M3& a : singular) {
        ASSERT_EQ(determinant(a), T(0)) << str(a);
        const std::string s = str(a);
        expect_invalid([&] { (void)nearest_rotation(a); }, kind::singular_matrix, "nearest_rotation", s);
        expect_invalid([&] { (void)quaternion_from_active_matrix(a); }, kind::singular_matrix,
                       "quaternion_from_active_matrix", s);
        expect_invalid([&] { (void)quaternion_from_passive_matrix(a); }, kind::singular_matrix,
                       "quaternion_from_passive_matrix", s);
    }
}

// =================================================================================
// Proper but non-orthogonal matrices are accepted.
// =================================================================================

/// Checks that the rotation nearest to m is accepted, orthogonal, the polar
/// factor of m (Q^T m symmetric), and gives a unit quaternion of canonical sign.
Q check_accepted(const M3& m) {
    SCOPED_TRACE(str(m));
    M3 near;
    Q q;
    EXPECT_NO_THROW(near = nearest_rotation(m));
    EXPECT_NO_THROW(q = quaternion_from_active_matrix(m));
    EXPECT_LT(max_abs_diff(transpose(near) * near, id3()), kTight);
    EXPECT_LT(abs_t(determinant(near) - T(1)), kTight);
    const M3 s = transpose(near) * m;
    EXPECT_LT(max_abs_diff(s, transpose(s)), kTight) << "not the polar factor";
    // Unit, canonical sign, and the quaternion of the nearest rotation.
    EXPECT_LT(abs_t(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - T(1)), kTight);
    EXPECT_GE(q.w, T(0));
    EXPECT_LT(max_abs_diff(active_matrix(q), near), kTight);
    // The passive function on the transpose gives the same quaternion.
    Q qp;
    EXPECT_NO_THROW(qp = quaternion_from_passive_matrix(transpose(m)));
    EXPECT_LT(max_abs_diff(qp, q), kTight);
    return q;
}

TEST(ReferenceErrors, ProperNonOrthogonalMatrixIsAccepted) {
    const M3 r = generic_rotation();
    // Scaled rotations: the nearest rotation is the rotation itself.
    for (const T& k : {T(3), num(1, 1000), T(1000)}) {
        const Q q = check_accepted(k * r);
        EXPECT_LT(max_abs_diff(q, kGenericQ), kTight) << "scale " << str(k);
    }
    // A rotation plus a small perturbation: close to the rotation's quaternion.
    M3 perturbation = mi({{{3, -1, 4}, {1, -5, 9}, {2, 6, -5}}});
    const T eps = num(1, 10000);
    const Q q = check_accepted(r + eps * perturbation);
    // ||eps P||_F = 1.41e-3 moves the polar factor by at most 2 ||eps P||_F / (1 +
    // sigma_min(r + eps P)) < 1.41e-3 in Frobenius norm (the perturbation bound of the
    // orthogonal polar factor), i.e. the rotation by at most 1.41e-3 / sqrt2 = 1.0e-3
    // rad, and the canonical unit quaternion by at most half that per component:
    // 5.0e-4, bound 1/2000.
    EXPECT_LT(max_abs_diff(q, kGenericQ), num(1, 2000));
    EXPECT_GT(max_abs_diff(q, kGenericQ), kTight) << "the perturbation was ignored";
    // Clearly non-orthogonal but proper (det = 3 > 0): a shear and a stretch.
    check_accepted(mi({{{2, 1, 0}, {1, 2, 0}, {0, 0, 1}}}));
    check_accepted(mi({{{1, 1, 0}, {0, 1, 0}, {0, 0, 1}}}));
    // diag(2, 1, 1) is nearest to I; diag(-1, -1, 2) (det 2) to the half turn about z.
    EXPECT_LT(max_abs_diff(check_accepted(mi({{{2, 0, 0}, {0, 1, 0}, {0, 0, 1}}})), qi(1, 0, 0, 0)), kTight);
    EXPECT_LT(max_abs_diff(check_accepted(mi({{{-1, 0, 0}, {0, -1, 0}, {0, 0, 2}}})), qi(0, 0, 0, 1)), kTight);
}

// =================================================================================
// Polynomial operations propagate NaN and infinity (no validation).
// =================================================================================

TEST(ReferenceErrors, PolynomialOperationsPropagateNonFinite) {
    // Contract: add, subtract, scale, negate, conjugate, hamilton, shuster,
    // squared_norm and dot4 are plain arithmetic. They never throw; a NaN
    // input component gives NaN in every output component that depends on it.
    const Q a = {kNaN, T(1), T(2), T(3)};
    const Q b = {T(4), T(5), T(6), T(7)};
    Q r;
    EXPECT_NO_THROW(r = add(a, b));
    EXPECT_TRUE(is_nan(r.w));
    EXPECT_EQ(r.x, T(6));
    EXPECT_EQ(r.z, T(10));
    EXPECT_NO_THROW(r = subtract(b, a));
    EXPECT_TRUE(is_nan(r.w));
    EXPECT_EQ(r.y, T(4));
    EXPECT_NO_THROW(r = scale(T(2), a));
    EXPECT_TRUE(is_nan(r.w));
    EXPECT_EQ(r.z, T(6));
    EXPECT_NO_THROW(r = scale(kNaN, b));
    EXPECT_TRUE(is_nan(r.w) && is_nan(r.x) && is_nan(r.y) && is_nan(r.z));
    EXPECT_NO_THROW(r = negate(a));
    EXPECT_TRUE(is_nan(r.w));
    EXPECT_NO_THROW(r = conjugate(a));
    EXPECT_TRUE(is_nan(r.w));
    EXPECT_EQ(r.x, T(-1));
    // Every component of a product involves a0 (a0 b0 and a0 vb): all NaN.
    for (const auto& prod : {std::function<Q(const Q&, const Q&)>([](const Q& p, const Q& q) { return hamilton(p, q); }),
                             std::function<Q(const Q&, const Q&)>([](const Q& p, const Q& q) { return shuster(p, q); })}) {
        EXPECT_NO_THROW(r = prod(a, b));
        EXPECT_TRUE(is_nan(r.w) && is_nan(r.x) && is_nan(r.y) && is_nan(r.z));
        EXPECT_NO_THROW(r = prod(b, a));
        EXPECT_TRUE(is_nan(r.w) && is_nan(r.x) && is_nan(r.y) && is_nan(r.z));
        // NaN in z reaches w (va.vb), x and y (cross product) and z (a0 vb, b0 va).
        EXPECT_NO_THROW(r = prod(Q{T(1), T(2), T(3), kNaN}, b));
        EXPECT_TRUE(is_nan(r.w) && is_nan(r.x) && is_nan(r.y) && is_nan(r.z));
    }
    T s;
    EXPECT_NO_THROW(s = squared_norm(a));
    EXPECT_TRUE(is_nan(s));
    EXPECT_NO_THROW(s = dot4(a, b));
    EXPECT_TRUE(is_nan(s));
    // Infinity propagates as infinity where IEEE arithmetic says so.
    const Q inf_q = {kInf, T(0), T(0), T(0)};
    EXPECT_NO_THROW(r = add(inf_q, b));
    EXPECT_TRUE(is_inf(r.w) && r.w > T(0));
    EXPECT_EQ(r.x, T(5));
    EXPECT_NO_THROW(s = squared_norm(inf_q));
    EXPECT_TRUE(is_inf(s));
    EXPECT_NO_THROW(r = hamilton(inf_q, qi(2, 0, 0, 0)));
    EXPECT_TRUE(is_inf(r.w) && r.w > T(0));
    // inf * 0 is NaN, as in IEEE arithmetic.
    EXPECT_TRUE(is_nan(r.x));
}

}  // namespace

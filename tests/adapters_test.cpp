// The third-party built-in subjects of issue 6 (tools/subjects/: boost-math,
// ceres, kdl, bullet, bullet-float, tf2), each only where it is built
// (QUATREF_SUBJECT_<LIB>): a few cases on which every correct adapter must
// agree with quatref, so that an adapter's LAYOUT mistake (w and x swapped,
// scalar-last read as scalar-first, a transposed matrix, a column-major read,
// squared norm for norm) is caught. They test the adapters, not the
// libraries' accuracy: every input is a unit quaternion or small integers, and
// the answers are O(1) apart from any layout mistake.
//
// "reference-double" runs the same cases as the control (it has every
// operation), which checks the expected values themselves.
//
// Tolerances. U is the unit roundoff of the subject's scalar: 2^-53, or 2^-24
// for bullet-float (whose inputs are rounded to float). "exact" cases involve
// only 0, +-1, +-0.5 and small integers: every product and sum is exactly
// representable, in float too, so the result is bitwise known (tolerance 0).
// The quarter turn about z uses s = 0.70710678118654757 = fl(sqrt(1/2)), so
// |2 s^2 - 1| <= 2 U (float: s rounded once more, still <= 4 U); every output
// entry below is a sum of at most 8 products of numbers of magnitude <= 1,
// each rounded (<= 8 U), plus that input error doubled (<= 8 U): 16 U bounds it.
// The library functions with transcendental steps (axis-angle, rotation
// vectors, exp, slerp, angle_between) add a few ulps of sin/cos/atan2/acos of
// arguments near pi/4, pi/2: 64 U bounds those — still 10^13 (float: 10^5)
// times smaller than any layout mistake.
#include "builtin_adapters.hpp"
#include "library_subject.hpp"
#include "must_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace quatref::vec;
using status = call_result::status;

std::vector<std::string> adapter_subjects() {
    std::vector<std::string> names{"reference-double"};
#ifdef QUATREF_SUBJECT_BOOST_MATH
    names.emplace_back("boost-math");
#endif
#ifdef QUATREF_SUBJECT_CERES
    names.emplace_back("ceres");
#endif
#ifdef QUATREF_SUBJECT_KDL
    names.emplace_back("kdl");
#endif
#ifdef QUATREF_SUBJECT_BULLET
    names.emplace_back("bullet");
    names.emplace_back("bullet-float");
#endif
#ifdef QUATREF_SUBJECT_TF2
    names.emplace_back("tf2");
#endif
    return names;
}

constexpr double kS = std::numbers::sqrt2 / 2;  // cos(pi/4) = sin(pi/4), rounded
constexpr double kPi = std::numbers::pi;

/// An adapter case that compared nothing skips (finish(), naming what the
/// subject lacks), and one that neither compared nor skipped fails
/// (must_check.hpp): no instantiation passes with zero assertions.
class Adapter : public quatref::test::must_check<::testing::TestWithParam<std::string>> {
protected:
    void SetUp() override { s_ = make_builtin_subject(GetParam()); }
    void finish() { must_check::finish(GetParam()); }
    double unit() const { return GetParam() == "bullet-float" ? 0x1p-24 : 0x1p-53; }

    /// Calls op; returns false (the case does not apply) if the subject lacks it.
    bool call(const std::string& op, const values& in, values& out) {
        const call_result r = s_->call(op, in);
        if (r.st == status::unsupported) return lacking(op), false;
        checked();
        EXPECT_EQ(r.st, status::ok) << GetParam() << " " << op << ": " << r.message;
        out = r.outputs;
        return r.st == status::ok;
    }
    /// Expects op(in) == want componentwise within tol (and, with either_sign,
    /// alternatively == -want: a quaternion of a rotation).
    void expect(const std::string& op, const values& in, const values& want, double tol, bool either_sign = false) {
        values got;
        if (!call(op, in, got)) return;
        ASSERT_EQ(got.size(), want.size()) << op;
        auto close = [&](double sign) {
            for (std::size_t i = 0; i < want.size(); ++i) {
                if (got[i].size() != want[i].size()) return false;
                for (std::size_t j = 0; j < want[i].size(); ++j)
                    if (!(std::fabs(got[i][j] - sign * want[i][j]) <= tol)) return false;
            }
            return true;
        };
        const bool ok = close(1) || (either_sign && close(-1));
        std::string shown;
        for (const auto& v : got) {
            shown += "(";
            for (double x : v) shown += std::to_string(x) + " ";
            shown += ") ";
        }
        EXPECT_TRUE(ok) << GetParam() << " " << op << " returned " << shown << "(tolerance " << tol << ")";
    }

    std::unique_ptr<subject> s_;
};

TEST_P(Adapter, ProductOfBasisQuaternionsIsExact) {
    // i j = k, j i = -k, i i = -1, k i = j (Hamilton): exact.
    expect("product", {{0, 1, 0, 0}, {0, 0, 1, 0}}, {{0, 0, 0, 1}}, 0);
    expect("product", {{0, 0, 1, 0}, {0, 1, 0, 0}}, {{0, 0, 0, -1}}, 0);
    expect("product", {{0, 1, 0, 0}, {0, 1, 0, 0}}, {{-1, 0, 0, 0}}, 0);
    expect("product", {{0, 0, 0, 1}, {0, 1, 0, 0}}, {{0, 0, 1, 0}}, 0);
    // (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = -60 + 12i + 30j + 24k: small integers, exact.
    expect("product", {{1, 2, 3, 4}, {5, 6, 7, 8}}, {{-60, 12, 30, 24}}, 0);
    finish();
}

TEST_P(Adapter, AlgebraOnSmallIntegersIsExact) {
    expect("add", {{1, 2, 3, 4}, {5, 6, 7, 8}}, {{6, 8, 10, 12}}, 0);
    expect("subtract", {{1, 2, 3, 4}, {5, 7, 9, 11}}, {{-4, -5, -6, -7}}, 0);
    expect("scale", {{2}, {1, 2, 3, 4}}, {{2, 4, 6, 8}}, 0);
    expect("conjugate", {{1, 2, 3, 4}}, {{1, -2, -3, -4}}, 0);
    // Squared norm 30 (exact); norm sqrt(30) in [4, 8), where an ulp is 8 U: within 4 ulps, 32 U.
    expect("squared_norm", {{1, 2, 3, 4}}, {{30}}, 0);
    expect("norm", {{1, 2, 3, 4}}, {{std::sqrt(30.0)}}, 32 * unit());
    // A unit quaternion with distinct w: its inverse is its conjugate, exact.
    expect("inverse", {{0.5, 0.5, -0.5, 0.5}}, {{0.5, -0.5, 0.5, -0.5}}, 0);
    expect("normalize", {{0, 0, 0, 2}}, {{0, 0, 0, 1}}, 0);
    expect("normalize", {{2, 0, 0, 0}}, {{1, 0, 0, 0}}, 0);
    finish();
}

TEST_P(Adapter, QuarterTurnAboutZTakesXToY) {
    const double tol = 16 * unit();
    const std::vector<double> q{kS, 0, 0, kS};
    expect("rotate", {q, {1, 0, 0}}, {{0, 1, 0}}, tol);
    expect("rotate", {q, {0, 1, 0}}, {{-1, 0, 0}}, tol);
    expect("rotate", {q, {0, 0, 1}}, {{0, 0, 1}}, tol);
    // Row-major m[r][c]: the columns are the images of x, y, z.
    expect("to_matrix", {q}, {{0, -1, 0, 1, 0, 0, 0, 0, 1}}, tol);
    expect("from_matrix", {{0, -1, 0, 1, 0, 0, 0, 0, 1}}, {q}, tol, true);
    finish();
}

TEST_P(Adapter, QuarterTurnAboutXRotatesYToZ) {
    // Another axis, so that an x/z or w/x mix-up cannot pass by symmetry.
    const double tol = 16 * unit();
    const std::vector<double> q{kS, kS, 0, 0};
    expect("rotate", {q, {0, 1, 0}}, {{0, 0, 1}}, tol);
    expect("to_matrix", {q}, {{1, 0, 0, 0, 0, -1, 0, 1, 0}}, tol);
    expect("from_matrix", {{1, 0, 0, 0, 0, -1, 0, 1, 0}}, {q}, tol, true);
    // A half turn about y, exact: (x, y, z) -> (-x, y, -z).
    expect("rotate", {{0, 0, 1, 0}, {1, 2, 3}}, {{-1, 2, -3}}, 0);
    expect("to_matrix", {{0, 0, 1, 0}}, {{-1, 0, 0, 0, 1, 0, 0, 0, -1}}, 0);
    finish();
}

TEST_P(Adapter, AxisAngleAndRotationVectorOfAQuarterTurn) {
    const double tol = 64 * unit();
    const std::vector<double> q{kS, 0, 0, kS};
    expect("from_axis_angle", {{0, 0, 1}, {kPi / 2}}, {q}, tol, true);
    expect("from_axis_angle", {{0, 0, 3}, {kPi / 2}}, {q}, tol, true);  // the axis is normalised
    expect("to_axis_angle", {q}, {{0, 0, 1}, {kPi / 2}}, tol);
    expect("from_rotation_vector", {{0, 0, kPi / 2}}, {q}, tol, true);
    expect("to_rotation_vector", {q}, {{0, 0, kPi / 2}}, tol);
    expect("to_rotation_vector", {{kS, kS, 0, 0}}, {{kPi / 2, 0, 0}}, tol);
    // exp([0, (0, 0, pi/4)]) = [cos(pi/4), (0, 0, sin(pi/4))].
    expect("exp", {{0, 0, 0, kPi / 4}}, {q}, tol);
    finish();
}

TEST_P(Adapter, SlerpHalfwayAndAngleBetween) {
    const double tol = 64 * unit();
    const std::vector<double> one{1, 0, 0, 0}, q{kS, 0, 0, kS};
    expect("slerp", {one, q, {0.5}}, {{std::cos(kPi / 8), 0, 0, std::sin(kPi / 8)}}, tol, true);
    expect("angle_between", {one, q}, {{kPi / 2}}, tol);
    expect("angle_between", {{kS, kS, 0, 0}, {kS, 0, kS, 0}}, {{2 * std::acos(0.5)}}, tol);
    finish();
}

// Euler angles: for every sequence an adapter answers, from_euler of a generic
// triple is the reference's rotation, and the angles to_euler returns make the
// rotation they were asked for (whatever their ranges). A function the audit's
// fingerprint shows to compute another sequence than its documentation names
// is the one exception, listed with its finding.
TEST_P(Adapter, EulerAnglesOfAGenericRotation) {
    auto ref = make_builtin_subject("reference-double");
    const double tol = 64 * unit();
    // to_euler: each returned angle within 64 U of the exact one (as above: a
    // few ulps of atan2/asin of arguments whose condition is about 1 at this
    // rotation, b = 0.5 far from lock); R_i(a + e) = R_i(a) R_i(e), so the three
    // errors turn the rotation by at most their sum, 192 U; the reference's
    // from_euler and product at double add their budgets, 40 u and 8 u
    // (vectors/README.md): 192 U + 48 u, in radians. (The former check,
    // 1 - |back . q| <= 64 U, grew with the square of the angle and accepted
    // angles off by 2.4e-7 rad in double, 5.5e-3 rad in float.)
    const double angle_tol = 192 * unit() + 48 * 0x1p-53;
    const std::vector<double> angles{0.3, 0.5, 0.7};
    int answered = 0;
    for (const auto& op : operations()) {
        const std::string seq = euler_sequence_of(op.name);
        if (seq.empty()) continue;
        if (GetParam().rfind("bullet", 0) == 0 && op.name == "to_euler_intrinsic_yxz") continue;  // bullet-geteuleryp-documented-yxz-computes-zyx
        const values q = ref->call("from_euler_" + seq, {angles}).outputs;
        if (op.name.rfind("from_", 0) == 0) {
            if (s_->call(op.name, {angles}).st == status::unsupported) {
                lacking(op.name);
                continue;
            }
            ++answered;
            expect(op.name, {angles}, q, tol, true);
        } else {
            // to_euler takes q; matrix_to_euler takes q's active matrix.
            const bool from_matrix = op.name.rfind("matrix_", 0) == 0;
            const call_result r = s_->call(op.name, from_matrix ? ref->call("to_matrix", q).outputs : q);
            if (r.st == status::unsupported) {
                lacking(op.name);
                continue;
            }
            ++answered, checked();
            ASSERT_EQ(r.st, status::ok) << op.name;
            // The angle of the rotation between what the angles make and q:
            // 2 atan2(|vec(conj(back) q)|, |scalar|) (the double cover folded).
            const values back = ref->call("from_euler_" + seq, r.outputs).outputs;
            const values d = ref->call("product", {ref->call("conjugate", back).outputs[0], q[0]}).outputs;
            const double angle = 2 * std::atan2(std::hypot(d[0][1], d[0][2], d[0][3]), std::fabs(d[0][0]));
            EXPECT_LE(angle, angle_tol) << GetParam() << " " << op.name;
        }
    }
    if (GetParam() == "reference-double") {
        EXPECT_EQ(answered, 72);  // from_euler, to_euler and matrix_to_euler, 24 sequences each
    }
    finish();
}

INSTANTIATE_TEST_SUITE_P(Subjects, Adapter, ::testing::ValuesIn(adapter_subjects()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });

// library_subject.hpp: a sequence the adapter's predicate rejects is answered
// unsupported and the adapter's function is never called; without a
// predicate every sequence is passed on.
struct partial_euler {
    static constexpr const char* name = "partial";
    static std::string version() { return "1"; }
    static convention_spec convention() { return {}; }
    static inline int calls = 0;
    static bool supports_to_euler(const std::string& seq) { return seq == "intrinsic_zyx"; }
    static vec3_d to_euler(const std::string&, const quat_d&) { return ++calls, vec3_d{1, 2, 3}; }
    static quat_d from_euler(const std::string&, const vec3_d&) { return ++calls, quat_d{1, 0, 0, 0}; }
};

TEST(LibrarySubject, SequencesThePredicateRejectsAreUnsupported) {
    auto s = make_library_subject<partial_euler>();
    partial_euler::calls = 0;
    EXPECT_EQ(s->call("to_euler_intrinsic_xyz", {{1, 0, 0, 0}}).st, status::unsupported);
    EXPECT_EQ(s->call("to_euler_extrinsic_zyx", {{1, 0, 0, 0}}).st, status::unsupported);
    EXPECT_EQ(partial_euler::calls, 0);
    const call_result r = s->call("to_euler_intrinsic_zyx", {{1, 0, 0, 0}});
    ASSERT_EQ(r.st, status::ok);
    EXPECT_EQ(r.outputs[0], (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(s->call("from_euler_extrinsic_xyx", {{0, 0, 0}}).st, status::ok);  // no from predicate: all 24
    EXPECT_EQ(partial_euler::calls, 2);
    EXPECT_EQ(s->call("product", {{1, 0, 0, 0}, {1, 0, 0, 0}}).st, status::unsupported);  // not in the adapter at all
}

TEST(LibrarySubject, SequenceNamesTakenApart) {
    const euler_axes e = parse_euler_axes("extrinsic_zyx");
    EXPECT_FALSE(e.intrinsic);
    EXPECT_EQ(e.i, 2);
    EXPECT_EQ(e.j, 1);
    EXPECT_EQ(e.k, 0);
    EXPECT_TRUE(parse_euler_axes("intrinsic_xyx").intrinsic);
}

#ifdef QUATREF_SUBJECT_EIGEN
TEST(LibrarySubject, EigenHasTheTwelveIntrinsicSequencesOnly) {
    auto s = make_builtin_subject("eigen");
    int intrinsic = 0, extrinsic = 0;
    for (const auto& op : operations())
        if (op.name.rfind("to_euler_", 0) == 0 && s->call(op.name, {{1, 0, 0, 0}}).st != status::unsupported)
            (op.name.find("intrinsic") != std::string::npos ? intrinsic : extrinsic)++;
    EXPECT_EQ(intrinsic, 12);
    EXPECT_EQ(extrinsic, 0);
}
#endif

}  // namespace

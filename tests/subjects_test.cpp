// The built-in subjects of `quatref check` (tools/subjects): "reference-double"
// (the reference at T = double) and "naive" (textbook formulas).
//
//  * Both: the registry, dispatch through static_subject (status ok / error /
//    unsupported), and a few values that can be verified by hand.
//  * Each: what it actually does on the inputs where the naive formulas break
//    (the list at the top of tools/subjects/naive.cpp). The naive subject must
//    really break there — otherwise the golden vectors for those cases would
//    prove nothing — and reference-double must not, except where the
//    reference's own formulas are unscaled (norm overflow/underflow), which is
//    asserted as what it is.
//
// Tolerances. u = 2^-53 (unit roundoff of double); ulp(x) for x in [0.5, 1) is
// u, in [1, 2) it is 2u. Every tolerance is derived next to its test; "exact"
// means every operation involved has an exactly representable result (small
// integers, halving, products with 0 and +-1), so the result is bitwise known.
#include "builtin_adapters.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace quatref::vec;
using status = call_result::status;

constexpr double u = 0x1p-53;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Distance in units in the last place: the number of doubles between a and b
/// (0 when equal, 1 for neighbours; +0 and -0 are 0 apart).
std::uint64_t ulp_distance(double a, double b) {
    auto key = [](double x) {
        const auto i = std::bit_cast<std::int64_t>(x);
        return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;  // monotone in x
    };
    const std::int64_t ka = key(a), kb = key(b);
    return ka > kb ? static_cast<std::uint64_t>(ka) - static_cast<std::uint64_t>(kb)
                   : static_cast<std::uint64_t>(kb) - static_cast<std::uint64_t>(ka);
}

bool all_nan(const std::vector<double>& v, std::size_t from = 0) {
    for (std::size_t i = from; i < v.size(); ++i)
        if (!std::isnan(v[i])) return false;
    return true;
}

/// Calls s and requires status ok; returns the outputs.
values ok(subject& s, const std::string& op, const values& in) {
    const call_result r = s.call(op, in);
    EXPECT_EQ(r.st, status::ok) << s.name() << " " << op << ": " << r.message;
    if (r.st != status::ok) return values(operation(op).outputs.size());
    EXPECT_EQ(r.outputs.size(), operation(op).outputs.size()) << s.name() << " " << op;
    return r.outputs;
}

/// Rotation angle in [0, 2pi) of a unit quaternion (w, 0, 0, z), z >= 0: 2 atan2(z, w).
double angle_about_z(const std::vector<double>& q) { return 2 * std::atan2(q[3], q[0]); }

// ---- the registry ------------------------------------------------------------

TEST(BuiltinSubjects, RegistryNamesAndMetadata) {
    std::vector<std::string> expected = {"reference-double", "reference-float", "naive", "fast", "fast-accurate", "fast-batch"};
#ifdef QUATREF_SUBJECT_EIGEN
    expected.push_back("eigen");  // built where Eigen 3.4 was found
#endif
#ifdef QUATREF_SUBJECT_GLM
    expected.push_back("glm");  // built where glm was found
    expected.push_back("glm-float");
#endif
    // The audit's in-process adapters, each where its library was found; the
    // (x, y, z, w) APIs declare scalar-last storage.
    std::vector<std::string> scalar_last;
#ifdef QUATREF_SUBJECT_BOOST_MATH
    expected.push_back("boost-math");
#endif
#ifdef QUATREF_SUBJECT_CERES
    expected.push_back("ceres");
#endif
#ifdef QUATREF_SUBJECT_KDL
    expected.push_back("kdl"), scalar_last.push_back("kdl");
#endif
#ifdef QUATREF_SUBJECT_BULLET
    expected.push_back("bullet"), scalar_last.push_back("bullet");
    expected.push_back("bullet-float"), scalar_last.push_back("bullet-float");
#endif
#ifdef QUATREF_SUBJECT_TF2
    expected.push_back("tf2"), scalar_last.push_back("tf2");
#endif
    EXPECT_EQ(builtin_subject_names(), expected);
    for (const auto& n : builtin_subject_names()) {
        const auto s = make_builtin_subject(n);
        ASSERT_NE(s, nullptr);
        EXPECT_EQ(s->name(), n);
        const bool last = std::find(scalar_last.begin(), scalar_last.end(), n) != scalar_last.end();
        // Bullet's default build computes in float: it declares (and is judged by) binary32.
        const std::string precision = n == "bullet-float" || n == "glm-float" || n == "reference-float" ? "binary32" : "binary64";
        EXPECT_EQ(s->convention(), (convention_spec{"hamilton", last ? "scalar_last" : "scalar_first", "active", precision})) << n;
    }
    EXPECT_EQ(make_builtin_subject("reference-double")->version(), "quatref reference at double");
    EXPECT_EQ(make_builtin_subject("reference-float")->version(), "quatref reference at float");
    EXPECT_EQ(make_builtin_subject("naive")->version(), "textbook formulas");
}

TEST(BuiltinSubjects, UnknownNameThrowsAndNamesTheKnownOnes) {
    try {
        (void)make_builtin_subject("no-such-library");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("no-such-library"), std::string::npos) << m;
        EXPECT_NE(m.find("reference-double"), std::string::npos) << m;
        EXPECT_NE(m.find("naive"), std::string::npos) << m;
    }
}

/// An adapter that implements one operation only: the others are "unsupported".
struct product_only_adapter {
    static constexpr const char* name = "product-only";
    static std::string version() { return "0"; }
    static convention_spec convention() { return {}; }
    static quat_d product(const quat_d& a, const quat_d&) { return a; }
};

TEST(BuiltinSubjects, LeftOutOperationIsUnsupported) {
    const auto s = make_static_subject<product_only_adapter>();
    EXPECT_EQ(s->call("product", {{1, 0, 0, 0}, {1, 0, 0, 0}}).st, status::ok);
    const call_result r = s->call("normalize", {{1, 0, 0, 0}});
    EXPECT_EQ(r.st, status::unsupported);
    EXPECT_TRUE(r.outputs.empty());
}

// ---- both subjects: hand-verifiable values -------------------------------------

template <class A>
class BothSubjects : public ::testing::Test {
protected:
    std::unique_ptr<subject> s = make_builtin_subject(A::name);
};
struct adapter_names {
    template <class A>
    static std::string GetName(int) {
        return std::is_same_v<A, naive_adapter> ? "naive" : "reference_double";
    }
};
using Adapters = ::testing::Types<reference_double_adapter, naive_adapter>;
TYPED_TEST_SUITE(BothSubjects, Adapters, adapter_names);

TYPED_TEST(BothSubjects, EveryCatalogueOperationIsImplemented) {
    // Well-conditioned inputs of the right shapes: no operation may answer
    // "unsupported", and none should refuse them.
    for (const auto& op : operations()) {
        values in;
        for (const auto& [name, k] : op.inputs) {
            if (k == kind::quat) in.push_back({0.5, 0.5, -0.5, 0.5});
            else if (k == kind::vec3) in.push_back({0.25, 0.5, 1});
            else if (k == kind::mat3) in.push_back({0, -1, 0, 1, 0, 0, 0, 0, 1});
            else in.push_back({0.5});
        }
        const call_result r = this->s->call(op.name, in);
        EXPECT_EQ(r.st, status::ok) << op.name << ": " << r.message;
        ASSERT_EQ(r.outputs.size(), op.outputs.size()) << op.name;
        for (std::size_t i = 0; i < op.outputs.size(); ++i)
            EXPECT_EQ(r.outputs[i].size(), size_of(op.outputs[i].second)) << op.name;
    }
}

TYPED_TEST(BothSubjects, UnknownOperationIsUnsupported) {
    const call_result r = this->s->call("frobnicate", {{1, 0, 0, 0}});
    EXPECT_EQ(r.st, status::unsupported);
    EXPECT_TRUE(r.outputs.empty());
}

TYPED_TEST(BothSubjects, LinearOperationsAreExact) {
    // Exact: sums, differences and products of small dyadic numbers.
    subject& s = *this->s;
    EXPECT_EQ(ok(s, "add", {{1, 2, 3, 4}, {0.5, -2, 1, 0}})[0], (std::vector<double>{1.5, 0, 4, 4}));
    EXPECT_EQ(ok(s, "subtract", {{1, 2, 3, 4}, {0.5, -2, 1, 0}})[0], (std::vector<double>{0.5, 4, 2, 4}));
    EXPECT_EQ(ok(s, "scale", {{-2}, {1, 2, 3, 4}})[0], (std::vector<double>{-2, -4, -6, -8}));
    EXPECT_EQ(ok(s, "conjugate", {{1, 2, 3, 4}})[0], (std::vector<double>{1, -2, -3, -4}));
    EXPECT_EQ(ok(s, "squared_norm", {{1, 2, 3, 4}})[0][0], 30);
    EXPECT_EQ(ok(s, "norm", {{1, 2, 2, 4}})[0][0], 5);  // sqrt(25) is exact
}

TYPED_TEST(BothSubjects, ProductOfUnitsIsHamilton) {
    // eq. 2: ij = k, jk = i, ki = j, i^2 = -1. Exact: every term is 0 or +-1.
    subject& s = *this->s;
    const std::vector<double> one{1, 0, 0, 0}, i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
    EXPECT_EQ(ok(s, "product", {i, j})[0], k);
    EXPECT_EQ(ok(s, "product", {j, k})[0], i);
    EXPECT_EQ(ok(s, "product", {k, i})[0], j);
    EXPECT_EQ(ok(s, "product", {j, i})[0], (std::vector<double>{0, 0, 0, -1}));
    EXPECT_EQ(ok(s, "product", {i, i})[0], (std::vector<double>{-1, 0, 0, 0}));
    EXPECT_EQ(ok(s, "product", {one, k})[0], k);
    // A general case, multiplied out by hand:
    // (1,2,3,4)(5,6,7,8) = (5-12-21-32, 6+10+24-28, 7-16+15+32, 8+14-18+20).
    EXPECT_EQ(ok(s, "product", {{1, 2, 3, 4}, {5, 6, 7, 8}})[0], (std::vector<double>{-60, 12, 30, 24}));
}

TYPED_TEST(BothSubjects, NormalizeIsCorrectlyRounded) {
    // |(0,3,0,4)|^2 = 25 and sqrt(25) = 5 are exact, so each component is one
    // correctly rounded division 3/5, 4/5 (both subjects divide by |q|): within
    // 0.5 ulp of 0.6 and 0.8, i.e. equal to the nearest doubles 0.6 and 0.8.
    const auto q = ok(*this->s, "normalize", {{0, 3, 0, 4}})[0];
    EXPECT_EQ(q[0], 0);
    EXPECT_EQ(ulp_distance(q[1], 0.6), 0u) << q[1];
    EXPECT_EQ(q[2], 0);
    EXPECT_EQ(ulp_distance(q[3], 0.8), 0u) << q[3];
}

TYPED_TEST(BothSubjects, InverseOfADyadicQuaternionIsExact) {
    // (1,1,1,1)^-1 = (1,-1,-1,-1)/4: |q|^2 = 4 and the divisions by 4 are exact.
    EXPECT_EQ(ok(*this->s, "inverse", {{1, 1, 1, 1}})[0], (std::vector<double>{0.25, -0.25, -0.25, -0.25}));
}

TYPED_TEST(BothSubjects, QuarterTurnAboutZMapsXToY) {
    // q = (s, 0, 0, s), s = fl(sqrt(1/2)) = (1 + e0)/sqrt(2), |e0| <= u.
    // fl(s*s) = 1/2 + eta with |eta| <= (1/2)(2u + u) + O(u^2) = 1.5u.
    // naive R00 = 1 - 2 fl(s^2) and R10 = 2 fl(s^2) (every other operation exact,
    // the subtraction by Sterbenz): off by 2|eta| <= 3u. The reference divides
    // (w^2 - z^2 = 0 exactly, 2 w z = 2 fl(s^2)) by |q|^2 = 2 fl(s^2): R00 = 0,
    // R10 = 1 up to the two roundings of 1/|q|^2 and the product, <= 2u + O(u^2).
    // rotate: naive q [0,x] q* gives (0, 2 fl(s^2), 0) exactly as R10 (<= 3u);
    // the reference's q [0,x] q^-1 has one more rounding per term (<= 3u + O(u^2)).
    // Tolerance 3u on every component, R x = first column of R (the O(u^2) cannot
    // count: every value compared is a sum or difference of doubles near 1/2 or 1,
    // on a grid of u/4).
    const double s = std::sqrt(0.5), tol = 3 * u;
    const auto m = ok(*this->s, "to_matrix", {{s, 0, 0, s}})[0];
    EXPECT_NEAR(m[0], 0, tol);  // R00
    EXPECT_NEAR(m[3], 1, tol);  // R10
    EXPECT_NEAR(m[6], 0, tol);  // R20
    EXPECT_NEAR(m[8], 1, tol);  // R22: z stays
    const auto v = ok(*this->s, "rotate", {{s, 0, 0, s}, {1, 0, 0}})[0];
    EXPECT_NEAR(v[0], 0, tol);
    EXPECT_NEAR(v[1], 1, tol);
    EXPECT_NEAR(v[2], 0, tol);
}

TYPED_TEST(BothSubjects, FromMatrixOfIdentityIsIdentity) {
    // Exact: trace 3, sqrt(1 + 3) / 2 = 1, the off-diagonal differences are 0
    // (the reference: I is exactly orthogonal, no polar iteration; Shepperd's
    // pivot is q0 with the same exact arithmetic).
    EXPECT_EQ(ok(*this->s, "from_matrix", {{1, 0, 0, 0, 1, 0, 0, 0, 1}})[0], (std::vector<double>{1, 0, 0, 0}));
}

TYPED_TEST(BothSubjects, ErrorQuaternionIsTheHamiltonReadingOfEq23) {
    // Hamilton convention: dq = q (.) qd^-1. For q = i, qd = j: i (.) (-j) = -k
    // (the Shuster reading qd^-1 (.) q would be +k). Exact: unit basis elements.
    EXPECT_EQ(ok(*this->s, "error_quaternion", {{0, 1, 0, 0}, {0, 0, 1, 0}})[0],
              (std::vector<double>{0, 0, 0, -1}));
    // dq(q, q) = 1 for a unit dyadic q: exact ((1,1,1,1)/2 has |q|^2 = 1 exactly).
    EXPECT_EQ(ok(*this->s, "error_quaternion", {{0.5, 0.5, 0.5, 0.5}, {0.5, 0.5, 0.5, 0.5}})[0],
              (std::vector<double>{1, 0, 0, 0}));
}

TYPED_TEST(BothSubjects, DerivativeIsHalfQTimesRate) {
    // q' = 1/2 q (.) [0, w]; q = 1, w = (2, 4, 6): (0, 1, 2, 3). Exact.
    EXPECT_EQ(ok(*this->s, "derivative", {{1, 0, 0, 0}, {2, 4, 6}})[0], (std::vector<double>{0, 1, 2, 3}));
}

TYPED_TEST(BothSubjects, NormOverflowsAndUnderflowsInBoth) {
    // Neither subject rescales: |q|^2 = 1e400 overflows to inf, so norm is inf
    // (the true 1e200 is representable) and q/inf = 0; |q|^2 = 1e-400 underflows
    // to 0, so norm is 0 and normalize divides by 0 (1e-200/0 = inf, 0/0 = NaN).
    // The reference is written for MPFR, whose exponent range never overflows
    // here; at double it inherits the unscaled sum of squares, and its zero check
    // (exact q == 0) does not catch a quaternion whose squares underflow. So this
    // is what reference-double does, not what a robust double library must do.
    subject& s = *this->s;
    EXPECT_EQ(ok(s, "norm", {{1e200, 0, 0, 0}})[0][0], kInf);
    EXPECT_EQ(ok(s, "norm", {{1e-200, 0, 0, 0}})[0][0], 0);
    EXPECT_EQ(ok(s, "normalize", {{1e200, 0, 0, 0}})[0], (std::vector<double>{0, 0, 0, 0}));
    const auto tiny = ok(s, "normalize", {{1e-200, 0, 0, 0}})[0];
    EXPECT_EQ(tiny[0], kInf);
    EXPECT_TRUE(all_nan(tiny, 1));
}

// ---- reference-double: refuses invalid input, exact at the degenerate points --------

class ReferenceDouble : public ::testing::Test {
protected:
    std::unique_ptr<subject> s = make_builtin_subject("reference-double");
};

TEST_F(ReferenceDouble, ZeroQuaternionIsAnError) {
    const values zero{{0, 0, 0, 0}};
    for (const char* op : {"inverse", "normalize", "to_matrix", "to_axis_angle", "log"}) {
        const call_result r = s->call(op, zero);
        EXPECT_EQ(r.st, status::error) << op;
        EXPECT_NE(r.message.find("zero"), std::string::npos) << op << ": " << r.message;
    }
    const call_result r = s->call("error_quaternion", {{1, 0, 0, 0}, {0, 0, 0, 0}});
    EXPECT_EQ(r.st, status::error);
    EXPECT_NE(r.message.find("error_quaternion"), std::string::npos) << r.message;
    EXPECT_EQ(s->call("from_axis_angle", {{0, 0, 0}, {1}}).st, status::error);  // zero axis
}

TEST_F(ReferenceDouble, NonFiniteInputIsAnError) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(s->call("normalize", {{nan, 0, 0, 0}}).st, status::error);
    EXPECT_EQ(s->call("error_quaternion", {{kInf, 0, 0, 0}, {1, 0, 0, 0}}).st, status::error);
    EXPECT_EQ(s->call("from_matrix", {{nan, 0, 0, 0, 1, 0, 0, 0, 1}}).st, status::error);
    // Polynomial operations have no domain: they propagate (CONVENTIONS.md 12).
    EXPECT_EQ(s->call("product", {{nan, 0, 0, 0}, {1, 0, 0, 0}}).st, status::ok);
}

TEST_F(ReferenceDouble, FromMatrixOfAHalfTurnUsesAPivot) {
    // diag(1,-1,-1) is the half turn about x. Shepperd's pivot is q1:
    // 4 q1^2 = 1 - tr + 2 R00 = 4, q1 = 1, the rest 0/4. Exact: (0, 1, 0, 0).
    EXPECT_EQ(ok(*s, "from_matrix", {{1, 0, 0, 0, -1, 0, 0, 0, -1}})[0], (std::vector<double>{0, 1, 0, 0}));
}

TEST_F(ReferenceDouble, DegeneratePointsGiveTheirLimits) {
    // Each is an explicit branch in the reference, exact.
    EXPECT_EQ(ok(*s, "propagate", {{1, 0, 0, 0}, {0, 0, 0}, {0.1}})[0], (std::vector<double>{1, 0, 0, 0}));
    EXPECT_EQ(ok(*s, "exp", {{0, 0, 0, 0}})[0], (std::vector<double>{1, 0, 0, 0}));
    EXPECT_EQ(ok(*s, "log", {{1, 0, 0, 0}})[0], (std::vector<double>{0, 0, 0, 0}));
    EXPECT_EQ(ok(*s, "from_rotation_vector", {{0, 0, 0}})[0], (std::vector<double>{1, 0, 0, 0}));
    EXPECT_EQ(ok(*s, "to_rotation_vector", {{1, 0, 0, 0}})[0], (std::vector<double>{0, 0, 0}));
    const auto aa = ok(*s, "to_axis_angle", {{2, 0, 0, 0}});  // non-unit identity: angle 0, axis (1,0,0)
    EXPECT_EQ(aa[0], (std::vector<double>{1, 0, 0}));
    EXPECT_EQ(aa[1][0], 0);
}

// ---- naive: breaks where naive.cpp says it does --------------------------------------
//
// Every check below is paired with what reference-double returns for the same input.

class Naive : public ::testing::Test {
protected:
    std::unique_ptr<subject> s = make_builtin_subject("naive");
    std::unique_ptr<subject> ref = make_builtin_subject("reference-double");
};

TEST_F(Naive, InverseOfZeroIsNaNNotAnError) {
    // conj(0) / |0|^2 = 0/0 per component; the reference refuses (status error).
    const auto q = ok(*s, "inverse", {{0, 0, 0, 0}})[0];
    EXPECT_TRUE(all_nan(q));
    EXPECT_TRUE(all_nan(ok(*s, "normalize", {{0, 0, 0, 0}})[0]));
    EXPECT_EQ(ref->call("inverse", {{0, 0, 0, 0}}).st, status::error);
}

TEST_F(Naive, ZeroDesiredQuaternionGivesZeroErrorQuaternion) {
    EXPECT_EQ(ok(*s, "error_quaternion", {{1, 0, 0, 0}, {0, 0, 0, 0}})[0], (std::vector<double>{0, 0, 0, 0}));
}

TEST_F(Naive, NormOfHugeQuaternionIsInf) {
    // 1e200^2 overflows: inf although |q| = 1e200 is representable. (reference-double
    // does the same: BothSubjects.NormOverflowsAndUnderflowsInBoth.)
    EXPECT_EQ(ok(*s, "norm", {{1e200, 0, 0, 0}})[0][0], kInf);
    EXPECT_EQ(ok(*s, "inverse", {{1e200, 0, 0, 0}})[0], (std::vector<double>{0, -0.0, -0.0, -0.0}));
}

TEST_F(Naive, FromMatrixOfAHalfTurnIsNaN) {
    // diag(1,-1,-1): 1 + tr = 0, w = 0, and the off-diagonal differences are 0:
    // x, y, z = 0 / (4 * 0) = NaN. The reference pivots: (0, 1, 0, 0), exactly.
    const auto q = ok(*s, "from_matrix", {{1, 0, 0, 0, -1, 0, 0, 0, -1}})[0];
    EXPECT_EQ(q[0], 0);
    EXPECT_TRUE(all_nan(q, 1)) << q[1] << " " << q[2] << " " << q[3];
    // Rounding pushes tr slightly below -1: sqrt of a negative, NaN everywhere.
    // The half turn about (1,1,0)/sqrt(2) has R = [[0,1,0],[1,0,0],[0,0,-1]]
    // exactly; perturb R22 by one ulp towards -inf (tr = -1 - 2u).
    const auto p = ok(*s, "from_matrix", {{0, 1, 0, 1, 0, 0, 0, 0, std::nextafter(-1.0, -2.0)}})[0];
    EXPECT_TRUE(all_nan(p));
    EXPECT_EQ(ref->call("from_matrix", {{0, 1, 0, 1, 0, 0, 0, 0, std::nextafter(-1.0, -2.0)}}).st, status::ok);
}

TEST_F(Naive, NonUnitInputsAreNotNormalised) {
    // Exact in both subjects (powers of 2 and small integers).
    // rotate: q [0,v] q* with q = 2: scales by |q|^2 = 4; the reference: (1, 0, 0).
    EXPECT_EQ(ok(*s, "rotate", {{2, 0, 0, 0}, {1, 0, 0}})[0], (std::vector<double>{4, 0, 0}));
    EXPECT_EQ(ok(*ref, "rotate", {{2, 0, 0, 0}, {1, 0, 0}})[0], (std::vector<double>{1, 0, 0}));
    // to_matrix of q = 2k (the half turn about z): unit-only form gives diag(-7,-7,1);
    // the reference divides by |q|^2: diag(-1,-1,1).
    const auto m = ok(*s, "to_matrix", {{0, 0, 0, 2}})[0];
    EXPECT_EQ(m[0], -7);
    EXPECT_EQ(m[4], -7);
    EXPECT_EQ(m[8], 1);
    EXPECT_EQ(ok(*ref, "to_matrix", {{0, 0, 0, 2}})[0], (std::vector<double>{-1, 0, 0, 0, -1, 0, 0, 0, 1}));
    // error_quaternion with qd = 2: q conj(qd) = 2 instead of q qd^-1 = 1/2.
    EXPECT_EQ(ok(*s, "error_quaternion", {{1, 0, 0, 0}, {2, 0, 0, 0}})[0], (std::vector<double>{2, 0, 0, 0}));
    EXPECT_EQ(ok(*ref, "error_quaternion", {{1, 0, 0, 0}, {2, 0, 0, 0}})[0], (std::vector<double>{0.5, 0, 0, 0}));
    // from_axis_angle with axis (2,0,0), angle pi: x = sin(fl(pi)/2) * 2. sin(fl(pi)/2)
    // = cos((pi - fl(pi))/2) = 1 - 1.9e-33, which rounds to 1: x = 2 (naive), 1 (reference).
    EXPECT_EQ(ok(*s, "from_axis_angle", {{2, 0, 0}, {std::numbers::pi}})[0][1], 2);
    EXPECT_EQ(ok(*ref, "from_axis_angle", {{2, 0, 0}, {std::numbers::pi}})[0][1], 1);
    // to_axis_angle of the non-unit identity (2,0,0,0): acos(2) = NaN.
    EXPECT_TRUE(std::isnan(ok(*s, "to_axis_angle", {{2, 0, 0, 0}})[1][0]));
}

TEST_F(Naive, ZeroInputsAreNotRefused) {
    // Where the reference reports an error, naive returns a finite answer. Exact.
    const values zero_axis{{0, 0, 0}, {1}};
    EXPECT_EQ(ok(*s, "from_axis_angle", zero_axis)[0][1], 0);  // [cos(1/2), 0, 0, 0]
    EXPECT_EQ(ref->call("from_axis_angle", zero_axis).st, status::error);
    EXPECT_EQ(ok(*s, "rotate", {{0, 0, 0, 0}, {1, 2, 3}})[0], (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(ref->call("rotate", {{0, 0, 0, 0}, {1, 2, 3}}).st, status::error);
    EXPECT_EQ(ok(*s, "to_matrix", {{0, 0, 0, 0}})[0], (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    EXPECT_EQ(ref->call("to_matrix", {{0, 0, 0, 0}}).st, status::error);
}

TEST_F(Naive, ZeroOverZeroAtTheIdentity) {
    // sin(x)/x-type quotients evaluated at x = 0: NaN. The reference returns the
    // limits exactly (ReferenceDouble.DegeneratePointsGiveTheirLimits).
    EXPECT_TRUE(all_nan(ok(*s, "propagate", {{1, 0, 0, 0}, {0, 0, 0}, {0.1}})[0]));
    const auto e = ok(*s, "exp", {{0, 0, 0, 0}})[0];
    EXPECT_EQ(e[0], 1);
    EXPECT_TRUE(all_nan(e, 1));
    EXPECT_TRUE(all_nan(ok(*s, "log", {{1, 0, 0, 0}})[0], 1));
    EXPECT_TRUE(all_nan(ok(*s, "log", {{-1, 0, 0, 0}})[0], 1));  // pi/0 * 0
    EXPECT_TRUE(all_nan(ok(*s, "from_rotation_vector", {{0, 0, 0}})[0], 1));
    EXPECT_TRUE(all_nan(ok(*s, "to_rotation_vector", {{1, 0, 0, 0}})[0]));
    EXPECT_TRUE(all_nan(ok(*s, "to_rotation_vector", {{2, 0, 0, 0}})[0]));  // acos(2), sqrt(-3)
}

TEST_F(Naive, AcosLosesSmallAngles) {
    // q = (1, 5e-11, 0, 0): the rotation by 2 atan2(5e-11, 1) = 1e-10 (to
    // relative 1e-21) about x; |q|^2 = 1 + 2.5e-21 rounds to 1, so q is unit in
    // double. Naive: acos(w) = acos(1) = 0, angle 0. Reference: 2 atan2(|v|, w),
    // atan2 within 1 ulp (glibc) of atan(x) = x (1 - 8e-22), x = fl(5e-11) = |v|
    // (the square root of a rounded square is exact; normalising by |q| = 1 and the
    // product with the identity are exact), doubling exact: within 1 ulp (and
    // 2e-5 ulp) of 2x = fl(1e-10), a double: at most 1 ulp apart.
    const std::vector<double> q{1, 5e-11, 0, 0}, one{1, 0, 0, 0};
    EXPECT_EQ(ok(*s, "to_axis_angle", {q})[1][0], 0);
    EXPECT_LE(ulp_distance(ok(*ref, "to_axis_angle", {q})[1][0], 1e-10), 1u);
    EXPECT_EQ(ok(*s, "angle_between", {one, q})[0][0], 0);
    EXPECT_LE(ulp_distance(ok(*ref, "angle_between", {one, q})[0][0], 1e-10), 1u);
}

TEST_F(Naive, SlerpAboveTheCutoffIsNlerp) {
    // b = rotation by theta = 2 atan2(sin .03, cos .03) ~ 0.06 about z; a = 1;
    // dot = cos(.03) = 0.99955 > 0.9995, so naive takes normalised lerp, whose
    // angle at t is 2 atan2(t sin h, 1 - t + t cos h), h = theta/2. At t = 1/4
    // that is 8.4379746289498e-7 rad short of t theta (evaluated at 300 bits on
    // these doubles b). The double evaluation here: want's atan2 within 1 ulp of
    // 0.03 (u/32), times 1/2; the lerp's w = 1 + t (c - 1) one rounding (c - 1
    // exact, t a power of two), the normalisation two divisions (their common
    // factor does not turn the pair), so the pair (w, z) is off by relative 2.5u,
    // which turns atan2 by |sin cos| 2.5u <= 0.019u, and atan2's 1 ulp of 0.0075
    // (u/128): doubled 0.054u; in all < 0.07u = 8e-18.
    // Reference: on these small angles its errors are relative ones of angles
    // <= 0.03 or turns of pairs by |sin cos| <= 0.03 times their relative errors:
    // b's normalisation (the common factor cancels; two divisions u) and atan2 of
    // the half angle 0.09u, the quotient and product 0.06u, times t = 1/4 exact:
    // 0.04u; exp's cos (u) and sin, quotient, product (4u) turn the pair by
    // 0.0075 x 6u = 0.045u; the final product by 1 and angle_about_z's atan2
    // (u/128): 0.09u doubled = 0.18u, and want's 0.016u: < 0.2u.
    const std::vector<double> a{1, 0, 0, 0}, b{std::cos(0.03), 0, 0, std::sin(0.03)};
    const double want = 0.25 * angle_about_z(b);
    const double naive_err = want - angle_about_z(ok(*s, "slerp", {a, b, {0.25}})[0]);
    EXPECT_NEAR(naive_err, 8.4379746289498195e-7, 8e-18);
    EXPECT_NEAR(angle_about_z(ok(*ref, "slerp", {a, b, {0.25}})[0]), want, 0.2 * u);
}

TEST_F(Naive, HalfTurnAxisIsNotCanonicalised) {
    // (0, -1, 0, 0) is the half turn about x (= -(0,1,0,0)). Naive does not apply
    // the canonical sign at w = 0 and returns axis -x; the reference returns +x.
    // Both are the same rotation; the vectors decide whether that is accepted.
    const auto n = ok(*s, "to_axis_angle", {{0, -1, 0, 0}});
    EXPECT_EQ(n[0], (std::vector<double>{-1, 0, 0}));
    const auto r = ok(*ref, "to_axis_angle", {{0, -1, 0, 0}});
    EXPECT_EQ(r[0][0], 1);
    // pi = 2 acos(0) = 2 atan2(1, 0) in both: fl(pi/2) doubled, exact.
    EXPECT_EQ(n[1][0], std::numbers::pi);
    EXPECT_EQ(r[1][0], std::numbers::pi);
}

// ---- the library subjects (eigen, glm), where built -------------------------------
// Thin adapters: these tests check the translation of argument layout (w
// first for us, last in Eigen's and glm's storage; row-major for us,
// column-major in both libraries) on inputs whose answers are exact, so that
// a swapped component or a transposed matrix shows as a wrong number.

#if defined(QUATREF_SUBJECT_EIGEN) || defined(QUATREF_SUBJECT_GLM)
class LibrarySubject : public ::testing::TestWithParam<std::string> {
protected:
    std::unique_ptr<subject> s = make_builtin_subject(GetParam());
};

TEST_P(LibrarySubject, NameVersionAndConvention) {
    EXPECT_EQ(s->name(), GetParam());
    EXPECT_NE(s->version().find(GetParam() == "eigen" ? "Eigen 3.4" : "glm 0.9.9"), std::string::npos) << s->version();
    EXPECT_EQ(s->convention(), (convention_spec{"hamilton", "scalar_first", "active"}));
}

TEST_P(LibrarySubject, ProductComponentsInOurOrder) {
    // eq. 2: ij = k; (1,2,3,4)(5,6,7,8) = (5-12-21-32, 6+10+24-28, 7-16+15+32, 8+14-18+20), exact.
    EXPECT_EQ(ok(*s, "product", {{0, 1, 0, 0}, {0, 0, 1, 0}})[0], (std::vector<double>{0, 0, 0, 1}));
    EXPECT_EQ(ok(*s, "product", {{1, 2, 3, 4}, {5, 6, 7, 8}})[0], (std::vector<double>{-60, 12, 30, 24}));
}

// q = (1,1,1,1)/2: the turn by 120 degrees about (1,1,1), x -> y -> z -> x.
// Its matrix, row-major, is [0 0 1; 1 0 0; 0 1 0] (R e_x = e_y is column 0);
// every term of the unit-quaternion formulas is 0, 1/4 or 1/2, so the
// answers are exact (a transposed matrix would read [0 1 0; 0 0 1; 1 0 0]).
TEST_P(LibrarySubject, MatricesRowMajorBothWays) {
    const std::vector<double> q{0.5, 0.5, 0.5, 0.5}, r{0, 0, 1, 1, 0, 0, 0, 1, 0};
    EXPECT_EQ(ok(*s, "to_matrix", {q})[0], r);
    EXPECT_EQ(ok(*s, "from_matrix", {r})[0], q);
    EXPECT_EQ(ok(*s, "rotate", {q, {1, 0, 0}})[0], (std::vector<double>{0, 1, 0}));
}

TEST_P(LibrarySubject, HalfTurnAxisAngle) {
    // (0,0,0,1): half turn about z. The angle is 2 atan2(1, 0) or 2 acos(0): the C
    // library's pi/2 within 1 ulp (2^-52 = 2u in [1, 2)), doubled exactly: within 4u
    // of pi, and fl(pi) = std::numbers::pi is within 1.1u of pi: 5.1u.
    const values r = ok(*s, "to_axis_angle", {{0, 0, 0, 1}});
    EXPECT_EQ(r[0], (std::vector<double>{0, 0, 1}));
    EXPECT_NEAR(r[1][0], std::numbers::pi, 5.1 * u);
}

TEST_P(LibrarySubject, OperationsTheLibraryLacksAreNotAvailable) {
    // Neither library has an error quaternion, kinematics or rotation vectors.
    for (const char* op : {"error_quaternion", "derivative", "to_rotation_vector"})
        EXPECT_EQ(s->call(op, {{1, 0, 0, 0}, {1, 0, 0, 0}}).st, status::unsupported) << op;
    // Eigen has no quaternion exp; glm has no angle between two quaternions.
    if (GetParam() == "eigen") {
        EXPECT_EQ(s->call("exp", {{0, 1, 0, 0}}).st, status::unsupported);
    } else {
        EXPECT_EQ(s->call("angle_between", {{1, 0, 0, 0}, {1, 0, 0, 0}}).st, status::unsupported);
    }
}

std::vector<std::string> library_subjects() {
    std::vector<std::string> names;
#ifdef QUATREF_SUBJECT_EIGEN
    names.push_back("eigen");
#endif
#ifdef QUATREF_SUBJECT_GLM
    names.push_back("glm");
#endif
    return names;
}
INSTANTIATE_TEST_SUITE_P(Built, LibrarySubject, ::testing::ValuesIn(library_subjects()),
                         [](const auto& info) { return info.param; });
#endif

}  // namespace

// The audit's convention fingerprint (tools/audit/fingerprint.hpp) on
// synthetic libraries whose conventions are known because they are built
// here, one trait changed at a time: each probe must name the convention the
// library really has, whatever it declares, and report a mismatch or an
// inconsistency as a problem.
#include <fingerprint.hpp>

#include <quatref/vectors/subject.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using quatref::vec::axis_angle_d;
using quatref::vec::convention_spec;
using quatref::vec::mat3_d;
using quatref::vec::quat_d;
using quatref::vec::vec3_d;

constexpr double kPi = 3.14159265358979323846;

enum class range { zero_pi, zero_two_pi, minus_pi_pi };

/// A tiny rotation library with switchable conventions. Formulas in plain
/// double; the probes' answers differ between conventions by signs and
/// factors, far above these roundings.
template <bool Shuster, bool Passive, bool TransposedMatrix, range Range, bool Normalises = true>
struct toy {
    static constexpr const char* name = "toy";
    static std::string version() { return "toy 1"; }
    static convention_spec convention() { return {"hamilton", "scalar_first", "active"}; }  // declared: always the default

    static quat_d hamilton(const quat_d& a, const quat_d& b) {
        return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
    }
    static quat_d product(const quat_d& a, const quat_d& b) { return Shuster ? hamilton(b, a) : hamilton(a, b); }
    /// The active matrix of q/|q| (or |q|^2 times it when not normalising).
    static mat3_d active(const quat_d& q) {
        const double n = Normalises ? q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z : 1;
        const double w = q.w, x = q.x, y = q.y, z = q.z;
        mat3_d m{{{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                  {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
                  {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}}};
        for (auto& row : m.m)
            for (double& e : row) e /= n;
        return m;
    }
    static mat3_d transposed(const mat3_d& a) {
        mat3_d t;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
        return t;
    }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) {
        const mat3_d r = Passive ? transposed(active(q)) : active(q);
        return {r.m[0][0] * v.x + r.m[0][1] * v.y + r.m[0][2] * v.z, r.m[1][0] * v.x + r.m[1][1] * v.y + r.m[1][2] * v.z,
                r.m[2][0] * v.x + r.m[2][1] * v.y + r.m[2][2] * v.z};
    }
    static mat3_d to_matrix(const quat_d& q) {
        const mat3_d r = Passive ? transposed(active(q)) : active(q);
        return TransposedMatrix ? transposed(r) : r;
    }
    static axis_angle_d to_axis_angle(const quat_d& q) {
        const double v = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
        vec3_d axis = {q.x / v, q.y / v, q.z / v};
        double a = 2 * std::atan2(v, q.w);  // in [0, 2pi): the quaternion's own sign
        if (Range == range::zero_pi && a > kPi) a = 2 * kPi - a, axis = {-axis.x, -axis.y, -axis.z};
        if (Range == range::minus_pi_pi && a > kPi) a -= 2 * kPi;
        return {axis, a};
    }
};

quatref::audit::fingerprint probe_of(quatref::vec::subject& s) { return quatref::audit::probe(s, nullptr, s.convention()); }
std::string trait(const quatref::audit::fingerprint& f, const std::string& name) {
    for (const auto& t : f.traits)
        if (t.name == name) return t.value;
    return "(missing)";
}

TEST(Fingerprint, TheDefaultConventionIsRecognisedAndConsistent) {
    auto s = quatref::vec::make_static_subject<toy<false, false, false, range::zero_pi>>();
    const auto f = probe_of(*s);
    EXPECT_TRUE(f.consistent) << (f.problems.empty() ? "" : f.problems[0]);
    EXPECT_EQ(trait(f, "product"), "hamilton");
    EXPECT_EQ(trait(f, "rotation"), "active");
    EXPECT_EQ(trait(f, "matrix_layout").rfind("row-major", 0), 0u) << trait(f, "matrix_layout");
    EXPECT_EQ(trait(f, "axis_angle_range"), "[0, pi] (pi/2 about -z)");
    EXPECT_EQ(trait(f, "non_unit"), "rotate normalises; to_matrix normalises");
    EXPECT_EQ(f.convention.str(), "hamilton/active/scalar_first");
}

TEST(Fingerprint, AShusterProductIsFoundWhateverIsDeclared) {
    auto s = quatref::vec::make_static_subject<toy<true, false, false, range::zero_pi>>();
    const auto f = probe_of(*s);
    EXPECT_EQ(trait(f, "product"), "shuster");
    EXPECT_EQ(f.convention.product, "shuster");  // the audit checks it against the Shuster vectors
    EXPECT_FALSE(f.consistent);
    ASSERT_FALSE(f.problems.empty());
    EXPECT_NE(f.problems[0].find("product probed shuster, declared hamilton"), std::string::npos) << f.problems[0];
}

TEST(Fingerprint, APassiveRotationAndMatrixAreFound) {
    auto s = quatref::vec::make_static_subject<toy<false, true, false, range::zero_pi>>();
    const auto f = probe_of(*s);
    EXPECT_EQ(trait(f, "rotation"), "passive");
    EXPECT_EQ(f.convention.sense, "passive");
    EXPECT_EQ(trait(f, "matrix_layout").rfind("row-major", 0), 0u) << trait(f, "matrix_layout");
}

TEST(Fingerprint, AMatrixThatIsTheTransposeOfTheRotationIsAProblem) {
    // Column-major storage read as row-major, or a passive matrix beside an active rotate.
    auto s = quatref::vec::make_static_subject<toy<false, false, true, range::zero_pi>>();
    const auto f = probe_of(*s);
    EXPECT_EQ(trait(f, "rotation"), "active");  // rotate decides the sense
    EXPECT_EQ(trait(f, "matrix_layout").rfind("column-major", 0), 0u) << trait(f, "matrix_layout");
    EXPECT_FALSE(f.consistent);
}

TEST(Fingerprint, TheAxisAngleRangeIsReported) {
    auto a = quatref::vec::make_static_subject<toy<false, false, false, range::zero_two_pi>>();
    auto b = quatref::vec::make_static_subject<toy<false, false, false, range::minus_pi_pi>>();
    // The toy's 2 atan2(|v|, w) gives 2 pi for -1: the range is closed.
    EXPECT_EQ(trait(probe_of(*a), "axis_angle_range"), "[0, 2pi] (3pi/2 about z; 2pi for -1)");
    EXPECT_EQ(trait(probe_of(*b), "axis_angle_range"), "(-pi, pi] (-pi/2 about z)");
}

TEST(Fingerprint, NonUnitBehaviourIsReported) {
    auto s = quatref::vec::make_static_subject<toy<false, false, false, range::zero_pi, false>>();
    EXPECT_EQ(trait(probe_of(*s), "non_unit"), "rotate scales by |q|^2 (q v q*); to_matrix scales by |q|^2");
}

/// The toy library on a wire that stores quaternions scalar-last: what a
/// protocol subject declared scalar_first (no reordering) looks like to the probe.
class scalar_last_wire final : public quatref::vec::subject {
public:
    explicit scalar_last_wire(quatref::vec::subject& inner) : inner_(inner) {}
    std::string name() const override { return "wire"; }
    std::string version() const override { return "1"; }
    convention_spec convention() const override { return {}; }
    quatref::vec::call_result call(const std::string& op, const quatref::vec::values& in) override {
        const auto& info = quatref::vec::operation(op);
        quatref::vec::values canon = in;
        for (std::size_t i = 0; i < in.size(); ++i)
            if (info.inputs[i].second == quatref::vec::kind::quat) canon[i] = quatref::vec::from_storage("scalar_last", in[i]);
        auto r = inner_.call(op, canon);
        for (std::size_t i = 0; i < r.outputs.size() && i < info.outputs.size(); ++i)
            if (info.outputs[i].second == quatref::vec::kind::quat) r.outputs[i] = quatref::vec::to_storage("scalar_last", r.outputs[i]);
        return r;
    }

private:
    quatref::vec::subject& inner_;
};

TEST(Fingerprint, StorageOrderIsProbedOnTheRawWire) {
    auto lib = quatref::vec::make_static_subject<toy<false, false, false, range::zero_pi>>();
    scalar_last_wire wire(*lib);
    EXPECT_EQ(quatref::audit::probe_storage(*lib).value, "scalar_first");
    EXPECT_EQ(quatref::audit::probe_storage(wire).value, "scalar_last");
    // Declared scalar_first, probed scalar_last: the convention follows the probe, and says so.
    const auto f = quatref::audit::probe(*lib, &wire, {"hamilton", "scalar_first", "active"});
    EXPECT_EQ(f.convention.storage, "scalar_last");
    EXPECT_FALSE(f.consistent);
    ASSERT_FALSE(f.problems.empty());
    EXPECT_NE(f.problems[0].find("storage probed scalar_last, declared scalar_first"), std::string::npos) << f.problems[0];
}

// The Euler probes (fingerprint_euler.cpp). The reference at double: all 48
// functions, each the sequence it is named, in quatref's ranges, with the
// third angle 0 at lock. A library whose "intrinsic_xyz" computes the angles of
// intrinsic zyx (what Bullet's getEulerYPR does to its documented YXZ) is a
// problem that names the sequence it really computes.
class renamed_euler final : public quatref::vec::subject {
public:
    explicit renamed_euler(quatref::vec::subject& inner) : inner_(inner) {}
    std::string name() const override { return "renamed"; }
    std::string version() const override { return "1"; }
    convention_spec convention() const override { return {}; }
    quatref::vec::call_result call(const std::string& op, const quatref::vec::values& in) override {
        if (op == "to_euler_intrinsic_xyz") return inner_.call("to_euler_intrinsic_zyx", in);
        if (op.rfind("to_euler_", 0) == 0 || op.rfind("from_euler_", 0) == 0) return {quatref::vec::call_result::status::unsupported, {}, {}};
        return inner_.call(op, in);
    }

private:
    quatref::vec::subject& inner_;
};

TEST(Fingerprint, EulerFunctionsOfTheReference) {
    auto ref = quatref::vec::make_builtin_subject("reference-double");
    std::vector<std::string> problems;
    const auto fns = quatref::audit::probe_euler(*ref, problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
    ASSERT_EQ(fns.size(), 48u);
    for (const auto& f : fns) {
        EXPECT_TRUE(f.consistent) << f.operation << ": " << f.evidence;
        EXPECT_EQ(f.sequence, f.operation.substr(f.operation.find("_euler_") + 7)) << f.evidence;
        if (f.operation.rfind("to_", 0) != 0) continue;
        EXPECT_TRUE(f.canonical_ranges) << f.operation << ": " << f.range_text;
        EXPECT_EQ(f.lock_rule, "third angle 0") << f.operation << ": " << f.gimbal_lock;
        const bool proper = f.operation.back() == f.operation[f.operation.size() - 3];
        EXPECT_EQ(f.ranges[1].first, proper ? 0 : -kPi / 2) << f.range_text;
    }
}

TEST(Fingerprint, AnEulerFunctionComputingAnotherSequenceIsAProblem) {
    auto ref = quatref::vec::make_builtin_subject("reference-double");
    renamed_euler lib(*ref);
    std::vector<std::string> problems;
    const auto fns = quatref::audit::probe_euler(lib, problems);
    ASSERT_EQ(fns.size(), 1u);
    EXPECT_FALSE(fns[0].consistent);
    EXPECT_EQ(fns[0].sequence, "intrinsic_zyx");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("returns angles of intrinsic_zyx, not intrinsic_xyz"), std::string::npos) << problems[0];
    // And probe() reports it among the fingerprint's problems.
    const auto f = quatref::audit::probe(lib, nullptr, {});
    EXPECT_FALSE(f.consistent);
}

}  // namespace

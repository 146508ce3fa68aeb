// Case builders. Every input is a double built deterministically: integer
// draws from SplitMix64 mapped to doubles by our own rules (cases.hpp), and
// any value that needs a transcendental function (a rotation by a chosen
// angle, a point on S^3) computed in MPFR and rounded once, so that the
// inputs do not depend on the C library's sin and cos.
//
// Determinism rule: at most one random draw per full-expression argument
// list — the evaluation order of function arguments is unspecified (gcc and
// clang differ), so draws go into named variables or braced lists, whose
// elements are evaluated in order.
//
// This file: the double source, the notes, build_cases() — a dispatcher over
// the table of family builders (cases_support.hpp; one file per group of
// families: cases_algebra, cases_rotation, cases_kinematics, cases_euler,
// cases_rodrigues.cpp, with the shared helpers in cases_support.cpp) — and
// the flags and ambiguities it reads off every family's finished inputs.
#include <quatref/vectors/cases.hpp>

#include <quatref/vectors/exact_facts.hpp>
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace quatref::vec {

using namespace cases_detail;

double double_source::uniform() { return static_cast<double>(g_.next() >> 11) * 0x1p-52 - 1.0; }
double double_source::uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(g_.next() >> 11) * 0x1p-53);
}
double double_source::any_finite() {
    double x;
    do x = std::bit_cast<double>(g_.next());
    while (!std::isfinite(x));
    return x;
}
double double_source::with_exponent(int lo, int hi) {
    const std::uint64_t frac = g_.next() >> 12;  // 52 random fraction bits
    const int e = lo + static_cast<int>(g_.below(static_cast<std::uint64_t>(hi - lo + 1)));
    const double m = 1.0 + static_cast<double>(frac) * 0x1p-52;
    return (g_.next() >> 63 ? -1.0 : 1.0) * std::ldexp(m, e);
}

const std::map<std::string, std::string>& flag_notes() {
    static const std::map<std::string, std::string> notes = {
        {"Random", "seeded random input: components uniform in [-1, 1), or a uniform rotation"},
        {"Structured", "enumerated input with exactly representable values (axis-aligned and 120-degree turns, signs)"},
        {"Identity", "the identity rotation, as +1 or -1"},
        {"NearIdentity", "rotation angle 2^-60 .. 2^-10: formulas through acos(w) or sqrt(1 - w^2) lose digits here"},
        {"NearPi", "rotation angle within 2^-10 of pi: w is tiny; trace-only matrix conversion fails here"},
        {"ExactlyPi", "a half turn (w = 0): the axis sign and the double cover are ambiguous"},
        {"NonUnit", "a quaternion or axis whose norm is not 1: formulas that assume |q| = 1 fail here"},
        {"Huge", "magnitudes 2^900 .. 2^1000: unscaled sums of squares overflow"},
        {"Tiny", "magnitudes 2^-1000 .. 2^-900: unscaled sums of squares underflow"},
        {"Subnormal", "at least one subnormal component"},
        {"WideRange", "components with very different exponents (2^-500 .. 2^500)"},
        {"RandomBits", "components from random 64-bit patterns (every finite double, every exponent)"},
        {"AngleBelowHalf", "a rotation angle (or the angle between two rotations) below 1/2 rad: acos loses digits "
                           "there as 1/sin(angle/2)"},
        {"Cancellation", "the exact result is much smaller than its terms"},
        {"ShepperdBoundary", "two of Shepperd's four pivots 4 q_i^2 are equal or nearly equal"},
        {"TraceNegative", "trace of the rotation matrix < 0 (angle > 2 pi / 3): the q0 pivot is not the best"},
        {"NonOrthogonal", "a proper matrix that is not orthogonal; the expected answer is the nearest rotation's quaternion"},
        {"Reflection", "det < 0: not a rotation; the operation must refuse it"},
        {"Singular", "det = 0: no nearest rotation; the operation must refuse it"},
        {"NonFinite", "a NaN or infinite input; the operation must refuse it"},
        {"ZeroQuaternion", "the zero quaternion: no inverse, no direction, no rotation; the operation must refuse it"},
        {"ZeroAxis", "a zero rotation axis; the operation must refuse it"},
        {"ZeroVector", "a zero vector part or rotation vector: 0/0 in the naive formula"},
        {"SmallAngle", "a rotation vector or rate step with angle 2^-60 .. 2^-10"},
        {"AngleAbovePi", "an input angle or rotation-vector length above pi"},
        {"ZeroRate", "angular rate exactly zero: the limit of eq. 27"},
        {"LargeStep", "|w| dt above 2 pi"},
        {"NearlyEqual", "two rotations less than 2^-20 rad apart"},
        {"Antipodal", "the two quaternions have a negative dot product: the shorter arc goes through -q"},
        {"Orthogonal", "the two quaternions have dot product 0: rotations pi apart, two shortest arcs"},
        {"Extrapolation", "slerp parameter outside [0, 1]"},
        {"GimbalLock", "Euler angles exactly at gimbal lock (middle angle +-pi/2 Tait-Bryan, 0 or pi proper): only "
                       "the sum or difference of the other two is determined; asin(1.0000001) and 0/0 live here"},
        {"NearGimbalLock", "Euler angles 1e-3 .. 1e-12 (or 1 ulp) from gimbal lock: the first and third angles are "
                           "ill-conditioned, the rotation they make is not"},
        {"GimbalLockUlp", "one component 1 ulp from an exact gimbal lock: a tolerance-based lock test snaps here"},
        {"AngleWrap", "an Euler angle at or near +-pi, where the canonical range (-pi, pi] wraps"},
        {"ParameterSingularity", "a rotation the parameter set cannot represent (Gibbs vector of a half turn, a "
                                 "composition turning by pi): the operation must refuse it"},
        {"ShadowSet", "modified Rodrigues parameters with |p| > 1 (the shadow set of -q)"},
    };
    return notes;
}

const std::map<std::string, std::string>& family_flag_notes(const std::string& family) {
    // The flags only one family uses, noted in that family's file only (the
    // other files' notes stay as they were).
    static const std::map<std::string, std::string> none;
    static const std::map<std::string, std::string> two_vectors = {
        {"Parallel", "b is a positive multiple of a, exactly: the identity"},
        {"Antiparallel", "b is a negative multiple of a, exactly: a half turn about a x e_k, e_k the basis vector of "
                         "a's smallest component (first of ties; CONVENTIONS.md section 15)"},
        {"NearlyParallel", "b within 2^-10 rad (down to one ulp) of the direction of a"},
        {"NearlyAntiparallel", "b within 2^-10 rad (down to one ulp, 1e-8) of the direction of -a: |a||b| + a.b "
                               "cancels; the budget grows as 2.25 / sin(phi/2)"},
        {"Orthogonal", "a . b = 0 (exactly, or rounded once from a perpendicular pair): a turn by pi/2 about a x b"},
    };
    return family == "two_vectors" ? two_vectors : none;
}

const std::map<std::string, std::string>& ambiguity_notes() {
    static const std::map<std::string, std::string> notes = {
        {"EitherAxisSignAtPi", "at angle pi, axis n and -n (rotation vector r and -r, MRP p and -p) are the same rotation; "
                               "`alternatives` lists both"},
        {"EitherArcAtOrthogonal", "when q0.q1 = 0 both arcs are shortest; `alternatives` lists the result along "
                                  "each"},
    };
    return notes;
}

void infer_ambiguity(test_case& c) {
    if (!c.ambiguity.empty()) return;
    for (const auto& v : c.inputs)
        for (double x : v)
            if (!std::isfinite(x)) return;
    if ((c.op == "to_axis_angle" || c.op == "to_rotation_vector" || c.op == "to_mrp") && c.inputs[0][0] == 0 &&
        !(c.inputs[0][1] == 0 && c.inputs[0][2] == 0 && c.inputs[0][3] == 0))
        c.ambiguity = "EitherAxisSignAtPi";
    if (c.op == "slerp") {
        // a . b = 0 decided in exact rationals (exact_facts), never at a working precision.
        const auto &a = c.inputs[0], &b = c.inputs[1];
        const auto zero = [](const std::vector<double>& q) { return q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0; };
        if (!zero(a) && !zero(b) && facts_of(c).dot_sign == 0) c.ambiguity = "EitherArcAtOrthogonal";
    }
}

double to_binary32_input(double x) {
    if (x == 0 || !std::isfinite(x)) return x;
    // Exponents within +-60 are kept (products of two such stay in float's
    // range); beyond, [61, 1023] is compressed linearly onto [61, 127] and
    // [-1074, -61] onto [-149, -61], so a double input that overflows or
    // underflows a square (2^600, 2^-600, a subnormal) becomes a float input
    // that does the same in float (2^98, 2^-107, a float subnormal). The
    // significand is then rounded to float's 24 bits, once (the scaled double
    // is exact, its conversion to float correctly rounded, subnormals included).
    const int e = std::ilogb(x);
    int f = e;
    if (e > 60) f = 60 + static_cast<int>(std::lround((e - 60) * (127.0 - 60) / (1023 - 60)));
    if (e < -60) f = -60 - static_cast<int>(std::lround((-60 - e) * (149.0 - 60) / (1074 - 60)));
    const double m = std::ldexp(std::scalbn(x, -e), f);  // x's significand at exponent f (exact: f in float's range)
    return static_cast<double>(static_cast<float>(m));
}

namespace cases_detail {

void no_cases_for(const operation_info& op) {
    throw std::invalid_argument("build_cases: no cases for operation " + op.name);
}

}  // namespace cases_detail

namespace {

/// Every operation family of the catalogue (operation_info::family, the
/// vector file vectors/<family>.json) with the builder of its cases.
constexpr std::pair<std::string_view, family_builder> family_builders[] = {
    {"algebra", algebra_cases},
    {"product", product_cases},
    {"norm", norm_cases},
    {"axis_angle", axis_angle_cases},
    {"rotate", rotate_cases},
    {"matrix", matrix_cases},
    {"from_matrix", from_matrix_cases},
    {"error_quaternion", error_quaternion_cases},
    {"kinematics", kinematics_cases},
    {"exp_log", exp_log_cases},
    {"slerp", slerp_cases},
    {"euler", euler_cases},
    {"rodrigues", rodrigues_cases},
    {"two_vectors", two_vectors_cases},
};

/// What every family's cases get once built, read off their inputs: the
/// binary32 mapping, then the flags and ambiguities that depend on it.
void finish_cases(std::vector<test_case>& out, const operation_info& op, const convention_spec& conv) {
    const std::string& name = op.name;
    // binary32: every input mapped into float (to_binary32_input), before the
    // flags and ambiguities below are read off the inputs.
    if (conv.single())
        for (auto& c : out) {
            for (auto& v : c.inputs)
                for (double& x : v) x = to_binary32_input(x);
            c.comment += " (binary32: rounded to float, exponents beyond +-60 compressed)";
        }
    flag_gimbal_lock(out, op);
    // Every quaternion input (and rotation axis) that is not unit to 2^-40 is
    // flagged NonUnit, whatever class it was built for: formulas that assume
    // |q| = 1 fail on all of them (e.g. the random components in [-1, 1)).
    for (auto& c : out) {
        bool non_unit = false;
        for (std::size_t i = 0; i < op.inputs.size(); ++i) {
            const bool q = op.inputs[i].second == kind::quat, axis = op.inputs[i].first == "axis";
            if (!q && !axis) continue;
            mp n2(0);
            for (double x : c.inputs[i]) n2 += mp(x) * mp(x);
            // 2^-40 in binary64; in binary32 a unit quaternion rounded to float is
            // off by up to ~4 2^-24, so there 2^-20.
            if (isfinite(n2) && n2 != 0 && abs(n2 - mp(1)) > mp(1) / pow(mp(2), conv.single() ? 20 : 40)) non_unit = true;
        }
        if (non_unit && std::find(c.flags.begin(), c.flags.end(), "NonUnit") == c.flags.end())
            c.flags.push_back("NonUnit");
    }
    // A rotation angle below 1/2 rad is where acos(w) (or acos of a dot product)
    // loses digits, as 1/sin(angle/2): flag it wherever such an angle is read.
    const bool reads_angle = name == "to_axis_angle" || name == "to_rotation_vector" || name == "log" ||
                             name == "angle_between" || name == "slerp";
    if (reads_angle)
        for (auto& c : out) {
            auto has = [&](const char* f) { return std::find(c.flags.begin(), c.flags.end(), f) != c.flags.end(); };
            if (has("NonFinite") || has("ZeroQuaternion") || has("NearIdentity") || has("NearlyEqual")) continue;
            mp cw(0), vn2(0), n2(0);
            if (name == "angle_between" || name == "slerp") {  // the relative rotation a^-1 b
                const auto& a = c.inputs[0];
                const auto& q = c.inputs[1];
                const quatref::ref::quat<mp> am{mp(a[0]), mp(a[1]), mp(a[2]), mp(a[3])},
                    bm{mp(q[0]), mp(q[1]), mp(q[2]), mp(q[3])};
                const auto d = quatref::ref::hamilton(quatref::ref::conjugate(am), bm);
                cw = d.w, vn2 = d.x * d.x + d.y * d.y + d.z * d.z;
            } else {
                const auto& q = c.inputs[0];
                cw = mp(q[0]), vn2 = mp(q[1]) * mp(q[1]) + mp(q[2]) * mp(q[2]) + mp(q[3]) * mp(q[3]);
            }
            n2 = cw * cw + vn2;
            if (!isfinite(n2) || n2 == 0 || vn2 == 0) continue;
            const mp angle = mp(2) * atan2(sqrt(vn2), mp(abs(cw)));
            if (angle < mp(1) / mp(2)) c.flags.push_back("AngleBelowHalf");
        }
    if (name == "to_rodrigues")  // a half turn has no Gibbs vector: an invalid test, named
        for (auto& c : out)
            if (c.inputs[0][0] == 0 && !(c.inputs[0][1] == 0 && c.inputs[0][2] == 0 && c.inputs[0][3] == 0))
                c.flags.push_back("ParameterSingularity");
    if (name == "to_axis_angle" || name == "to_rotation_vector" || name == "to_mrp")
        for (auto& c : out) {
            const auto& q = c.inputs[0];
            if (q[0] == 0 && !(q[1] == 0 && q[2] == 0 && q[3] == 0) && std::isfinite(q[1]) && std::isfinite(q[2]) &&
                std::isfinite(q[3]))
                c.ambiguity = "EitherAxisSignAtPi";
        }
}

}  // namespace

std::vector<test_case> build_cases(const operation_info& op, const convention_spec& conv, std::uint64_t seed,
                                   long n, bool curated) {
    builder b(op, conv, seed);
    const auto entry = std::find_if(std::begin(family_builders), std::end(family_builders),
                                    [&](const auto& e) { return e.first == op.family; });
    if (entry == std::end(family_builders)) no_cases_for(op);
    entry->second(b, op, n, curated);
    std::vector<test_case> out = b.take();
    finish_cases(out, op, conv);
    return out;
}

}  // namespace quatref::vec

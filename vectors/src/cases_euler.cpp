// Case builders of the family euler (reference/CONVENTIONS.md section 13):
// from_euler, to_euler and matrix_to_euler in every sequence, at, near and 1
// ulp from gimbal lock and near the wrap at +-pi. Same rules as cases.cpp: our
// own integer-to-double mapping, transcendental values computed in MPFR and
// rounded once, at most one draw per full-expression argument list.
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace quatref::vec::cases_detail {

namespace {

namespace r = quatref::ref;

Q round_quat(const r::quat<mp>& q) { return {rd(q.w), rd(q.x), rd(q.y), rd(q.z)}; }

/// b at gimbal lock for s: +pi/2 or -pi/2 (Tait-Bryan), 0 or pi (proper).
mp lock_angle(const r::euler_sequence& s, bool upper) {
    if (s.proper()) return upper ? mp(0) : r::pi<mp>();
    return upper ? r::pi<mp>() / mp(2) : -r::pi<mp>() / mp(2);
}
/// The same b moved by d towards the inside of the range.
mp inside(const r::euler_sequence& s, bool upper, const mp& d) {
    const mp b = lock_angle(s, upper);
    return s.proper() ? (upper ? b + d : b - d) : (upper ? b - d : b + d);
}

/// Angles in the canonical ranges of s (a, c in [-pi, pi), b in its range).
V canonical_angles(const r::euler_sequence& s, double_source& src) {
    const double a = src.uniform(-3.14159, 3.14159), c = src.uniform(-3.14159, 3.14159);
    const double b = s.proper() ? src.uniform(0, 3.14159) : src.uniform(-1.5707, 1.5707);
    return {a, b, c};
}

/// A quaternion exactly at gimbal lock of s (its intrinsic reading), free pair (x, y):
/// Tait-Bryan q0 = +-qj, qi = +-ql'; proper qj = ql = 0 (b = 0) or q0 = qi = 0 (b = pi).
Q locked_quaternion(const r::euler_sequence& seq, bool upper, double x, double y) {
    const r::euler_sequence s = seq.extrinsic ? seq.reversed() : seq;
    Q q = {0, 0, 0, 0};
    const double sg = s.parity();
    auto at = [&](int axis) -> double& { return q[static_cast<std::size_t>(axis + 1)]; };
    if (s.proper()) {
        if (upper) q[0] = x, at(s.i) = y;
        else at(s.j) = x, at(s.other()) = sg * y;
    } else {
        const double k = upper ? 1 : -1;
        q[0] = x, at(s.j) = k * x, at(s.i) = y, at(s.other()) = sg * k * y;
    }
    return q;
}

void from_euler_cases(builder& b, const r::euler_sequence& s, long n) {
    auto& src = b.src();
    const long nr = std::max(8L, n / 8);
    for (long i = 0; i < nr; ++i) b.add({canonical_angles(s, src)}, {"Random"}, "angles in the canonical ranges");
    for (long i = 0; i < nr / 2; ++i)
        b.add({V{src.uniform(-10, 10), src.uniform(-10, 10), src.uniform(-10, 10)}}, {"AngleAbovePi"},
              "angles in [-10, 10): outside the canonical ranges");
    if (b.conv().storage == "scalar_last") return;  // the storage is all such a group tests
    for (bool upper : {true, false}) {
        b.add({V{src.uniform(-3, 3), rd(lock_angle(s, upper)), src.uniform(-3, 3)}}, {"GimbalLock"},
              "middle angle the double nearest the gimbal lock");
        for (int k = 3; k <= 12; k += 3) {
            const V a = {src.uniform(-3, 3), rd(inside(s, upper, mp(1) / pow(mp(10), k))), src.uniform(-3, 3)};
            b.add({a}, {"NearGimbalLock"}, "middle angle 1e-" + std::to_string(k) + " from gimbal lock");
        }
    }
    const double p = rd(r::pi<mp>());
    b.add({V{p, s.proper() ? 1.0 : 0.5, -p}}, {"AngleWrap"}, "first and third angles +-pi (rounded)");
    b.add({V{0, 0, 0}}, {"Structured", "Identity"}, "all angles zero");
    b.add({V{std::ldexp(1.0, 30), -std::ldexp(3.0, 28), 12345.0}}, {"AngleAbovePi"}, "angles ~ 2^30");
    b.add({V{nan_, 0, 0}}, {"NonFinite"}, "NaN angle");
    b.add({V{0, inf, 0}}, {"NonFinite"}, "infinite angle");
}

void to_euler_cases(builder& b, const r::euler_sequence& s, long n) {
    auto& src = b.src();
    const long nr = std::max(8L, n / 8);
    for (long i = 0; i < nr; ++i) b.add({random_quat(src)}, {"Random"}, "components uniform in [-1, 1)");
    for (long i = 0; i < nr / 2; ++i) b.add({unit_random(src)}, {"Random"}, "uniform rotation (unit to rounding)");
    for (bool upper : {true, false}) {
        const Q u = unit_random(src);
        b.add({locked_quaternion(s, upper, u[0], u[1])}, {"GimbalLock"}, "exactly at gimbal lock");
    }
    if (b.conv().storage == "scalar_last") return;
    for (long i = 0; i < nr / 4; ++i) {
        const int k = static_cast<int>(src.below(61)) - 30;
        b.add({scaled(unit_random(src), k == 0 ? 7 : k)}, {"NonUnit"}, "unit quaternion times 2^k, |k| <= 30");
    }
    {
        const int kh = 900 + static_cast<int>(src.below(100)), kt = -1000 + static_cast<int>(src.below(100));
        b.add({scaled(unit_random(src), kh)}, {"Huge", "NonUnit"}, "norm 2^900 .. 2^1000: sums overflow unscaled");
        b.add({scaled(unit_random(src), kt)}, {"Tiny", "NonUnit"}, "norm 2^-1000 .. 2^-900");
        Q q = random_quat(src);
        q[src.below(4)] = random_subnormal(src);
        b.add({scaled(q, -1020)}, {"Subnormal", "Tiny", "NonUnit"}, "components near and below the normal range");
    }
    for (bool upper : {true, false}) {
        for (int i = 0; i < 3; ++i) {
            const Q u = unit_random(src);
            const int k = static_cast<int>(src.below(21)) - 10;
            b.add({locked_quaternion(s, upper, std::ldexp(u[0], k), std::ldexp(u[1], k))}, {"GimbalLock", "NonUnit"},
                  "exactly at gimbal lock, any scale");
        }
        b.add({locked_quaternion(s, upper, 1, 0)}, {"GimbalLock", "Structured"}, "at gimbal lock, integer components");
        b.add({locked_quaternion(s, upper, 3, -4)}, {"GimbalLock", "Structured"}, "at gimbal lock, integer components");
        for (int k = 3; k <= 12; ++k) {
            const V a = {src.uniform(-3, 3), 0, src.uniform(-3, 3)};
            const r::vec3<mp> ang{mp(a[0]), inside(s, upper, mp(1) / pow(mp(10), k)), mp(a[2])};
            b.add({round_quat(r::from_euler(s, ang))}, {"NearGimbalLock"},
                  "middle angle 1e-" + std::to_string(k) + " from gimbal lock");
        }
        // One ulp away: an exactly locked quaternion with one component moved by 1 ulp.
        const Q u = unit_random(src);
        Q q = locked_quaternion(s, upper, u[0], u[1]);
        for (double& x : q)
            if (x != 0) {
                x = std::nextafter(x, inf);
                break;
            }
        b.add({q}, {"NearGimbalLock", "GimbalLockUlp"}, "one component 1 ulp from an exact gimbal lock");
    }
    // First and third angles near the wrap at +-pi, and exactly pi (a half turn).
    for (int k : {20, 45}) {
        const mp e = mp(1) / pow(mp(2), k);
        const V mid = canonical_angles(s, src);
        b.add({round_quat(r::from_euler(s, r::vec3<mp>{r::pi<mp>() - e, mp(mid[1]), mp(mid[2])}))}, {"AngleWrap"},
              "first angle pi - 2^-" + std::to_string(k));
        b.add({round_quat(r::from_euler(s, r::vec3<mp>{mp(mid[0]), mp(mid[1]), e - r::pi<mp>()}))}, {"AngleWrap"},
              "third angle -pi + 2^-" + std::to_string(k));
    }
    {
        Q q = {0, 0, 0, 0};
        q[static_cast<std::size_t>(s.i + 1)] = 1;
        b.add({q}, {"AngleWrap", "ExactlyPi", "Structured"}, "half turn about the first axis: first angle pi");
    }
    b.add({Q{1, 0, 0, 0}}, {"Structured", "Identity"}, "the identity");
    b.add({Q{-1, 0, 0, 0}}, {"Structured", "Identity"}, "-1, the identity's other sign");
    b.add({Q{0.5, 0.5, 0.5, 0.5}}, {"Structured"}, "120 degrees about (1,1,1)");
    b.add({Q{0, 0, 0, 0}}, {"ZeroQuaternion"}, "the zero quaternion");
    b.add({Q{nan_, 0, 0, 0}}, {"NonFinite"}, "NaN component");
    b.add({Q{1, inf, 0, 0}}, {"NonFinite"}, "infinite component");
}

/// The rounded active matrices of to_euler's kinds of rotation (random, at
/// and near gimbal lock, near the wrap), and non-orthogonal ones (the nearest
/// rotation's angles are meant; an entry beyond 1 is where asin fails).
/// (A matrix exactly at lock with exact entries is left out: Shepperd's square
/// roots put its quaternion 2^-201 off the lock, where the split of a and c
/// is decided by the last bits and the two backends cannot certify it.)
void matrix_to_euler_cases(builder& b, const r::euler_sequence& s, long n) {
    auto& src = b.src();
    const long nr = std::max(8L, n / 8);
    for (long i = 0; i < nr; ++i) b.add({matrix_of(unit_random(src), false)}, {"Random"}, "the rounded matrix of a uniform rotation");
    for (bool upper : {true, false}) {
        const Q u = unit_random(src);
        b.add({matrix_of(locked_quaternion(s, upper, u[0], u[1]), false)}, {"GimbalLock"},
              "the rounded matrix of a rotation exactly at gimbal lock");
        for (int k = 3; k <= 12; k += 3) {
            const V a = {src.uniform(-3, 3), 0, src.uniform(-3, 3)};
            const r::vec3<mp> ang{mp(a[0]), inside(s, upper, mp(1) / pow(mp(10), k)), mp(a[2])};
            b.add({matrix_of(round_quat(r::from_euler(s, ang)), false)}, {"NearGimbalLock"},
                  "middle angle 1e-" + std::to_string(k) + " from gimbal lock");
        }
        // A locked matrix scaled by 1 + 2^-40: the lock entry is beyond 1 (asin's NaN).
        auto m = matrix_of(locked_quaternion(s, upper, u[0], u[1]), false);
        for (double& e : m) e *= 1 + 0x1p-40;
        b.add({m}, {"GimbalLock", "NonOrthogonal"}, "a locked rotation's matrix times 1 + 2^-40: an entry beyond 1");
    }
    for (long i = 0; i < nr / 4; ++i) {
        auto m = matrix_of(unit_random(src), false);
        const int k = 20 + static_cast<int>(src.below(20));
        for (double& e : m) e += std::ldexp(src.uniform(), -k);
        b.add({m}, {"NonOrthogonal"}, "rotation + 2^-" + std::to_string(k) + " noise");
    }
    {
        const V mid = canonical_angles(s, src);
        b.add({matrix_of(round_quat(r::from_euler(s, r::vec3<mp>{r::pi<mp>() - mp(1) / pow(mp(2), 30), mp(mid[1]),
                                                                   mp(mid[2])})), false)},
              {"AngleWrap"}, "first angle pi - 2^-30");
    }
    b.add({std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}}, {"Structured", "Identity"}, "the identity");
    b.add({std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, -1}}, {"Reflection", "Structured"}, "diag(1, 1, -1)");
    b.add({std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 0}}, {"Singular", "Structured"}, "diag(1, 1, 0)");
    b.add({std::vector<double>{1, 0, 0, 0, nan_, 0, 0, 0, 1}}, {"NonFinite"}, "NaN entry");
}

}  // namespace

void flag_gimbal_lock(std::vector<test_case>& cases, const operation_info& op) {
    const std::string seq = euler_sequence_of(op.name);
    if (seq.empty() || op.name.rfind("to_", 0) != 0) return;
    const r::euler_sequence s = r::parse_euler_sequence(seq);
    for (test_case& c : cases) {
        const auto& q = c.inputs[0];
        bool finite = true, zero = true;
        for (double x : q) finite = finite && std::isfinite(x), zero = zero && x == 0;
        if (!finite || zero) continue;
        // Exact: sums of two doubles in 201 bits (exponents within 150 of each
        // other are exact; beyond, the sum cannot vanish).
        if (r::at_gimbal_lock(s, r::quat<mp>{mp(q[0]), mp(q[1]), mp(q[2]), mp(q[3])}) &&
            std::find(c.flags.begin(), c.flags.end(), "GimbalLock") == c.flags.end())
            c.flags.push_back("GimbalLock");
    }
}

void euler_cases(builder& b, const operation_info& op, long n, bool) {
    const std::string seq = euler_sequence_of(op.name);
    if (seq.empty()) no_cases_for(op);
    const r::euler_sequence s = r::parse_euler_sequence(seq);
    if (op.name.rfind("from_", 0) == 0) from_euler_cases(b, s, n);
    else if (op.name.rfind("matrix_", 0) == 0) matrix_to_euler_cases(b, s, n);
    else to_euler_cases(b, s, n);
}

}  // namespace quatref::vec::cases_detail

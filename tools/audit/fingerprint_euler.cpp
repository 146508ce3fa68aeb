// The Euler-angle probes of fingerprint.hpp: for each to_euler_/from_euler_
// operation a library answers, which of quatref's 24 sequences it really is
// (the adapter names the one the library's documentation names; the probe
// compares rotations, so a function that computes another sequence shows),
// the ranges its angles come in, and what it does at gimbal lock.
#include "fingerprint.hpp"

#include <quatref/reference/euler.hpp>
#include <quatref/reference/random.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace quatref::audit {

namespace {

namespace ref = quatref::ref;
using vec::call_result;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-6;  // the probes' tolerance: far above rounding, far below a wrong axis
constexpr int kRangeSamples = 1000;

ref::quat<double> q_of(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }
std::vector<double> flat(const ref::quat<double>& q) { return {q.w, q.x, q.y, q.z}; }

/// The angle between the rotations of two quaternions (any norms), in radians.
double rotation_distance(const ref::quat<double>& a, const ref::quat<double>& b) {
    const double na = std::sqrt(a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z);
    const double nb = std::sqrt(b.w * b.w + b.x * b.x + b.y * b.y + b.z * b.z);
    const double d = std::fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) / (na * nb);
    return 2 * std::acos(std::min(1.0, d));  // the probes need 1e-6, not accuracy
}
double rotation_error(const std::string& seq, const std::vector<double>& angles, const ref::quat<double>& q) {
    for (double x : angles)
        if (!std::isfinite(x)) return INFINITY;
    return rotation_distance(ref::from_euler(ref::parse_euler_sequence(seq), ref::vec3<double>{angles[0], angles[1], angles[2]}), q);
}

std::string num(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", x == 0 ? 0.0 : x);
    return b;
}
std::string show(const std::vector<double>& v) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
    return s + ")";
}

/// The sequences whose rotation of `angles` is `q` (up to sign).
std::vector<std::string> sequences_of(const std::vector<double>& angles, const ref::quat<double>& q) {
    std::vector<std::string> out;
    for (const auto& s : ref::all_euler_sequences())
        if (rotation_error(ref::name_of(s), angles, q) < kTol) out.push_back(ref::name_of(s));
    return out;
}
std::string list(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : " or ") + x;
    return s.empty() ? "none of the 24" : s;
}

/// The narrowest usual interval holding [lo, hi] (with a little slack for
/// rounding), or the observed interval itself.
std::pair<double, double> range_class(double lo, double hi) {
    const double e = 1e-9;
    const std::pair<double, double> usual[] = {{0, kPi / 2}, {-kPi / 2, kPi / 2}, {0, kPi}, {-kPi, kPi}, {0, 2 * kPi}, {-2 * kPi, 2 * kPi}};
    for (const auto& [a, b] : usual)
        if (lo >= a - e && hi <= b + e) return {a, b};
    return {lo, hi};
}
std::string interval_name(const std::pair<double, double>& r) {
    auto n = [](double x) {
        if (std::fabs(x) < 1e-12) return std::string("0");
        for (const auto& [v, s] : {std::pair{kPi / 2, "pi/2"}, {kPi, "pi"}, {2 * kPi, "2pi"}})
            if (std::fabs(std::fabs(x) - v) < 1e-12) return std::string(x < 0 ? "-" : "") + s;
        return num(x);
    };
    return "[" + n(r.first) + ", " + n(r.second) + "]";
}

/// A quaternion exactly at gimbal lock for `seq`: the first angle `turn`, the
/// middle one at `which` lock (+1: b = pi/2 or 0 (proper), -1: b = -pi/2 or
/// pi), the third 0. Computed in double, then snapped onto the lock set (the
/// components that must be equal in magnitude made equal, those that must
/// vanish set to 0), so that a library sees a rotation exactly at lock.
ref::quat<double> locked(const ref::euler_sequence& s, double turn, int which) {
    const double b = s.proper() ? (which > 0 ? 0.0 : kPi) : which * kPi / 2;
    ref::quat<double> q = ref::from_euler(s, ref::vec3<double>{turn, b, 0.0});
    const ref::euler_sequence in = s.extrinsic ? s.reversed() : s;  // intrinsic form: (k, j, i)
    double* c[4] = {&q.w, &q.x, &q.y, &q.z};
    double &q0 = *c[0], &qi = *c[1 + in.i], &qj = *c[1 + in.j], &ql = *c[1 + in.other()];
    if (!s.proper()) {
        qj = std::copysign(std::fabs(q0), qj);
        ql = std::copysign(std::fabs(qi), ql);
    } else if (which > 0) {
        qj = 0, ql = 0;
    } else {
        q0 = 0, qi = 0;
    }
    return q;
}

}  // namespace

std::vector<euler_function> probe_euler(vec::subject& s, std::vector<std::string>& problems) {
    std::vector<euler_function> out;
    const std::vector<double> probe_angles = {0.3, 0.5, 0.7};  // away from lock for every sequence
    for (const auto& seq_info : ref::all_euler_sequences()) {
        const std::string seq = ref::name_of(seq_info);
        // from_euler: which sequence turns (0.3, 0.5, 0.7) into the answer?
        {
            const std::string op = "from_euler_" + seq;
            const call_result r = s.call(op, {probe_angles});
            if (r.st == call_result::status::ok && r.outputs.size() == 1 && r.outputs[0].size() == 4) {
                euler_function f;
                f.operation = op;
                const auto seqs = sequences_of(probe_angles, q_of(r.outputs[0]));
                f.sequence = list(seqs);
                f.consistent = std::find(seqs.begin(), seqs.end(), seq) != seqs.end();
                f.evidence = op + show(probe_angles) + " = " + show(r.outputs[0]) + ": the rotation of " + f.sequence;
                if (!f.consistent) problems.push_back(op + " computes " + f.sequence + ", not " + seq + ": " + f.evidence);
                out.push_back(f);
            }
        }
        const std::string op = "to_euler_" + seq;
        const ref::quat<double> q1 = ref::from_euler(seq_info, ref::vec3<double>{0.3, 0.5, 0.7});
        const call_result r = s.call(op, {flat(q1)});
        if (r.st != call_result::status::ok || r.outputs.size() != 1 || r.outputs[0].size() != 3) continue;
        euler_function f;
        f.operation = op;
        const auto seqs = sequences_of(r.outputs[0], q1);
        f.sequence = list(seqs);
        f.consistent = std::find(seqs.begin(), seqs.end(), seq) != seqs.end();
        f.evidence = op + " of from_euler_" + seq + "(0.3, 0.5, 0.7) = " + show(r.outputs[0]) + ": angles of " + f.sequence;
        if (!f.consistent) problems.push_back(op + " returns angles of " + f.sequence + ", not " + seq + ": " + f.evidence);

        // Ranges: random rotations (uniform on the sphere, fixed seed).
        ref::splitmix64 rng(7);
        auto uniform = [&] { return static_cast<double>(rng.next() >> 11) * 0x1p-53 * 2 - 1; };
        double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (int n = 0; n < kRangeSamples;) {
            ref::quat<double> q{uniform(), uniform(), uniform(), uniform()};
            const double m = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
            if (m > 1 || m < 0.1) continue;
            ++n;
            const call_result a = s.call(op, {{q.w / m, q.x / m, q.y / m, q.z / m}});
            if (a.st != call_result::status::ok || a.outputs.size() != 1 || a.outputs[0].size() != 3) continue;
            for (int k = 0; k < 3; ++k)
                if (std::isfinite(a.outputs[0][k]))
                    lo[k] = std::min(lo[k], a.outputs[0][k]), hi[k] = std::max(hi[k], a.outputs[0][k]);
        }
        const std::pair<double, double> canon[3] = {{-kPi, kPi}, seq_info.proper() ? std::pair{0.0, kPi} : std::pair{-kPi / 2, kPi / 2}, {-kPi, kPi}};
        f.canonical_ranges = true;
        std::string rs;
        for (int k = 0; k < 3; ++k) {
            f.observed[k] = {lo[k], hi[k]};
            f.ranges[k] = range_class(lo[k], hi[k]);
            const bool inside = f.ranges[k].first >= canon[k].first - 1e-9 && f.ranges[k].second <= canon[k].second + 1e-9;
            f.canonical_ranges = f.canonical_ranges && inside;
            rs += std::string(k ? ", " : "") + "abc"[k] + " in " + interval_name(f.ranges[k]) + " (seen " + num(lo[k]) + ".." + num(hi[k]) + ")";
        }
        f.range_text = rs + (f.canonical_ranges ? ": within quatref's canonical ranges" : ": NOT quatref's canonical ranges");

        // Gimbal lock: a locked rotation with a turn of 0.6 on the first axis,
        // at both locks, and the locked rotation with no turn ((1, 0, 1, 0)-type).
        std::string rule;
        std::vector<std::string> kinds;  // what the two probes with a turn say
        for (const auto& [turn, which] : {std::pair{0.6, 1}, {0.6, -1}, {0.0, 1}}) {
            const ref::quat<double> q = locked(seq_info, turn, which);
            const call_result a = s.call(op, {flat(q)});
            std::string what;
            if (turn != 0 && (a.st != call_result::status::ok || a.outputs.size() != 1)) kinds.push_back("no answer");
            if (a.st != call_result::status::ok || a.outputs.size() != 1 || a.outputs[0].size() != 3) what = "no answer";
            else {
                const auto& e = a.outputs[0];
                const double err = rotation_error(seq, e, q);
                if (!std::isfinite(e[0]) || !std::isfinite(e[1]) || !std::isfinite(e[2])) what = "NaN or inf";
                else if (err > kTol) what = "WRONG rotation (off by " + num(err) + " rad)";
                else if (turn == 0) what = "right rotation";
                else if (std::fabs(e[2]) < kTol) what = "third angle 0";
                else if (std::fabs(e[0]) < kTol) what = "first angle 0";
                else what = "turn split between first and third";
                if (turn != 0) kinds.push_back(what);
                what += " " + show(e);
            }
            rule += (rule.empty() ? "" : "; ") + std::string(seq_info.proper() ? (which > 0 ? "b = 0" : "b = pi") : (which > 0 ? "b = pi/2" : "b = -pi/2")) +
                    ", turn " + num(turn) + ", q = " + show(flat(q)) + ": " + what;
        }
        f.gimbal_lock = rule;
        f.lock_rule = kinds.empty() ? "n/a" : kinds.front();
        for (const auto& k : kinds)
            if (k != kinds.front()) f.lock_rule = kinds.front() + " / " + k;
        // (A wrong rotation or NaN at lock is not a convention: the vectors'
        // GimbalLock tests fail, and the findings say so; no problem here.)
        out.push_back(f);
    }
    return out;
}

}  // namespace quatref::audit

// Case builders of motion: the families kinematics (derivative, propagate),
// exp_log (exp, log and the rotation vector) and slerp (slerp, angle_between).
// Same rules as cases.cpp: our own integer-to-double mapping, transcendental
// values computed in MPFR and rounded once, at most one random draw per
// full-expression argument list.
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <cmath>
#include <string>
#include <utility>

namespace quatref::vec::cases_detail {

void kinematics_cases(builder& b, const operation_info& op, long n, bool) {
    auto& s = b.src();
    const std::string& name = op.name;
    if (name == "derivative") {
        for (long i = 0; i < n; ++i) b.add({unit_random(s), random_vec(s)}, {"Random"}, "unit q, rate in [-1, 1)");
        for (long i = 0; i < n / 4; ++i) {
            const int k = static_cast<int>(s.below(41)) - 20;
            b.add({random_quat(s), scaled(random_vec(s), k)}, {"NonUnit"}, "any q, rate 2^-20 .. 2^20");
        }
        b.add({unit_random(s), V{0, 0, 0}}, {"ZeroRate"}, "zero rate");
    } else if (name == "propagate") {
        for (long i = 0; i < n; ++i)
            b.add({unit_random(s), random_vec(s), {s.uniform(0, 1)}}, {"Random"}, "unit q, rate in [-1, 1), dt < 1");
        for (long i = 0; i < n / 4; ++i) {
            b.add({random_quat(s), random_vec(s), {s.uniform(0, 1)}}, {"NonUnit"}, "any q");
            const int ks = -10 - static_cast<int>(s.below(50));
            b.add({unit_random(s), scaled(random_vec(s), ks), {s.uniform(0, 1)}}, {"SmallAngle"},
                  "tiny rate: no 0/0 in sin(|w| dt/2)/|w|");
            const int kl = 3 + static_cast<int>(s.below(4));
            b.add({unit_random(s), scaled(random_vec(s), kl), {s.uniform(1, 2)}}, {"LargeStep"}, "|w| dt up to 100");
        }
        b.add({unit_random(s), V{0, 0, 0}, {0.01}}, {"ZeroRate"}, "zero rate: the identity step");
        b.add({unit_random(s), V{0, -0.0, 0}, {1.0}}, {"ZeroRate"}, "zero rate with a signed zero");
        b.add({unit_random(s), V{nan_, 0, 0}, {0.01}}, {"NonFinite"}, "NaN rate");
        b.add({unit_random(s), V{0, 0, 1}, {inf}}, {"NonFinite"}, "infinite dt");
    } else {
        no_cases_for(op);
    }
}

void exp_log_cases(builder& b, const operation_info& op, long n, bool) {
    auto& s = b.src();
    const std::string& name = op.name;
    if (name == "exp" || name == "log" || name == "to_rotation_vector") {
        const bool domain = name != "exp";
        quaternion_classes(b, n, domain, name != "exp", one_quaternion);
        if (name == "exp") {
            for (int k = 10; k <= 60; k += 10)
                b.add({Q{s.uniform(), std::ldexp(s.uniform(), -k), 0, std::ldexp(s.uniform(), -k)}}, {"SmallAngle"},
                      "vector part ~ 2^-" + std::to_string(k));
            b.add({Q{0.5, 0, 0, 0}}, {"ZeroVector"}, "a real quaternion");
            b.add({Q{-3, 0, 0, 0}}, {"ZeroVector"}, "a negative real quaternion");
            for (int i = 0; i < 8; ++i)
                b.add({Q{s.uniform(-20, 20), s.uniform(-50, 50), s.uniform(-50, 50), s.uniform(-50, 50)}},
                      {"AngleAbovePi"}, "|v| up to 87: many turns");
        }
        if (name == "log") {
            for (auto& c : b.take()) {  // a negative real has many logarithms: leave those out
                const auto& q = c.inputs[0];
                if (!(q[1] == 0 && q[2] == 0 && q[3] == 0 && q[0] < 0)) b.add(c.inputs, c.flags, c.comment);
            }
        }
    } else if (name == "from_rotation_vector") {
        for (long i = 0; i < n; ++i) b.add({random_vec(s)}, {"Random"}, "components in [-1, 1)");
        for (long i = 0; i < n / 4; ++i) {
            const int k = 2 + static_cast<int>(s.below(8));
            b.add({scaled(random_vec(s), k)}, {"AngleAbovePi"}, "length up to 1000");
        }
        for (int k = 10; k <= 60; k += 5)
            b.add({scaled(unit_axis(s), -k)}, {"SmallAngle", "NearIdentity"}, "length 2^-" + std::to_string(k));
        b.add({V{0, 0, 0}}, {"ZeroVector"}, "zero: the identity");
        b.add({V{nan_, 0, 0}}, {"NonFinite"}, "NaN");
    } else {
        no_cases_for(op);
    }
}

void slerp_cases(builder& b, const operation_info& op, long n, bool) {
    const std::string& name = op.name;
    if (name != "slerp" && name != "angle_between") no_cases_for(op);
    auto& s = b.src();
    const bool sl = name == "slerp";
    auto t = [&]() { return std::vector<double>{s.uniform(0, 1)}; };
    auto wrap = [&](const Q& a, const Q& c, std::vector<double> tt) {
        values v{a, c};
        if (sl) v.push_back(std::move(tt));
        return v;
    };
    for (long i = 0; i < n; ++i) {
        const Q a = unit_random(s), c = unit_random(s);
        double d = 0;
        for (std::size_t j = 0; j < 4; ++j) d += a[j] * c[j];
        std::vector<std::string> f = {"Random"};
        if (d < 0) f.push_back("Antipodal");
        b.add(wrap(a, c, t()), f, "two uniform rotations");
    }
    for (long i = 0; i < n / 4; ++i) {
        const Q a = scaled(unit_random(s), 5), c = scaled(unit_random(s), -7);
        b.add(wrap(a, c, t()), {"NonUnit"}, "non-unit inputs");
        if (sl) {
            const Q a2 = unit_random(s), c2 = unit_random(s);
            b.add(wrap(a2, c2, {s.uniform(-2, 3)}), {"Extrapolation"}, "t in [-2, 3)");
        }
    }
    for (int k = 20; k <= 60; k += 5) {
        const Q a = unit_random(s), d = rotation(unit_axis(s), mp(1) / pow(mp(2), k));
        const quatref::ref::quat<mp> am{mp(a[0]), mp(a[1]), mp(a[2]), mp(a[3])}, dm{mp(d[0]), mp(d[1]), mp(d[2]), mp(d[3])};
        const auto p = quatref::ref::hamilton(am, dm);
        const Q c = {rd(p.w), rd(p.x), rd(p.y), rd(p.z)};
        b.add(wrap(a, c, {0.25}), {"NearlyEqual"}, "2^-" + std::to_string(k) + " rad apart");
        b.add(wrap(a, Q{-c[0], -c[1], -c[2], -c[3]}, {0.75}), {"NearlyEqual", "Antipodal"},
              "2^-" + std::to_string(k) + " rad apart, opposite signs");
    }
    if (sl) {
        const Q a = unit_random(s), c = unit_random(s);
        b.add(wrap(a, c, {0.0}), {"Structured"}, "t = 0");
        b.add(wrap(a, c, {1.0}), {"Structured"}, "t = 1");
        b.add(wrap(Q{1, 0, 0, 0}, Q{0, 1, 0, 0}, {0.5}), {"Orthogonal"}, "identity and a half turn",
              "EitherArcAtOrthogonal");
        b.add(wrap(Q{0.5, 0.5, 0.5, 0.5}, Q{0.5, -0.5, -0.5, 0.5}, {0.25}), {"Orthogonal"},
              "dot product exactly 0", "EitherArcAtOrthogonal");
    } else {
        const Q a = unit_random(s);
        b.add(wrap(a, Q{-a[0], -a[1], -a[2], -a[3]}, {}), {"Antipodal"}, "q and -q: angle 0");
        b.add(wrap(Q{1, 0, 0, 0}, Q{0, 0, 1, 0}, {}), {"Orthogonal", "Structured"}, "angle pi exactly");
    }
    b.add(wrap(Q{0, 0, 0, 0}, unit_random(s), {0.5}), {"ZeroQuaternion"}, "zero first input");
    b.add(wrap(unit_random(s), Q{nan_, 0, 0, 0}, {0.5}), {"NonFinite"}, "NaN input");
    if (sl) {
        const Q a = unit_random(s), c = unit_random(s);
        b.add(wrap(a, c, {nan_}), {"NonFinite"}, "NaN t");
    }
}

}  // namespace quatref::vec::cases_detail

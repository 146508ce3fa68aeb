// Case builders of the rotation operator and its representations: the families
// axis_angle (from_axis_angle, to_axis_angle), rotate, matrix (to_matrix) and
// from_matrix (Shepperd's method: every pivot, ties between pivots,
// non-orthogonal, reflected and singular matrices). Same rules as cases.cpp:
// our own integer-to-double mapping, transcendental values computed in MPFR
// and rounded once, at most one random draw per full-expression argument list.
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <cmath>
#include <string>
#include <utility>

namespace quatref::vec::cases_detail {

void axis_angle_cases(builder& b, const operation_info& op, long n, bool) {
    auto& s = b.src();
    const std::string& name = op.name;
    if (name == "to_axis_angle") {
        quaternion_classes(b, n, true, true, one_quaternion);
    } else if (name == "from_axis_angle") {
        for (long i = 0; i < n; ++i)
            b.add({unit_axis(s), {s.uniform(-3.14159, 3.14159)}}, {"Random"}, "unit axis, angle in (-pi, pi)");
        for (long i = 0; i < n / 4; ++i) {
            const int k = static_cast<int>(s.below(41)) - 20;
            b.add({scaled(random_vec(s), k), {s.uniform(-3, 3)}}, {"NonUnit"}, "axis of any length: it is normalised");
            b.add({unit_axis(s), {s.uniform(-1000, 1000)}}, {"AngleAbovePi"}, "angle up to 1000 rad");
        }
        for (int k = 10; k <= 60; k += 5) {
            b.add({unit_axis(s), {std::ldexp(1.0, -k)}}, {"NearIdentity"}, "angle 2^-" + std::to_string(k));
            b.add({unit_axis(s), {rd(quatref::ref::pi<mp>() - mp(1) / pow(mp(2), k))}}, {"NearPi"},
                  "angle pi - 2^-" + std::to_string(k) + " (rounded)");
        }
        b.add({V{1, 0, 0}, {rd(quatref::ref::pi<mp>())}}, {"NearPi"}, "angle = double(pi), just below pi");
        b.add({V{0, 0, 0}, {1.0}}, {"ZeroAxis"}, "zero axis");
        b.add({V{0, 0, 0}, {0.0}}, {"ZeroAxis"}, "zero axis, zero angle");
        b.add({V{1, 0, 0}, {nan_}}, {"NonFinite"}, "NaN angle");
        b.add({V{inf, 0, 0}, {1.0}}, {"NonFinite"}, "infinite axis");
        b.add({scaled(unit_axis(s), 1000), {1.0}}, {"Huge", "NonUnit"}, "axis of length 2^1000");
        b.add({scaled(unit_axis(s), -1060), {1.0}}, {"Subnormal", "NonUnit"}, "subnormal axis");
    } else {
        no_cases_for(op);
    }
}

void rotate_cases(builder& b, const operation_info& op, long n, bool) {
    if (op.name != "rotate") no_cases_for(op);
    auto& s = b.src();
    quaternion_classes(b, n, true, true, [&](const Q& q) { return values{q, random_vec(s)}; });
    for (long i = 0; i < n / 8; ++i) {
        b.add({unit_random(s), scaled(random_vec(s), 900)}, {"Huge"}, "vector ~ 2^900");
        b.add({unit_random(s), scaled(random_vec(s), -1000)}, {"Tiny"}, "vector ~ 2^-1000");
    }
    b.add({unit_random(s), V{nan_, 0, 1}}, {"NonFinite"}, "NaN in the vector");
}

void matrix_cases(builder& b, const operation_info& op, long n, bool) {
    if (op.name != "to_matrix") no_cases_for(op);
    quaternion_classes(b, n, true, true, one_quaternion);
}

void from_matrix_cases(builder& b, const operation_info& op, long n, bool) {
    if (op.name != "from_matrix") no_cases_for(op);
    auto& s = b.src();
    const bool passive = b.conv().sense == "passive";
    auto mat = [&](const Q& q) { return matrix_of(q, passive); };
    for (long i = 0; i < n; ++i) {
        const auto m = mat(unit_random(s));
        std::vector<std::string> f = {"Random"};
        if (trace9(m) < 0) f.push_back("TraceNegative");
        b.add({m}, f, "the rounded matrix of a uniform rotation");
    }
    for (int k = 10; k <= 50; k += 10) {
        b.add({mat(rotation(unit_axis(s), mp(1) / pow(mp(2), k)))}, {"NearIdentity"},
              "rotation by 2^-" + std::to_string(k));
        b.add({mat(rotation(unit_axis(s), quatref::ref::pi<mp>() - mp(1) / pow(mp(2), k)))},
              {"NearPi", "TraceNegative"}, "rotation by pi - 2^-" + std::to_string(k));
    }
    for (int i = 0; i < 4; ++i) {  // each Shepperd branch as the only good pivot: a half turn about axis i
        Q q = {0, 0, 0, 0};
        q[static_cast<std::size_t>(i)] = 1;
        b.add({mat(q)}, {"Structured", i ? "ExactlyPi" : "Identity"}, "pivot q" + std::to_string(i) + " only");
    }
    const double h = 0.5;
    b.add({mat({h, h, h, h})}, {"Structured", "ShepperdBoundary"}, "all four pivots equal");
    b.add({mat({0, 0.6, 0.8, 0})}, {"Structured", "ExactlyPi", "TraceNegative"}, "half turn about (0.6, 0.8, 0)");
    for (long i = 0; i < n / 8; ++i) {  // two equal largest components
        // a >= rest needs a^2 >= (1 - c^2) / 3; rest^2 = 1 - 2 a^2 - c^2 >= 0 needs a^2 <= (1 - c^2) / 2.
        const double a = s.uniform(0.58, 0.68), c = s.uniform(-0.2, 0.2);
        const mp rest = sqrt(mp(1) - mp(2) * mp(a) * mp(a) - mp(c) * mp(c));
        const std::size_t p = s.below(4), q2 = (p + 1 + s.below(3)) % 4;
        Q q = {0, 0, 0, 0};
        q[p] = a;
        q[q2] = s.coin() ? a : -a;
        std::size_t others[2], k = 0;
        for (std::size_t j = 0; j < 4; ++j)
            if (j != p && j != q2) others[k++] = j;
        q[others[0]] = c;
        q[others[1]] = rd(rest);
        b.add({mat(q)}, {"ShepperdBoundary"}, "two equal largest |q_i|");
    }
    for (long i = 0; i < n / 4; ++i) {
        auto m = mat(unit_random(s));
        const int k = 10 + static_cast<int>(s.below(20));
        for (double& e : m) e += std::ldexp(s.uniform(), -k);
        b.add({m}, {"NonOrthogonal"}, "rotation + 2^-" + std::to_string(k) + " noise");
    }
    {
        auto m = mat(unit_random(s));
        for (double& e : m) e *= 3;
        b.add({m}, {"NonOrthogonal"}, "3 times a rotation");
        auto r = mat(unit_random(s));
        for (double& e : r) e = -e;
        b.add({r}, {"Reflection"}, "minus a rotation");
        b.add({std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, -1}}, {"Reflection", "Structured"}, "diag(1, 1, -1)");
        auto sw = mat(unit_random(s));
        for (int j = 0; j < 3; ++j) std::swap(sw[static_cast<std::size_t>(j)], sw[static_cast<std::size_t>(3 + j)]);
        b.add({sw}, {"Reflection"}, "a rotation with two rows swapped");
        b.add({std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 0}}, {"Singular", "Structured"}, "diag(1, 1, 0)");
        b.add({std::vector<double>{1, 2, 3, 2, 4, 6, 0, 0, 1}}, {"Singular"}, "two parallel rows");
        auto bad = mat(unit_random(s));
        bad[4] = nan_;
        b.add({bad}, {"NonFinite"}, "NaN entry");
        bad[4] = inf;
        b.add({bad}, {"NonFinite"}, "infinite entry");
    }
}

}  // namespace quatref::vec::cases_detail

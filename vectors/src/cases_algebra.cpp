// Case builders of the quaternion algebra: the families algebra (add,
// subtract, scale, conjugate), product, norm (squared_norm, norm, normalize,
// inverse) and error_quaternion. Same rules as cases.cpp: our own
// integer-to-double mapping, transcendental values computed in MPFR and
// rounded once, at most one random draw per full-expression argument list.
#include <quatref/vectors/cases_support.hpp>

#include <quatref/reference.hpp>

#include <cmath>
#include <string>

namespace quatref::vec::cases_detail {

namespace {

/// Two quaternion inputs (add, subtract, product, error_quaternion): random,
/// unit, scaled, huge, tiny, subnormal and wide-range pairs; cancelling pairs
/// for product and subtract; error_quaternion's refused and nearly equal
/// attitudes; with `curated`, small integer pairs.
void two_quaternion_cases(builder& b, const std::string& name, long n, bool curated) {
    auto& s = b.src();
    const bool domain = name == "error_quaternion";
    for (long i = 0; i < n; ++i) b.add({random_quat(s), random_quat(s)}, {"Random"}, "components in [-1, 1)");
    for (long i = 0; i < n / 2; ++i) b.add({unit_random(s), unit_random(s)}, {"Random"}, "two uniform rotations");
    for (long i = 0; i < n / 4; ++i) {
        const int k1 = static_cast<int>(s.below(41)) - 20, k2 = static_cast<int>(s.below(41)) - 20;
        b.add({scaled(unit_random(s), k1 ? k1 : 3), scaled(unit_random(s), k2 ? k2 : -3)}, {"NonUnit"},
              "unit quaternions times 2^k1, 2^k2");
    }
    for (long i = 0; i < n / 8; ++i) {
        const int k = 400 + static_cast<int>(s.below(100));
        b.add({scaled(unit_random(s), k), scaled(unit_random(s), name == "add" || name == "subtract" ? k : -k)},
              {"Huge", "NonUnit"}, "magnitudes 2^400 .. 2^500");
        b.add({scaled(unit_random(s), -k), scaled(unit_random(s), name == "add" || name == "subtract" ? -k : -200)},
              {"Tiny", "NonUnit"}, "magnitudes 2^-500 .. 2^-400 (and 2^-200)");
        Q a = random_quat(s), c = random_quat(s);
        const std::size_t at = s.below(4);
        a[at] = random_subnormal(s);
        b.add({a, c}, {"Subnormal"}, "a subnormal component among ordinary ones");
        Q w(4), z(4);
        for (double& x : w) x = s.with_exponent(-250, 250);
        for (double& x : z) x = s.with_exponent(-250, 250);
        b.add({w, z}, {"WideRange", "NonUnit"}, "components with exponents from -250 to 250");
    }
    if (name == "product" || name == "subtract") {
        for (long i = 0; i < n / 4; ++i) {  // a (.) b with a nearly (x) or exactly a multiple of b*'s inverse
            const Q a = unit_random(s);
            const Q c = {a[0], -a[1], -a[2], -a[3]};
            Q bq = name == "product" ? c : a;
            const std::size_t at = s.below(4);
            bq[at] += std::ldexp(s.uniform(), -30);
            b.add({a, bq}, {"Cancellation"},
                  name == "product" ? "a (.) ~a*: the vector part cancels" : "a - ~a: every component cancels");
        }
    }
    if (domain) {
        b.add({unit_random(s), Q{0, 0, 0, 0}}, {"ZeroQuaternion"}, "desired attitude is zero");
        b.add({unit_random(s), Q{nan_, 0, 0, 1}}, {"NonFinite"}, "NaN in the desired attitude");
        b.add({Q{inf, 0, 0, 1}, unit_random(s)}, {"NonFinite"}, "infinity in the current attitude");
        for (int k = 10; k <= 50; k += 10) {
            const Q q = unit_random(s);
            const Q d = rotation(unit_axis(s), mp(1) / pow(mp(2), k));
            const quatref::ref::quat<mp> qm{mp(q[0]), mp(q[1]), mp(q[2]), mp(q[3])},
                dm{mp(d[0]), mp(d[1]), mp(d[2]), mp(d[3])};
            const auto p = quatref::ref::hamilton(qm, dm);
            b.add({q, Q{rd(p.w), rd(p.x), rd(p.y), rd(p.z)}}, {"NearlyEqual"},
                  "desired attitude 2^-" + std::to_string(k) + " rad from the current one");
        }
    }
    if (curated) {
        b.add({Q{0, 1, 0, 0}, Q{0, 0, 1, 0}}, {"Structured"}, "i and j");
        b.add({Q{0, 0, 1, 0}, Q{0, 1, 0, 0}}, {"Structured"}, "j and i");
        b.add({Q{1, 2, 3, 4}, Q{5, 6, 7, 8}}, {"Structured"}, "small integers");
    }
}

}  // namespace

void algebra_cases(builder& b, const operation_info& op, long n, bool curated) {
    auto& s = b.src();
    const std::string& name = op.name;
    if (name == "add" || name == "subtract") {
        two_quaternion_cases(b, name, n, curated);
    } else if (name == "scale") {
        for (long i = 0; i < n; ++i) b.add({{s.uniform()}, random_quat(s)}, {"Random"}, "s and components in [-1, 1)");
        for (long i = 0; i < n / 4; ++i) {
            b.add({{s.with_exponent(400, 500)}, scaled(random_quat(s), 400)}, {"Huge"}, "s ~ 2^450, |a| ~ 2^400");
            b.add({{s.with_exponent(-500, -400)}, scaled(random_quat(s), -500)}, {"Tiny", "Subnormal"},
                  "products in the subnormal range");
        }
    } else if (name == "conjugate") {
        quaternion_classes(b, n, false, false, one_quaternion);
    } else {
        no_cases_for(op);
    }
}

void product_cases(builder& b, const operation_info& op, long n, bool curated) {
    if (op.name != "product") no_cases_for(op);
    two_quaternion_cases(b, op.name, n, curated);
}

void norm_cases(builder& b, const operation_info& op, long n, bool) {
    const std::string& name = op.name;
    if (!(name == "squared_norm" || name == "norm" || name == "normalize" || name == "inverse")) no_cases_for(op);
    const bool domain = name == "normalize" || name == "inverse";
    quaternion_classes(b, n, domain, name == "normalize", one_quaternion);
    if (!domain) b.add({Q{0, 0, 0, 0}}, {"ZeroQuaternion"}, "zero has norm zero (a valid answer)");
}

void error_quaternion_cases(builder& b, const operation_info& op, long n, bool curated) {
    if (op.name != "error_quaternion") no_cases_for(op);
    two_quaternion_cases(b, op.name, n, curated);
}

}  // namespace quatref::vec::cases_detail

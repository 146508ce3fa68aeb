// Backend agreement: every operation computed on the same inputs by MPFR and
// by cpp_bin_float (independent arithmetic and elementary functions). The
// inputs are 192-bit dyadic rationals, exact in both 201-bit backends, so any
// difference is the backends' own. Each row reports the smallest number of
// agreeing decimal digits seen, -log10(|x_mpfr - x_bin|_inf / |x_mpfr|_inf);
// the floor is 50 digits (three times double's 17, and the precision later
// used to certify golden vectors). The elementary functions are measured in
// ulps of cpp_bin_float instead: MPFR rounds them correctly, so the difference
// is cpp_bin_float's error (+ 1/2 ulp). The identity bounds (VERIFICATION.md)
// assume an error of at most KAPPA ulps of max(1, |f(x)|) — 4 for sin, cos,
// atan2, sqrt and cbrt, 16 for exp and log (measured: 4.3 and 7.8) — absolute for
// values below 1. (Relative to |f(x)|, cpp_bin_float's sin and cos lose
// accuracy near their zeros — tens of ulps — which is why the unit is this.)
#include "check_support.hpp"

#include <functional>
#include <map>

namespace quatref::verify {
namespace {

using namespace detail;
using cmp_real = mpfr_real_t<80>;  // both results are compared in this type
constexpr double digits_floor = 50;
constexpr double kappa_trig_ulps = 4;    // sin, cos, atan2, sqrt, cbrt
constexpr double kappa_exp_log_ulps = 16; // exp, log

template <class T>
cmp_real widen(const T& x) {
    return cmp_real(x.str(0, std::ios_base::scientific));
}

/// One named operation's outputs as a flat list of numbers.
template <class T>
using outputs = std::vector<std::pair<std::string, std::vector<T>>>;

template <class T> void put(std::vector<T>& o, const quat<T>& q) { o.insert(o.end(), {q.w, q.x, q.y, q.z}); }
template <class T> void put(std::vector<T>& o, const vec3<T>& v) { o.insert(o.end(), {v.x, v.y, v.z}); }
template <class T> void put(std::vector<T>& o, const mat3<T>& m) {
    for (const auto& r : m.m) o.insert(o.end(), r.begin(), r.end());
}
template <class T> void put(std::vector<T>& o, const T& x) { o.push_back(x); }

template <class T>
outputs<T> compute_case(splitmix64& g) {
    const quat<T> a = random_quat<T>(g), b = random_quat<T>(g);
    const vec3<T> v = random_vec3<T>(g), w = random_vec3<T>(g);
    const T s = uniform_signed<T>(g), t = uniform_signed<T>(g);
    const quat<T> q = normalize(a), p = normalize(b);
    mat3<T> M = active_matrix(q);
    for (auto& r : M.m)
        for (auto& e : r) e += uniform_signed<T>(g) / T(1024);
    const T dt = (s + T(1)) / T(2);
    outputs<T> o;
    auto rec = [&o](const char* name, auto&&... xs) {
        std::vector<T> vals;
        (put(vals, xs), ...);
        o.emplace_back(name, std::move(vals));
    };
    using std::atan2;
    using std::cbrt;
    using std::cos;
    using std::exp;
    using std::log;
    using std::sin;
    using std::sqrt;
    rec("sin (elementary)", sin(T(4) * s), sin(s / T(1 << 20)));
    rec("cos (elementary)", cos(T(4) * s));
    rec("atan2 (elementary)", atan2(s, t));
    rec("exp (elementary)", exp(T(8) * s));
    rec("log (elementary)", log(abs_(s)), log(T(1) + s / T(1 << 20)));
    rec("sqrt, cbrt (elementary)", sqrt(abs_(s)), cbrt(s));
    rec("pi (constant)", pi<T>());
    rec("hamilton product", hamilton(a, b));
    rec("shuster product", shuster(a, b));
    rec("inverse", inverse(a));
    rec("norm", norm(a));
    rec("normalize", q);
    const axis_angle<T> aa = to_axis_angle(q);
    rec("to_axis_angle", aa.axis, aa.angle);
    rec("from_axis_angle", from_axis_angle(v, T(3) * s));
    rec("rotate", rotate(a, v));
    rec("active_matrix", active_matrix(a));
    rec("passive_matrix", passive_matrix(a));
    rec("nearest_rotation", nearest_rotation(M));
    rec("quaternion_from_active_matrix", quaternion_from_active_matrix(M));
    rec("davenport_quaternion", davenport_quaternion(M));
    rec("error_quaternion", error_quaternion(product_rule::shuster, a, b));
    rec("propagate", propagate(a, w, dt));
    rec("exp", ref::exp(a));
    rec("log", ref::log(a));
    rec("to_rotation_vector", to_rotation_vector(a));
    rec("slerp", slerp(q, p, T(2) * t));
    rec("angle_between", angle_between(a, b));
    {
        std::vector<T> from, to;
        for (const euler_sequence& e : all_euler_sequences()) {
            put(from, from_euler(e, T(3) * v));
            put(to, to_euler(e, a));
        }
        o.emplace_back("from_euler (24 sequences)", std::move(from));
        o.emplace_back("to_euler (24 sequences)", std::move(to));
    }
    rec("Rodrigues parameters", to_rodrigues(a), from_rodrigues(T(4) * v), compose_rodrigues(v, w), rodrigues_rate(v, w));
    rec("modified Rodrigues parameters", to_mrp(a), from_mrp(T(2) * v), mrp_shadow(v), mrp_rate(v, w));
    return o;
}

}  // namespace

std::vector<check> backend_agreement_checks(const options& opt) {
    splitmix64 gm(opt.seed), gb(opt.seed);
    std::vector<check> rows;
    for (int k = 0; k < opt.cases; ++k) {
        const auto om = compute_case<mpfr_real>(gm);
        const auto ob = compute_case<bin_real>(gb);
        if (rows.empty())
            for (const auto& [name, vals] : om) {
                if (name.find("(elementary)") != std::string::npos)
                    rows.push_back({"agreement", name, "-", "mpfr~cpp_bin_float", "ulp", 0, 0,
                                    name.starts_with("exp") || name.starts_with("log") ? kappa_exp_log_ulps
                                                                                       : kappa_trig_ulps});
                else
                    rows.push_back({"agreement", name, "-", "mpfr~cpp_bin_float", "digits", 0, 1000, digits_floor});
            }
        for (std::size_t i = 0; i < om.size(); ++i) {
            cmp_real diff(0), mag(0);
            for (std::size_t j = 0; j < om[i].second.size(); ++j) {
                const cmp_real xm = widen(om[i].second[j]), xb = widen(ob[i].second[j]);
                diff = std::max(diff, abs_(cmp_real(xm - xb)));
                mag = std::max(mag, abs_(xm));
            }
            check& r = rows[i];
            ++r.cases;
            if (r.unit == "ulp") {  // componentwise, in ulps of max(1, |f|)
                const cmp_real eps(std::numeric_limits<bin_real>::epsilon());
                for (std::size_t j = 0; j < om[i].second.size(); ++j) {
                    const cmp_real xm = widen(om[i].second[j]), xb = widen(ob[i].second[j]);
                    const cmp_real scale = std::max(cmp_real(1), abs_(xm));
                    r.worst = std::max(r.worst, static_cast<double>(abs_(cmp_real(xm - xb)) / scale / eps));
                }
            } else {
                r.worst = std::min(r.worst, diff == 0 ? double(80) : -static_cast<double>(log10(diff / mag)));
            }
        }
    }
    return rows;
}

}  // namespace quatref::verify

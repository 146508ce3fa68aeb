// The only translation unit that instantiates the reference for the
// generator (four scalar types: two backends at two precisions).
#include "evaluate.hpp"

#include <quatref/reference.hpp>

#include <cmath>
#include <limits>

namespace quatref::vec {

namespace {

using namespace quatref::ref;

template <class T>
using outputs = std::vector<std::vector<T>>;

template <class T>
quat<T> q_of(const std::vector<double>& v) {
    return {T(v[0]), T(v[1]), T(v[2]), T(v[3])};
}
template <class T>
vec3<T> v_of(const std::vector<double>& v) {
    return {T(v[0]), T(v[1]), T(v[2])};
}
template <class T>
mat3<T> m_of(const std::vector<double>& v) {
    mat3<T> m;
    for (int i = 0; i < 9; ++i) m.m[i / 3][i % 3] = T(v[static_cast<std::size_t>(i)]);
    return m;
}
template <class T> std::vector<T> fl(const quat<T>& q) { return {q.w, q.x, q.y, q.z}; }
template <class T> std::vector<T> fl(const vec3<T>& v) { return {v.x, v.y, v.z}; }
template <class T> std::vector<T> fl(const mat3<T>& m) {
    std::vector<T> r;
    for (const auto& row : m.m) r.insert(r.end(), row.begin(), row.end());
    return r;
}

/// Every answer of the case (one, or the alternatives of an ambiguity) and
/// the normwise scale. Throws invalid_input when the reference refuses.
template <class T>
std::vector<outputs<T>> compute(const test_case& c, T& scale) {
    const auto& in = c.inputs;
    const std::string& op = c.op;
    const bool shus = c.conv.product == "shuster", passive = c.conv.sense == "passive";
    scale = T(1);
    auto single = [](std::vector<T> v) { return std::vector<outputs<T>>{{std::move(v)}}; };
    if (op == "add") return single(fl(add(q_of<T>(in[0]), q_of<T>(in[1]))));
    if (op == "subtract") return single(fl(subtract(q_of<T>(in[0]), q_of<T>(in[1]))));
    if (op == "scale") return single(fl(ref::scale(T(in[0][0]), q_of<T>(in[1]))));
    if (op == "conjugate") return single(fl(conjugate(q_of<T>(in[0]))));
    if (op == "product") {
        const quat<T> a = q_of<T>(in[0]), b = q_of<T>(in[1]);
        scale = norm(a) * norm(b);
        return single(fl(shus ? shuster(a, b) : hamilton(a, b)));
    }
    if (op == "squared_norm") return single({squared_norm(q_of<T>(in[0]))});
    if (op == "norm") return single({norm(q_of<T>(in[0]))});
    if (op == "normalize") return single(fl(normalize(q_of<T>(in[0]))));
    if (op == "inverse") return single(fl(inverse(q_of<T>(in[0]))));
    if (op == "from_axis_angle") return single(fl(from_axis_angle(v_of<T>(in[0]), T(in[1][0]))));
    if (op == "to_axis_angle") {
        const axis_angle<T> aa = to_axis_angle(q_of<T>(in[0]));
        std::vector<outputs<T>> r = {{fl(aa.axis), {aa.angle}}};
        if (c.ambiguity == "EitherAxisSignAtPi") r.push_back({fl(-aa.axis), {aa.angle}});
        return r;
    }
    if (op == "rotate") {
        const vec3<T> v = v_of<T>(in[1]);
        scale = length(v);
        return single(fl(passive ? rotate_passive(q_of<T>(in[0]), v) : ref::rotate(q_of<T>(in[0]), v)));
    }
    if (op == "to_matrix") return single(fl(passive ? passive_matrix(q_of<T>(in[0])) : active_matrix(q_of<T>(in[0]))));
    if (op == "from_matrix")
        return single(fl(passive ? quaternion_from_passive_matrix(m_of<T>(in[0]))
                                 : quaternion_from_active_matrix(m_of<T>(in[0]))));
    if (op == "error_quaternion") {
        // eq. 23 read with the convention's own product: q (.) qd^-1 or q (x) qd^-1.
        const quat<T> q = q_of<T>(in[0]), qd = q_of<T>(in[1]);
        const quat<T> r = shus ? error_quaternion(q, qd) : detail::named("error_quaternion", [&] {
            detail::require_finite(q, "error_quaternion");
            return hamilton(q, inverse(qd));
        });
        scale = norm(q) / norm(qd);
        return single(fl(r));
    }
    if (op == "derivative") {
        const quat<T> q = q_of<T>(in[0]);
        const vec3<T> w = v_of<T>(in[1]);
        scale = norm(q) * length(w) / T(2);
        return single(fl(derivative_eq25(q, w)));
    }
    if (op == "propagate") {
        const quat<T> q = q_of<T>(in[0]);
        const quat<T> r = propagate(q, v_of<T>(in[1]), T(in[2][0]));
        scale = norm(q);
        return single(fl(r));
    }
    if (op == "exp") {
        const quat<T> r = ref::exp(q_of<T>(in[0]));
        scale = norm(r);
        return single(fl(r));
    }
    if (op == "log") {
        const quat<T> r = ref::log(q_of<T>(in[0]));
        scale = std::max(T(1), norm(r));
        return single(fl(r));
    }
    if (op == "from_rotation_vector") return single(fl(from_rotation_vector(v_of<T>(in[0]))));
    if (op == "to_rotation_vector") {
        const vec3<T> r = to_rotation_vector(q_of<T>(in[0]));
        std::vector<outputs<T>> out = {{fl(r)}};
        if (c.ambiguity == "EitherAxisSignAtPi") out.push_back({fl(-r)});
        return out;
    }
    if (op == "slerp") {
        const quat<T> a = q_of<T>(in[0]), b = q_of<T>(in[1]);
        const T t(in[2][0]);
        std::vector<outputs<T>> out = {{fl(slerp(a, b, t))}};
        if (c.ambiguity == "EitherArcAtOrthogonal") out.push_back({fl(slerp(a, negate(b), t))});
        return out;
    }
    if (op == "angle_between") return single({angle_between(q_of<T>(in[0]), q_of<T>(in[1]))});
    if (const std::string seq = euler_sequence_of(op); !seq.empty()) {
        const euler_sequence es = parse_euler_sequence(seq);
        if (op.rfind("from_", 0) == 0) return single(fl(from_euler(es, v_of<T>(in[0]))));
        // to_euler: the scale is the angles' condition number kappa = 1/|cos b|
        // (Tait-Bryan) or 1/|sin b| (proper), infinite at gimbal lock, where
        // only the rotation and the ranges are judged (vectors/README.md).
        // matrix_to_euler: the same, for the quaternion of the nearest rotation.
        const quat<T> q = op.rfind("matrix_", 0) == 0
                              ? detail::named(op.c_str(), [&] { return quaternion_from_active_matrix(m_of<T>(in[0])); })
                              : q_of<T>(in[0]);
        const vec3<T> e = to_euler(es, q);
        using std::cos;
        using std::sin;
        const T cb = es.proper() ? sin(e.y) : cos(e.y);
        scale = at_gimbal_lock(es, q) || cb == T(0) ? std::numeric_limits<T>::infinity() : T(1) / detail::abs_of(cb);
        return single(fl(e));
    }
    // CONVENTIONS.md section 14; the normwise scales are those of vectors/README.md.
    if (op == "to_rodrigues") {
        const vec3<T> g = to_rodrigues(q_of<T>(in[0]));
        scale = length(g);
        return single(fl(g));
    }
    if (op == "from_rodrigues") return single(fl(from_rodrigues(v_of<T>(in[0]))));
    if (op == "compose_rodrigues") {
        const vec3<T> g2 = v_of<T>(in[0]), g1 = v_of<T>(in[1]);
        const vec3<T> g = compose_rodrigues(g2, g1);
        const T n1 = length(g1), n2 = length(g2);
        scale = (n1 + n2 + n1 * n2 + length(g) * (T(1) + n1 * n2)) / detail::abs_of(T(1) - dot(g2, g1));
        return single(fl(g));
    }
    if (op == "rodrigues_rate") {
        const vec3<T> g = v_of<T>(in[0]), w = v_of<T>(in[1]);
        scale = (T(1) + length(g)) * (T(1) + length(g)) * length(w) / T(2);
        return single(fl(rodrigues_rate(g, w)));
    }
    if (op == "to_mrp") {
        const vec3<T> p = to_mrp(q_of<T>(in[0]));
        std::vector<outputs<T>> out = {{fl(p)}};
        if (c.ambiguity == "EitherAxisSignAtPi") out.push_back({fl(-p)});
        return out;
    }
    if (op == "from_mrp") return single(fl(from_mrp(v_of<T>(in[0]))));
    if (op == "mrp_shadow") return single(fl(mrp_shadow(v_of<T>(in[0]))));
    if (op == "mrp_rate") {
        const vec3<T> p = v_of<T>(in[0]), w = v_of<T>(in[1]);
        scale = (T(1) + length(p)) * (T(1) + length(p)) * length(w) / T(4);
        return single(fl(mrp_rate(p, w)));
    }
    throw std::invalid_argument("evaluate: no reference for operation " + op);
}

template <class T>
double to_double(const T& x) {
    return static_cast<double>(x);  // correct rounding to nearest (mpfr_get_d / cpp_bin_float convert_to)
}
/// Correctly rounded to the case's format: to double, or to float (mpfr_get_flt /
/// cpp_bin_float convert_to<float>: one rounding, with float's subnormals and
/// overflow; never through double, which could round twice), held as a double
/// (exactly).
template <class T>
double to_format(const T& x, bool single) {
    return single ? static_cast<double>(static_cast<float>(x)) : static_cast<double>(x);
}

/// True when x is within a relative 10^-40 of the midpoint between two doubles
/// but not on it (then the working-precision value cannot decide the rounding:
/// recompute higher). A value exactly on a midpoint is the exact midpoint when
/// the computation was exact — which, at 2325 bits, sums of products of doubles
/// always are — and then the tie rounds to even, as the conversion does.
template <class T>
bool near_midpoint(const T& x, double rounded, bool exact_ties_ok, bool single) {
    if (x == T(0) || !std::isfinite(rounded)) return false;
    const float f = static_cast<float>(rounded);  // exact when single
    const double up = single ? static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity()))
                             : std::nextafter(rounded, std::numeric_limits<double>::infinity());
    const double dn = single ? static_cast<double>(std::nextafter(f, -std::numeric_limits<float>::infinity()))
                             : std::nextafter(rounded, -std::numeric_limits<double>::infinity());
    const T mid_up = (T(rounded) + T(up)) / T(2), mid_dn = (T(rounded) + T(dn)) / T(2);
    if (exact_ties_ok && (x == mid_up || x == mid_dn)) return false;
    const T tol = T(abs(x)) / pow(T(10), 40);
    return T(abs(T(x - mid_up))) < tol || T(abs(T(x - mid_dn))) < tol;
}

/// Operations whose exact result is a polynomial or rational function of the
/// inputs: at 2325 bits their results are exact (or a correctly rounded quotient).
bool polynomial_op(const std::string& op) {
    return op == "add" || op == "subtract" || op == "scale" || op == "conjugate" || op == "product" ||
           op == "squared_norm" || op == "derivative" || op == "to_matrix" || op == "to_rodrigues" ||
           op == "compose_rodrigues" || op == "rodrigues_rate" || op == "mrp_shadow" || op == "mrp_rate";
}

template <class A, class B>
bool certify(const std::vector<outputs<A>>& a, const std::vector<outputs<B>>& b, bool exact_ties_ok, bool single,
             std::string& why) {
    if (a.size() != b.size()) return why = "backends disagree on the number of answers", false;
    using wide = mpfr_real_t<800>;
    const wide tol = wide(1) / pow(wide(10), certify_digits);
    for (std::size_t k = 0; k < a.size(); ++k)
        for (std::size_t o = 0; o < a[k].size(); ++o)
            for (std::size_t i = 0; i < a[k][o].size(); ++i) {
                const A& x = a[k][o][i];
                const wide xa(x.str(0, std::ios_base::scientific)), xb(b[k][o][i].str(0, std::ios_base::scientific));
                const double d = to_format(x, single);
                if (!std::isfinite(d)) return why = single ? "the result is not finite in float" : "the result is not finite in double", false;
                if (d != to_format(b[k][o][i], single)) return why = "backends round to different values", false;
                if (xa != xb && wide(abs(wide(xa - xb))) > tol * wide(abs(xa)))
                    return why = "backends agree to fewer than 45 digits", false;
                if (near_midpoint(x, d, exact_ties_ok, single)) return why = "the value is too close to a rounding midpoint", false;
            }
    return true;
}

template <class T>
answer to_answer(const outputs<T>& o, bool single) {
    answer a;
    for (const auto& comp : o) {
        std::vector<double> r;
        std::vector<std::string> e;
        for (const T& x : comp) {
            r.push_back(to_format(x, single));
            e.push_back(x == T(0) ? std::string("0") : x.str(exact_digits - 1, std::ios_base::scientific));
        }
        a.rounded.push_back(std::move(r));
        a.exact.push_back(std::move(e));
    }
    return a;
}

/// Evaluates at one precision: returns false with `why` when not certified.
template <class A, class B>
bool evaluate_at(const test_case& c, evaluation& ev, bool exact_ties_ok, std::string& why) {
    A sa;
    B sb;
    std::vector<outputs<A>> ra;
    try {
        ra = compute<A>(c, sa);
    } catch (const invalid_input& e) {
        std::vector<outputs<B>> rb;
        try {
            rb = compute<B>(c, sb);
        } catch (const invalid_input&) {
            ev.res = result::invalid;
            ev.invalid_reason = e.what();
            return true;
        }
        why = "backends disagree on validity";
        return false;
    }
    const std::vector<outputs<B>> rb = compute<B>(c, sb);
    const bool single = c.conv.single();
    if (!certify(ra, rb, exact_ties_ok, single, why)) return false;
    ev.res = ra.size() > 1 ? result::acceptable : result::valid;
    ev.answers.clear();
    for (const auto& o : ra) ev.answers.push_back(to_answer(o, single));
    // The normwise scale in the format (its smallest normal number at least: a
    // scale of 0 would make every error infinite).
    ev.scale = single ? std::max(to_format(sa, true), static_cast<double>(std::numeric_limits<float>::min()))
                      : std::max(to_double(sa), std::numeric_limits<double>::min());
    return true;
}

}  // namespace

values compute_with(backend b, const test_case& c) {
    auto round = [](const auto& outs) {
        values v;
        for (const auto& o : outs[0]) {
            std::vector<double> d;
            for (const auto& x : o) d.push_back(to_double(x));
            v.push_back(std::move(d));
        }
        return v;
    };
    if (b == backend::mpfr) {
        mpfr_real s;
        return round(compute<mpfr_real>(c, s));
    }
    bin_real s;
    return round(compute<bin_real>(c, s));
}

evaluation evaluate(const test_case& c) {
    evaluation ev;
    std::string why;
    if (evaluate_at<mpfr_real, bin_real>(c, ev, false, why)) return ev;
    ev.precision_bits = std::numeric_limits<mpfr_real_t<700>>::digits;
    std::string why_high;
    if (evaluate_at<mpfr_real_t<700>, bin_real_t<700>>(c, ev, polynomial_op(c.op), why_high)) return ev;
    ev.certified = false;
    ev.why_not = why_high;
    return ev;
}

}  // namespace quatref::vec

// Where the generator instantiates the reference (exact_facts.cpp adds its
// rational decisions): exact rationals for the rational operations, and two
// backends at clearly different precisions with Ziv's test for the others.
#include <quatref/vectors/evaluate.hpp>

#include <quatref/vectors/exact.hpp>
#include <quatref/vectors/exact_facts.hpp>

#include <boost/multiprecision/gmp.hpp>
#include <quatref/reference.hpp>
#include <quatref/reference/two_vectors.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <type_traits>

namespace quatref::vec {

namespace {

using namespace quatref::ref;

/// The four scalar types the generator instantiates the reference with (the
/// only translation unit that does): exact rationals for the rational
/// operations; Boost cpp_bin_float at 201 bits, MPFR at 433 and at 2325 bits
/// for the others (two backends, two precisions: no shared rounding pattern).
using rational = boost::multiprecision::number<boost::multiprecision::gmp_rational, boost::multiprecision::et_off>;
using mid_real = mpfr_real_t<130>;
using high_real = mpfr_real_t<700>;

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

/// True for the exact rational type: the operations computed with it are the
/// rational ones (exact_facts.hpp, rational_op), whose scales come from a
/// multiprecision evaluation (they need square roots).
template <class T>
inline constexpr bool is_exact = std::is_same_v<T, rational>;

/// Every answer of the case (one, or the alternatives of an ambiguity) and
/// the normwise scale. Throws invalid_input when the reference refuses.
/// The rational operations come first: they are all the exact type computes.
template <class T>
std::vector<outputs<T>> compute(const test_case& c, T& scale, const exact_facts& decided) {
    const auto& in = c.inputs;
    const std::string& op = c.op;
    const bool shus = c.conv.product == "shuster", passive = c.conv.sense == "passive";
    scale = T(1);
    auto single = [](std::vector<T> v) { return std::vector<outputs<T>>{{std::move(v)}}; };
    // The normwise scale, where the metric has one, is not computed exactly
    // (it needs square roots): `if constexpr (!is_exact<T>)` below.
    if (op == "add") return single(fl(add(q_of<T>(in[0]), q_of<T>(in[1]))));
    if (op == "subtract") return single(fl(subtract(q_of<T>(in[0]), q_of<T>(in[1]))));
    if (op == "scale") return single(fl(ref::scale(T(in[0][0]), q_of<T>(in[1]))));
    if (op == "conjugate") return single(fl(conjugate(q_of<T>(in[0]))));
    if (op == "product") {
        const quat<T> a = q_of<T>(in[0]), b = q_of<T>(in[1]);
        if constexpr (!is_exact<T>) scale = norm(a) * norm(b);
        return single(fl(shus ? shuster(a, b) : hamilton(a, b)));
    }
    if (op == "squared_norm") return single({squared_norm(q_of<T>(in[0]))});
    if (op == "inverse") return single(fl(inverse(q_of<T>(in[0]))));
    if (op == "rotate") {
        const vec3<T> v = v_of<T>(in[1]);
        if constexpr (!is_exact<T>) scale = length(v);
        return single(fl(passive ? rotate_passive(q_of<T>(in[0]), v) : ref::rotate(q_of<T>(in[0]), v)));
    }
    if (op == "to_matrix") return single(fl(passive ? passive_matrix(q_of<T>(in[0])) : active_matrix(q_of<T>(in[0]))));
    if (op == "error_quaternion") {
        // eq. 23 read with the convention's own product: q (.) qd^-1 or q (x) qd^-1.
        const quat<T> q = q_of<T>(in[0]), qd = q_of<T>(in[1]);
        const quat<T> r = error_quaternion(shus ? product_rule::shuster : product_rule::hamilton, q, qd);
        if constexpr (!is_exact<T>) scale = norm(q) / norm(qd);
        return single(fl(r));
    }
    if (op == "derivative") {
        const quat<T> q = q_of<T>(in[0]);
        const vec3<T> w = v_of<T>(in[1]);
        if constexpr (!is_exact<T>) scale = norm(q) * length(w) / T(2);
        return single(fl(derivative_eq25(q, w)));
    }
    // CONVENTIONS.md section 14; the normwise scales are those of vectors/README.md.
    if (op == "to_rodrigues") {
        const vec3<T> g = to_rodrigues(q_of<T>(in[0]));
        if constexpr (!is_exact<T>) scale = length(g);
        return single(fl(g));
    }
    if (op == "compose_rodrigues") {
        const vec3<T> g2 = v_of<T>(in[0]), g1 = v_of<T>(in[1]);
        const vec3<T> g = compose_rodrigues(g2, g1);
        if constexpr (!is_exact<T>) {
            const T n1 = length(g1), n2 = length(g2);
            scale = (n1 + n2 + n1 * n2 + length(g) * (T(1) + n1 * n2)) / detail::abs_of(T(1) - dot(g2, g1));
        }
        return single(fl(g));
    }
    if (op == "rodrigues_rate") {
        const vec3<T> g = v_of<T>(in[0]), w = v_of<T>(in[1]);
        if constexpr (!is_exact<T>) scale = (T(1) + length(g)) * (T(1) + length(g)) * length(w) / T(2);
        return single(fl(rodrigues_rate(g, w)));
    }
    if (op == "from_mrp") return single(fl(from_mrp(v_of<T>(in[0]))));
    if (op == "mrp_shadow") return single(fl(mrp_shadow(v_of<T>(in[0]))));
    if (op == "mrp_rate") {
        const vec3<T> p = v_of<T>(in[0]), w = v_of<T>(in[1]);
        if constexpr (!is_exact<T>) scale = (T(1) + length(p)) * (T(1) + length(p)) * length(w) / T(4);
        return single(fl(mrp_rate(p, w)));
    }
    if constexpr (!is_exact<T>) {
        if (op == "norm") return single({norm(q_of<T>(in[0]))});
        if (op == "normalize") return single(fl(normalize(q_of<T>(in[0]))));
        if (op == "from_axis_angle") return single(fl(from_axis_angle(v_of<T>(in[0]), T(in[1][0]))));
        // A half turn's axis (rotation vector, MRP) is acceptable with either sign.
        auto either_sign = [&](const vec3<T>& v) {
            std::vector<outputs<T>> out = {{fl(v)}};
            if (c.ambiguity == "EitherAxisSignAtPi") out.push_back({fl(-v)});
            return out;
        };
        if (op == "to_axis_angle") {
            const axis_angle<T> aa = to_axis_angle(q_of<T>(in[0]));
            std::vector<outputs<T>> r = {{fl(aa.axis), {aa.angle}}};
            if (c.ambiguity == "EitherAxisSignAtPi") r.push_back({fl(-aa.axis), {aa.angle}});
            return r;
        }
        if (op == "from_matrix")
            return single(fl(passive ? quaternion_from_passive_matrix(m_of<T>(in[0]))
                                     : quaternion_from_active_matrix(m_of<T>(in[0]))));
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
        // CONVENTIONS.md section 15: the shortest arc taking a's direction to b's. The
        // rules (a x b = 0: identity or the half turn) are decided in T's arithmetic,
        // exactly for double inputs (products exact at >= 106 bits); exact_facts agrees.
        if (op == "from_two_vectors") return single(fl(from_two_vectors(v_of<T>(in[0]), v_of<T>(in[1]))));
        if (op == "to_rotation_vector") return either_sign(to_rotation_vector(q_of<T>(in[0])));
        if (op == "slerp") {
            const quat<T> a = q_of<T>(in[0]), b = q_of<T>(in[1]);
            const T t(in[2][0]);
            // The arc from the exact sign of a . b (exact_facts): at a . b = 0 both
            // arcs, b and -b, each taken as given.
            const slerp_arc arc = decided.dot_sign == 2 ? slerp_arc::shorter
                                  : decided.dot_sign < 0 ? slerp_arc::negated : slerp_arc::as_given;
            std::vector<outputs<T>> out = {{fl(slerp(a, b, t, arc))}};
            if (c.ambiguity == "EitherArcAtOrthogonal") out.push_back({fl(slerp(a, b, t, slerp_arc::negated))});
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
            // Gimbal lock as decided exactly (exact_facts), never from a rounded q.
            const vec3<T> e = to_euler(es, q, decided.lock);
            using std::cos;
            using std::sin;
            const T cb = es.proper() ? sin(e.y) : cos(e.y);
            const bool locked = decided.lock == euler_lock::detect ? at_gimbal_lock(es, q)
                                                                   : decided.lock != euler_lock::none;
            scale = locked || cb == T(0) ? std::numeric_limits<T>::infinity() : T(1) / detail::abs_of(cb);
            return single(fl(e));
        }
        if (op == "from_rodrigues") return single(fl(from_rodrigues(v_of<T>(in[0]))));
        if (op == "to_mrp") return either_sign(to_mrp(q_of<T>(in[0])));
    }
    throw std::invalid_argument("evaluate: no reference for operation " + op);
}

template <class T>
double to_double(const T& x) {
    return static_cast<double>(x);  // correct rounding to nearest (mpfr_get_d / cpp_bin_float convert_to)
}
/// Correctly rounded to the case's format: to double, or to float (one
/// rounding, never through double), held as a double (exactly).
template <class T>
double to_format(const T& x, bool single) {
    return single ? static_cast<double>(static_cast<float>(x)) : static_cast<double>(x);
}
/// The normwise scale in the format (its smallest normal number at least: a
/// scale of 0 would make every error infinite).
template <class T>
double scale_in_format(const T& s, bool single) {
    return single ? std::max(to_format(s, true), static_cast<double>(std::numeric_limits<float>::min()))
                  : std::max(to_double(s), std::numeric_limits<double>::min());
}

// ---- the rational operations: exact ------------------------------------------

/// Exact answers, rounded and written from the rationals themselves.
bool evaluate_exactly(const test_case& c, evaluation& ev) {
    const exact_facts none;
    rational unused;
    std::vector<outputs<rational>> exact;
    try {
        exact = compute<rational>(c, unused, none);
    } catch (const invalid_input& e) {
        ev.res = result::invalid;
        ev.invalid_reason = e.what();
        return true;
    }
    const bool single = c.conv.single();
    ev.res = exact.size() > 1 ? result::acceptable : result::valid;
    for (const auto& o : exact) {
        answer a;
        for (const auto& comp : o) {
            std::vector<double> r;
            std::vector<std::string> e;
            for (const rational& x : comp) {
                r.push_back(exact::round_rational(x.backend().data(), single));
                if (!std::isfinite(r.back())) {
                    ev.certified = false;
                    ev.why_not = single ? "the result is not finite in float" : "the result is not finite in double";
                    return false;
                }
                e.push_back(exact::decimal_rational(x.backend().data()));
            }
            a.rounded.push_back(std::move(r));
            a.exact.push_back(std::move(e));
        }
        ev.answers.push_back(std::move(a));
    }
    // The scale needs square roots: from the MPFR evaluation (it is the
    // metric's yardstick, not a certified value), and only where the metric
    // has one (the file carries no scale for the ulp and rotation metrics).
    if (const metric m = operation(c.op).m; m == metric::normwise || m == metric::euler) {
        mid_real s;
        compute<mid_real>(c, s, none);
        ev.scale = scale_in_format(s, single);
    }
    ev.precision_bits = 0;
    return true;
}

// ---- the irrational operations: two precisions, a bound, Ziv's test ---------

/// The constant K of the working-precision bound |computed - exact| <= K 2^-p S
/// (vectors/README.md, "How the values are certified"): the longest evaluation
/// (the polar iteration's last step, then Shepperd and to_euler) makes fewer
/// than 2^10 roundings after the last contraction, each within 2^-p of a value
/// of magnitude <= 2^4 S (the factors that can exceed S are in S), and the
/// elementary functions are within 2^2 ulps (MPFR: 1/2 ulp): K = 2^20 leaves a
/// factor 2^4 of margin. Every accepted value also checks it: the evaluation
/// at p must lie within K 2^-p S + K 2^-P S of the one at P >= 2p.
template <class T>
T bound(const T& scale) {
    using std::ldexp;
    return ldexp(scale, 20 - std::numeric_limits<T>::digits);
}

template <class T>
T max_abs(const std::vector<T>& x) {
    T m(0);
    for (const T& v : x) m = std::max(m, T(abs(v)));
    return m;
}
template <class T>
T input_length(const test_case& c, std::size_t i, std::size_t from) {
    T s(0);
    for (std::size_t k = from; k < c.inputs[i].size(); ++k) s += T(c.inputs[i][k]) * T(c.inputs[i][k]);
    return detail::sqrt_of(s);
}
/// ||M||_F ||M^-1||_F >= the 2-norm condition number of the input matrix:
/// the amplification of a relative perturbation in the nearest rotation.
template <class T>
T matrix_condition(const test_case& c) {
    const mat3<T> m = m_of<T>(c.inputs[0]);
    return detail::sqrt_of(frobenius_squared(m)) * detail::sqrt_of(frobenius_squared(inverse(m)));
}

/// The magnitude S of output `o` that the bound is stated in: the size of the
/// result, times what amplifies an error of the reference's evaluation beyond
/// it (a rounded |v| inside cos|v| for exp, t times a rounded angle for slerp,
/// the conditioning of the nearest rotation, ...); angles are judged against pi.
template <class T>
T bound_scale(const test_case& c, std::size_t o, const std::vector<T>& x, const T& kappa) {
    const std::string& op = c.op;
    const T mag = max_abs(x), one(1);
    if (op == "to_axis_angle") return o == 0 ? std::max(one, mag) : pi<T>();
    if (op == "to_rotation_vector" || op == "angle_between" || op.rfind("to_euler_", 0) == 0) return pi<T>();
    if (op == "log") return std::max(one, mag) + pi<T>();
    if (op == "exp") return mag * (one + input_length<T>(c, 0, 1));
    if (op == "from_rotation_vector") return std::max(one, mag) * (one + input_length<T>(c, 0, 0));
    if (op == "propagate") return mag * (one + input_length<T>(c, 1, 0) * T(abs(T(c.inputs[2][0]))));
    if (op == "slerp") return std::max(one, mag) * (one + T(abs(T(c.inputs[2][0]))));
    if (op == "from_matrix") return std::max(one, mag) * matrix_condition<T>(c);
    if (op.rfind("matrix_to_euler_", 0) == 0)
        return pi<T>() * matrix_condition<T>(c) * (boost::multiprecision::isinf(kappa) ? one : std::max(one, kappa));
    return mag;  // norm, normalize, from_axis_angle, from_euler, from_rodrigues, to_mrp, from_two_vectors
}

inline const std::string below_range = "a nonzero result is below the multiprecision exponent range";

struct rung_result {
    bool decided = false;       ///< every value certified at this rung
    std::string why;
};

/// One rung of the ladder: the reference at precision p (type L) and P >= 2p
/// (type H, MPFR); the exact facts override zeros and pi; everything else is
/// written only when its enclosure decides the rounding and the 44 digits.
template <class L, class H>
rung_result evaluate_rung(const test_case& c, const exact_facts& facts, evaluation& ev) {
    rung_result rr;
    L sl;
    H sh;
    std::vector<outputs<L>> xl;
    std::vector<outputs<H>> xh;
    std::string reason;
    bool invalid_l = false, invalid_h = false;
    try {
        xl = compute<L>(c, sl, facts);
    } catch (const invalid_input&) {
        invalid_l = true;
    }
    try {
        xh = compute<H>(c, sh, facts);
    } catch (const invalid_input& e) {
        invalid_h = true;
        reason = e.what();
    }
    if (invalid_l != invalid_h) return rr.why = "the two precisions disagree on validity", rr;
    // A matrix's validity is its determinant's sign, decided exactly.
    if (facts.det_sign != 2 && (facts.det_sign > 0) == invalid_h)
        return rr.why = "the validity differs from the exact determinant's sign", rr;
    if (invalid_h) {
        ev.res = result::invalid;
        ev.invalid_reason = reason;
        rr.decided = true;
        return rr;
    }
    if (xl.size() != xh.size()) return rr.why = "the two precisions disagree on the number of answers", rr;
    const bool single = c.conv.single();
    std::vector<answer> answers;
    for (std::size_t k = 0; k < xh.size(); ++k) {
        answer a;
        for (std::size_t o = 0; o < xh[k].size(); ++o) {
            const H S = bound_scale<H>(c, o, xh[k][o], sh);
            const H bh = bound(S);
            const L bl = bound(L(bound_scale<L>(c, o, xl[k][o], sl)));
            const std::vector<fact>* known = o < facts.outputs.size() ? &facts.outputs[o] : nullptr;
            std::vector<double> r;
            std::vector<std::string> e;
            for (std::size_t i = 0; i < xh[k][o].size(); ++i) {
                const fact f = known && i < known->size() ? (*known)[i] : fact::none;
                H vh = xh[k][o][i];
                const L& vl = xl[k][o][i];
                using std::isfinite;
                if (!boost::multiprecision::isfinite(vh))
                    return rr.why = single ? "the result is not finite in float" : "the result is not finite in double", rr;
                if (f == fact::zero) {
                    // Exactly 0 (exact_facts); both evaluations must be within their bounds of it.
                    if (H(abs(vh)) > bh || L(abs(vl)) > bl)
                        return rr.why = "an exact zero is computed beyond the error bound", rr;
                    r.push_back(0.0);
                    e.push_back("0");
                    continue;
                }
                if (f == fact::plus_pi) {
                    // Exactly pi, the closed end of (-pi, pi]: a rounded -pi is the same angle.
                    if (H(abs(H(abs(vh)) - pi<H>())) > bh || L(abs(L(abs(vl)) - pi<L>())) > bl)
                        return rr.why = "an exact pi is computed beyond the error bound", rr;
                    vh = pi<H>();
                } else if (H(abs(H(vh - H(vl)))) > bh + H(bl)) {
                    return rr.why = "the two precisions differ by more than their error bounds", rr;
                }
                // Ziv: the enclosure vh -+ 2 bh (2: room for the rounding of the ends).
                if (vh == H(0) && bh == H(0))  // a nonzero value (no fact says 0) flushed to 0
                    return rr.why = below_range, rr;
                const H lo = vh - H(2) * bh, hi = vh + H(2) * bh;
                const std::optional<double> d = exact::round_enclosure(lo.backend().data(), hi.backend().data(), single);
                const std::optional<std::string> digits = exact::decimal_enclosure(lo.backend().data(), hi.backend().data());
                if (!d || !digits) return rr.why = "the rounding is not decided", rr;
                if (!std::isfinite(*d))
                    return rr.why = single ? "the result is not finite in float" : "the result is not finite in double", rr;
                r.push_back(*d);
                e.push_back(*digits);
            }
            // from_matrix's canonical sign (the first nonzero component positive) is
            // taken by the reference from a rounded quaternion: where an exact zero
            // comes first, a residue's sign could have flipped it. Written only
            // when the first component not exactly 0 is certified positive.
            if (c.op == "from_matrix") {
                const auto first = std::find_if(e.begin(), e.end(), [](const std::string& x) { return x != "0"; });
                if (first != e.end() && (*first)[0] == '-')
                    return rr.why = "the canonical sign was taken from a residue", rr;
            }
            a.rounded.push_back(std::move(r));
            a.exact.push_back(std::move(e));
        }
        answers.push_back(std::move(a));
    }
    ev.res = answers.size() > 1 ? result::acceptable : result::valid;
    ev.answers = std::move(answers);
    ev.scale = scale_in_format(sh, single);
    ev.precision_bits = std::numeric_limits<H>::digits;
    rr.decided = true;
    return rr;
}

/// matrix_to_euler without an exact lock decision: the nearest rotation's
/// corner entry (R(i, k) Tait-Bryan, R(i, i) proper) at precision P, within
/// K 2^-P kappa(M) of the exact one; not locked when |corner| is farther than
/// that from 1, undecided otherwise.
template <class H>
bool decide_lock_by_enclosure(const test_case& c, exact_facts& facts) {
    const euler_sequence s = parse_euler_sequence(euler_sequence_of(c.op));
    const euler_sequence in = s.extrinsic ? s.reversed() : s;
    const mat3<H> R = nearest_rotation(m_of<H>(c.inputs[0]));
    const H corner = in.proper() ? R(static_cast<std::size_t>(in.i), static_cast<std::size_t>(in.i))
                                 : R(static_cast<std::size_t>(in.i), static_cast<std::size_t>(in.k));
    if (H(abs(H(H(1) - H(abs(corner))))) <= H(2) * bound(H(matrix_condition<H>(c)))) return false;
    facts.lock = euler_lock::none;
    return true;
}

/// exp(a) = e^w u with u = exp([0, v]) = [cos|v|, sin|v| v/|v|], for a w so
/// negative that e^w is below MPFR's exponent range (the rungs flush it to 0):
/// each component is written from its decimal logarithm
/// log10|x_i| = w / ln 10 + log10|u_i|, whose enclosure (at P bits, checked
/// against p bits like any value) decides the decimal exponent and the 44
/// digits; such a value rounds to a zero of its sign in every format.
template <class L, class H>
bool exp_below_range(const test_case& c, const exact_facts& facts, evaluation& ev) {
    const auto& in = c.inputs[0];
    const quat<L> ul = ref::exp(quat<L>{L(0), L(in[1]), L(in[2]), L(in[3])});
    const quat<H> uh = ref::exp(quat<H>{H(0), H(in[1]), H(in[2]), H(in[3])});
    const H bh = bound(H(H(1) + input_length<H>(c, 0, 1)));  // exp's S for u: |u| = 1
    const L bl = bound(L(L(1) + input_length<L>(c, 0, 1)));
    using std::floor;
    using std::log;
    using std::log10;
    using std::pow;
    answer a;
    std::vector<double> rounded;
    std::vector<std::string> exact;
    for (std::size_t i = 0; i < 4; ++i) {
        if (!facts.outputs.empty() && facts.outputs[0][i] == fact::zero) {
            rounded.push_back(0.0);
            exact.push_back("0");
            continue;
        }
        const H x = component(uh, i);
        if (H(abs(H(x - H(component(ul, i))))) > bh + H(bl) || H(abs(x)) <= H(2) * bh) return false;
        // |w| / ln 10 at P bits is within K 2^-P |w| / ln 10; log10|u_i| within 2 bh / |u_i|.
        const H lg = H(in[0]) / log(H(10)) + log10(H(abs(x)));
        const H err = bound(H(abs(H(in[0])))) + H(4) * bh / H(abs(x));
        const H lo = lg - err, hi = lg + err, e10 = floor(lo);
        if (floor(hi) != e10) return false;
        const H m_lo = pow(H(10), H(lo - e10)), m_hi = pow(H(10), H(hi - e10));
        const std::optional<std::string> m = exact::decimal_enclosure(m_lo.backend().data(), m_hi.backend().data());
        if (!m || m->substr(m->size() - 4) != "e+00") return false;
        mpz_t z;
        mpz_init(z);
        mpfr_get_z(z, e10.backend().data(), MPFR_RNDN);  // an integer already
        const std::string exponent = exact::integer_text(z);
        mpz_clear(z);
        const bool negative = x < H(0);
        exact.push_back((negative ? "-" : "") + m->substr(0, m->size() - 4) + "e" + exponent);
        rounded.push_back(negative ? -0.0 : 0.0);
    }
    a.rounded.push_back(std::move(rounded));
    a.exact.push_back(std::move(exact));
    ev = evaluation{};
    ev.answers.push_back(std::move(a));
    ev.scale = scale_in_format(H(0), c.conv.single());  // |exp a| = e^w: the floor
    ev.precision_bits = std::numeric_limits<H>::digits;
    return true;
}

}  // namespace

values compute_with(backend b, const test_case& c) {
    const exact_facts facts = facts_of(c);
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
        mid_real s;
        return round(compute<mid_real>(c, s, facts));
    }
    bin_real s;
    return round(compute<bin_real>(c, s, facts));
}

evaluation evaluate(const test_case& c) {
    evaluation ev;
    const bool finite = std::all_of(c.inputs.begin(), c.inputs.end(), [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    });
    if (finite && rational_op(c.op)) {
        if (!evaluate_exactly(c, ev)) ev.certified = false;
        return ev;
    }
    exact_facts facts = facts_of(c);
    const auto nonzero = [](const std::vector<double>& q) { return q[0] != 0 || q[1] != 0 || q[2] != 0 || q[3] != 0; };
    if (c.op == "slerp" && facts.dot_sign != 2 && nonzero(c.inputs[0]) && nonzero(c.inputs[1]) &&
        (facts.dot_sign == 0) != (c.ambiguity == "EitherArcAtOrthogonal")) {
        ev.certified = false;  // a hand-made case whose ambiguity contradicts the exact a . b
        ev.why_not = "the arc ambiguity disagrees with the exact sign of a . b";
        return ev;
    }
    if (facts.lock_needs_enclosure && facts.det_sign > 0) {
        bool decided = false;
        try {
            decided = decide_lock_by_enclosure<mid_real>(c, facts) || decide_lock_by_enclosure<high_real>(c, facts);
        } catch (const invalid_input&) {
            decided = true;  // the evaluation refuses it; the rungs say so
        }
        if (!decided) {
            ev.certified = false;
            ev.why_not = "gimbal lock is not decided (the nearest rotation is within its error bound of a lock)";
            return ev;
        }
    }
    // Rung 1: cpp_bin_float at 201 bits against MPFR at 433; rung 2: MPFR at
    // 433 against MPFR at 2325 bits. A rung that cannot decide hands over.
    rung_result r = evaluate_rung<bin_real, mid_real>(c, facts, ev);
    if (r.decided) return ev;
    ev = evaluation{};
    const rung_result r2 = evaluate_rung<mid_real, high_real>(c, facts, ev);
    if (r2.decided) return ev;
    if (c.op == "exp" && finite && r2.why == below_range && exp_below_range<mid_real, high_real>(c, facts, ev)) return ev;
    ev = evaluation{};
    ev.certified = false;
    ev.why_not = r2.why + " at " + std::to_string(std::numeric_limits<high_real>::digits) + " bits";
    return ev;
}

}  // namespace quatref::vec

// Exact facts of the irrational operations (exact_facts.hpp: the rules L1-L4).
#include <quatref/vectors/exact_facts.hpp>

#include <boost/multiprecision/gmp.hpp>
#include <quatref/reference.hpp>
#include <quatref/reference/two_vectors.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace quatref::vec {

namespace {

using rational = boost::multiprecision::number<boost::multiprecision::gmp_rational, boost::multiprecision::et_off>;
using namespace quatref::ref;

bool finite_inputs(const test_case& c) {
    for (const auto& in : c.inputs)
        for (double x : in)
            if (!std::isfinite(x)) return false;
    return true;
}
quat<rational> q_of(const std::vector<double>& v) { return {rational(v[0]), rational(v[1]), rational(v[2]), rational(v[3])}; }
vec3<rational> v_of(const std::vector<double>& v) { return {rational(v[0]), rational(v[1]), rational(v[2])}; }
mat3<rational> m_of(const std::vector<double>& v) {
    mat3<rational> m;
    for (int i = 0; i < 9; ++i) m.m[i / 3][i % 3] = rational(v[static_cast<std::size_t>(i)]);
    return m;
}
fact zero_if(bool z) { return z ? fact::zero : fact::none; }
bool is_zero(const vec3<rational>& v) { return v.x == 0 && v.y == 0 && v.z == 0; }
std::vector<fact> zero_where_zero(const vec3<rational>& v) { return {zero_if(v.x == 0), zero_if(v.y == 0), zero_if(v.z == 0)}; }

/// The wrapped argument of z = re + i im != 0, in (-pi, pi] (L2): 0 iff im = 0 < re,
/// pi iff im = 0 > re.
fact fact_of_arg(const rational& re, const rational& im) {
    if (im != 0) return fact::none;
    return re > 0 ? fact::zero : fact::plus_pi;
}

// ---- to_euler on an exact (rational) quaternion -----------------------------

/// The facts of to_euler(s, q) (euler.hpp, CONVENTIONS.md section 13): with
/// z1 = sig_c + i sig_s and z2 = del_c + i del_s (rational in q), a = arg(z1 z2),
/// c' = arg(z1 conj z2) (modulo 2 pi, wrapped), the Tait-Bryan b = atan2(2 N,
/// |z1||z2|) with N = q0 qj + qi ql', the proper b = 2 atan2(|z2|, |z1|); at
/// lock the lost pair's radius is 0 and the kept angle is 2 sigma or 2 delta,
/// the argument of z1^2 or z2^2. Scale and sign of q do not change any of
/// these (atan2 is homogeneous; -q shifts sigma and delta by pi each).
exact_facts euler_facts(const euler_sequence& s, const quat<rational>& q) {
    const euler_sequence in = s.extrinsic ? s.reversed() : s;
    const bool zero_first = s.extrinsic;
    const vec3<rational> v = q.vec();
    const rational q0 = q.w, qi = detail::axis_of(v, in.i), qj = detail::axis_of(v, in.j);
    const rational ql = rational(in.parity()) * detail::axis_of(v, in.other());
    rational sc, ss, dc, ds;
    if (in.proper()) sc = q0, ss = qi, dc = qj, ds = ql;
    else sc = q0 + qj, ss = qi + ql, dc = q0 - qj, ds = qi - ql;
    const bool sig_lost = sc == 0 && ss == 0, del_lost = dc == 0 && ds == 0;
    exact_facts f;
    f.lock = sig_lost ? euler_lock::sigma_lost : del_lost ? euler_lock::delta_lost : euler_lock::none;
    fact fa, fb, fc;
    if (in.proper()) fb = del_lost ? fact::zero : sig_lost ? fact::plus_pi : fact::none;
    else fb = (!sig_lost && !del_lost && q0 * qj + qi * ql == 0) ? fact::zero : fact::none;
    if (del_lost || sig_lost) {
        // The kept angle: 2 arg(z) wrapped, the argument of z^2 (L2).
        const rational& zc = del_lost ? sc : dc;
        const rational& zs = del_lost ? ss : ds;
        const fact kept = fact_of_arg(zc * zc - zs * zs, rational(2) * zc * zs);
        fa = zero_first ? fact::zero : kept;
        fc = zero_first ? kept : fact::zero;
    } else {
        fa = fact_of_arg(sc * dc - ss * ds, sc * ds + ss * dc);  // arg(z1 z2)
        fc = fact_of_arg(sc * dc + ss * ds, ss * dc - sc * ds);  // arg(z1 conj z2); c = +-c' keeps 0 and pi
    }
    f.outputs = {zero_first ? std::vector<fact>{fc, fb, fa} : std::vector<fact>{fa, fb, fc}};
    return f;
}

// ---- matrices ------------------------------------------------------------------

rational det3(const mat3<rational>& m) { return determinant(m); }
int sign_of(const rational& x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }

bool exactly_rotation(const mat3<rational>& m) { return transpose(m) * m == identity3<rational>() && det3(m) == 1; }

/// For an exact rotation R, a rational quaternion with the direction of R's
/// quaternion: Shepperd's eqs. 21-22 multiplied by 4 q_p (> 0), i.e. 4 q_p^2 at
/// the pivot and the products 4 q_p q_r elsewhere. Any pivot with 4 q_p^2 > 0
/// would do; the largest is one.
quat<rational> rational_direction(const mat3<rational>& R) {
    const mat3<rational> A = transpose(R);  // the passive matrix, as in shepperd_passive
    const auto& Q = A.m;
    const rational tr = Q[0][0] + Q[1][1] + Q[2][2];
    const rational d[4] = {1 + tr, 1 - tr + 2 * Q[0][0], 1 - tr + 2 * Q[1][1], 1 - tr + 2 * Q[2][2]};
    std::size_t p = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (d[i] > d[p]) p = i;
    const rational f01 = Q[1][2] - Q[2][1], f02 = Q[2][0] - Q[0][2], f03 = Q[0][1] - Q[1][0];
    const rational f23 = Q[1][2] + Q[2][1], f31 = Q[2][0] + Q[0][2], f12 = Q[0][1] + Q[1][0];
    switch (p) {
        case 0: return {d[0], f01, f02, f03};
        case 1: return {f01, d[1], f12, f31};
        case 2: return {f02, f12, d[2], f23};
        default: return {f03, f31, f23, d[3]};
    }
}

/// Whether the nearest rotation of M (det M > 0) is exactly locked for the
/// intrinsic sequence `in`, by a sufficient condition proved here: when row
/// r and column k of M are zero except their shared entry m = M(r, k), then
/// M e_k = m e_r and M^T e_r = m e_k, so M^T M e_k = m^2 e_k and the polar
/// factor R = M (M^T M)^(-1/2) maps e_k to sign(m) e_r: R(r, k) = sign(m)
/// exactly. Tait-Bryan lock is R(i, k) = +-1 (sin b = parity R(i, k)),
/// proper lock is R(i, i) = +-1 (cos b = R(i, i)). Returns 0 when the
/// pattern is absent (undecided here), else sign(m).
int locked_corner(const mat3<rational>& M, int r, int k) {
    for (int j = 0; j < 3; ++j)
        if (j != k && M(static_cast<std::size_t>(r), static_cast<std::size_t>(j)) != 0) return 0;
    for (int i = 0; i < 3; ++i)
        if (i != r && M(static_cast<std::size_t>(i), static_cast<std::size_t>(k)) != 0) return 0;
    const rational& m = M(static_cast<std::size_t>(r), static_cast<std::size_t>(k));
    return m > 0 ? 1 : (m < 0 ? -1 : 0);
}

exact_facts matrix_euler_facts(const euler_sequence& s, const mat3<rational>& M) {
    exact_facts f;
    f.det_sign = sign_of(det3(M));
    if (f.det_sign <= 0) return f;
    if (exactly_rotation(M)) {  // R = M: every fact of to_euler on its rational quaternion direction
        exact_facts e = euler_facts(s, rational_direction(M));
        e.det_sign = 1;
        return e;
    }
    const euler_sequence in = s.extrinsic ? s.reversed() : s;
    const int corner = in.proper() ? locked_corner(M, in.i, in.i) : locked_corner(M, in.i, in.k);
    if (corner == 0) {
        f.lock_needs_enclosure = true;  // decided from the nearest rotation's enclosure, or left out
        return f;
    }
    // sin b = parity R(i, k) (Tait-Bryan) or cos b = R(i, i) (proper): +1 loses delta.
    const int sign = in.proper() ? corner : in.parity() * corner;
    f.lock = sign > 0 ? euler_lock::delta_lost : euler_lock::sigma_lost;
    // The third angle is 0 by quatref's rule (for an extrinsic sequence the
    // reversed sequence's first, which is again the third printed); the proper
    // b is 0 or pi.
    const fact fb = !in.proper() ? fact::none : (sign > 0 ? fact::zero : fact::plus_pi);
    f.outputs = {{fact::none, fb, fact::zero}};
    return f;
}

bool symmetric(const mat3<rational>& M) { return M == transpose(M); }
/// Sylvester's criterion: every leading principal minor positive.
bool positive_definite(const mat3<rational>& M) {
    return M(0, 0) > 0 && M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0) > 0 && det3(M) > 0;
}

exact_facts from_matrix_facts(const mat3<rational>& M, bool passive) {
    exact_facts f;
    f.det_sign = sign_of(det3(M));
    if (f.det_sign <= 0) return f;
    if (exactly_rotation(M)) {
        const quat<rational> d = rational_direction(passive ? transpose(M) : M);
        f.outputs = {{zero_if(d.w == 0), zero_if(d.x == 0), zero_if(d.y == 0), zero_if(d.z == 0)}};
        return f;
    }
    // The nearest rotation R of a matrix that is not a rotation (the same
    // facts for M and M^T, so for both senses):
    std::vector<fact> z(4, fact::none);
    // - a symmetric M has a symmetric R (M commutes with (M^T M)^(1/2) = |M|):
    //   the identity when M is positive definite, else a half turn (q0 = 0);
    if (symmetric(M)) {
        if (positive_definite(M)) z = {fact::none, fact::zero, fact::zero, fact::zero};
        else z[0] = fact::zero;
    }
    // - a decoupled axis r (row and column r zero but M(r, r)) has R e_r =
    //   sign(M(r, r)) e_r (locked_corner's argument): R turns about e_r (the other
    //   two vector components 0), or is a half turn about an axis normal to e_r
    //   (an eigenvalue -1 means the angle pi: q0 = 0 and q_r = 0).
    for (int r = 0; r < 3; ++r) {
        const int sign = locked_corner(M, r, r);
        if (sign > 0) {
            for (int k = 0; k < 3; ++k)
                if (k != r) z[static_cast<std::size_t>(1 + k)] = fact::zero;
        } else if (sign < 0) {
            z[0] = fact::zero;
            z[static_cast<std::size_t>(1 + r)] = fact::zero;
        }
    }
    f.outputs = {z};
    return f;
}

// ---- from_euler: trigonometric polynomials (L4) ---------------------------------

/// A finite sum of c e^(i b), keyed by the exact exponent b, with Gaussian
/// rational coefficients c = (re, im).
using trig = std::map<rational, std::pair<rational, rational>>;

trig times(const trig& a, const trig& b) {
    trig r;
    for (const auto& [ea, ca] : a)
        for (const auto& [eb, cb] : b) {
            auto& c = r[ea + eb];
            c.first += ca.first * cb.first - ca.second * cb.second;
            c.second += ca.first * cb.second + ca.second * cb.first;
        }
    return r;
}
trig plus(trig a, const trig& b, int sign) {
    for (const auto& [e, c] : b) {
        auto& t = a[e];
        t.first += sign * c.first;
        t.second += sign * c.second;
    }
    return a;
}
bool vanishes(const trig& t) {
    return std::all_of(t.begin(), t.end(), [](const auto& e) { return e.second.first == 0 && e.second.second == 0; });
}

/// The axis quaternion [cos t, sin t e_axis] with cos t = (e^(it) + e^(-it))/2,
/// sin t = (e^(it) - e^(-it))/(2i) = -i/2 e^(it) + i/2 e^(-it).
std::array<trig, 4> axis_trig(int axis, const rational& t) {
    std::array<trig, 4> q;
    const rational half = rational(1) / 2;
    q[0] = trig{{t, {half, 0}}};
    q[0][-t].first += half;
    trig s;
    s[t] = {0, -half};
    s[-t].second += half;
    q[static_cast<std::size_t>(1 + axis)] = s;
    return q;
}
/// The Hamilton product (eq. 5) on trigonometric polynomials.
std::array<trig, 4> hamilton_trig(const std::array<trig, 4>& a, const std::array<trig, 4>& b) {
    auto t = [&](int i, int j) { return times(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(j)]); };
    std::array<trig, 4> r;
    r[0] = plus(plus(plus(t(0, 0), t(1, 1), -1), t(2, 2), -1), t(3, 3), -1);
    r[1] = plus(plus(plus(t(0, 1), t(1, 0), 1), t(2, 3), 1), t(3, 2), -1);
    r[2] = plus(plus(plus(t(0, 2), t(2, 0), 1), t(3, 1), 1), t(1, 3), -1);
    r[3] = plus(plus(plus(t(0, 3), t(3, 0), 1), t(1, 2), 1), t(2, 1), -1);
    return r;
}

exact_facts from_euler_facts(const euler_sequence& s, const vec3<rational>& angles) {
    const auto qa = axis_trig(s.i, angles.x / 2), qb = axis_trig(s.j, angles.y / 2), qc = axis_trig(s.k, angles.z / 2);
    const auto q = s.extrinsic ? hamilton_trig(hamilton_trig(qc, qb), qa) : hamilton_trig(hamilton_trig(qa, qb), qc);
    exact_facts f;
    f.outputs = {{zero_if(vanishes(q[0])), zero_if(vanishes(q[1])), zero_if(vanishes(q[2])), zero_if(vanishes(q[3]))}};
    return f;
}

}  // namespace

bool rational_op(const std::string& op) {
    static const char* const ops[] = {"add", "subtract", "scale", "conjugate", "product", "squared_norm", "inverse",
                                      "rotate", "to_matrix", "error_quaternion", "derivative", "to_rodrigues",
                                      "compose_rodrigues", "rodrigues_rate", "from_mrp", "mrp_shadow", "mrp_rate"};
    return std::find(std::begin(ops), std::end(ops), op) != std::end(ops);
}

exact_facts facts_of(const test_case& c) {
    exact_facts f;
    if (!finite_inputs(c) || rational_op(c.op)) return f;
    const std::string& op = c.op;
    const auto& in = c.inputs;
    if (op == "norm") {
        f.outputs = {{zero_if(squared_norm(q_of(in[0])) == 0)}};
    } else if (op == "normalize") {
        const quat<rational> a = q_of(in[0]);
        f.outputs = {{zero_if(a.w == 0), zero_if(a.x == 0), zero_if(a.y == 0), zero_if(a.z == 0)}};
    } else if (op == "from_axis_angle") {
        // [cos(t/2), sin(t/2) n/|n|]: cos never 0, sin only at t = 0 (L1).
        const vec3<rational> n = v_of(in[0]);
        const bool t0 = in[1][0] == 0;
        f.outputs = {{fact::none, zero_if(t0 || n.x == 0), zero_if(t0 || n.y == 0), zero_if(t0 || n.z == 0)}};
    } else if (op == "to_axis_angle" || op == "to_rotation_vector" || op == "to_mrp") {
        // axis v/|v|, r = angle v/|v|, p = v/(|q| + |q0|): zero where v is; the
        // angle 2 atan2(|v|, |q0|) is 0 iff v = 0 (L2). At v = 0 the axis is e_x.
        const vec3<rational> v = q_of(in[0]).vec();
        if (op == "to_axis_angle")
            f.outputs = {is_zero(v) ? std::vector<fact>{fact::none, fact::zero, fact::zero} : zero_where_zero(v),
                         {zero_if(is_zero(v))}};
        else
            f.outputs = {zero_where_zero(v)};
    } else if (op == "exp" || op == "from_rotation_vector") {
        // e^w [cos|v|, sin|v| v/|v|]: e^w, cos|v| never 0; sin|v| / |v| never 0 (L1, L3).
        const vec3<rational> v = op == "exp" ? q_of(in[0]).vec() : v_of(in[0]);
        const std::vector<fact> z = zero_where_zero(v);
        f.outputs = {{fact::none, z[0], z[1], z[2]}};
    } else if (op == "log") {
        // [ln|q|, atan2(|v|, w) v/|v|]: ln|q| = 0 iff |q|^2 = 1 (L3); at v = 0 the
        // vector is 0 (w > 0) or pi e_x (w < 0).
        const quat<rational> q = q_of(in[0]);
        const vec3<rational> v = q.vec();
        const fact w = zero_if(squared_norm(q) == 1);
        if (is_zero(v)) f.outputs = {{w, q.w > 0 ? fact::zero : fact::none, fact::zero, fact::zero}};
        else {
            const std::vector<fact> z = zero_where_zero(v);
            f.outputs = {{w, z[0], z[1], z[2]}};
        }
    } else if (op == "angle_between") {
        // 2 atan2(|vec d|, |d0|), d = conj(a) b / (|a||b|): 0 iff vec d = 0 (L2).
        f.outputs = {{zero_if(is_zero(hamilton(conjugate(q_of(in[0])), q_of(in[1])).vec()))}};
    } else if (op == "slerp") {
        // a' (.) d^t with d = D/|D|, D = +-conj(a) (.) b: the result is
        // (cos(t th) a + sin(t th)/|D_v| a (.) [0, D_v]) / |a|, so component k is
        // 0 where a_k and (a (.) [0, D_v])_k both are (sufficient, not necessary:
        // with rational t, e^(i t th) is algebraic and the two terms can cancel;
        // such a zero is left undecided).
        const quat<rational> a = q_of(in[0]), b = q_of(in[1]);
        const rational d = dot4(a, b);
        f.dot_sign = sign_of(d);
        const quat<rational> D = hamilton(conjugate(a), b);
        const quat<rational> turn = hamilton(a, quat<rational>::pure(D.vec()));
        std::vector<fact> z;
        for (std::size_t k = 0; k < 4; ++k) z.push_back(zero_if(component(a, k) == 0 && component(turn, k) == 0));
        f.outputs = {z};
    } else if (op == "from_rodrigues") {
        const std::vector<fact> z = zero_where_zero(v_of(in[0]));
        f.outputs = {{fact::none, z[0], z[1], z[2]}};
    } else if (op == "propagate") {
        // Phi(w, dt) q = cos(t) q + sin(t)/|w| Omega(w) q, t = |w| dt / 2 (eqs.
        // 26-27): at t = 0 it is q; otherwise component k is 0 iff q_k = 0 and
        // (Omega(w) q)_k = 0 (L1: cos t, sin t independent over the algebraics).
        const quat<rational> q = q_of(in[0]);
        const vec3<rational> w = v_of(in[1]);
        const bool still = is_zero(w) || in[2][0] == 0;
        const quat<rational> om = omega_matrix(w) * q;
        std::vector<fact> z;
        for (std::size_t k = 0; k < 4; ++k)
            z.push_back(zero_if(component(q, k) == 0 && (still || component(om, k) == 0)));
        f.outputs = {z};
    } else if (op == "from_two_vectors") {
        // X / |X|, X = [|a||b| + a.b, a x b] (CONVENTIONS.md section 15): |a||b| + a.b
        // > 0 unless a x b = 0 and a.b < 0 (Lagrange's identity); a component of
        // a x b is 0 exactly where it is (rational). a x b = 0: the identity
        // (a.b > 0) or the half turn [0, a x e_k] (rational, a's components).
        const vec3<rational> a = v_of(in[0]), b = v_of(in[1]);
        if (!is_zero(a) && !is_zero(b)) {
            const vec3<rational> v = cross(a, b);
            if (!is_zero(v)) {
                const std::vector<fact> z = zero_where_zero(v);
                f.outputs = {{fact::none, z[0], z[1], z[2]}};
            } else if (dot(a, b) > 0) {
                f.outputs = {{fact::none, fact::zero, fact::zero, fact::zero}};
            } else {
                const std::vector<fact> z = zero_where_zero(detail::half_turn_axis(a));
                f.outputs = {{fact::zero, z[0], z[1], z[2]}};
            }
        }
    } else if (op == "from_matrix") {
        f = from_matrix_facts(m_of(in[0]), c.conv.sense == "passive");
    } else if (const std::string seq = euler_sequence_of(op); !seq.empty()) {
        const euler_sequence es = parse_euler_sequence(seq);
        if (op.rfind("from_", 0) == 0) f = from_euler_facts(es, v_of(in[0]));
        else if (op.rfind("matrix_", 0) == 0) f = matrix_euler_facts(es, m_of(in[0]));
        else if (!detail::is_zero(q_of(in[0]))) f = euler_facts(es, q_of(in[0]));
    }
    return f;
}

}  // namespace quatref::vec

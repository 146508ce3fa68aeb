// quatref vectors — built-in subject "naive": the textbook formulas, in plain
// double, with NO robustness measures: no scaling, no zero or domain checks,
// no normalisation of inputs, acos where atan2 belongs, no pivoting. It exists
// to show that the golden vectors catch the classic bugs; it is NOT meant to
// be fixed. Convention: Hamilton, scalar-first, active. It never throws: where
// the reference refuses an input (an `invalid` test) this subject returns NaN,
// inf or a finite wrong answer with status ok.
//
// Which formula breaks where (tests/subjects_test.cpp checks each hard break):
//   norm, squared_norm   w^2+x^2+y^2+z^2 unscaled: overflows to inf for |q| above
//                        ~1.3e154; below ~1.5e-154 the squares are subnormal
//                        (digits lost) and below ~2e-162 they are 0. The true
//                        norm is representable in both ranges.
//   normalize            q / norm: 0 above ~1.3e154; wrong, inf or NaN below
//                        ~1.5e-154; 0/0 = NaN for q = 0 (not an error).
//   inverse              conj / squared_norm: 0 above ~1.3e154; wrong or inf
//                        below ~1.5e-154; NaN for q = 0 (not an error).
//   from_axis_angle      the axis is not normalised: a non-unit axis gives a
//                        non-unit q (wrong rotation); a zero axis gives [cos, 0].
//   to_axis_angle        2 acos(w) assumes |q| = 1: NaN for w > 1, wrong angle for
//                        any non-unit q; acos loses half the digits near 0 (an
//                        angle below ~2e-8 comes out 0: cos(angle/2) rounds to
//                        1) and near pi; at w = 0 the axis sign is not
//                        canonicalised (v = -n gives axis -n).
//   rotate               q [0,v] q* assumes |q| = 1: scales v by |q|^2; q = 0 gives 0.
//   to_matrix            unit-only form: for non-unit q not a rotation matrix
//                        (e.g. q = (0,0,0,2): R00 = -7); q = 0 gives I.
//   from_matrix          trace-only, no pivot: w = sqrt(1+tr)/2 -> 0 at angle pi,
//                        so the other components are 0/0 = NaN or x/0 = inf there
//                        (e.g. diag(1,-1,-1)); sqrt of a negative (NaN) when
//                        rounding puts tr below -1; cancellation in 1+tr loses
//                        accuracy near pi; a non-orthogonal matrix is not projected.
//   error_quaternion     q conj(qd) assumes |qd| = 1: scaled by |qd|^2; qd = 0 gives 0.
//   derivative           0.5 q [0,w]: the formula itself is fine.
//   propagate            sin(|w|dt/2)/|w|: 0/0 = NaN at w = 0.
//   exp                  sin|v|/|v|: 0/0 = NaN for a real quaternion (v = 0).
//   log                  acos(w/|a|)/|v|: 0/0 = NaN for a real quaternion; acos
//                        loses accuracy for small |v|; |a| overflows as norm does.
//   from_rotation_vector sin(t/2)/t: NaN at r = 0.
//   to_rotation_vector   2 acos(w) v / sqrt(1-w^2): NaN at the identity (0*0/0) and
//                        for w > 1; acos inaccurate near 0; assumes |q| = 1.
//   slerp                above the d > 0.9995 cut-off normalised lerp is not slerp:
//                        up to ~1e-6 rad off in rotation angle (half-angle
//                        acos(0.9995) = 0.0316); inputs are not normalised; the
//                        acos/sin(th) quotient loses accuracy just below the cut-off.
//   angle_between        2 acos(min(1,|d|)): an angle below ~2e-8 comes out 0,
//                        ~sqrt(u) absolute error near 0; assumes unit inputs.
//   to_euler             the angles read off the unit-only matrix with asin
//                        (Tait-Bryan) or acos (proper) for the middle angle: NaN
//                        when rounding puts the entry beyond 1, half the digits
//                        lost near gimbal lock, and at gimbal lock atan2(0, 0) for
//                        the other two (the wrong rotation); non-unit q wrong.
//   from_euler           the product of the three axis quaternions: fine.
//   matrix_to_euler      the same asin/acos formulas on the matrix as given: an
//                        entry beyond 1 (a non-orthogonal matrix) gives NaN.
//   to_rodrigues         v / w: inf or NaN at a half turn (not an error).
//   from_rodrigues       [1, g] / sqrt(1 + |g|^2) unscaled: |g|^2 overflows.
//   to_mrp               v / (1 + w) after flipping to w >= 0: assumes |q| = 1.
//   from_mrp, mrp_shadow |p|^2 unscaled: overflow and underflow; -p/0 at p = 0.
//   compose_rodrigues, rodrigues_rate, mrp_rate: the formulas, unscaled, unchecked.
//   from_two_vectors     sqrt(2 (1 + a.b)) of the normalised inputs (Gems 2.10): 1 + a.b
//                        cancels near antiparallel, 0/0 = NaN at it; |a| unscaled.
#include "builtin_adapters.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace quatref::vec {

namespace {

quat_d mul(const quat_d& a, const quat_d& b) {  // eq. 5, multiplied out
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
quat_d conj(const quat_d& q) { return {q.w, -q.x, -q.y, -q.z}; }
quat_d times(double s, const quat_d& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
quat_d neg(const quat_d& q) { return {-q.w, -q.x, -q.y, -q.z}; }
double sq(const quat_d& q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }
double len(const vec3_d& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
double dot(const quat_d& a, const quat_d& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
quat_d unit(const quat_d& q) {
    const double n = std::sqrt(sq(q));
    return {q.w / n, q.x / n, q.y / n, q.z / n};
}

}  // namespace

std::string naive_adapter::version() { return "textbook formulas"; }
convention_spec naive_adapter::convention() { return {"hamilton", "scalar_first", "active"}; }

quat_d naive_adapter::add(const quat_d& a, const quat_d& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
quat_d naive_adapter::subtract(const quat_d& a, const quat_d& b) {
    return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
quat_d naive_adapter::scale(double s, const quat_d& a) { return times(s, a); }
quat_d naive_adapter::conjugate(const quat_d& a) { return conj(a); }
quat_d naive_adapter::product(const quat_d& a, const quat_d& b) { return mul(a, b); }
double naive_adapter::squared_norm(const quat_d& a) { return sq(a); }
double naive_adapter::norm(const quat_d& a) { return std::sqrt(sq(a)); }
quat_d naive_adapter::normalize(const quat_d& a) { return unit(a); }
quat_d naive_adapter::inverse(const quat_d& a) {
    const double n2 = sq(a);
    const quat_d c = conj(a);
    return {c.w / n2, c.x / n2, c.y / n2, c.z / n2};
}

quat_d naive_adapter::from_axis_angle(const vec3_d& axis, double angle) {
    const double s = std::sin(angle / 2);
    return {std::cos(angle / 2), s * axis.x, s * axis.y, s * axis.z};
}

axis_angle_d naive_adapter::to_axis_angle(const quat_d& q_in) {
    const quat_d q = q_in.w < 0 ? neg(q_in) : q_in;
    const double angle = 2 * std::acos(q.w);
    const double s = std::sqrt(1 - q.w * q.w);
    if (s < 1e-12) return {{1, 0, 0}, angle};
    return {{q.x / s, q.y / s, q.z / s}, angle};
}

vec3_d naive_adapter::rotate(const quat_d& q, const vec3_d& v) {
    const quat_d r = mul(mul(q, {0, v.x, v.y, v.z}), conj(q));
    return {r.x, r.y, r.z};
}

mat3_d naive_adapter::to_matrix(const quat_d& q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

// For the active R of to_matrix: R21 - R12 = 4wx, R02 - R20 = 4wy,
// R10 - R01 = 4wz, and 1 + tr R = 4w^2 (unit q).
quat_d naive_adapter::from_matrix(const mat3_d& m) {
    const auto& R = m.m;
    const double w = std::sqrt(1 + R[0][0] + R[1][1] + R[2][2]) / 2;
    return {w, (R[2][1] - R[1][2]) / (4 * w), (R[0][2] - R[2][0]) / (4 * w), (R[1][0] - R[0][1]) / (4 * w)};
}

quat_d naive_adapter::error_quaternion(const quat_d& q, const quat_d& q_desired) {
    return mul(q, conj(q_desired));
}

quat_d naive_adapter::derivative(const quat_d& q, const vec3_d& w) {
    return times(0.5, mul(q, {0, w.x, w.y, w.z}));
}

quat_d naive_adapter::propagate(const quat_d& q, const vec3_d& w, double dt) {
    const double n = len(w);
    const double s = std::sin(n * dt / 2) / n;
    return mul(q, {std::cos(n * dt / 2), s * w.x, s * w.y, s * w.z});
}

quat_d naive_adapter::exp(const quat_d& a) {
    const double vn = len({a.x, a.y, a.z});
    const double ew = std::exp(a.w);
    const double s = ew * std::sin(vn) / vn;
    return {ew * std::cos(vn), s * a.x, s * a.y, s * a.z};
}

quat_d naive_adapter::log(const quat_d& a) {
    const double n = std::sqrt(sq(a));
    const double vn = len({a.x, a.y, a.z});
    const double s = std::acos(a.w / n) / vn;
    return {std::log(n), s * a.x, s * a.y, s * a.z};
}

quat_d naive_adapter::from_rotation_vector(const vec3_d& r) {
    const double t = len(r);
    const double s = std::sin(t / 2) / t;
    return {std::cos(t / 2), s * r.x, s * r.y, s * r.z};
}

/// Game Programming Gems 2.10: s = sqrt(2 (1 + a.b)) of the normalised inputs,
/// [s/2, a x b / s]: 1 + a.b cancels near antiparallel, 0/0 at it.
quat_d naive_adapter::from_two_vectors(const vec3_d& a_in, const vec3_d& b_in) {
    const double la = len(a_in), lb = len(b_in);
    const vec3_d a = {a_in.x / la, a_in.y / la, a_in.z / la}, b = {b_in.x / lb, b_in.y / lb, b_in.z / lb};
    const double s = std::sqrt(2 * (1 + a.x * b.x + a.y * b.y + a.z * b.z));
    return {s / 2, (a.y * b.z - a.z * b.y) / s, (a.z * b.x - a.x * b.z) / s, (a.x * b.y - a.y * b.x) / s};
}

vec3_d naive_adapter::to_rotation_vector(const quat_d& q_in) {
    const quat_d q = q_in.w < 0 ? neg(q_in) : q_in;
    const double f = 2 * std::acos(q.w) / std::sqrt(1 - q.w * q.w);
    return {f * q.x, f * q.y, f * q.z};
}

quat_d naive_adapter::slerp(const quat_d& a, const quat_d& b_in, double t) {
    quat_d b = b_in;
    double d = dot(a, b);
    if (d < 0) {
        b = neg(b);
        d = -d;
    }
    if (d > 0.9995)
        return unit({a.w + t * (b.w - a.w), a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)});
    const double th = std::acos(d);
    const double st = std::sin(th);
    const double ca = std::sin((1 - t) * th) / st, cb = std::sin(t * th) / st;
    return {ca * a.w + cb * b.w, ca * a.x + cb * b.x, ca * a.y + cb * b.y, ca * a.z + cb * b.z};
}

double naive_adapter::angle_between(const quat_d& a, const quat_d& b) {
    return 2 * std::acos(std::min(1.0, std::abs(dot(a, b))));
}

namespace {
struct axes {
    int i, j, k;
    bool extrinsic;
};
axes parse_axes(const std::string& seq) {  // "intrinsic_zyx": the letters after the underscore
    const std::string t = seq.substr(seq.size() - 3);
    return {t[0] - 'x', t[1] - 'x', t[2] - 'x', seq.rfind("extrinsic", 0) == 0};
}
quat_d axis_q(int a, double angle) {
    quat_d q{std::cos(angle / 2), 0, 0, 0};
    (a == 0 ? q.x : a == 1 ? q.y : q.z) = std::sin(angle / 2);
    return q;
}
/// The textbook unit-quaternion matrix R(q) (1 - 2(y^2 + z^2), ...).
void unit_matrix(const quat_d& q, double r[3][3]) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) r[a][b] = m[a][b];
}
vec3_d intrinsic_from_matrix(int i, int j, int k, const double r[3][3]) {
    const int l = 3 - i - j;
    const double s = (j - i + 3) % 3 == 1 ? 1 : -1;
    if (i == k)
        return {std::atan2(r[j][i], -s * r[l][i]), std::acos(r[i][i]), std::atan2(r[i][j], s * r[i][l])};
    return {std::atan2(-s * r[j][l], r[l][l]), std::asin(s * r[i][l]), std::atan2(-s * r[i][j], r[i][i])};
}
/// The angles of any sequence off a matrix: extrinsic (i, j, k) read as intrinsic (k, j, i).
vec3_d angles_of_matrix(const std::string& seq, const double r[3][3]) {
    const axes s = parse_axes(seq);
    if (!s.extrinsic) return intrinsic_from_matrix(s.i, s.j, s.k, r);
    const vec3_d v = intrinsic_from_matrix(s.k, s.j, s.i, r);
    return {v.z, v.y, v.x};
}
vec3_d cross3(const vec3_d& a, const vec3_d& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot3(const vec3_d& a, const vec3_d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
}  // namespace

quat_d naive_adapter::from_euler(const std::string& seq, const vec3_d& a) {
    const axes s = parse_axes(seq);
    const quat_d qa = axis_q(s.i, a.x), qb = axis_q(s.j, a.y), qc = axis_q(s.k, a.z);
    return s.extrinsic ? mul(mul(qc, qb), qa) : mul(mul(qa, qb), qc);
}
vec3_d naive_adapter::to_euler(const std::string& seq, const quat_d& q) {
    double r[3][3];
    unit_matrix(q, r);
    return angles_of_matrix(seq, r);
}
vec3_d naive_adapter::matrix_to_euler(const std::string& seq, const mat3_d& m) { return angles_of_matrix(seq, m.m); }
vec3_d naive_adapter::to_rodrigues(const quat_d& q) { return {q.x / q.w, q.y / q.w, q.z / q.w}; }
quat_d naive_adapter::from_rodrigues(const vec3_d& g) {
    const double r = 1 / std::sqrt(1 + dot3(g, g));
    return {r, r * g.x, r * g.y, r * g.z};
}
vec3_d naive_adapter::compose_rodrigues(const vec3_d& g2, const vec3_d& g1) {
    const vec3_d c = cross3(g2, g1);
    const double d = 1 - dot3(g2, g1);
    return {(g1.x + g2.x + c.x) / d, (g1.y + g2.y + c.y) / d, (g1.z + g2.z + c.z) / d};
}
vec3_d naive_adapter::rodrigues_rate(const vec3_d& g, const vec3_d& w) {
    const vec3_d c = cross3(g, w);
    const double d = dot3(g, w);
    return {0.5 * (w.x + c.x + d * g.x), 0.5 * (w.y + c.y + d * g.y), 0.5 * (w.z + c.z + d * g.z)};
}
vec3_d naive_adapter::to_mrp(const quat_d& q_in) {
    const quat_d q = q_in.w < 0 ? neg(q_in) : q_in;
    return {q.x / (1 + q.w), q.y / (1 + q.w), q.z / (1 + q.w)};
}
quat_d naive_adapter::from_mrp(const vec3_d& p) {
    const double p2 = dot3(p, p);
    return {(1 - p2) / (1 + p2), 2 * p.x / (1 + p2), 2 * p.y / (1 + p2), 2 * p.z / (1 + p2)};
}
vec3_d naive_adapter::mrp_shadow(const vec3_d& p) {
    const double p2 = dot3(p, p);
    return {-p.x / p2, -p.y / p2, -p.z / p2};
}
vec3_d naive_adapter::mrp_rate(const vec3_d& p, const vec3_d& w) {
    const vec3_d c = cross3(p, w);
    const double p2 = dot3(p, p), d = dot3(p, w);
    return {0.25 * ((1 - p2) * w.x + 2 * c.x + 2 * d * p.x), 0.25 * ((1 - p2) * w.y + 2 * c.y + 2 * d * p.y),
            0.25 * ((1 - p2) * w.z + 2 * c.z + 2 * d * p.z)};
}

std::unique_ptr<subject> make_naive_subject() { return make_static_subject<naive_adapter>(); }

}  // namespace quatref::vec

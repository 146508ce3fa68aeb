// quatref vectors — built-in subject "reference-double": the reference
// (quatref::ref, reference/include) instantiated at T = double, one call per
// operation of the catalogue. Convention: Hamilton, scalar-first, active.
//
// It is the reference's algorithms with every operation rounded to double
// (the reference proper is meant for multiprecision scalars, mpfr_real = 60
// digits), so it shows how far the reference's formulas themselves are from
// the exact values in double. The reference does not rescale, so like any unscaled sum
// of squares its norms overflow above |q| ~ 1.3e154 and underflow below
// ~1.5e-154 (norm -> inf or 0; normalize/inverse/matrices then give 0, inf or
// NaN) — harmless at MPFR's exponent range, visible here.
//
// Invalid input: the reference throws quatref::ref::invalid_input (a
// std::domain_error); it propagates, and static_subject reports "error".
#include "builtin_adapters.hpp"

#include <quatref/reference.hpp>

#include <string>

namespace quatref::vec {

namespace {

namespace ref = quatref::ref;
using D = double;

ref::quat<D> in(const quat_d& q) { return {q.w, q.x, q.y, q.z}; }
ref::vec3<D> in(const vec3_d& v) { return {v.x, v.y, v.z}; }
ref::mat3<D> in(const mat3_d& m) {
    ref::mat3<D> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = m.m[i][j];
    return r;
}
quat_d out(const ref::quat<D>& q) { return {q.w, q.x, q.y, q.z}; }
vec3_d out(const ref::vec3<D>& v) { return {v.x, v.y, v.z}; }
mat3_d out(const ref::mat3<D>& m) {
    mat3_d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return r;
}

}  // namespace

std::string reference_double_adapter::version() { return "quatref reference at double"; }
convention_spec reference_double_adapter::convention() { return {"hamilton", "scalar_first", "active"}; }

quat_d reference_double_adapter::add(const quat_d& a, const quat_d& b) { return out(ref::add(in(a), in(b))); }
quat_d reference_double_adapter::subtract(const quat_d& a, const quat_d& b) {
    return out(ref::subtract(in(a), in(b)));
}
quat_d reference_double_adapter::scale(double s, const quat_d& a) { return out(ref::scale(s, in(a))); }
quat_d reference_double_adapter::conjugate(const quat_d& a) { return out(ref::conjugate(in(a))); }
quat_d reference_double_adapter::product(const quat_d& a, const quat_d& b) {
    return out(ref::hamilton(in(a), in(b)));
}
double reference_double_adapter::squared_norm(const quat_d& a) { return ref::squared_norm(in(a)); }
double reference_double_adapter::norm(const quat_d& a) { return ref::norm(in(a)); }
quat_d reference_double_adapter::normalize(const quat_d& a) { return out(ref::normalize(in(a))); }
quat_d reference_double_adapter::inverse(const quat_d& a) { return out(ref::inverse(in(a))); }

quat_d reference_double_adapter::from_axis_angle(const vec3_d& axis, double angle) {
    return out(ref::from_axis_angle(in(axis), angle));
}
axis_angle_d reference_double_adapter::to_axis_angle(const quat_d& q) {
    const ref::axis_angle<D> r = ref::to_axis_angle(in(q));
    return {out(r.axis), r.angle};
}
vec3_d reference_double_adapter::rotate(const quat_d& q, const vec3_d& v) { return out(ref::rotate(in(q), in(v))); }
mat3_d reference_double_adapter::to_matrix(const quat_d& q) { return out(ref::active_matrix(in(q))); }
quat_d reference_double_adapter::from_matrix(const mat3_d& m) {
    return out(ref::quaternion_from_active_matrix(in(m)));
}

/// Eq. 23 read with the convention's own product: for Hamilton,
/// dq = q (.) qd^-1. (quatref::ref::error_quaternion is eq. 23 as printed,
/// with Shuster's product: q (x) qd^-1 = qd^-1 (.) q, a different
/// quaternion; it is the Shuster groups' value.) Validation as in the
/// reference's error_quaternion: a non-finite q and a zero or non-finite qd
/// are invalid_input naming "error_quaternion".
quat_d reference_double_adapter::error_quaternion(const quat_d& q, const quat_d& q_desired) {
    const ref::quat<D> a = in(q), d = in(q_desired);
    if (!ref::all_finite(a))
        throw ref::invalid_input(ref::invalid_input::kind::non_finite,
                                 "error_quaternion: quaternion has a NaN or infinite component");
    return out(ref::detail::named("error_quaternion", [&] { return ref::hamilton(a, ref::inverse(d)); }));
}

quat_d reference_double_adapter::derivative(const quat_d& q, const vec3_d& w) {
    return out(ref::derivative_eq25(in(q), in(w)));
}
quat_d reference_double_adapter::propagate(const quat_d& q, const vec3_d& w, double dt) {
    return out(ref::propagate(in(q), in(w), dt));
}
quat_d reference_double_adapter::exp(const quat_d& a) { return out(ref::exp(in(a))); }
quat_d reference_double_adapter::log(const quat_d& a) { return out(ref::log(in(a))); }
quat_d reference_double_adapter::from_rotation_vector(const vec3_d& r) {
    return out(ref::from_rotation_vector(in(r)));
}
vec3_d reference_double_adapter::to_rotation_vector(const quat_d& q) {
    return out(ref::to_rotation_vector(in(q)));
}
quat_d reference_double_adapter::slerp(const quat_d& a, const quat_d& b, double t) {
    return out(ref::slerp(in(a), in(b), t));
}
double reference_double_adapter::angle_between(const quat_d& a, const quat_d& b) {
    return ref::angle_between(in(a), in(b));
}

std::unique_ptr<subject> make_reference_double_subject() {
    return make_static_subject<reference_double_adapter>();
}

}  // namespace quatref::vec

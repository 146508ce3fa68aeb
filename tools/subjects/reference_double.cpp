// quatref vectors — built-in subjects "reference-double" and "reference-float":
// the reference (quatref::ref, reference/include) instantiated at T = double
// and T = float, one call per operation of the catalogue. Convention:
// Hamilton, scalar-first, active (reference-float: binary32).
//
// It is the reference's algorithms with every operation rounded to double
// (the reference proper is meant for multiprecision scalars, mpfr_real = 60
// digits), so it shows how far the reference's formulas themselves are from
// the exact values in double. The reference does not rescale, so like any unscaled sum
// of squares its norms overflow above |q| ~ 1.3e154 and underflow below
// ~1.5e-154 (norm -> inf or 0; normalize/inverse/matrices then give 0, inf or
// NaN) — harmless at MPFR's exponent range, visible here (in float above
// |q| ~ 1.8e19 and below ~1.1e-19).
//
// Invalid input: the reference throws quatref::ref::invalid_input (a
// std::domain_error); it propagates, and static_subject reports "error".
#include "builtin_adapters.hpp"

#include <quatref/reference.hpp>
#include <quatref/reference/two_vectors.hpp>

#include <string>

namespace quatref::vec {

namespace {

namespace ref = quatref::ref;

// Inputs to T (float: the binary32 vectors' inputs are floats, exactly), results back to double.
template <class D> ref::quat<D> in(const quat_d& q) { return {D(q.w), D(q.x), D(q.y), D(q.z)}; }
template <class D> ref::vec3<D> in(const vec3_d& v) { return {D(v.x), D(v.y), D(v.z)}; }
template <class D> ref::mat3<D> in(const mat3_d& m) {
    ref::mat3<D> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = D(m.m[i][j]);
    return r;
}
template <class D> quat_d out(const ref::quat<D>& q) { return {q.w, q.x, q.y, q.z}; }
template <class D> vec3_d out(const ref::vec3<D>& v) { return {v.x, v.y, v.z}; }
template <class D> mat3_d out(const ref::mat3<D>& m) {
    mat3_d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return r;
}

}  // namespace

template <class D> std::string reference_adapter<D>::version() {
    return sizeof(D) == sizeof(float) ? "quatref reference at float" : "quatref reference at double";
}
template <class D> convention_spec reference_adapter<D>::convention() {
    convention_spec c{"hamilton", "scalar_first", "active"};
    if (sizeof(D) == sizeof(float)) c.precision = "binary32";
    return c;
}

template <class D> quat_d reference_adapter<D>::add(const quat_d& a, const quat_d& b) { return out(ref::add(in<D>(a), in<D>(b))); }
template <class D> quat_d reference_adapter<D>::subtract(const quat_d& a, const quat_d& b) {
    return out(ref::subtract(in<D>(a), in<D>(b)));
}
template <class D> quat_d reference_adapter<D>::scale(double s, const quat_d& a) { return out(ref::scale(D(s), in<D>(a))); }
template <class D> quat_d reference_adapter<D>::conjugate(const quat_d& a) { return out(ref::conjugate(in<D>(a))); }
template <class D> quat_d reference_adapter<D>::product(const quat_d& a, const quat_d& b) {
    return out(ref::hamilton(in<D>(a), in<D>(b)));
}
template <class D> double reference_adapter<D>::squared_norm(const quat_d& a) { return ref::squared_norm(in<D>(a)); }
template <class D> double reference_adapter<D>::norm(const quat_d& a) { return ref::norm(in<D>(a)); }
template <class D> quat_d reference_adapter<D>::normalize(const quat_d& a) { return out(ref::normalize(in<D>(a))); }
template <class D> quat_d reference_adapter<D>::inverse(const quat_d& a) { return out(ref::inverse(in<D>(a))); }

template <class D> quat_d reference_adapter<D>::from_axis_angle(const vec3_d& axis, double angle) {
    return out(ref::from_axis_angle(in<D>(axis), D(angle)));
}
template <class D> axis_angle_d reference_adapter<D>::to_axis_angle(const quat_d& q) {
    const ref::axis_angle<D> r = ref::to_axis_angle(in<D>(q));
    return {out(r.axis), r.angle};
}
template <class D> vec3_d reference_adapter<D>::rotate(const quat_d& q, const vec3_d& v) { return out(ref::rotate(in<D>(q), in<D>(v))); }
template <class D> mat3_d reference_adapter<D>::to_matrix(const quat_d& q) { return out(ref::active_matrix(in<D>(q))); }
template <class D> quat_d reference_adapter<D>::from_matrix(const mat3_d& m) {
    return out(ref::quaternion_from_active_matrix(in<D>(m)));
}

/// Eq. 23 read with the convention's own product: for Hamilton,
/// dq = q (.) qd^-1. (quatref::ref::error_quaternion is eq. 23 as printed,
/// with Shuster's product: q (x) qd^-1 = qd^-1 (.) q, a different
/// quaternion; it is the Shuster groups' value.) Validation as in the
/// reference's error_quaternion: a non-finite q and a zero or non-finite qd
/// are invalid_input naming "error_quaternion".
template <class D> quat_d reference_adapter<D>::error_quaternion(const quat_d& q, const quat_d& q_desired) {
    const ref::quat<D> a = in<D>(q), d = in<D>(q_desired);
    if (!ref::all_finite(a))
        throw ref::invalid_input(ref::invalid_input::kind::non_finite,
                                 "error_quaternion: quaternion has a NaN or infinite component");
    return out(ref::detail::named("error_quaternion", [&] { return ref::hamilton(a, ref::inverse(d)); }));
}

template <class D> quat_d reference_adapter<D>::derivative(const quat_d& q, const vec3_d& w) {
    return out(ref::derivative_eq25(in<D>(q), in<D>(w)));
}
template <class D> quat_d reference_adapter<D>::propagate(const quat_d& q, const vec3_d& w, double dt) {
    return out(ref::propagate(in<D>(q), in<D>(w), D(dt)));
}
template <class D> quat_d reference_adapter<D>::exp(const quat_d& a) { return out(ref::exp(in<D>(a))); }
template <class D> quat_d reference_adapter<D>::log(const quat_d& a) { return out(ref::log(in<D>(a))); }
template <class D> quat_d reference_adapter<D>::from_rotation_vector(const vec3_d& r) {
    return out(ref::from_rotation_vector(in<D>(r)));
}
template <class D> vec3_d reference_adapter<D>::to_rotation_vector(const quat_d& q) {
    return out(ref::to_rotation_vector(in<D>(q)));
}
template <class D> quat_d reference_adapter<D>::from_two_vectors(const vec3_d& a, const vec3_d& b) {
    return out(ref::from_two_vectors(in<D>(a), in<D>(b)));
}
template <class D> quat_d reference_adapter<D>::slerp(const quat_d& a, const quat_d& b, double t) {
    return out(ref::slerp(in<D>(a), in<D>(b), D(t)));
}
template <class D> double reference_adapter<D>::angle_between(const quat_d& a, const quat_d& b) {
    return ref::angle_between(in<D>(a), in<D>(b));
}

template <class D> quat_d reference_adapter<D>::from_euler(const std::string& seq, const vec3_d& angles) {
    return out(ref::from_euler(ref::parse_euler_sequence(seq), in<D>(angles)));
}
template <class D> vec3_d reference_adapter<D>::to_euler(const std::string& seq, const quat_d& q) {
    return out(ref::to_euler(ref::parse_euler_sequence(seq), in<D>(q)));
}
template <class D> vec3_d reference_adapter<D>::matrix_to_euler(const std::string& seq, const mat3_d& m) {
    return out(ref::euler_from_active_matrix(ref::parse_euler_sequence(seq), in<D>(m)));
}
template <class D> vec3_d reference_adapter<D>::to_rodrigues(const quat_d& q) { return out(ref::to_rodrigues(in<D>(q))); }
template <class D> quat_d reference_adapter<D>::from_rodrigues(const vec3_d& g) { return out(ref::from_rodrigues(in<D>(g))); }
template <class D> vec3_d reference_adapter<D>::compose_rodrigues(const vec3_d& g2, const vec3_d& g1) {
    return out(ref::compose_rodrigues(in<D>(g2), in<D>(g1)));
}
template <class D> vec3_d reference_adapter<D>::rodrigues_rate(const vec3_d& g, const vec3_d& w) {
    return out(ref::rodrigues_rate(in<D>(g), in<D>(w)));
}
template <class D> vec3_d reference_adapter<D>::to_mrp(const quat_d& q) { return out(ref::to_mrp(in<D>(q))); }
template <class D> quat_d reference_adapter<D>::from_mrp(const vec3_d& p) { return out(ref::from_mrp(in<D>(p))); }
template <class D> vec3_d reference_adapter<D>::mrp_shadow(const vec3_d& p) { return out(ref::mrp_shadow(in<D>(p))); }
template <class D> vec3_d reference_adapter<D>::mrp_rate(const vec3_d& p, const vec3_d& w) {
    return out(ref::mrp_rate(in<D>(p), in<D>(w)));
}

template struct reference_adapter<double>;
template struct reference_adapter<float>;

std::unique_ptr<subject> make_reference_double_subject() { return make_static_subject<reference_double_adapter>(); }
std::unique_ptr<subject> make_reference_float_subject() { return make_static_subject<reference_float_adapter>(); }

}  // namespace quatref::vec

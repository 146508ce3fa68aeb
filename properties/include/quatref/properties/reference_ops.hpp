// quatref properties — the reference at the precision of T, in any of the
// vectors' conventions (the same readings as vectors/src/evaluate.cpp:
// error_quaternion with the convention's product, derivative and propagate
// always Hamilton, rotate / to_matrix / from_matrix with the convention's sense).
// The budgets of vectors/README.md are derived in the standard model for the
// reference's evaluation order, so they hold at any precision with u = 2^-p.
#pragma once

#include "ops.hpp"

#include <quatref/reference.hpp>

namespace quatref::prop {

template <class T, class Wide>
class reference_ops {
public:
    using real = T;
    using wide = Wide;
    static constexpr bool is_reference = true;

    reference_ops(std::string name, vec::convention_spec c) : name_(std::move(name)), conv_(std::move(c)) {}
    std::string name() const { return name_; }
    vec::convention_spec convention() const { return conv_; }
    /// Unit roundoff 2^-p of T (epsilon is 2^(1-p)).
    wide u() const { return wide(std::numeric_limits<T>::epsilon()) / 2; }
    /// Multiprecision exponents do not underflow in the ranges the properties use.
    wide underflow() const { return wide(0); }
    bool has(const std::string&) const { return true; }

    quat<T> add(const quat<T>& a, const quat<T>& b) const { return ref::add(a, b); }
    quat<T> conjugate(const quat<T>& a) const { return ref::conjugate(a); }
    quat<T> product(const quat<T>& a, const quat<T>& b) const { return shuster() ? ref::shuster(a, b) : ref::hamilton(a, b); }
    /// The other convention's product (eq. 6 for Hamilton, eq. 5 for Shuster): only
    /// the reference has both, so only it runs the law that relates them.
    quat<T> opposite_product(const quat<T>& a, const quat<T>& b) const { return shuster() ? ref::hamilton(a, b) : ref::shuster(a, b); }
    T squared_norm(const quat<T>& a) const { return ref::squared_norm(a); }
    T norm(const quat<T>& a) const { return ref::norm(a); }
    quat<T> normalize(const quat<T>& a) const { return wrap([&] { return ref::normalize(a); }); }
    quat<T> inverse(const quat<T>& a) const { return wrap([&] { return ref::inverse(a); }); }
    quat<T> from_axis_angle(const vec3<T>& n, const T& angle) const { return wrap([&] { return ref::from_axis_angle(n, angle); }); }
    axis_angle_of<T> to_axis_angle(const quat<T>& q) const {
        return wrap([&] {
            const auto r = ref::to_axis_angle(q);
            return axis_angle_of<T>{r.axis, r.angle};
        });
    }
    vec3<T> rotate(const quat<T>& q, const vec3<T>& v) const {
        return wrap([&] { return passive() ? ref::rotate_passive(q, v) : ref::rotate(q, v); });
    }
    mat3<T> to_matrix(const quat<T>& q) const {
        return wrap([&] { return passive() ? ref::passive_matrix(q) : ref::active_matrix(q); });
    }
    quat<T> from_matrix(const mat3<T>& m) const {
        return wrap([&] { return passive() ? ref::quaternion_from_passive_matrix(m) : ref::quaternion_from_active_matrix(m); });
    }
    quat<T> error_quaternion(const quat<T>& q, const quat<T>& qd) const {
        return wrap([&] { return ref::error_quaternion(shuster() ? ref::product_rule::shuster : ref::product_rule::hamilton, q, qd); });
    }
    quat<T> derivative(const quat<T>& q, const vec3<T>& w) const { return ref::derivative_eq25(q, w); }
    quat<T> propagate(const quat<T>& q, const vec3<T>& w, const T& dt) const {
        return wrap([&] { return ref::propagate(q, w, dt); });
    }
    quat<T> exp(const quat<T>& a) const { return wrap([&] { return ref::exp(a); }); }
    quat<T> log(const quat<T>& a) const { return wrap([&] { return ref::log(a); }); }
    quat<T> from_rotation_vector(const vec3<T>& r) const { return wrap([&] { return ref::from_rotation_vector(r); }); }
    vec3<T> to_rotation_vector(const quat<T>& q) const { return wrap([&] { return ref::to_rotation_vector(q); }); }
    quat<T> slerp(const quat<T>& a, const quat<T>& b, const T& t) const { return wrap([&] { return ref::slerp(a, b, t); }); }
    T angle_between(const quat<T>& a, const quat<T>& b) const { return wrap([&] { return ref::angle_between(a, b); }); }
    quat<T> from_euler(const std::string& s, const vec3<T>& a) const {
        return wrap([&] { return ref::from_euler(ref::parse_euler_sequence(s), a); });
    }
    vec3<T> to_euler(const std::string& s, const quat<T>& q) const {
        return wrap([&] { return ref::to_euler(ref::parse_euler_sequence(s), q); });
    }
    vec3<T> matrix_to_euler(const std::string& s, const mat3<T>& m) const {
        return wrap([&] { return ref::euler_from_active_matrix(ref::parse_euler_sequence(s), m); });
    }
    vec3<T> to_rodrigues(const quat<T>& q) const { return wrap([&] { return ref::to_rodrigues(q); }); }
    quat<T> from_rodrigues(const vec3<T>& g) const { return wrap([&] { return ref::from_rodrigues(g); }); }
    vec3<T> compose_rodrigues(const vec3<T>& g2, const vec3<T>& g1) const {
        return wrap([&] { return ref::compose_rodrigues(g2, g1); });
    }
    vec3<T> rodrigues_rate(const vec3<T>& g, const vec3<T>& w) const { return wrap([&] { return ref::rodrigues_rate(g, w); }); }
    vec3<T> to_mrp(const quat<T>& q) const { return wrap([&] { return ref::to_mrp(q); }); }
    quat<T> from_mrp(const vec3<T>& p) const { return wrap([&] { return ref::from_mrp(p); }); }
    vec3<T> mrp_shadow(const vec3<T>& p) const { return wrap([&] { return ref::mrp_shadow(p); }); }
    vec3<T> mrp_rate(const vec3<T>& p, const vec3<T>& w) const { return wrap([&] { return ref::mrp_rate(p, w); }); }

private:
    bool shuster() const { return conv_.product == "shuster"; }
    bool passive() const { return conv_.sense == "passive"; }
    template <class F>
    static auto wrap(F&& f) -> decltype(f()) {
        try {
            return f();
        } catch (const ref::invalid_input& e) {
            throw refused(std::string("the reference refused a valid input: ") + e.what());
        }
    }
    std::string name_;
    vec::convention_spec conv_;
};

}  // namespace quatref::prop

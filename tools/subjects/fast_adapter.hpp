// The static adapter of quatref::fast (impl/), shared by the built-in
// subjects "fast" (fast.cpp) and "fast-accurate" (fast_accurate.cpp): it
// translates only argument layout (both use w, x, y, z; row-major).
#pragma once

#include <quatref/vectors/subject.hpp>

#include <quatref/fast/operations.hpp>
#include <quatref/fast/parameterizations.hpp>

#include <string>

namespace quatref::vec::fast_subject {

namespace f = quatref::fast;
inline f::quat in(const quat_d& q) { return {q.w, q.x, q.y, q.z}; }
inline f::vec3 in(const vec3_d& v) { return {v.x, v.y, v.z}; }
inline f::mat3 in(const mat3_d& m) {
    f::mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
    return r;
}
inline quat_d out(const f::quat& q) { return {q.w, q.x, q.y, q.z}; }
inline vec3_d out(const f::vec3& v) { return {v.x, v.y, v.z}; }
inline mat3_d out(const f::mat3& m) {
    mat3_d r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
    return r;
}

struct fast_adapter {
    static constexpr const char* name = "fast";
    static std::string version() { return f::version(); }
    static convention_spec convention() { return {}; }
    static quat_d add(const quat_d& a, const quat_d& b) { return out(f::add(in(a), in(b))); }
    static quat_d subtract(const quat_d& a, const quat_d& b) { return out(f::subtract(in(a), in(b))); }
    static quat_d scale(double s, const quat_d& a) { return out(f::scale(s, in(a))); }
    static quat_d conjugate(const quat_d& a) { return out(f::conjugate(in(a))); }
    static quat_d product(const quat_d& a, const quat_d& b) { return out(f::product(in(a), in(b))); }
    static double squared_norm(const quat_d& a) { return f::squared_norm(in(a)); }
    static double norm(const quat_d& a) { return f::norm(in(a)); }
    static quat_d normalize(const quat_d& a) { return out(f::normalize(in(a))); }
    static quat_d inverse(const quat_d& a) { return out(f::inverse(in(a))); }
    static quat_d from_axis_angle(const vec3_d& axis, double angle) { return out(f::from_axis_angle(in(axis), angle)); }
    static axis_angle_d to_axis_angle(const quat_d& q) {
        const f::axis_angle r = f::to_axis_angle(in(q));
        return {out(r.axis), r.angle};
    }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) { return out(f::rotate(in(q), in(v))); }
    static mat3_d to_matrix(const quat_d& q) { return out(f::to_matrix(in(q))); }
    static quat_d from_matrix(const mat3_d& m) { return out(f::from_matrix(in(m))); }
    static quat_d error_quaternion(const quat_d& q, const quat_d& qd) { return out(f::error_quaternion(in(q), in(qd))); }
    static quat_d derivative(const quat_d& q, const vec3_d& w) { return out(f::derivative(in(q), in(w))); }
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt) { return out(f::propagate(in(q), in(w), dt)); }
    static quat_d exp(const quat_d& a) { return out(f::exp(in(a))); }
    static quat_d log(const quat_d& a) { return out(f::log(in(a))); }
    static quat_d from_rotation_vector(const vec3_d& r) { return out(f::from_rotation_vector(in(r))); }
    static quat_d from_two_vectors(const vec3_d& a, const vec3_d& b) { return out(f::from_two_vectors(in(a), in(b))); }
    static vec3_d to_rotation_vector(const quat_d& q) { return out(f::to_rotation_vector(in(q))); }
    static quat_d slerp(const quat_d& a, const quat_d& b, double t) { return out(f::slerp(in(a), in(b), t)); }
    static double angle_between(const quat_d& a, const quat_d& b) { return f::angle_between(in(a), in(b)); }
    // CONVENTIONS.md sections 13-14.
    static quat_d from_euler(const std::string& seq, const vec3_d& a) {
        return out(f::from_euler(f::euler_sequence_from_name(seq), in(a)));
    }
    static vec3_d to_euler(const std::string& seq, const quat_d& q) {
        return out(f::to_euler(f::euler_sequence_from_name(seq), in(q)));
    }
    /// The angles of the nearest rotation: from_matrix, then to_euler.
    static vec3_d matrix_to_euler(const std::string& seq, const mat3_d& m) {
        return out(f::to_euler(f::euler_sequence_from_name(seq), f::from_matrix(in(m))));
    }
    static vec3_d to_rodrigues(const quat_d& q) { return out(f::to_rodrigues(in(q))); }
    static quat_d from_rodrigues(const vec3_d& g) { return out(f::from_rodrigues(in(g))); }
    static vec3_d compose_rodrigues(const vec3_d& g2, const vec3_d& g1) { return out(f::compose_rodrigues(in(g2), in(g1))); }
    static vec3_d rodrigues_rate(const vec3_d& g, const vec3_d& w) { return out(f::rodrigues_rate(in(g), in(w))); }
    static vec3_d to_mrp(const quat_d& q) { return out(f::to_mrp(in(q))); }
    static quat_d from_mrp(const vec3_d& p) { return out(f::from_mrp(in(p))); }
    static vec3_d mrp_shadow(const vec3_d& p) { return out(f::mrp_shadow(in(p))); }
    static vec3_d mrp_rate(const vec3_d& p, const vec3_d& w) { return out(f::mrp_rate(in(p), in(w))); }
};

}  // namespace quatref::vec::fast_subject

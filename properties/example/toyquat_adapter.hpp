// The quatref adapter of toyquat: the struct shape of quatref's subject.hpp.
// It translates layout only (quatref's canonical w, x, y, z to toyquat's
// x, y, z, w, and back) and computes nothing itself. Operations toyquat does
// not have are simply left out; their tests show as skipped.
#pragma once

#include <quatref/kit/gtest.hpp>

#include <toyquat/toyquat.hpp>

#include <string>

struct toyquat_adapter {
    using quat_d = quatref::vec::quat_d;
    using vec3_d = quatref::vec::vec3_d;
    using mat3_d = quatref::vec::mat3_d;

    static constexpr const char* name = "toyquat";
    static std::string version() { return "1.0"; }
    // Hamilton product, active rotations, stored scalar last: the vectors'
    // scalar-last groups (quatref translates their layout to canonical w, x, y, z).
    static quatref::vec::convention_spec convention() { return {"hamilton", "scalar_last", "active"}; }

    static toyquat::quat in(const quat_d& q) { return {q.x, q.y, q.z, q.w}; }
    static quat_d out(const toyquat::quat& q) { return {q.w, q.x, q.y, q.z}; }

    static quat_d product(const quat_d& a, const quat_d& b) { return out(toyquat::mul(in(a), in(b))); }
    static quat_d normalize(const quat_d& a) { return out(toyquat::normalized(in(a))); }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) {
        const toyquat::vec3 r = toyquat::rotate(in(q), {v.x, v.y, v.z});
        return {r.x, r.y, r.z};
    }
    static mat3_d to_matrix(const quat_d& q) {
        const toyquat::mat3 m = toyquat::to_matrix(in(q));
        mat3_d r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
        return r;
    }
};

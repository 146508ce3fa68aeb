// The built-in subject "fast-batch": quatref::fast's batch API
// (<quatref/fast/batch.hpp>) for the operations it has — product, rotate,
// to_matrix, from_matrix, normalize, propagate — each test answered by a
// batch call with n = 1, which runs the padded SIMD tail chunk of the kernels
// (impl/src/batch/kernels.hpp, drive()) and, for edge inputs, the scalar
// fallback; every other operation is fast's scalar one (fast_adapter.hpp).
// The kernels are those batch::selected_isa() picks: the best the CPU runs,
// or QUATREF_FAST_ISA=portable|avx2|avx512 (the vectors.fast_batch_passes_*
// tests run all three).
#include "builtin_adapters.hpp"
#include "fast_adapter.hpp"

#include <quatref/fast/batch.hpp>

#include <string>

namespace quatref::vec {

namespace {

namespace b = quatref::fast::batch;

struct fast_batch_adapter : fast_subject::fast_adapter {
    static constexpr const char* name = "fast-batch";
    static std::string version() {
        return std::string(quatref::fast::version()) + ", batch API (" + b::isa_name(b::selected_isa()) + ")";
    }
    static quat_d product(const quat_d& a, const quat_d& c) {
        quat_d r;
        b::product(1, {&a.w, &a.x, &a.y, &a.z}, {&c.w, &c.x, &c.y, &c.z}, {&r.w, &r.x, &r.y, &r.z});
        return r;
    }
    static vec3_d rotate(const quat_d& q, const vec3_d& v) {
        vec3_d r;
        b::rotate(1, {&q.w, &q.x, &q.y, &q.z}, {&v.x, &v.y, &v.z}, {&r.x, &r.y, &r.z});
        return r;
    }
    static mat3_d to_matrix(const quat_d& q) {
        mat3_d r;
        b::mat3s out;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) out.m[i][j] = &r.m[i][j];
        b::to_matrix(1, {&q.w, &q.x, &q.y, &q.z}, out);
        return r;
    }
    static quat_d from_matrix(const mat3_d& m) {
        quat_d r;
        const b::const_mat3s in(&m.m[0][0], &m.m[0][1], &m.m[0][2], &m.m[1][0], &m.m[1][1], &m.m[1][2], &m.m[2][0],
                                &m.m[2][1], &m.m[2][2]);
        b::from_matrix(1, in, {&r.w, &r.x, &r.y, &r.z});
        return r;
    }
    static quat_d normalize(const quat_d& a) {
        quat_d r;
        b::normalize(1, {&a.w, &a.x, &a.y, &a.z}, {&r.w, &r.x, &r.y, &r.z});
        return r;
    }
    static quat_d propagate(const quat_d& q, const vec3_d& w, double dt) {
        quat_d r;
        b::propagate(1, {&q.w, &q.x, &q.y, &q.z}, {&w.x, &w.y, &w.z}, dt, {&r.w, &r.x, &r.y, &r.z});
        return r;
    }
};

}  // namespace

std::unique_ptr<subject> make_fast_batch_subject() { return make_static_subject<fast_batch_adapter>(); }
std::string fast_batch_isa() { return b::isa_name(b::selected_isa()); }

}  // namespace quatref::vec

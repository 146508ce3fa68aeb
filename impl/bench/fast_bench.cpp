// quatref::fast against Eigen 3.4 and glm 0.9.9, single calls, in one run
// (Google Benchmark; `.build/impl/quatref_fast_bench`, built for the baseline
// x86-64, and `quatref_fast_bench_v3`, the same source built with
// -march=x86-64-v3 for all three libraries). For each operation:
//   .../latency     a dependency chain (each call's output feeds the next)
//   .../throughput  independent calls over a small array (L1-resident)
// The same inputs for all three libraries; compare items_per_second across
// rows of one run (the ratios are what the README reports).
#include "splitmix64.hpp"
#include <quatref/fast/eigen.hpp>
#include <quatref/fast/operations.hpp>
#include <quatref/fast/parameterizations.hpp>

#include <benchmark/benchmark.h>

#define GLM_FORCE_XYZW_ONLY
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

namespace f = quatref::fast;
constexpr int N = 256;

struct inputs {
    std::vector<f::quat> q, p;
    std::vector<f::vec3> v;
    std::vector<f::mat3> m;
    std::vector<f::vec3> e;  // Euler angles (a, b, c) in the canonical ranges of intrinsic zyx
    std::vector<Eigen::Quaterniond> eq, ep;
    std::vector<Eigen::Vector3d> ev;
    std::vector<Eigen::Matrix3d> em;
    std::vector<Eigen::Vector3d> ee;
    std::vector<glm::dquat> gq, gp;
    std::vector<glm::dvec3> gv;
    std::vector<glm::dmat3> gm;
    inputs() {
        quatref::bench::signed_unit_source next;
        for (int i = 0; i < N; ++i) {
            f::quat a{next(), next(), next(), next()}, b{next(), next(), next(), next()};
            a = f::normalize(a), b = f::normalize(b);
            const f::vec3 w{next(), next(), next()};
            q.push_back(a), p.push_back(b), v.push_back(w), m.push_back(f::to_matrix(a));
            eq.push_back(f::to_eigen(a)), ep.push_back(f::to_eigen(b)), ev.emplace_back(w.x, w.y, w.z);
            em.push_back(f::as_eigen(m.back()));
            gq.emplace_back(a.w, a.x, a.y, a.z), gp.emplace_back(b.w, b.x, b.y, b.z), gv.emplace_back(w.x, w.y, w.z);
            gm.push_back(glm::mat3_cast(gq.back()));
            const f::vec3 ang{M_PI * next(), M_PI / 2 * next(), M_PI * next()};
            e.push_back(ang), ee.emplace_back(ang.x, ang.y, ang.z);
        }
    }
};
const inputs& in() {
    static const inputs i;
    return i;
}

template <class F>
void throughput(benchmark::State& st, F f) {
    for (auto _ : st)
        for (int i = 0; i < N; ++i) f(i);
    st.SetItemsProcessed(st.iterations() * N);
}
/// A dependency chain: x <- step(x), one call per iteration.
template <class X, class F>
void latency(benchmark::State& st, X x, F step) {
    for (auto _ : st) {
        x = step(x);
        benchmark::DoNotOptimize(x);
    }
    st.SetItemsProcessed(st.iterations());
}
/// For operations whose output is not their input's type, the chain feeds
/// 0 * (an output component) back into the input: an IEEE multiply and add
/// the compiler may not drop (NaN, -0), the same extra latency for every library.
inline double feed(double input, double output) { return input + 0.0 * output; }

// Inputs are unit quaternions, proper rotation matrices, vectors in [-1, 1]^3;
// propagate: rate in [-1, 1]^3 rad/s, dt = 1/200 s.
constexpr double kDt = 1.0 / 200, kT = 0.3;

// ---- product -------------------------------------------------------------------
void BM_product_latency_fast(benchmark::State& st) {
    latency(st, in().q[0], [](const f::quat& a) { return f::product(a, in().p[1]); });
}
void BM_product_latency_eigen(benchmark::State& st) {
    latency(st, in().eq[0], [](const Eigen::Quaterniond& a) { return Eigen::Quaterniond(a * in().ep[1]); });
}
void BM_product_latency_glm(benchmark::State& st) {
    latency(st, in().gq[0], [](const glm::dquat& a) { return a * in().gp[1]; });
}
void BM_product_throughput_fast(benchmark::State& st) {
    throughput(st, [q = in().q.data(), p = in().p.data()](int i) { benchmark::DoNotOptimize(f::product(q[i], p[i])); });
}
void BM_product_throughput_eigen(benchmark::State& st) {
    throughput(st, [eq = in().eq.data(), ep = in().ep.data()](int i) { benchmark::DoNotOptimize((eq[i] * ep[i]).coeffs()); });
}
void BM_product_throughput_glm(benchmark::State& st) {
    throughput(st, [gq = in().gq.data(), gp = in().gp.data()](int i) { benchmark::DoNotOptimize(gq[i] * gp[i]); });
}

// ---- rotate ----------------------------------------------------------------------
void BM_rotate_latency_fast(benchmark::State& st) {
    latency(st, in().v[0], [](const f::vec3& v) { return f::rotate(in().q[1], v); });
}
void BM_rotate_latency_eigen(benchmark::State& st) {
    latency(st, in().ev[0], [](const Eigen::Vector3d& v) { return Eigen::Vector3d(in().eq[1] * v); });
}
void BM_rotate_latency_glm(benchmark::State& st) {
    latency(st, in().gv[0], [](const glm::dvec3& v) { return in().gq[1] * v; });
}
void BM_rotate_throughput_fast(benchmark::State& st) {
    throughput(st, [q = in().q.data(), v = in().v.data()](int i) { benchmark::DoNotOptimize(f::rotate(q[i], v[i])); });
}
void BM_rotate_throughput_eigen(benchmark::State& st) {
    throughput(st, [eq = in().eq.data(), ev = in().ev.data()](int i) { benchmark::DoNotOptimize(Eigen::Vector3d(eq[i] * ev[i])); });
}
void BM_rotate_throughput_glm(benchmark::State& st) {
    throughput(st, [gq = in().gq.data(), gv = in().gv.data()](int i) { benchmark::DoNotOptimize(gq[i] * gv[i]); });
}

// ---- to_matrix -------------------------------------------------------------------
void BM_to_matrix_latency_fast(benchmark::State& st) {
    latency(st, in().q[0], [](f::quat q) {
        const f::mat3 m = f::to_matrix(q);
        q.w = feed(q.w, m.m[2][2]);
        return q;
    });
}
void BM_to_matrix_latency_eigen(benchmark::State& st) {
    latency(st, in().eq[0], [](Eigen::Quaterniond q) {
        const Eigen::Matrix3d m = q.toRotationMatrix();
        q.w() = feed(q.w(), m(2, 2));
        return q;
    });
}
void BM_to_matrix_latency_glm(benchmark::State& st) {
    latency(st, in().gq[0], [](glm::dquat q) {
        const glm::dmat3 m = glm::mat3_cast(q);
        q.w = feed(q.w, m[2][2]);
        return q;
    });
}
void BM_to_matrix_throughput_fast(benchmark::State& st) {
    throughput(st, [q = in().q.data()](int i) { benchmark::DoNotOptimize(f::to_matrix(q[i])); });
}
void BM_to_matrix_throughput_eigen(benchmark::State& st) {
    throughput(st, [eq = in().eq.data()](int i) { benchmark::DoNotOptimize(Eigen::Matrix3d(eq[i].toRotationMatrix())); });
}
void BM_to_matrix_throughput_glm(benchmark::State& st) {
    throughput(st, [gq = in().gq.data()](int i) { benchmark::DoNotOptimize(glm::mat3_cast(gq[i])); });
}

// ---- from_matrix -------------------------------------------------------------------
void BM_from_matrix_latency_fast(benchmark::State& st) {
    latency(st, in().m[0], [](f::mat3 m) {
        const f::quat q = f::from_matrix(m);
        m.m[0][0] = feed(m.m[0][0], q.w);
        return m;
    });
}
void BM_from_matrix_latency_eigen(benchmark::State& st) {
    latency(st, in().em[0], [](Eigen::Matrix3d m) {
        const Eigen::Quaterniond q(m);
        m(0, 0) = feed(m(0, 0), q.w());
        return m;
    });
}
void BM_from_matrix_latency_glm(benchmark::State& st) {
    latency(st, in().gm[0], [](glm::dmat3 m) {
        const glm::dquat q = glm::quat_cast(m);
        m[0][0] = feed(m[0][0], q.w);
        return m;
    });
}
void BM_from_matrix_throughput_fast(benchmark::State& st) {
    throughput(st, [m = in().m.data()](int i) { benchmark::DoNotOptimize(f::from_matrix(m[i])); });
}
void BM_from_matrix_throughput_eigen(benchmark::State& st) {
    throughput(st, [em = in().em.data()](int i) { benchmark::DoNotOptimize(Eigen::Quaterniond(em[i]).coeffs()); });
}
void BM_from_matrix_throughput_glm(benchmark::State& st) {
    throughput(st, [gm = in().gm.data()](int i) { benchmark::DoNotOptimize(glm::quat_cast(gm[i])); });
}

// ---- normalize ---------------------------------------------------------------------
void BM_normalize_latency_fast(benchmark::State& st) {
    latency(st, in().p[0], [](const f::quat& q) { return f::normalize(q); });
}
void BM_normalize_latency_eigen(benchmark::State& st) {
    latency(st, in().ep[0], [](const Eigen::Quaterniond& q) { return q.normalized(); });
}
void BM_normalize_latency_glm(benchmark::State& st) {
    latency(st, in().gp[0], [](const glm::dquat& q) { return glm::normalize(q); });
}
void BM_normalize_throughput_fast(benchmark::State& st) {
    throughput(st, [p = in().p.data()](int i) { benchmark::DoNotOptimize(f::normalize(p[i])); });
}
void BM_normalize_throughput_eigen(benchmark::State& st) {
    throughput(st, [ep = in().ep.data()](int i) { benchmark::DoNotOptimize(ep[i].normalized().coeffs()); });
}
void BM_normalize_throughput_glm(benchmark::State& st) {
    throughput(st, [gp = in().gp.data()](int i) { benchmark::DoNotOptimize(glm::normalize(gp[i])); });
}

// ---- slerp -------------------------------------------------------------------------
void BM_slerp_latency_fast(benchmark::State& st) {
    latency(st, in().q[0], [](f::quat a) {
        const f::quat r = f::slerp(a, in().p[0], kT);
        a.w = feed(a.w, r.w);
        return a;
    });
}
void BM_slerp_latency_eigen(benchmark::State& st) {
    latency(st, in().eq[0], [](Eigen::Quaterniond a) {
        const Eigen::Quaterniond r = a.slerp(kT, in().ep[0]);
        a.w() = feed(a.w(), r.w());
        return a;
    });
}
void BM_slerp_latency_glm(benchmark::State& st) {
    latency(st, in().gq[0], [](glm::dquat a) {
        const glm::dquat r = glm::slerp(a, in().gp[0], kT);
        a.w = feed(a.w, r.w);
        return a;
    });
}
void BM_slerp_throughput_fast(benchmark::State& st) {
    throughput(st, [q = in().q.data(), p = in().p.data()](int i) { benchmark::DoNotOptimize(f::slerp(q[i], p[i], kT)); });
}
void BM_slerp_throughput_eigen(benchmark::State& st) {
    throughput(st, [eq = in().eq.data(), ep = in().ep.data()](int i) { benchmark::DoNotOptimize(eq[i].slerp(kT, ep[i]).coeffs()); });
}
void BM_slerp_throughput_glm(benchmark::State& st) {
    throughput(st, [gq = in().gq.data(), gp = in().gp.data()](int i) { benchmark::DoNotOptimize(glm::slerp(gq[i], gp[i], kT)); });
}

// ---- propagate: q (.) exp(w dt / 2) as each library's users write it ---------------
Eigen::Quaterniond eigen_propagate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
    const double n = w.norm();
    return q * Eigen::Quaterniond(Eigen::AngleAxisd(n * kDt, w / n));
}
glm::dquat glm_propagate(const glm::dquat& q, const glm::dvec3& w) {
    const double n = glm::length(w);
    return q * glm::angleAxis(n * kDt, w / n);
}
void BM_propagate_latency_fast(benchmark::State& st) {
    latency(st, in().q[0], [](const f::quat& q) { return f::propagate(q, in().v[1], kDt); });
}
void BM_propagate_latency_eigen(benchmark::State& st) {
    latency(st, in().eq[0], [](const Eigen::Quaterniond& q) { return eigen_propagate(q, in().ev[1]); });
}
void BM_propagate_latency_glm(benchmark::State& st) {
    latency(st, in().gq[0], [](const glm::dquat& q) { return glm_propagate(q, in().gv[1]); });
}
void BM_propagate_throughput_fast(benchmark::State& st) {
    throughput(st, [q = in().q.data(), v = in().v.data()](int i) { benchmark::DoNotOptimize(f::propagate(q[i], v[i], kDt)); });
}
void BM_propagate_throughput_eigen(benchmark::State& st) {
    throughput(st, [eq = in().eq.data(), ev = in().ev.data()](int i) { benchmark::DoNotOptimize(eigen_propagate(eq[i], ev[i]).coeffs()); });
}
void BM_propagate_throughput_glm(benchmark::State& st) {
    throughput(st, [gq = in().gq.data(), gv = in().gv.data()](int i) { benchmark::DoNotOptimize(glm_propagate(gq[i], gv[i])); });
}

// ---- Euler angles, intrinsic zyx (yaw, pitch, roll) --------------------------------
// fast: quaternion-direct (parameterizations.hpp); Eigen: its documented route,
// the rotation matrix's eulerAngles(2, 1, 0) (R = R_z(a) R_y(b) R_x(c)), and
// for from_euler the product of three AngleAxisd. The latency chains feed back
// the last angle (Eigen computes it last, from the other two; fast from sigma
// and delta) and the quaternion's w.
const f::euler_sequence kZyx = f::euler_sequence_from_name("intrinsic_zyx");
Eigen::Quaterniond eigen_from_euler(const Eigen::Vector3d& e) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(e.z(), Eigen::Vector3d::UnitX()));
}
void BM_to_euler_latency_fast(benchmark::State& st) {
    latency(st, in().q[0], [](f::quat q) {
        const f::vec3 e = f::to_euler(kZyx, q);
        q.w = feed(q.w, e.z);
        return q;
    });
}
void BM_to_euler_latency_eigen(benchmark::State& st) {
    latency(st, in().eq[0], [](Eigen::Quaterniond q) {
        const Eigen::Vector3d e = q.toRotationMatrix().eulerAngles(2, 1, 0);
        q.w() = feed(q.w(), e.z());
        return q;
    });
}
void BM_to_euler_throughput_fast(benchmark::State& st) {
    throughput(st, [q = in().q.data()](int i) { benchmark::DoNotOptimize(f::to_euler(kZyx, q[i])); });
}
void BM_to_euler_throughput_eigen(benchmark::State& st) {
    throughput(st, [eq = in().eq.data()](int i) {
        benchmark::DoNotOptimize(Eigen::Vector3d(eq[i].toRotationMatrix().eulerAngles(2, 1, 0)));
    });
}
void BM_from_euler_latency_fast(benchmark::State& st) {
    latency(st, in().e[0], [](f::vec3 e) {
        const f::quat q = f::from_euler(kZyx, e);
        e.x = feed(e.x, q.w);
        return e;
    });
}
void BM_from_euler_latency_eigen(benchmark::State& st) {
    latency(st, in().ee[0], [](Eigen::Vector3d e) {
        const Eigen::Quaterniond q = eigen_from_euler(e);
        e.x() = feed(e.x(), q.w());
        return e;
    });
}
void BM_from_euler_throughput_fast(benchmark::State& st) {
    throughput(st, [e = in().e.data()](int i) { benchmark::DoNotOptimize(f::from_euler(kZyx, e[i])); });
}
void BM_from_euler_throughput_eigen(benchmark::State& st) {
    throughput(st, [ee = in().ee.data()](int i) { benchmark::DoNotOptimize(eigen_from_euler(ee[i]).coeffs()); });
}

}  // namespace

BENCHMARK(BM_product_latency_fast);
BENCHMARK(BM_product_latency_eigen);
BENCHMARK(BM_product_latency_glm);
BENCHMARK(BM_product_throughput_fast);
BENCHMARK(BM_product_throughput_eigen);
BENCHMARK(BM_product_throughput_glm);
BENCHMARK(BM_rotate_latency_fast);
BENCHMARK(BM_rotate_latency_eigen);
BENCHMARK(BM_rotate_latency_glm);
BENCHMARK(BM_rotate_throughput_fast);
BENCHMARK(BM_rotate_throughput_eigen);
BENCHMARK(BM_rotate_throughput_glm);
BENCHMARK(BM_to_matrix_latency_fast);
BENCHMARK(BM_to_matrix_latency_eigen);
BENCHMARK(BM_to_matrix_latency_glm);
BENCHMARK(BM_to_matrix_throughput_fast);
BENCHMARK(BM_to_matrix_throughput_eigen);
BENCHMARK(BM_to_matrix_throughput_glm);
BENCHMARK(BM_from_matrix_latency_fast);
BENCHMARK(BM_from_matrix_latency_eigen);
BENCHMARK(BM_from_matrix_latency_glm);
BENCHMARK(BM_from_matrix_throughput_fast);
BENCHMARK(BM_from_matrix_throughput_eigen);
BENCHMARK(BM_from_matrix_throughput_glm);
BENCHMARK(BM_normalize_latency_fast);
BENCHMARK(BM_normalize_latency_eigen);
BENCHMARK(BM_normalize_latency_glm);
BENCHMARK(BM_normalize_throughput_fast);
BENCHMARK(BM_normalize_throughput_eigen);
BENCHMARK(BM_normalize_throughput_glm);
BENCHMARK(BM_slerp_latency_fast);
BENCHMARK(BM_slerp_latency_eigen);
BENCHMARK(BM_slerp_latency_glm);
BENCHMARK(BM_slerp_throughput_fast);
BENCHMARK(BM_slerp_throughput_eigen);
BENCHMARK(BM_slerp_throughput_glm);
BENCHMARK(BM_propagate_latency_fast);
BENCHMARK(BM_propagate_latency_eigen);
BENCHMARK(BM_propagate_latency_glm);
BENCHMARK(BM_propagate_throughput_fast);
BENCHMARK(BM_propagate_throughput_eigen);
BENCHMARK(BM_propagate_throughput_glm);
BENCHMARK(BM_to_euler_latency_fast);
BENCHMARK(BM_to_euler_latency_eigen);
BENCHMARK(BM_to_euler_throughput_fast);
BENCHMARK(BM_to_euler_throughput_eigen);
BENCHMARK(BM_from_euler_latency_fast);
BENCHMARK(BM_from_euler_latency_eigen);
BENCHMARK(BM_from_euler_throughput_fast);
BENCHMARK(BM_from_euler_throughput_eigen);
BENCHMARK_MAIN();

// quatref::fast against Eigen 3.4 and glm 0.9.9, single calls, in one run
// (Google Benchmark; `.build/impl/quatref_fast_bench`). For each operation:
//   .../latency     a dependency chain (each call's output feeds the next)
//   .../throughput  independent calls over a small array (L1-resident)
// The same inputs for all three libraries; compare items_per_second across
// rows of one run (the ratios are what the README reports).
#include <quatref/fast/eigen.hpp>
#include <quatref/fast/operations.hpp>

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
    std::vector<Eigen::Quaterniond> eq, ep;
    std::vector<Eigen::Vector3d> ev;
    std::vector<Eigen::Matrix3d> em;
    std::vector<glm::dquat> gq, gp;
    std::vector<glm::dvec3> gv;
    std::vector<glm::dmat3> gm;
    inputs() {
        std::uint64_t s = 0x9E3779B97F4A7C15ull;
        auto next = [&] {
            std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1p-52 - 1.0;
        };
        for (int i = 0; i < N; ++i) {
            f::quat a{next(), next(), next(), next()}, b{next(), next(), next(), next()};
            a = f::normalize(a), b = f::normalize(b);
            const f::vec3 w{next(), next(), next()};
            q.push_back(a), p.push_back(b), v.push_back(w), m.push_back(f::to_matrix(a));
            eq.push_back(f::to_eigen(a)), ep.push_back(f::to_eigen(b)), ev.emplace_back(w.x, w.y, w.z);
            em.push_back(f::as_eigen(m.back()));
            gq.emplace_back(a.w, a.x, a.y, a.z), gp.emplace_back(b.w, b.x, b.y, b.z), gv.emplace_back(w.x, w.y, w.z);
            gm.push_back(glm::mat3_cast(gq.back()));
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

// ---- product -------------------------------------------------------------------
void BM_product_latency_fast(benchmark::State& st) {
    f::quat a = in().q[0];
    for (auto _ : st) benchmark::DoNotOptimize(a = f::product(a, in().p[1]));
    st.SetItemsProcessed(st.iterations());
}
void BM_product_latency_eigen(benchmark::State& st) {
    Eigen::Quaterniond a = in().eq[0];
    for (auto _ : st) benchmark::DoNotOptimize((a = a * in().ep[1]).coeffs());
    st.SetItemsProcessed(st.iterations());
}
void BM_product_latency_glm(benchmark::State& st) {
    glm::dquat a = in().gq[0];
    for (auto _ : st) benchmark::DoNotOptimize(a = a * in().gp[1]);
    st.SetItemsProcessed(st.iterations());
}
void BM_product_throughput_fast(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(f::product(in().q[i], in().p[i])); });
}
void BM_product_throughput_eigen(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize((in().eq[i] * in().ep[i]).coeffs()); });
}
void BM_product_throughput_glm(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(in().gq[i] * in().gp[i]); });
}

// ---- rotate ----------------------------------------------------------------------
void BM_rotate_throughput_fast(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(f::rotate(in().q[i], in().v[i])); });
}
void BM_rotate_throughput_eigen(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(Eigen::Vector3d(in().eq[i] * in().ev[i])); });
}
void BM_rotate_throughput_glm(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(in().gq[i] * in().gv[i]); });
}

// ---- to_matrix / from_matrix / normalize / slerp ------------------------------------
void BM_to_matrix_throughput_fast(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(f::to_matrix(in().q[i])); });
}
void BM_to_matrix_throughput_eigen(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(Eigen::Matrix3d(in().eq[i].toRotationMatrix())); });
}
void BM_to_matrix_throughput_glm(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(glm::mat3_cast(in().gq[i])); });
}
void BM_from_matrix_throughput_fast(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(f::from_matrix(in().m[i])); });
}
void BM_from_matrix_throughput_eigen(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(Eigen::Quaterniond(in().em[i]).coeffs()); });
}
void BM_from_matrix_throughput_glm(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(glm::quat_cast(in().gm[i])); });
}
void BM_normalize_throughput_fast(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(f::normalize(in().p[i])); });
}
void BM_normalize_throughput_eigen(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(in().ep[i].normalized().coeffs()); });
}
void BM_normalize_throughput_glm(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(glm::normalize(in().gp[i])); });
}
void BM_slerp_throughput_fast(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(f::slerp(in().q[i], in().p[i], 0.3)); });
}
void BM_slerp_throughput_eigen(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(in().eq[i].slerp(0.3, in().ep[i]).coeffs()); });
}
void BM_slerp_throughput_glm(benchmark::State& st) {
    throughput(st, [](int i) { benchmark::DoNotOptimize(glm::slerp(in().gq[i], in().gp[i], 0.3)); });
}

}  // namespace

BENCHMARK(BM_product_latency_fast);
BENCHMARK(BM_product_latency_eigen);
BENCHMARK(BM_product_latency_glm);
BENCHMARK(BM_product_throughput_fast);
BENCHMARK(BM_product_throughput_eigen);
BENCHMARK(BM_product_throughput_glm);
BENCHMARK(BM_rotate_throughput_fast);
BENCHMARK(BM_rotate_throughput_eigen);
BENCHMARK(BM_rotate_throughput_glm);
BENCHMARK(BM_to_matrix_throughput_fast);
BENCHMARK(BM_to_matrix_throughput_eigen);
BENCHMARK(BM_to_matrix_throughput_glm);
BENCHMARK(BM_from_matrix_throughput_fast);
BENCHMARK(BM_from_matrix_throughput_eigen);
BENCHMARK(BM_from_matrix_throughput_glm);
BENCHMARK(BM_normalize_throughput_fast);
BENCHMARK(BM_normalize_throughput_eigen);
BENCHMARK(BM_normalize_throughput_glm);
BENCHMARK(BM_slerp_throughput_fast);
BENCHMARK(BM_slerp_throughput_eigen);
BENCHMARK(BM_slerp_throughput_glm);
BENCHMARK_MAIN();

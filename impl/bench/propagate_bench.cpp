// quatref::fast::batch::propagate against plain loops (Google Benchmark;
// `.build/impl/quatref_fast_propagate_bench`; impl/bench/propagate_report runs
// it with repetitions and prints the Markdown table of medians and ratios).
// One step of eqs. 26-27 per element, q (.) [cos(|w| dt/2), sin(|w| dt/2) w/|w|],
// all elements with the same dt. Benchmarks are named
//   propagate/<inputs>/<impl>/<N>
// inputs: imu    unit q, w uniform in [-3, 3]^3 rad/s, dt = 1/200 s (h < 0.013)
//         large  unit q, |w| log-uniform in 2^-10 .. 2^21 rad/s, dt = 1 s
//                (h up to 2^20, the kernel's bound: every reduction quadrant)
// impl:   batch_portable, batch_avx2, batch_avx512  batch::propagate on SoA
//                arrays with batch::select_isa (skipped where unsupported)
//         fast_loop      for each element fast::propagate (libm sin and cos),
//                AoS arrays of fast::quat and fast::vec3
//         textbook_loop  the formula written out with std::sqrt, std::sin,
//                std::cos and the product of eq. 5, AoS
// N: 256 (L1), 10^4 (L2), 10^6 (memory). items_per_second counts elements.
#include "splitmix64.hpp"
#include <quatref/fast/batch.hpp>
#include <quatref/fast/operations.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

namespace f = quatref::fast;
namespace b = quatref::fast::batch;

constexpr std::size_t kMaxN = 1000000;

struct rng {
    quatref::bench::signed_unit_source source;
    double signed_unit() { return source(); }  // uniform in [-1, 1)
};

/// The same inputs as SoA arrays (batch) and AoS structs (loops), and outputs.
struct inputs {
    double dt;
    std::vector<double> qw, qx, qy, qz, wx, wy, wz, ow, ox, oy, oz;
    std::vector<f::quat> q, out;
    std::vector<f::vec3> w;
    inputs(bool large) : dt(large ? 1.0 : 1.0 / 200) {
        rng g;
        for (std::size_t i = 0; i < kMaxN; ++i) {
            const f::quat a = f::normalize({g.signed_unit(), g.signed_unit(), g.signed_unit(), g.signed_unit()});
            f::vec3 v{3 * g.signed_unit(), 3 * g.signed_unit(), 3 * g.signed_unit()};
            if (large) {  // direction of v, length 2^-10 .. 2^21: h = |w|/2 <= 2^20
                const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
                const double len = std::exp2(-10 + 31 * (0.5 + 0.5 * g.signed_unit()));
                v = {v.x / n * len, v.y / n * len, v.z / n * len};
            }
            q.push_back(a), w.push_back(v);
            qw.push_back(a.w), qx.push_back(a.x), qy.push_back(a.y), qz.push_back(a.z);
            wx.push_back(v.x), wy.push_back(v.y), wz.push_back(v.z);
        }
        out.resize(kMaxN), ow.resize(kMaxN), ox.resize(kMaxN), oy.resize(kMaxN), oz.resize(kMaxN);
    }
};
inputs& data(bool large) {
    static inputs imu(false), big(true);
    return large ? big : imu;
}

void batch(benchmark::State& st, bool large, b::isa i, std::size_t n) {
    if (!b::isa_supported(i)) {
        st.SkipWithError("this CPU cannot run this ISA");
        return;
    }
    inputs& d = data(large);
    const b::isa saved = b::selected_isa();
    b::select_isa(i);
    for (auto _ : st) {
        b::propagate(n, {d.qw.data(), d.qx.data(), d.qy.data(), d.qz.data()}, {d.wx.data(), d.wy.data(), d.wz.data()},
                     d.dt, {d.ow.data(), d.ox.data(), d.oy.data(), d.oz.data()});
        benchmark::ClobberMemory();
    }
    b::select_isa(saved);
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n));
}

void fast_loop(benchmark::State& st, bool large, std::size_t n) {
    inputs& d = data(large);
    for (auto _ : st) {
        for (std::size_t k = 0; k < n; ++k) d.out[k] = f::propagate(d.q[k], d.w[k], d.dt);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n));
}

/// What a user writes without the library: no scaling, no checks, the limit
/// at w = 0 by a branch.
inline f::quat textbook_step(const f::quat& q, const f::vec3& w, double dt) {
    const double n = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z), h = n * dt / 2;
    const double c = std::cos(h), s = n > 0 ? std::sin(h) / n : dt / 2;
    const double x = s * w.x, y = s * w.y, z = s * w.z;
    return {q.w * c - q.x * x - q.y * y - q.z * z, q.w * x + q.x * c + q.y * z - q.z * y,
            q.w * y - q.x * z + q.y * c + q.z * x, q.w * z + q.x * y - q.y * x + q.z * c};
}
void textbook_loop(benchmark::State& st, bool large, std::size_t n) {
    inputs& d = data(large);
    for (auto _ : st) {
        for (std::size_t k = 0; k < n; ++k) d.out[k] = textbook_step(d.q[k], d.w[k], d.dt);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n));
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    for (bool large : {false, true}) {
        const std::string kind = large ? "large" : "imu";
        for (std::size_t n : {std::size_t{256}, std::size_t{10000}, kMaxN}) {
            const std::string tail = "/" + std::to_string(n);
            for (b::isa i : {b::isa::portable, b::isa::avx2_fma, b::isa::avx512})
                benchmark::RegisterBenchmark(("propagate/" + kind + "/batch_" + b::isa_name(i) + tail).c_str(),
                                             [=](benchmark::State& st) { batch(st, large, i, n); });
            benchmark::RegisterBenchmark(("propagate/" + kind + "/fast_loop" + tail).c_str(),
                                         [=](benchmark::State& st) { fast_loop(st, large, n); });
            benchmark::RegisterBenchmark(("propagate/" + kind + "/textbook_loop" + tail).c_str(),
                                         [=](benchmark::State& st) { textbook_loop(st, large, n); });
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

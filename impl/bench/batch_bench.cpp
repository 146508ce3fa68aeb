// quatref::fast::batch against Eigen 3.4 and the plain scalar loop, in one run
// (Google Benchmark; `.build/impl/quatref_fast_batch_bench`; impl/bench/report
// prints the table). For N = 256, 10^4, 10^6 and each operation:
//   <op>/batch_<isa>/N  the batch API on SoA columns aligned to 64 bytes,
//                       kernels of that ISA (select_isa; every ISA this CPU
//                       runs); batch_<best>_vector: the same on std::vector
//                       columns (16-byte aligned: AVX-512 loads split lines)
//   <op>/eigen/N        a loop over Eigen's own types in the layout a user has
//                       (std::vector<Eigen::Quaterniond>, Vector3d, Matrix3d)
//   <op>/scalar/N       a loop of fast::<op> over std::vector<fast::quat>, ...
// plus stream/copy, stream/triad and stream/8in4out: the memory bandwidth of
// plain loops over arrays of the product's byte size at N = 10^6 (96 MB).
// Same inputs for all (unit quaternions, vectors in [-1, 1), rotation
// matrices). items_per_second = elements; bytes_per_second counts the bytes
// an element reads and writes (the "bytes" counter), as STREAM counts its own.
#include "splitmix64.hpp"
#include <quatref/fast/accurate.hpp>
#include <quatref/fast/batch.hpp>
#include <quatref/fast/eigen.hpp>
#include <quatref/fast/operations.hpp>

#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace f = quatref::fast;
namespace b = quatref::fast::batch;

/// The SoA arrays of every operation: a, c quaternions; v vectors; m matrices;
/// the outputs oq, ov, om. 36 columns of n doubles.
struct soa {
    double *a[4], *c[4], *v[3], *m[9], *oq[4], *ov[3], *om[9];
    double** column(int k) {
        double** all[] = {a, a + 1, a + 2, a + 3, c, c + 1, c + 2, c + 3, v, v + 1, v + 2, m, m + 1, m + 2, m + 3,
                          m + 4, m + 5, m + 6, m + 7, m + 8, oq, oq + 1, oq + 2, oq + 3, ov, ov + 1, ov + 2, om,
                          om + 1, om + 2, om + 3, om + 4, om + 5, om + 6, om + 7, om + 8};
        return all[k];
    }
    b::const_quats A() const { return {a[0], a[1], a[2], a[3]}; }
    b::const_quats C() const { return {c[0], c[1], c[2], c[3]}; }
    b::const_vec3s V() const { return {v[0], v[1], v[2]}; }
    b::const_mat3s M() const { return {m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]}; }
    b::quats OQ() const { return {oq[0], oq[1], oq[2], oq[3]}; }
    b::vec3s OV() const { return {ov[0], ov[1], ov[2]}; }
    b::mat3s OM() const { return {{{om[0], om[1], om[2]}, {om[3], om[4], om[5]}, {om[6], om[7], om[8]}}}; }
};
constexpr int kColumns = 36;

/// Every input and output of every operation at one N, in three layouts:
///  - soa64: each column 64-byte aligned (a cache line: an AVX-512 load
///    from it touches one line), the columns staggered by 64 bytes so that
///    no two share their offset in a 4 KiB page (no 4K aliasing between the
///    streams, no L1 set conflicts);
///  - soa_vec: each column its own std::vector<double> (16-byte aligned by
///    malloc: most AVX-512 loads span two cache lines) — what a user gets
///    without care;
///  - AoS: std::vector<fast::quat> ... and std::vector<Eigen::Quaterniond> ...
struct data {
    std::size_t n;
    std::vector<double> pool;
    std::vector<double> vec_columns[kColumns];
    soa soa64, soa_vec;
    std::vector<f::quat> qa, qc, qo;
    std::vector<f::vec3> vv, vo;
    std::vector<f::mat3> mm, mo;
    std::vector<Eigen::Quaterniond> ea, ec, eo;
    std::vector<Eigen::Vector3d> ev, evo;
    std::vector<Eigen::Matrix3d> em, emo;

    explicit data(std::size_t count) : n(count) {
        // Column stride: an odd number of 64-byte lines (at least 9 more than
        // the data), so that column k starts k * stride lines after an aligned
        // base and the 36 columns fall at 36 distinct offsets modulo 64 lines
        // (a 4 KiB page).
        std::size_t lines = (n + 7) / 8 + 9;
        if (lines % 2 == 0) ++lines;
        const std::size_t stride = 8 * lines;  // doubles
        pool.assign(kColumns * stride + 8, 0.0);
        double* base = reinterpret_cast<double*>((reinterpret_cast<std::uintptr_t>(pool.data()) + 63) & ~std::uintptr_t(63));
        for (int k = 0; k < kColumns; ++k) {
            *soa64.column(k) = base + k * stride;
            vec_columns[k].assign(n, 0.0);
            *soa_vec.column(k) = vec_columns[k].data();
        }
        quatref::bench::signed_unit_source next;
        // Outputs written once here, so that no benchmark pays for first-touch page faults.
        qo.assign(n, f::quat{}), vo.assign(n, f::vec3{}), mo.assign(n, f::mat3{});
        eo.assign(n, Eigen::Quaterniond::Identity()), evo.assign(n, Eigen::Vector3d::Zero());
        emo.assign(n, Eigen::Matrix3d::Zero());
        qa.reserve(n), qc.reserve(n), vv.reserve(n), mm.reserve(n), ea.reserve(n), ec.reserve(n), ev.reserve(n);
        em.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            f::quat p{next(), next(), next(), next()}, q{next(), next(), next(), next()};
            p = f::normalize(p), q = f::normalize(q);
            const f::vec3 w{next(), next(), next()};
            const f::mat3 r = f::to_matrix(p);
            qa.push_back(p), qc.push_back(q), vv.push_back(w), mm.push_back(r);
            ea.push_back(f::to_eigen(p)), ec.push_back(f::to_eigen(q)), ev.emplace_back(w.x, w.y, w.z);
            em.push_back(f::as_eigen(mm.back()));
            for (soa* t : {&soa64, &soa_vec}) {
                t->a[0][i] = p.w, t->a[1][i] = p.x, t->a[2][i] = p.y, t->a[3][i] = p.z;
                t->c[0][i] = q.w, t->c[1][i] = q.x, t->c[2][i] = q.y, t->c[3][i] = q.z;
                t->v[0][i] = w.x, t->v[1][i] = w.y, t->v[2][i] = w.z;
                for (int k = 0; k < 9; ++k) t->m[k][i] = r.m[k / 3][k % 3];
            }
        }
    }
};

/// The inputs at N, made on first use and kept (about 1.2 GB at N = 10^6), so
/// that repetitions can be interleaved (--benchmark_enable_random_interleaving).
data& inputs(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<data>> all;
    auto& d = all[n];
    if (!d) d = std::make_unique<data>(n);
    return *d;
}

template <class F>
void run(benchmark::State& st, std::size_t n, int doubles, F body) {
    for (auto _ : st) {
        body();
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * n));
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * n * 8 * doubles));
    st.counters["bytes"] = 8.0 * doubles;
}

void register_all() {
    std::vector<b::isa> isas;
    for (b::isa i : {b::isa::portable, b::isa::avx2_fma, b::isa::avx512})
        if (b::isa_supported(i)) isas.push_back(i);
    for (std::size_t n : {std::size_t(256), std::size_t(10000), std::size_t(1000000)}) {
        const std::string N = "/" + std::to_string(n);
        auto reg = [&](const std::string& name, int doubles, auto body) {
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                data& d = inputs(n);
                run(st, n, doubles, [&] { body(d); });
            });
        };
        // batch_<isa>: 64-byte aligned columns; batch_<best>_vector: std::vector columns.
        auto batch = [&](const std::string& op, int doubles, auto body) {
            for (b::isa i : isas)
                reg(op + "/batch_" + b::isa_name(i) + N, doubles, [=](data& d) {
                    if (b::selected_isa() != i) b::select_isa(i);
                    body(d.soa64, d.n);
                });
            const b::isa best = isas.back();
            reg(op + "/batch_" + b::isa_name(best) + "_vector" + N, doubles, [=](data& d) {
                if (b::selected_isa() != best) b::select_isa(best);
                body(d.soa_vec, d.n);
            });
        };
        // ---- product (eq. 5): 8 doubles in, 4 out.
        batch("product", 12, [](const soa& t, std::size_t n) { b::product(n, t.A(), t.C(), t.OQ()); });
        reg("product/eigen" + N, 12, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.eo[i] = d.ea[i] * d.ec[i];
        });
        reg("product/scalar" + N, 12, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.qo[i] = f::product(d.qa[i], d.qc[i]);
        });
        // ---- product_accurate: against the plain product above.
        batch("product_accurate", 12, [](const soa& t, std::size_t n) { b::product_accurate(n, t.A(), t.C(), t.OQ()); });
        reg("product_accurate/scalar" + N, 12, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.qo[i] = f::product_accurate(d.qa[i], d.qc[i]);
        });
        // ---- rotate, one quaternion per vector (eq. 18): 7 in, 3 out.
        batch("rotate", 10, [](const soa& t, std::size_t n) { b::rotate(n, t.A(), t.V(), t.OV()); });
        reg("rotate/eigen" + N, 10, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.evo[i] = d.ea[i] * d.ev[i];
        });
        reg("rotate/scalar" + N, 10, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.vo[i] = f::rotate(d.qa[i], d.vv[i]);
        });
        // ---- rotate, one quaternion for all vectors: 3 in, 3 out.
        batch("rotate_one", 6, [](const soa& t, std::size_t n) {
            const f::quat q{t.a[0][0], t.a[1][0], t.a[2][0], t.a[3][0]};
            b::rotate(n, q, t.V(), t.OV());
        });
        reg("rotate_one/eigen" + N, 6, [](data& d) {
            const Eigen::Quaterniond q = d.ea[0];
            for (std::size_t i = 0; i < d.n; ++i) d.evo[i] = q * d.ev[i];
        });
        reg("rotate_one/scalar" + N, 6, [](data& d) {
            const f::quat q = d.qa[0];
            for (std::size_t i = 0; i < d.n; ++i) d.vo[i] = f::rotate(q, d.vv[i]);
        });
        // ---- to_matrix (eq. 20): 4 in, 9 out.
        batch("to_matrix", 13, [](const soa& t, std::size_t n) { b::to_matrix(n, t.A(), t.OM()); });
        reg("to_matrix/eigen" + N, 13, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.emo[i] = d.ea[i].toRotationMatrix();
        });
        reg("to_matrix/scalar" + N, 13, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.mo[i] = f::to_matrix(d.qa[i]);
        });
        // ---- normalize: 4 in, 4 out.
        batch("normalize", 8, [](const soa& t, std::size_t n) { b::normalize(n, t.C(), t.OQ()); });
        reg("normalize/eigen" + N, 8, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.eo[i] = d.ec[i].normalized();
        });
        reg("normalize/scalar" + N, 8, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.qo[i] = f::normalize(d.qc[i]);
        });
        // ---- from_matrix (eqs. 21-22): 9 in, 4 out.
        batch("from_matrix", 13, [](const soa& t, std::size_t n) { b::from_matrix(n, t.M(), t.OQ()); });
        reg("from_matrix/eigen" + N, 13, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.eo[i] = Eigen::Quaterniond(d.em[i]);
        });
        reg("from_matrix/scalar" + N, 13, [](data& d) {
            for (std::size_t i = 0; i < d.n; ++i) d.qo[i] = f::from_matrix(d.mm[i]);
        });
    }
}

// ---- streaming bandwidth: arrays of the product's size at N = 10^6 ----------------
// 12 arrays of 10^6 doubles = 96 MB. copy: 6M doubles read, 6M written;
// triad: a = b + s c over 4M doubles each; 8in4out: o_k = x_k + y_k,
// k = 0..3, the product's own access pattern (8 streams in, 4 out).
constexpr std::size_t kStream = 1000000;
struct stream_arrays {
    std::vector<double> x[12];
    stream_arrays() {
        for (auto& a : x) a.assign(kStream, 1.0);
    }
};
stream_arrays& streams() {
    static stream_arrays s;
    return s;
}
void BM_stream_copy(benchmark::State& st) {
    static std::vector<double> src(6 * kStream, 1.0), dst(6 * kStream, 0.0);
    for (auto _ : st) {
        double* __restrict d = dst.data();
        const double* __restrict s = src.data();
        for (std::size_t i = 0; i < src.size(); ++i) d[i] = s[i];
        benchmark::ClobberMemory();
    }
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * 12 * kStream * 8));
}
void BM_stream_triad(benchmark::State& st) {
    static std::vector<double> a(4 * kStream, 0.0), bb(4 * kStream, 1.0), c(4 * kStream, 2.0);
    for (auto _ : st) {
        double* __restrict pa = a.data();
        const double* __restrict pb = bb.data();
        const double* __restrict pc = c.data();
        for (std::size_t i = 0; i < a.size(); ++i) pa[i] = pb[i] + 3.0 * pc[i];
        benchmark::ClobberMemory();
    }
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * 12 * kStream * 8));
}
void BM_stream_8in4out(benchmark::State& st) {
    auto& s = streams();
    for (auto _ : st) {
        const double* __restrict x0 = s.x[0].data();
        const double* __restrict x1 = s.x[1].data();
        const double* __restrict x2 = s.x[2].data();
        const double* __restrict x3 = s.x[3].data();
        const double* __restrict y0 = s.x[4].data();
        const double* __restrict y1 = s.x[5].data();
        const double* __restrict y2 = s.x[6].data();
        const double* __restrict y3 = s.x[7].data();
        double* __restrict o0 = s.x[8].data();
        double* __restrict o1 = s.x[9].data();
        double* __restrict o2 = s.x[10].data();
        double* __restrict o3 = s.x[11].data();
        for (std::size_t i = 0; i < kStream; ++i) {
            o0[i] = x0[i] + y0[i], o1[i] = x1[i] + y1[i];
            o2[i] = x2[i] + y2[i], o3[i] = x3[i] + y3[i];
        }
        benchmark::ClobberMemory();
    }
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * 12 * kStream * 8));
}

}  // namespace

BENCHMARK(BM_stream_copy)->Name("stream/copy");
BENCHMARK(BM_stream_triad)->Name("stream/triad");
BENCHMARK(BM_stream_8in4out)->Name("stream/8in4out");

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

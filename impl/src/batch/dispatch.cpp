// quatref::fast batch — the public entry points (batch.hpp), the choice of
// kernels at run time, and the scalar fallbacks. Compiled for the baseline
// ISA, like the rest of the library.
#include "accurate_matrix.hpp"
#include "kernel_table.hpp"

#include <quatref/fast/accurate.hpp>
#include <quatref/fast/batch.hpp>
#include <quatref/fast/operations.hpp>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace quatref::fast::batch {

namespace {

#if defined(__x86_64__) || defined(__i386__)
#define QUATREF_BATCH_X86 1
#endif

const detail::kernel_table* table_of(isa i) {
#ifdef QUATREF_BATCH_X86
    switch (i) {
        case isa::avx512: return &avx512::table;
        case isa::avx2_fma: return &avx2::table;
        case isa::portable: break;
    }
#endif
    (void)i;
    return &portable::table;
}

isa best_supported() {
    if (isa_supported(isa::avx512)) return isa::avx512;
    if (isa_supported(isa::avx2_fma)) return isa::avx2_fma;
    return isa::portable;
}

isa initial_isa() {
    const char* env = std::getenv("QUATREF_FAST_ISA");
    if (env == nullptr || *env == 0) return best_supported();
    for (isa i : {isa::portable, isa::avx2_fma, isa::avx512})
        if (std::strcmp(env, isa_name(i)) == 0) {
            if (!isa_supported(i))
                throw std::invalid_argument(std::string("QUATREF_FAST_ISA=") + env + ": this CPU cannot run it");
            return i;
        }
    throw std::invalid_argument(std::string("QUATREF_FAST_ISA=") + env + ": expected portable, avx2 or avx512");
}

struct selection {
    std::atomic<isa> current{initial_isa()};
};
selection& chosen() {
    static selection s;
    return s;
}
const detail::kernel_table& kernels() { return *table_of(chosen().current.load(std::memory_order_relaxed)); }

std::atomic<std::size_t> fallback_counter{0};

/// Runs f(k) for k in [first, first + count), naming the element in any
/// invalid_input it throws.
template <class F>
void each(const char* op, std::size_t first, std::size_t count, F f) {
    fallback_counter.fetch_add(count, std::memory_order_relaxed);
    for (std::size_t k = first; k < first + count; ++k) {
        try {
            f(k);
        } catch (const invalid_input& e) {
            throw invalid_input(std::string("batch::") + op + ": element " + std::to_string(k) + ": " + e.what());
        }
    }
}

quat get_quat(const double* const* a, std::size_t k) { return {a[0][k], a[1][k], a[2][k], a[3][k]}; }
vec3 get_vec3(const double* const* a, std::size_t k) { return {a[0][k], a[1][k], a[2][k]}; }
mat3 get_mat3(const double* const* a, std::size_t k) {
    mat3 m;
    for (int i = 0; i < 9; ++i) m.m[i / 3][i % 3] = a[i][k];
    return m;
}
void put_quat(double* const* a, std::size_t k, const quat& q) {
    a[0][k] = q.w, a[1][k] = q.x, a[2][k] = q.y, a[3][k] = q.z;
}
void put_vec3(double* const* a, std::size_t k, const vec3& v) { a[0][k] = v.x, a[1][k] = v.y, a[2][k] = v.z; }
void put_mat3(double* const* a, std::size_t k, const mat3& m) {
    for (int i = 0; i < 9; ++i) a[i][k] = m.m[i / 3][i % 3];
}

}  // namespace

const char* isa_name(isa i) {
    switch (i) {
        case isa::avx512: return "avx512";
        case isa::avx2_fma: return "avx2";
        case isa::portable: break;
    }
    return "portable";
}

bool isa_supported(isa i) {
    switch (i) {
        case isa::portable: return true;
#ifdef QUATREF_BATCH_X86
        // libgcc/compiler-rt also check that the OS saves the wide registers (XCR0).
        case isa::avx2_fma: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        case isa::avx512:
            return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                   __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("fma");
#else
        default: return false;
#endif
    }
    return false;
}

isa selected_isa() { return chosen().current.load(); }

void select_isa(isa i) {
    if (!isa_supported(i)) throw std::invalid_argument(std::string("select_isa: this CPU cannot run ") + isa_name(i));
    chosen().current.store(i);
}

void normalize(std::size_t n, const_quats q, quats out) {
    const double* in[] = {q.w, q.x, q.y, q.z};
    double* o[] = {out.w, out.x, out.y, out.z};
    kernels().normalize(n, in, o, nullptr);
}

void product(std::size_t n, const_quats a, const_quats b, quats out) {
    const double* in[] = {a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z};
    double* o[] = {out.w, out.x, out.y, out.z};
    kernels().product(n, in, o, nullptr);
}

void product_accurate(std::size_t n, const_quats a, const_quats b, quats out) {
    const double* in[] = {a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z};
    double* o[] = {out.w, out.x, out.y, out.z};
    kernels().product_accurate(n, in, o, nullptr);
}

void rotate(std::size_t n, const_quats q, const_vec3s v, vec3s out) {
    const double* in[] = {q.w, q.x, q.y, q.z, v.x, v.y, v.z};
    double* o[] = {out.x, out.y, out.z};
    kernels().rotate(n, in, o, nullptr);
}

void rotate(std::size_t n, const quat& q, const_vec3s v, vec3s out) {
    const double* in[] = {v.x, v.y, v.z};
    double* o[] = {out.x, out.y, out.z};
    // param: the matrix (9), then q for the fallback (4).
    double param[13] = {};
    param[9] = q.w, param[10] = q.x, param[11] = q.y, param[12] = q.z;
    if (n == 0) return;
    if (!fast::detail::finite(q) || (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)) {
        detail::fallback_rotate_one(0, 1, in, o, param);  // throws, naming element 0
        return;
    }
    detail::accurate_matrix(q, param);
    kernels().rotate_one(n, in, o, param);
}

void to_matrix(std::size_t n, const_quats q, mat3s out) {
    const double* in[] = {q.w, q.x, q.y, q.z};
    double* o[9];
    for (int i = 0; i < 9; ++i) o[i] = out.m[i / 3][i % 3];
    kernels().to_matrix(n, in, o, nullptr);
}

void from_matrix(std::size_t n, const_mat3s m, quats out) {
    const double* in[9];
    for (int i = 0; i < 9; ++i) in[i] = m.m[i / 3][i % 3];
    double* o[] = {out.w, out.x, out.y, out.z};
    kernels().from_matrix(n, in, o, nullptr);
}

void propagate(std::size_t n, const_quats q, const_vec3s w, double dt, quats out) {
    const double* in[] = {q.w, q.x, q.y, q.z, w.x, w.y, w.z};
    double* o[] = {out.w, out.x, out.y, out.z};
    kernels().propagate(n, in, o, &dt);
}

namespace detail {

/// Not part of the API: how many elements the scalar fallbacks have been given
/// so far (tests/fast_batch_test.cpp declares it, to check that in-range
/// input takes the SIMD path).
std::size_t fallback_elements();
std::size_t fallback_elements() { return fallback_counter.load(std::memory_order_relaxed); }

void fallback_normalize(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                        const double*) {
    each("normalize", first, count, [&](std::size_t k) { put_quat(out, k, fast::normalize(get_quat(in, k))); });
}
void fallback_propagate(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                        const double* param) {
    each("propagate", first, count, [&](std::size_t k) {
        put_quat(out, k, fast::propagate(get_quat(in, k), get_vec3(in + 4, k), *param));
    });
}

void fallback_product(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                      const double*) {
    each("product", first, count,
         [&](std::size_t k) { put_quat(out, k, fast::product(get_quat(in, k), get_quat(in + 4, k))); });
}
void fallback_product_accurate(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                               const double*) {
    each("product_accurate", first, count,
         [&](std::size_t k) { put_quat(out, k, fast::product_accurate(get_quat(in, k), get_quat(in + 4, k))); });
}
void fallback_rotate(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                     const double*) {
    each("rotate", first, count,
         [&](std::size_t k) { put_vec3(out, k, fast::rotate(get_quat(in, k), get_vec3(in + 4, k))); });
}
void fallback_rotate_one(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                         const double* param) {
    const quat q{param[9], param[10], param[11], param[12]};
    each("rotate", first, count, [&](std::size_t k) { put_vec3(out, k, fast::rotate(q, get_vec3(in, k))); });
}
void fallback_to_matrix(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                        const double*) {
    each("to_matrix", first, count, [&](std::size_t k) { put_mat3(out, k, fast::to_matrix(get_quat(in, k))); });
}
void fallback_from_matrix(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                          const double*) {
    each("from_matrix", first, count, [&](std::size_t k) { put_quat(out, k, fast::from_matrix(get_mat3(in, k))); });
}

}  // namespace detail

}  // namespace quatref::fast::batch

// quatref::fast batch — the public entry points (batch.hpp), the choice of
// kernels at run time, and the scalar fallbacks. Compiled for the baseline
// ISA, like the rest of the library.
#include "kernel_table.hpp"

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

/// Runs f(k) for k in [first, first + count), naming the element in any
/// invalid_input it throws.
template <class F>
void each(const char* op, std::size_t first, std::size_t count, F f) {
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
void put_quat(double* const* a, std::size_t k, const quat& q) {
    a[0][k] = q.w, a[1][k] = q.x, a[2][k] = q.y, a[3][k] = q.z;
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

void propagate(std::size_t n, const_quats q, const_vec3s w, double dt, quats out) {
    const double* in[] = {q.w, q.x, q.y, q.z, w.x, w.y, w.z};
    double* o[] = {out.w, out.x, out.y, out.z};
    kernels().propagate(n, in, o, &dt);
}

namespace detail {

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

}  // namespace detail

}  // namespace quatref::fast::batch

// quatref::fast batch — the kernels, written once against pack.hpp and
// compiled once per ISA (portable.cpp, avx2.cpp, avx512.cpp). Each operation
// is a chunk function over W lanes that computes the fast path and reports
// whether every lane was inside its safe range; drive() runs it over the
// arrays, pads the tail to a full chunk (so the tail takes the SIMD path too,
// and n = 1 exercises it), and hands a chunk with any unsafe lane to the
// scalar fallback (kernel_table.hpp), which is the careful path of
// operations.hpp and reports invalid input with its index.
//
// Chunk signature: bool(const lanes<NI, const double*>& in, const lanes<NO,
// double*>& out, const double* param).
// A chunk function stores nothing unless every lane is safe: the fallback then
// reads the inputs untouched, in place or not.
//
// The operations, one header each (this file: drive, normalize; then
// product.hpp, product_accurate.hpp, rotate.hpp, matrix.hpp, propagate.hpp).
// Each states, next to its code, the scalar operations it mirrors, the lanes
// it accepts (the scalar fast path's own range tests, on the same values, so
// that every lane outside them reaches the scalar function), and its error
// bound on both paths.
//
// FMA. mul_add(a, b, c) is fl(fl(a b) + c) on the portable path and
// fl(a b + c) on the FMA paths: in the standard model (fl(x op y) =
// (x op y)(1 + d), |d| <= u) the fused form is the very same expression with
// the product's d set to 0. A bound proved for every choice of the d's in
// [-u, u] (Gappa, or a first-order bound summing |coefficient| u over the
// d's) therefore covers both paths at once — provided a fused product is not
// also used, rounded, elsewhere in the same result (its d would then be two
// variables). Each kernel fuses only products it uses once, or fused
// everywhere; shared squares and cross terms stay separate roundings.
#pragma once

#include "kernel_table.hpp"
#include "pack.hpp"

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

/// Pointers to the current chunk of each array: p[k] is array k's base plus
/// the chunk's offset. (Kept as bases and one offset, not as N pointers
/// rebuilt per chunk: the compiler then addresses base + offset in registers
/// instead of vectorising the pointer arithmetic and extracting each lane.)
template <int N, class P>
struct lanes {
    struct pointers {
        P base[N];
        std::size_t offset;
        [[gnu::always_inline]] P operator[](int k) const { return base[k] + offset; }
    } p;
};

/// A chunk function as a type: drive's loop then calls it directly and inlines
/// it (a function pointer is an indirect call per chunk, through memory).
template <auto Chunk>
struct chunk_fn {
    template <class In, class Out>
    [[gnu::always_inline]] bool operator()(const In& in, const Out& out, const double* param) const {
        return Chunk(in, out, param);
    }
};

template <int NI, int NO, class Chunk>
void drive(std::size_t n, const double* const* in, double* const* out, const double* param, const double (&pad)[NI],
           Chunk chunk, detail::fallback fallback) {
    lanes<NI, const double*> a;
    lanes<NO, double*> r;
    for (int k = 0; k < NI; ++k) a.p.base[k] = in[k];
    for (int k = 0; k < NO; ++k) r.p.base[k] = out[k];
    std::size_t i = 0;
    for (; i + W <= n; i += W) {
        a.p.offset = r.p.offset = i;
        if (!chunk(a, r, param)) fallback(i, W, in, out, param);
    }
    if (i == n) return;
    // The tail: padded with a safe value into a full chunk.
    const std::size_t m = n - i;
    alignas(64) double tin[NI][W];
    alignas(64) double tout[NO][W];
    for (int k = 0; k < NI; ++k) {
        for (int l = 0; l < W; ++l) tin[k][l] = static_cast<std::size_t>(l) < m ? in[k][i + l] : pad[k];
        a.p.base[k] = tin[k];
    }
    for (int k = 0; k < NO; ++k) r.p.base[k] = tout[k];
    a.p.offset = r.p.offset = 0;
    if (chunk(a, r, param)) {
        for (int k = 0; k < NO; ++k)
            for (std::size_t l = 0; l < m; ++l) out[k][i + l] = tout[k][l];
        return;
    }
    fallback(i, m, in, out, param);
}

/// The fast path's range for a sum of squares (operations.hpp,
/// detail::safe_sum_of_squares): no square overflowed, any square that
/// underflowed is negligible; NaN, infinity and 0 fail.
inline mask safe_sum_of_squares(pack n2) { return (n2 >= broadcast(0x1p-900)) & (n2 <= broadcast(0x1p900)); }

// ---- normalize: q / sqrt(|q|^2), the scalar fast path's operations in the
// same order (so the same roundings: bitwise equal to fast::normalize).
[[gnu::always_inline]] inline bool normalize_chunk(const lanes<4, const double*>& a, const lanes<4, double*>& r, const double*) {
    const pack w = load(a.p[0]), x = load(a.p[1]), y = load(a.p[2]), z = load(a.p[3]);
    const pack n2 = w * w + x * x + y * y + z * z;
    if (!all(safe_sum_of_squares(n2))) return false;
    const pack nn = sqrt(n2);
    store(r.p[0], w / nn), store(r.p[1], x / nn), store(r.p[2], y / nn), store(r.p[3], z / nn);
    return true;
}
void normalize(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[4] = {1, 0, 0, 0};
    drive<4, 4>(n, in, out, param, pad, chunk_fn<normalize_chunk>{}, &detail::fallback_normalize);
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

#include "matrix.hpp"
#include "product.hpp"
#include "product_accurate.hpp"
#include "propagate.hpp"
#include "rotate.hpp"

namespace quatref::fast::batch::QUATREF_BATCH_NS {

extern const detail::kernel_table table;
const detail::kernel_table table = {
    .normalize = &normalize,
    .propagate = &propagate,
    .product = &product,
    .product_accurate = &product_accurate,
    .rotate = &rotate,
    .rotate_one = &rotate_one,
    .to_matrix = &to_matrix,
    .from_matrix = &from_matrix,
};

}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

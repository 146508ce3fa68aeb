// quatref::fast batch — the SIMD layer: a pack of W doubles (a GCC/Clang
// vector extension, so + - * / and comparisons are plain operators) and the
// few operations that need the instruction set: square root, an exact fused
// multiply-add, "any lane" of a mask. The kernels (kernels.hpp) are written
// once against this interface; each ISA translation unit includes them with
// its own W (after Eigen's arch-specific functors: the generic code is the
// specification, the specialisation only swaps instructions).
//
// Compiled with -ffp-contract=off: no multiply-add is fused behind our back;
// where one is wanted, mul_add() says so, so that the error analysis is of
// the code as written.
//
// ODR: this header and kernels.hpp are included by translation units compiled
// for different instruction sets. Everything here has internal linkage (an
// unnamed namespace) so that no AVX-512 copy of an inline function can be
// picked by the linker for the portable path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#ifndef QUATREF_BATCH_WIDTH
#error "define QUATREF_BATCH_WIDTH (2, 4 or 8) before including pack.hpp"
#endif

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

constexpr int W = QUATREF_BATCH_WIDTH;
typedef double pack __attribute__((vector_size(8 * W)));
typedef std::int64_t mask __attribute__((vector_size(8 * W)));  ///< lanes all-ones (true) or zero

inline pack load(const double* p) {
    pack v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline void store(double* p, pack v) { std::memcpy(p, &v, sizeof v); }
inline pack broadcast(double s) { return pack{} + s; }

inline pack sqrt(pack v) {
#if defined(__AVX512F__) && QUATREF_BATCH_WIDTH == 8
    return (pack)_mm512_maskz_sqrt_pd(0xFF, (__m512d)v);  // maskz: gcc 12 warns on the unmasked form
#elif defined(__AVX__) && QUATREF_BATCH_WIDTH == 4
    return (pack)_mm256_sqrt_pd((__m256d)v);
#elif defined(__SSE2__) && QUATREF_BATCH_WIDTH == 2
    return (pack)_mm_sqrt_pd((__m128d)v);
#else
    pack r;
    for (int i = 0; i < W; ++i) r[i] = __builtin_sqrt(v[i]);
    return r;
#endif
}

/// a * b + c: fused (one rounding) where the ISA has FMA, else two roundings.
/// Error analyses must use the two-rounding bound unless they are for the
/// FMA paths only.
inline pack mul_add(pack a, pack b, pack c) {
#if defined(__AVX512F__) && QUATREF_BATCH_WIDTH == 8
    return (pack)_mm512_fmadd_pd((__m512d)a, (__m512d)b, (__m512d)c);
#elif defined(__FMA__) && QUATREF_BATCH_WIDTH == 4
    return (pack)_mm256_fmadd_pd((__m256d)a, (__m256d)b, (__m256d)c);
#else
    return a * b + c;
#endif
}

/// Whether mul_add() is fused on this path (one rounding) or not (two).
#if (defined(__AVX512F__) && QUATREF_BATCH_WIDTH == 8) || (defined(__FMA__) && QUATREF_BATCH_WIDTH == 4)
constexpr bool fused_mul_add = true;
#else
constexpr bool fused_mul_add = false;
#endif

/// The error-free product: p + e == a * b exactly (unless it under- or
/// overflows): with FMA e = fma(a, b, -p); without, Dekker's product with
/// Veltkamp's splitting (valid for |a|, |b| below 2^996).
inline void two_product(pack a, pack b, pack& p, pack& e) {
    p = a * b;
#if (defined(__AVX512F__) && QUATREF_BATCH_WIDTH == 8)
    e = (pack)_mm512_fmsub_pd((__m512d)a, (__m512d)b, (__m512d)p);
#elif defined(__FMA__) && QUATREF_BATCH_WIDTH == 4
    e = (pack)_mm256_fmsub_pd((__m256d)a, (__m256d)b, (__m256d)p);
#else
    const pack split = broadcast(134217729.0);  // 2^27 + 1
    const pack ca = split * a, cb = split * b;
    const pack ah = ca - (ca - a), al = a - ah;
    const pack bh = cb - (cb - b), bl = b - bh;
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
}

/// The error-free sum: s + e == a + b exactly (Knuth's TwoSum).
inline void two_sum(pack a, pack b, pack& s, pack& e) {
    s = a + b;
    const pack bb = s - a;
    e = (a - (s - bb)) + (b - bb);
}

/// |v| lane-wise (clears the sign bit: exact, NaN stays NaN).
inline pack fabs(pack v) { return (pack)((mask)v & (mask{} + 0x7fffffffffffffff)); }
/// The bit pattern of each lane, and back (no conversion).
inline mask bits_of(pack v) { return (mask)v; }
inline pack from_bits(mask m) { return (pack)m; }
/// A mask or integer vector with every lane equal to v.
inline mask broadcast_bits(std::int64_t v) { return mask{} + v; }

/// Lane-wise minimum and maximum of values that are not NaN (with a NaN the
/// result is unspecified).
inline pack lane_min(pack a, pack b) {
#if defined(__AVX512F__) && QUATREF_BATCH_WIDTH == 8
    return (pack)_mm512_maskz_min_pd(0xFF, (__m512d)a, (__m512d)b);  // maskz: see sqrt
#elif defined(__AVX__) && QUATREF_BATCH_WIDTH == 4
    return (pack)_mm256_min_pd((__m256d)a, (__m256d)b);
#elif defined(__SSE2__) && QUATREF_BATCH_WIDTH == 2
    return (pack)_mm_min_pd((__m128d)a, (__m128d)b);
#else
    pack r;
    for (int i = 0; i < W; ++i) r[i] = a[i] < b[i] ? a[i] : b[i];
    return r;
#endif
}
inline pack lane_max(pack a, pack b) {
#if defined(__AVX512F__) && QUATREF_BATCH_WIDTH == 8
    return (pack)_mm512_maskz_max_pd(0xFF, (__m512d)a, (__m512d)b);
#elif defined(__AVX__) && QUATREF_BATCH_WIDTH == 4
    return (pack)_mm256_max_pd((__m256d)a, (__m256d)b);
#elif defined(__SSE2__) && QUATREF_BATCH_WIDTH == 2
    return (pack)_mm_max_pd((__m128d)a, (__m128d)b);
#else
    pack r;
    for (int i = 0; i < W; ++i) r[i] = a[i] > b[i] ? a[i] : b[i];
    return r;
#endif
}
/// Lane-wise minimum of signed 64-bit integers.
inline mask lane_min(mask a, mask b) {
#if defined(__AVX512F__) && QUATREF_BATCH_WIDTH == 8
    return (mask)_mm512_maskz_min_epi64(0xFF, (__m512i)a, (__m512i)b);
#else
    const mask lt = a < b;
    return (a & lt) | (b & ~lt);
#endif
}

/// Whether every lane of m is true (lanes are all-ones or zero: the sign bit
/// decides).
inline bool all(mask m) {
#if defined(__AVX512DQ__) && QUATREF_BATCH_WIDTH == 8
    return _mm512_movepi64_mask((__m512i)m) == 0xFF;
#elif defined(__AVX__) && QUATREF_BATCH_WIDTH == 4
    return _mm256_movemask_pd((__m256d)m) == 0xF;
#elif defined(__SSE2__) && QUATREF_BATCH_WIDTH == 2
    return _mm_movemask_pd((__m128d)m) == 0x3;
#else
    std::int64_t r = -1;
    for (int i = 0; i < W; ++i) r &= m[i];
    return r != 0;
#endif
}
/// Lane-wise m ? a : b.
inline pack select(mask m, pack a, pack b) {
    return (pack)(((mask)a & m) | ((mask)b & ~m));
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

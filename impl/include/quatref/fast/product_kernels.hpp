// quatref::fast — the Hamilton product (eq. 5) for one pair: the generic
// scalar form is the specification; on x86 an SSE2 (two pairs of lanes) or
// AVX (one register) form computes the very same operations in the same
// order, so every path gives bitwise the same result (no fused multiply-add:
// negating a product is exact and x + (-y) is x - y). The path is chosen at
// compile time by the caller's target flags (-mavx, -march=...), like Eigen's
// arch-specific quat_product; the batch API (batch.hpp) chooses at run time.
//
// Each component is (t0 + t1) + (t2 + t3) with the signed products t_k of
// eq. 5 in the order w, x, y, z of a: every term passes through three
// roundings, so the error is at most gamma_3 sum |t_k| <= 3.0000001 u |a||b|
// (Cauchy-Schwarz: every a_i and b_j occurs once; vectors/README.md
// "product", 4.03125 u). The pairwise tree also halves the add latency.
#pragma once

#include "types.hpp"

#if defined(__SSE2__) && !defined(QUATREF_FAST_NO_SIMD)
#include <immintrin.h>
#endif

namespace quatref::fast::detail {

/// The specification: eq. 5 written out, each component a pairwise sum
/// (t0 + t1) + (t2 + t3) of its signed products in the order w, x, y, z of a.
inline quat product_generic(const quat& a, const quat& b) {
    return {(a.w * b.w + (-a.x) * b.x) + ((-a.y) * b.y + (-a.z) * b.z),
            (a.w * b.x + a.x * b.w) + (a.y * b.z + (-a.z) * b.y),
            (a.w * b.y + (-a.x) * b.z) + (a.y * b.w + a.z * b.x),
            (a.w * b.z + a.x * b.y) + ((-a.y) * b.x + a.z * b.w)};
}

#if defined(__AVX__) && !defined(QUATREF_FAST_NO_SIMD)
/// Lanes (w, x, y, z): aw b + (-+-+) ax (bx bw bz by) + (-++-) ay (by bz bw bx)
/// + (--++) az (bz by bx bw).
inline quat product_simd(const quat& a, const quat& b) {
    const __m256d B = _mm256_loadu_pd(&b.w);
    const __m256d p1 = _mm256_permute_pd(B, 0b0101);                       // bx bw bz by
    const __m256d p2 = _mm256_permute2f128_pd(B, B, 0x01);                 // by bz bw bx
    const __m256d p3 = _mm256_permute_pd(p2, 0b0101);                      // bz by bx bw
    const __m256d s1 = _mm256_set_pd(0.0, -0.0, 0.0, -0.0);                // set_pd lists lanes z, y, x, w
    const __m256d s2 = _mm256_set_pd(-0.0, 0.0, 0.0, -0.0);
    const __m256d s3 = _mm256_set_pd(0.0, 0.0, -0.0, -0.0);
    const __m256d t01 = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(a.w), B),
                                      _mm256_mul_pd(_mm256_xor_pd(_mm256_set1_pd(a.x), s1), p1));
    const __m256d t23 = _mm256_add_pd(_mm256_mul_pd(_mm256_xor_pd(_mm256_set1_pd(a.y), s2), p2),
                                      _mm256_mul_pd(_mm256_xor_pd(_mm256_set1_pd(a.z), s3), p3));
    const __m256d r = _mm256_add_pd(t01, t23);
    quat out;
    _mm256_storeu_pd(&out.w, r);
    return out;
}
#define QUATREF_FAST_PRODUCT_SIMD "avx"
#elif defined(__SSE2__) && !defined(QUATREF_FAST_NO_SIMD)
/// Pairs (w, x) and (y, z): the same terms and tree as the AVX form, two lanes at a time.
inline quat product_simd(const quat& a, const quat& b) {
    const __m128d b1 = _mm_loadu_pd(&b.w), b2 = _mm_loadu_pd(&b.y);
    const __m128d s1 = _mm_shuffle_pd(b1, b1, 1), s2 = _mm_shuffle_pd(b2, b2, 1);  // (bx bw), (bz by)
    const __m128d neg_lo = _mm_set_pd(0.0, -0.0), neg_hi = _mm_set_pd(-0.0, 0.0), neg = _mm_set1_pd(-0.0);
    const __m128d aw = _mm_set1_pd(a.w), ax = _mm_xor_pd(_mm_set1_pd(a.x), neg_lo);
    const __m128d ay = _mm_set1_pd(a.y), az = _mm_set1_pd(a.z);
    const __m128d ay_lo = _mm_xor_pd(ay, neg_lo), ay_hi = _mm_xor_pd(ay, neg_hi), az_both = _mm_xor_pd(az, neg);
    // (rw, rx) = aw (bw bx) + (-ax, ax)(bx bw) + (-ay, ay)(by bz) + (-az, -az)(bz by)
    const __m128d r1 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(aw, b1), _mm_mul_pd(ax, s1)),
                                  _mm_add_pd(_mm_mul_pd(ay_lo, b2), _mm_mul_pd(az_both, s2)));
    // (ry, rz) = aw (by bz) + (-ax, ax)(bz by) + (ay, -ay)(bw bx) + (az, az)(bx bw)
    const __m128d r2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(aw, b2), _mm_mul_pd(ax, s2)),
                                  _mm_add_pd(_mm_mul_pd(ay_hi, b1), _mm_mul_pd(az, s1)));
    quat out;
    _mm_storeu_pd(&out.w, r1);
    _mm_storeu_pd(&out.y, r2);
    return out;
}
#define QUATREF_FAST_PRODUCT_SIMD "sse2"
#else
inline quat product_simd(const quat& a, const quat& b) { return product_generic(a, b); }
#define QUATREF_FAST_PRODUCT_SIMD "generic"
#endif

/// (a.w / d, a.x / d, a.y / d, a.z / d): four correctly rounded divisions,
/// in one or two SIMD divisions where the target has them (the same bits).
inline quat divide(const quat& a, double d) {
#if defined(__AVX__) && !defined(QUATREF_FAST_NO_SIMD)
    quat out;
    _mm256_storeu_pd(&out.w, _mm256_div_pd(_mm256_loadu_pd(&a.w), _mm256_set1_pd(d)));
    return out;
#elif defined(__SSE2__) && !defined(QUATREF_FAST_NO_SIMD)
    quat out;
    const __m128d dd = _mm_set1_pd(d);
    _mm_storeu_pd(&out.w, _mm_div_pd(_mm_loadu_pd(&a.w), dd));
    _mm_storeu_pd(&out.y, _mm_div_pd(_mm_loadu_pd(&a.y), dd));
    return out;
#else
    return {a.w / d, a.x / d, a.y / d, a.z / d};
#endif
}

}  // namespace quatref::fast::detail

// quatref::fast batch — sin and cos of W lanes at once, for the propagation
// kernel (propagate.hpp, eqs. 26-27: cos and sin of the half-angle |w| dt/2).
// No libm call and no branch on a lane: Cody-Waite reduction by pi/2 into a
// double-double remainder, the fdlibm kernels on [-pi/4, pi/4] for both
// functions, and the quadrant chosen with masks. (One branch per chunk: when
// every lane is below pi/4 the reduction and the selects are skipped, which
// gives the same bits; tests/fast_batch_sincos_test.cpp checks it.)
//
// Same rules as pack.hpp: included (through propagate.hpp) by one translation
// unit per ISA, so everything has internal linkage (an unnamed namespace).
//
// ---- Domain and accuracy ---------------------------------------------------
// |x| <= max_arg = 2^20; outside it, and for NaN, the results are unspecified
// (the caller checks: propagate sends such a chunk to the scalar fallback).
//
// Reduction. k = nearest integer to |x| 2/pi (k <= 667544 < 2^20), and
// r + rr = |x| - k pi/2 with pi/2 = P1 + P2 + P3 + P3t + e (fdlibm's
// __ieee754_rem_pio2 constants pio2_1, pio2_2, pio2_3, pio2_3t; P1, P2, P3 have
// 31, 32 and 28 significant bits, so k P1, k P2, k P3 are exact; |e| < 2^-159).
//   r1 = |x| - k P1       exact (Sterbenz: |x| and k P1 are within a factor 2
//                         for k >= 1; nothing happens for k = 0)
//   s2 + e2 = r1 - k P2   TwoSum, exact; e2 != 0 only if |s2| >= 2^-12 (r1 and
//                         k P2 are multiples of 2^-65, so a difference below
//                         2^-12 fits in 53 bits)
//   s3 + e3 = s2 - k P3   TwoSum, exact; e3 != 0 only if |s3| >= 2^-43 (the
//                         grid is 2^-96 when e2 = 0)
//   tail = (e2 + e3) - k P3t;  r + rr = s3 + tail (Fast2Sum: |s3| >> |tail|)
// Near a multiple of pi/2 (|r| < 2^-43) e2 = e3 = 0 and the only errors are
// the rounding of k P3t (< 2^-84) and k e: at most 2^-136 absolute. The
// closest a double in [0, 2^20] comes to a multiple of pi/2 is 2^-60.49
// (x = 45.553093477052, k = 29; by the continued fractions of 2^(52-j) pi/2
// in each binade [2^j, 2^(j+1)), j = 0..19 — see the near-multiple inputs of
// tests/fast_batch_propagate_test.cpp), so r + rr carries a relative error
// below 2^-76 everywhere, far below one rounding.
//
// Kernels. fdlibm's __kernel_sin(x, y, 1) and __kernel_cos(x, y), in the
// FreeBSD msun form (lib/msun/src/k_sin.c, k_cos.c, rev. by Bruce D. Evans,
// 2008): minimax polynomials on [-pi/4, pi/4] with |sin x / x - (1 + S1 x^2 +
// ... + S6 x^12)| < 2^-58 and |cos x - (1 - x^2/2 + C1 x^4 + ... + C6 x^14)|
// < 2^-58, and first-order corrections for the tail y = rr. fdlibm states an
// error below 1 ulp for sin and cos; the test measures it against MPFR on
// every ISA (tests/fast_batch_propagate_test.cpp). The coefficients and the
// evaluation scheme are Sun's:
//   Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//   Developed at SunSoft, a Sun Microsystems, Inc. business.
//   Permission to use, copy, modify, and distribute this software is freely
//   granted, provided that this notice is preserved.
//
// FMA. The Horner steps of the high-order parts (the S2..S6 and C1..C6
// sums) use mul_add: fused on the AVX2 and AVX-512 paths, two roundings on
// the portable one. Those parts contribute at most |x|^5/120 < 0.003 |x| to sin and
// x^4/24 < 0.016 to cos, so either rounding changes the result by less than
// 0.03 ulp; every operation that carries the leading terms (the reduction,
// the final sums) is written without mul_add and rounds alike on every ISA.
#pragma once

#include "pack.hpp"

#include <cstdint>

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {
namespace trig {

/// The largest |x| whose reduction is accurate (k P1, k P2, k P3 exact).
constexpr double max_arg = 0x1p20;

// fdlibm e_rem_pio2.c: pi/2 in 33-bit pieces (the last one a full double), and 2/pi.
constexpr double P1 = 0x1.921fb54400000p+0;     // pio2_1
constexpr double P2 = 0x1.0b4611a600000p-34;    // pio2_2
constexpr double P3 = 0x1.3198a2e000000p-69;    // pio2_3
constexpr double P3t = 0x1.b839a252049c1p-104;  // pio2_3t
constexpr double inv_pio2 = 0x1.45f306dc9c883p-1;
// fdlibm k_sin.c and k_cos.c (hex of the same doubles as their decimal forms).
constexpr double S1 = -0x1.5555555555549p-3, S2 = 0x1.111111110f8a6p-7, S3 = -0x1.a01a019c161d5p-13,
                 S4 = 0x1.71de357b1fe7dp-19, S5 = -0x1.ae5e68a2b9cebp-26, S6 = 0x1.5d93a5acfd57cp-33;
constexpr double C1 = 0x1.555555555554cp-5, C2 = -0x1.6c16c16c15177p-10, C3 = 0x1.a01a019cb1590p-16,
                 C4 = -0x1.27e4f809c52adp-22, C5 = 0x1.1ee9ebdb4b1c4p-29, C6 = -0x1.8fae9be8838d4p-37;

inline mask splat(std::int64_t v) { return mask{} + v; }
inline pack abs(pack x) { return (pack)((mask)x & splat(0x7fffffffffffffff)); }

struct sin_cos {
    pack s, c;
};

/// sin and cos of every lane of x, |x| <= max_arg (see the top of the file).
__attribute__((always_inline)) inline sin_cos sincos(pack x) {
    const pack a = abs(x);
    pack r = a, rr = pack{};
    mask quadrant = splat(0);
    // When every lane is below 0.78125 < pi/4, k = 0 and the reduction below
    // returns r = a, rr = 0 and quadrant 0 exactly: skipped (a shortcut with
    // bitwise the same results; typical propagation steps take it).
    const bool reduce = !all(a <= broadcast(0.78125));
    if (reduce) {
        // k = round(a 2/pi): adding 1.5 2^52 rounds to an integer (ulp 1 there)
        // and leaves k in the low bits of the sum; subtracting it is exact.
        const pack magic = broadcast(0x1.8p52);
        const pack shifted = a * broadcast(inv_pio2) + magic;
        const pack k = shifted - magic;
        quadrant = (mask)shifted;  // k mod 4 in the two lowest bits

        const pack r1 = a - k * broadcast(P1);
        pack s2, e2, s3, e3;
        two_sum(r1, -(k * broadcast(P2)), s2, e2);
        two_sum(s2, -(k * broadcast(P3)), s3, e3);
        const pack tail = (e2 + e3) - k * broadcast(P3t);
        r = s3 + tail;
        rr = tail - (r - s3);
    }

    // __kernel_sin(r, rr, 1) and __kernel_cos(r, rr).
    const pack z = r * r, w = z * z;
    const pack sr = mul_add(z, mul_add(z, broadcast(S4), broadcast(S3)), broadcast(S2)) +
                    z * w * mul_add(z, broadcast(S6), broadcast(S5));
    const pack v = z * r;
    const pack sin_r = r - ((z * (broadcast(0.5) * rr - v * sr) - rr) - v * broadcast(S1));
    const pack cr = z * mul_add(z, mul_add(z, broadcast(C3), broadcast(C2)), broadcast(C1)) +
                    w * w * mul_add(z, mul_add(z, broadcast(C6), broadcast(C5)), broadcast(C4));
    const pack hz = broadcast(0.5) * z;
    const pack one_minus = broadcast(1.0) - hz;
    const pack cos_r = one_minus + (((broadcast(1.0) - one_minus) - hz) + (z * cr - r * rr));

    // Quadrant k mod 4: sin x = sin r, cos r, -sin r, -cos r; cos x = cos r,
    // -sin r, -cos r, sin r; and sin(-a) = -sin a. (Without the reduction
    // every lane is in quadrant 0, and the selects change nothing.)
    const mask sign_bit = splat(INT64_MIN);
    const mask x_sign = (mask)x & sign_bit;
    if (!reduce) return {(pack)((mask)sin_r ^ x_sign), cos_r};
    const mask odd = (quadrant & splat(1)) != splat(0);
    const mask sin_negative = (((quadrant & splat(2)) != splat(0)) & sign_bit) ^ x_sign;
    const mask cos_negative = (((quadrant + splat(1)) & splat(2)) != splat(0)) & sign_bit;
    const pack s = select(odd, cos_r, sin_r), c = select(odd, sin_r, cos_r);
    return {(pack)((mask)s ^ sin_negative), (pack)((mask)c ^ cos_negative)};
}

}  // namespace trig
}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

// quatref::fast batch — the accurate Hamilton product (eq. 5) with every
// component correctly rounded, bitwise fast::product_accurate (accurate.hpp)
// on every lane and every ISA. Included by kernels.hpp.
//
// The scalar function sums the eight terms of a component (four products
// p_k and their exact errors e_k) into a non-overlapping expansion with
// data-dependent branches. Here, branch-free: Ogita-Rump-Oishi Dot2 in double-
// double form, then a rounding test that proves, lane by lane, that the
// double result is the correctly rounded one; a lane that fails it (a result
// within the error bound of a rounding boundary: ties, heavy cancellation,
// exact zeros of non-zero terms) sends the chunk to the scalar function.
//
// Per component, S = sum_k a_k b_k (eq. 5, the signs moved onto b: exact):
//   p_k + e_k = a_k b_k               two_product (pack.hpp): exact
//   s + c1 + c2 + c3 = p1 + .. + p4   three two_sum: exact
//   r = ((c1 + c2) + (c3 + e1)) + ((e2 + e3) + e4)    rounded, depth 3
//   hi = s + r, lo = r - (hi - s)     Fast2Sum: hi + lo = s + r exactly when
//                                     |s| >= |r| (the test below demands it)
// so S = hi + lo + (r* - r), r* the exact sum of the seven terms of r.
//
// ---- The bound on r* - r ----------------------------------------------------
// Let P = |p1| + .. + |p4|. |e_k| <= u |p_k| (half an ulp of p_k);
// |c_j| <= u |s_j| for the partial sums s_j = fl(s_(j-1) + p_(j+1)), and
// |s_j| <= (1 + u)^3 P, so the seven terms of r sum in magnitude to
//   T <= u P + 3u (1 + u)^3 P <= 4.0001 u P,
// and a sum of depth 3 errs by at most gamma_3 T (gamma_3 = 3u / (1 - 3u)):
//   |r* - r| <= 12.01 u^2 P.
// Computed: P' = sum |a_k||b_k| through mul_add (four products and three
// additions of non-negative terms, fused or not: within gamma_4 of the exact
// sum, which is at least P / (1 + u)), so P <= 1.000001 P', and
// E = 2^-102 P' (exact) >= 15.99 u^2 P >= (1 + u) 12.01 u^2 P.
//
// ---- The rounding test --------------------------------------------------------
// RN(S) = hi if |S - hi| < g, g half the smaller gap between hi and its
// neighbours: ulp(hi)/2, or ulp(hi)/4 when |hi| is a power of two (the gap
// below it is half the one above). g = 2^e 2^-53 (or 2^-54) from hi's
// exponent bits: exact when normal, and 0 or too small when hi is zero or
// tiny (the test then fails: conservative). A lane passes when
//   fl(fl(g - |lo|) - E) >= 0  and  fl(|s| - |r|) >= 0
// (for doubles fl(x - y) >= 0 iff x >= y). If P > 0 the first gives
// g - |lo| >= E / (1 + u) > |r* - r| (fl(x) <= (1 + u) x for x >= 0; E's
// bound above is strict for P > 0), so |S - hi| <= |lo| + |r* - r| < g: hi
// is S correctly rounded, strictly inside the rounding interval (never a
// tie); the second makes Fast2Sum exact. If P' = 0 every product is zero:
// S = 0, g = lo = E = s = r = 0, the lane passes, and hi = s + r is +0 as the
// scalar's (x + y is -0 only if both are -0, and r is not: c1 + c2, of two
// two_sum errors of zeros, is +0). The chunk tests all four components and
// both conditions at once, by the minimum of their differences.
//
// The scalar function is correctly rounded (nearest-even) whenever every
// product is zero or in [2^-968, 2^1020] (accurate.hpp); so the two agree
// bit for bit on every lane that passes both tests below.
//
// ---- The lanes a chunk accepts ----------------------------------------------------
// Every component of a and b zero or of magnitude in [2^-300, 2^300] (NaN
// and infinity fail; accurate_range): then each product is 0 or in
// [2^-600, 2^600], two_product is exact on both paths (FMA: e = fma(a, b, -p)
// exact for |ab| >= 2^-968; portable: Dekker-Veltkamp exact for |a|, |b| <
// 2^996 when no partial product underflows — non-zero halves are at least
// 2^-352 here), P' and E are normal, nothing overflows, and the scalar is
// correctly rounded. Other lanes go to the scalar function (its own
// treatment of tiny, huge and non-finite products).
//
// FMA: two_product differs between the paths (fma against Dekker) and P'
// rounds differently; both two_products are exact and the bound on P' holds
// for both, so the paths give the same bits (the correctly rounded ones).
#pragma once

#include "product.hpp"  // quat_pack

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

/// A component of eq. 5 and its margin: the value is correctly rounded where
/// margin > 0 (see the top of the file).
struct rounded_component {
    pack value, margin;
};
/// One signed term a_k b_k of a component, with |a_k| and |b_k|.
struct term {
    pack a, b, abs_a, abs_b;
};
[[gnu::always_inline]] inline rounded_component dot4_rounded(const term& t1, const term& t2, const term& t3,
                                                             const term& t4) {
    pack p1, e1, p2, e2, p3, e3, p4, e4;
    two_product(t1.a, t1.b, p1, e1);
    two_product(t2.a, t2.b, p2, e2);
    two_product(t3.a, t3.b, p3, e3);
    two_product(t4.a, t4.b, p4, e4);
    pack s, c1, c2, c3;
    two_sum(p1, p2, s, c1);
    two_sum(s, p3, s, c2);
    two_sum(s, p4, s, c3);
    const pack r = ((c1 + c2) + (c3 + e1)) + ((e2 + e3) + e4);
    // Fast2Sum: exact when |s| >= |r|, which the margin below requires.
    const pack hi = s + r, lo = r - (hi - s);
    // P = sum |a_k||b_k| (mul_add: within gamma_4 of the exact sum on both paths).
    const pack P =
        mul_add(t4.abs_a, t4.abs_b, mul_add(t3.abs_a, t3.abs_b, mul_add(t2.abs_a, t2.abs_b, t1.abs_a * t1.abs_b)));
    const pack E = P * broadcast(0x1p-102);
    const mask bits = bits_of(hi);
    const pack pow2 = from_bits(bits & broadcast_bits(0x7ff0000000000000));  // 2^e; 0 for zero, subnormal
    const mask mantissa_zero = (bits & broadcast_bits(0x000fffffffffffff)) == broadcast_bits(0);
    const pack g = pow2 * select(mantissa_zero, broadcast(0x1p-54), broadcast(0x1p-53));
    // margin >= 0 iff g - |lo| >= E and |s| >= |r| (x - y >= 0 iff x >= y for doubles);
    // g - |lo| = mul_add(-1, |lo|, g), the same rounded subtraction on both paths; no
    // NaN reaches lane_min (the range test).
    return {hi, lane_min(mul_add(broadcast(-1.0), fabs(lo), g) - E, fabs(s) - fabs(r))};
}

/// The lanes whose eight components are all zero or in [2^-300, 2^300] (NaN
/// and infinity fail): sum |x_k| <= 2^300, and the smallest of
/// (bits(|x_k|) - 1) & INT64_MAX — a zero maps to INT64_MAX, a non-zero x to
/// bits(|x|) - 1, monotone in |x| — at least bits(2^-300) - 1.
[[gnu::always_inline]] inline mask accurate_range(const pack (&abs_x)[8]) {
    const mask low = broadcast_bits(0x7fffffffffffffff);
    pack sum = abs_x[0];
    mask smallest = (bits_of(abs_x[0]) - broadcast_bits(1)) & low;
    for (int k = 1; k < 8; ++k) {
        sum = sum + abs_x[k];
        smallest = lane_min(smallest, (bits_of(abs_x[k]) - broadcast_bits(1)) & low);
    }
    return (sum <= broadcast(0x1p300)) & (smallest >= broadcast_bits(0x2d30000000000000 - 1));  // bits(2^-300): exponent 1023 - 300
}

[[gnu::always_inline]] inline bool product_accurate_chunk(const lanes<8, const double*>& in, const lanes<4, double*>& out,
                                                          const double*) {
    const quat_pack a = load_quat(in.p, 0), b = load_quat(in.p, 4);
    const pack abs_x[8] = {fabs(a.w), fabs(a.x), fabs(a.y), fabs(a.z), fabs(b.w), fabs(b.x), fabs(b.y), fabs(b.z)};
    if (!all(accurate_range(abs_x))) return false;
    const pack aw = abs_x[0], ax = abs_x[1], ay = abs_x[2], az = abs_x[3];
    const pack bw = abs_x[4], bx = abs_x[5], by = abs_x[6], bz = abs_x[7];
    // eq. 5 row by row, the sign of each term on b, as accurate.hpp.
    const rounded_component w = dot4_rounded({a.w, b.w, aw, bw}, {a.x, -b.x, ax, bx}, {a.y, -b.y, ay, by},
                                             {a.z, -b.z, az, bz});
    const rounded_component x = dot4_rounded({a.w, b.x, aw, bx}, {a.x, b.w, ax, bw}, {a.y, b.z, ay, bz},
                                             {a.z, -b.y, az, by});
    const rounded_component y = dot4_rounded({a.w, b.y, aw, by}, {a.x, -b.z, ax, bz}, {a.y, b.w, ay, bw},
                                             {a.z, b.x, az, bx});
    const rounded_component z = dot4_rounded({a.w, b.z, aw, bz}, {a.x, b.y, ax, by}, {a.y, -b.x, ay, bx},
                                             {a.z, b.w, az, bw});
    if (!all(lane_min(lane_min(w.margin, x.margin), lane_min(y.margin, z.margin)) >= broadcast(0.0))) return false;
    store_quat(out.p, {w.value, x.value, y.value, z.value});
    return true;
}
void product_accurate(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[8] = {1, 0, 0, 0, 1, 0, 0, 0};
    drive<8, 4>(n, in, out, param, pad, chunk_fn<product_accurate_chunk>{}, &detail::fallback_product_accurate);
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

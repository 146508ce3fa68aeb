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
//   hi + lo = s + r                   two_sum: exact
// so S = hi + lo + (r* - r), r* the exact sum of the seven terms of r.
//
// ---- The bound on r* - r ----------------------------------------------------
// Let P = |p1| + .. + |p4|. |e_k| <= u |p_k| (half an ulp of p_k);
// |c_j| <= u |s_j| for the partial sums s_j = fl(s_(j-1) + p_(j+1)), and
// |s_j| <= (1 + u)^3 P, so the seven terms of r sum in magnitude to
//   T <= u P + 3u (1 + u)^3 P <= 4.0001 u P,
// and a sum of depth 3 errs by at most gamma_3 T (gamma_3 = 3u / (1 - 3u)):
//   |r* - r| <= 12.01 u^2 P.
// Computed: P~ = fl((|p1| + |p2|) + (|p3| + |p4|)) >= P (1 - u)^2 and
// E = 2^-102 P~ (exact) >= 15.99 u^2 P >= (1 + u) 12.01 u^2 P.
//
// ---- The rounding test --------------------------------------------------------
// RN(S) = hi if |S - hi| < g, g half the smaller gap between hi and its
// neighbours: ulp(hi)/2, or ulp(hi)/4 when |hi| is a power of two (the gap
// below it is half the one above). g = 2^e 2^-53 (or 2^-54) from hi's
// exponent bits: exact when normal, and 0 or too small when hi is zero or
// tiny (the test then fails: conservative). The test
//   fl(g - |lo|) > E
// implies g - |lo| > E / (1 + u) >= |r* - r| (fl(x) <= (1 + u) x for x >= 0;
// for g - |lo| < 0 the test fails), so |S - hi| <= |lo| + |r* - r| < g:
// hi is S correctly rounded, strictly inside the rounding interval (never a
// tie). Lanes with P = 0 (every product zero) are exact: S = 0, and the
// result is +0 (hi + 0.0), as the scalar's.
//
// The scalar function is correctly rounded (nearest-even) whenever every
// product is zero or in [2^-968, 2^1020] (accurate.hpp); so the two agree
// bit for bit on every lane that passes both tests below.
//
// ---- The lanes a chunk accepts ----------------------------------------------------
// Every component of a and b zero or of magnitude in [2^-300, 2^300] (NaN
// and infinity fail): then each product is 0 or in [2^-600, 2^600], two_product
// is exact on both paths (FMA: e = fma(a, b, -p) exact for |ab| >= 2^-968;
// portable: Dekker-Veltkamp exact for |a|, |b| < 2^996 when no partial
// product underflows — non-zero halves are at least 2^-352 here), P~ and E
// are normal, nothing overflows, and the
// scalar is correctly rounded. Other lanes go to the scalar function
// (its own treatment of tiny, huge and non-finite products).
//
// FMA: only two_product differs between the paths (fma against Dekker), and
// both are exact, so the paths give the same bits.
#pragma once

#include "product.hpp"  // quat_pack

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

/// Components whose products are all exact and in range (see above).
inline mask accurate_input(pack v) {
    const pack m = fabs(v);
    return (m <= broadcast(0x1p300)) & ((m >= broadcast(0x1p-300)) | (m == broadcast(0.0)));
}

/// A component of eq. 5, correctly rounded where `ok` (see the top of the file).
struct rounded_component {
    pack value;
    mask ok;
};
inline rounded_component dot4_rounded(pack a1, pack b1, pack a2, pack b2, pack a3, pack b3, pack a4, pack b4) {
    pack p1, e1, p2, e2, p3, e3, p4, e4;
    two_product(a1, b1, p1, e1);
    two_product(a2, b2, p2, e2);
    two_product(a3, b3, p3, e3);
    two_product(a4, b4, p4, e4);
    pack s, c1, c2, c3;
    two_sum(p1, p2, s, c1);
    two_sum(s, p3, s, c2);
    two_sum(s, p4, s, c3);
    const pack r = ((c1 + c2) + (c3 + e1)) + ((e2 + e3) + e4);
    pack hi, lo;
    two_sum(s, r, hi, lo);
    const pack P = (fabs(p1) + fabs(p2)) + (fabs(p3) + fabs(p4));
    const pack E = P * broadcast(0x1p-102);
    const mask b = bits_of(hi);
    const pack pow2 = from_bits(b & broadcast_bits(0x7ff0000000000000));  // 2^e; 0 for zero, subnormal
    const mask mantissa_zero = (b & broadcast_bits(0x000fffffffffffff)) == broadcast_bits(0);
    const pack g = pow2 * select(mantissa_zero, broadcast(0x1p-54), broadcast(0x1p-53));
    return {hi + broadcast(0.0), ((g - fabs(lo)) > E) | (P == broadcast(0.0))};
}

inline bool product_accurate_chunk(const lanes<8, const double*>& in, const lanes<4, double*>& out, const double*) {
    const quat_pack a = load_quat(in.p), b = load_quat(in.p + 4);
    const mask in_range = accurate_input(a.w) & accurate_input(a.x) & accurate_input(a.y) & accurate_input(a.z) &
                          accurate_input(b.w) & accurate_input(b.x) & accurate_input(b.y) & accurate_input(b.z);
    if (!all(in_range)) return false;
    // eq. 5 row by row, the sign of each term on b, as accurate.hpp.
    const rounded_component w = dot4_rounded(a.w, b.w, a.x, -b.x, a.y, -b.y, a.z, -b.z);
    const rounded_component x = dot4_rounded(a.w, b.x, a.x, b.w, a.y, b.z, a.z, -b.y);
    const rounded_component y = dot4_rounded(a.w, b.y, a.x, -b.z, a.y, b.w, a.z, b.x);
    const rounded_component z = dot4_rounded(a.w, b.z, a.x, b.y, a.y, -b.x, a.z, b.w);
    if (!all(w.ok & x.ok & y.ok & z.ok)) return false;
    store_quat(out.p, {w.value, x.value, y.value, z.value});
    return true;
}
void product_accurate(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[8] = {1, 0, 0, 0, 1, 0, 0, 0};
    drive<8, 4>(n, in, out, param, pad, product_accurate_chunk, &detail::fallback_product_accurate);
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

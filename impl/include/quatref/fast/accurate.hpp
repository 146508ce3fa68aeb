// quatref::fast — the accurate (compensated) Hamilton product: every
// component correctly rounded.
//
// Each component of a (.) b (eq. 5) is a signed sum of four products a_i b_j.
// product_accurate evaluates it with error-free transformations:
//
//   1. TwoProduct (with std::fma): p = fl(a_i b_j), e = fma(a_i, b_j, -p), so
//      that p + e = a_i b_j exactly (Ogita, Rump & Oishi 2005, "Accurate sum
//      and dot product", SIAM J. Sci. Comput. 26(6), their TwoProduct with FMA). The component is then exactly the
//      sum S of eight doubles p_1..p_4, e_1..e_4.
//   2. Fast path, their Dot2 with a certificate: TwoSum (Knuth) chains the p's to
//      s with residuals q_1..q_3 (s + q_1 + q_2 + q_3 = p_1 + .. + p_4
//      exactly), the seven small terms e_k, q_k are added plainly to c, and
//      TwoSum(s, c) = (hi, lo) — so S = hi + lo + d, where d = (sum of the
//      small terms) - c is the only error. Recursive summation of seven terms
//      errs by at most gamma_6 T (Higham, "Accuracy and Stability", eq. 4.4),
//      T = their absolute sum; the computed T is at least (1 - gamma_6) T, so
//      |d| <= gamma_6 / (1 - gamma_6) T_computed < 6.01 u T_computed, bounded
//      here by 8u T_computed (an exact power-of-two scaling) plus 2^-1072 (see
//      "tiny products" below). hi is RN(S) when |lo| + |d| is below half the
//      spacing of the doubles on lo's side of hi: ulp(hi)/2, or ulp(hi)/4 when
//      |hi| is a power of two (the spacing below it is half). The test is made
//      with ulp(hi)/4 for powers of two on both sides and in floating point:
//      fl(|lo| + bound) < half implies |lo| + bound < half, because half is a
//      double and rounding is monotone. It fails only when lo is within
//      ~8u^2 T of the half-way point, or hi is zero or subnormal.
//   3. Otherwise (massive cancellation, ties, subnormal results) the exact
//      path: the eight terms are summed without any error into a
//      non-overlapping expansion (Shewchuk 1997, "Adaptive precision
//      floating-point arithmetic", Grow-Expansion, TwoSum in its Fast2Sum
//      form after ordering the addends by magnitude), which is rounded once,
//      to nearest-even, by summing it from its largest part down to the first
//      inexact addition, with the half-way correction of Python's math.fsum.
//
// What is guaranteed (the bound proved, in the range below): every component
// is the exact component rounded to nearest-even — 0 ulp from the correctly
// rounded value, i.e. at most half an ulp of the exact value. In the vectors'
// normwise metric that is <= ulp(x_i)/2 / (u |a||b|) <= |x_i| / (|a||b|) <= 1 u,
// since ulp(x) <= 2u|x| and |x_i| <= |a (.) b| = |a||b| (the norm is
// multiplicative, eqs. 5 and 10). The correctness needs only:
//   (a) IEEE binary64 arithmetic, round to nearest even, no extended
//       precision (x86-64 SSE2). Contraction into fused multiply-adds (e.g.
//       -mfma with -ffp-contract=fast) cannot change a value here: the TwoSum
//       steps are pure additions, p = a*b feeds only std::fma, and the other
//       multiplications (2 lo, 2^-50 T, ulp scalings) are exact or only make
//       the bound larger;
//   (b) TwoProduct exact: its error a b - p is representable when the
//       exponents satisfy e_a + e_b >= e_min + p - 1 = -1022 + 52 = -970
//       (Boldo & Muller 2011), which holds when |a_i b_j| >= 2^-968 (then
//       2^(e_a + e_b + 2) > |a_i b_j| >= 2^-968) or a_i b_j = 0;
//   (c) no overflow: if every |p| of the component is <= 2^1020, the eight
//       terms sum in absolute value to at most 4 (1 + u) 2^1020; the
//       expansion (non-overlapping, so its largest part is within a factor
//       (1 - 2u)^-1 of its sum) and each running value (one input plus the
//       expansion's smaller parts, rounded) stay below 9 2^1020 < 2^1024, and
//       so do the fast path's s, c and T.
//   TwoSum and Fast2Sum are exact even in gradual underflow, so subnormal
//   results are correctly rounded too.
//
// Outside that range:
//   - Tiny products (some nonzero |a_i b_j| < 2^-968): the error term e of
//     such a product is itself rounded in the subnormal range, by at most
//     2^-1075, so the eight terms sum to within 4 * 2^-1075 = 2^-1073 of the
//     exact component. The fast path's bound carries 2^-1072 for this, so a
//     certified result is still RN(exact). The exact path then rounds a value
//     within 2^-1073 of the exact one: the result can differ from the
//     correctly rounded value only when the exact component is within 2^-1073
//     of a half-way point, and is within ulp/2 + 2^-1073 of it.
//   - Huge products (some |p| > 2^1020 in a component), and non-finite input:
//     that component is the plain product's (operations.hpp, eq. 5 in plain
//     double), so overflow gives the infinities of IEEE arithmetic, NaN and
//     infinity propagate exactly as in product(), and a finite component
//     keeps the plain product's error bound (4.03 u normwise, the budget of
//     vectors/README.md#product).
//
// Cost: the fast path is 4 multiplications, 4 fma and about 40 additions per
// component, branch-free; std::fma is one instruction with -mfma (x86-64-v3)
// and a C library call otherwise.
#pragma once

#include "product_kernels.hpp"
#include "types.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace quatref::fast {

namespace accurate_detail {

/// p + e == a * b exactly (condition (b) above).
struct exact_product {
    double p, e;
};
inline exact_product two_product(double a, double b) {
    const double p = a * b;
    return {p, std::fma(a, b, -p)};
}

/// s + t == a + b exactly, s = fl(a + b) (Knuth's TwoSum: no ordering needed).
struct exact_sum {
    double s, t;
};
inline exact_sum two_sum(double a, double b) {
    const double s = a + b;
    const double b_rounded = s - a;
    const double a_rounded = s - b_rounded;
    return {s, (a - a_rounded) + (b - b_rounded)};
}

/// The largest magnitude of a product for which the summation cannot overflow
/// (condition (c) above).
inline constexpr double kMaxProduct = 0x1p1020;

/// Step 2: RN(p_1 + .. + p_4 + e_1 + .. + e_4) if the certificate holds.
struct certified_value {
    double value;
    bool certified;
};
inline certified_value certified_sum(const std::array<exact_product, 4>& t) {
    const exact_sum s2 = two_sum(t[0].p, t[1].p), s3 = two_sum(s2.s, t[2].p), s4 = two_sum(s3.s, t[3].p);
    // Pairwise (depth 3: shorter latency, and an error of at most gamma_3 T <= gamma_6 T).
    const double c = ((t[0].e + t[1].e) + (t[2].e + t[3].e)) + ((s2.t + s3.t) + s4.t);
    const double small_abs = ((std::fabs(t[0].e) + std::fabs(t[1].e)) + (std::fabs(t[2].e) + std::fabs(t[3].e))) +
                             ((std::fabs(s2.t) + std::fabs(s3.t)) + std::fabs(s4.t));
    const exact_sum r = two_sum(s4.s, c);
    // |S - r.s| <= |r.t| + |d|, |d| <= 8u T + 2^-1072 (header, step 2 and "tiny products").
    const double distance = std::fabs(r.t) + (0x1p-50 * small_abs + 0x1p-1072);
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(r.s);
    const std::uint64_t exponent_bits = bits & 0x7ff0'0000'0000'0000ull;
    const bool power_of_two = (bits & 0x000f'ffff'ffff'ffffull) == 0;
    // 2^floor(log2|r.s|) for normal r.s (0 for zero and subnormals: never certified).
    const double binade = std::bit_cast<double>(exponent_bits);
    const double half_spacing = binade * (power_of_two ? 0x1p-54 : 0x1p-53);  // ulp/4 or ulp/2, exact
    return {r.s, exponent_bits != 0 && distance < half_spacing};
}

/// Step 3: the sum of `terms`, correctly rounded (nearest, ties to even),
/// provided that sum(|terms|) <= 4.01 * 2^1020 (no intermediate overflow).
template <std::size_t N>
[[gnu::noinline]] double correctly_rounded_sum(const std::array<double, N>& terms) {
    // Grow-Expansion: `parts[0..n)` is non-overlapping, increasing in
    // magnitude, with no zeros, and sums exactly to the terms seen so far.
    std::array<double, N> parts{};
    std::size_t n = 0;
    for (double x : terms) {
        std::size_t kept = 0;
        for (std::size_t j = 0; j < n; ++j) {
            double y = parts[j];
            if (std::fabs(x) < std::fabs(y)) std::swap(x, y);
            const double hi = x + y;  // Fast2Sum (|x| >= |y|): hi + lo == x + y
            const double lo = y - (hi - x);
            if (lo != 0) parts[kept++] = lo;
            x = hi;
        }
        n = kept;
        if (x != 0) parts[n++] = x;
    }
    if (n == 0) return 0;
    // From the top, until an addition is inexact.
    double hi = parts[--n];
    double lo = 0;
    while (n > 0) {
        const double x = hi, y = parts[--n];
        hi = x + y;
        lo = y - (hi - x);
        if (lo != 0) break;
    }
    // hi = RN(x + y) with remainder lo; the parts below sum to a value of the
    // sign of parts[n-1], the largest of them (non-overlapping: the others add
    // up to less than its ulp). If lo is exactly half an ulp of hi (a tie,
    // rounded to even) and the rest has lo's sign, the exact sum is past the
    // half-way point: round away, to hi + 2 lo (exact then).
    if (n > 0 && ((lo < 0 && parts[n - 1] < 0) || (lo > 0 && parts[n - 1] > 0))) {
        const double twice = 2 * lo;
        const double away = hi + twice;
        if (away - hi == twice) hi = away;
    }
    return hi;
}

/// One component of eq. 5: a1 b1 + a2 b2 + a3 b3 + a4 b4 (the signs of eq. 5
/// are put on the b's by the caller: negation is exact), correctly rounded;
/// `in_range` is false when a product is outside condition (c), NaN or
/// infinite (the caller then takes the plain product's component).
struct component_result {
    double value;
    bool in_range;
};
inline component_result dot4(double a1, double b1, double a2, double b2, double a3, double b3, double a4,
                             double b4) {
    const std::array<exact_product, 4> t = {two_product(a1, b1), two_product(a2, b2), two_product(a3, b3),
                                            two_product(a4, b4)};
    const bool in_range = std::fabs(t[0].p) <= kMaxProduct && std::fabs(t[1].p) <= kMaxProduct &&
                          std::fabs(t[2].p) <= kMaxProduct && std::fabs(t[3].p) <= kMaxProduct;  // false for NaN
    if (!in_range) return {0, false};
    const certified_value fast = certified_sum(t);
    if (fast.certified) return {fast.value, true};
    return {correctly_rounded_sum(std::array<double, 8>{t[0].p, t[1].p, t[2].p, t[3].p, t[0].e, t[1].e, t[2].e, t[3].e}),
            true};
}

}  // namespace accurate_detail

/// The Hamilton product a (.) b (eq. 5) with every component correctly
/// rounded (to nearest, ties to even) whenever each of its products a_i b_j
/// is zero or has magnitude in [2^-968, 2^1020]; see the top of this file for
/// the proof and for what happens outside (tiny products: within 2^-1073 of
/// correct rounding; huge products, NaN, infinity: the plain product's
/// component). No domain: nothing is refused.
inline quat product_accurate(const quat& a, const quat& b) {
    using accurate_detail::dot4;
    // eq. 5, row by row, the sign of each term moved onto b.
    const accurate_detail::component_result c[4] = {
        dot4(a.w, b.w, a.x, -b.x, a.y, -b.y, a.z, -b.z),
        dot4(a.w, b.x, a.x, b.w, a.y, b.z, a.z, -b.y),
        dot4(a.w, b.y, a.x, -b.z, a.y, b.w, a.z, b.x),
        dot4(a.w, b.z, a.x, b.y, a.y, -b.x, a.z, b.w),
    };
    if (c[0].in_range && c[1].in_range && c[2].in_range && c[3].in_range)
        return {c[0].value, c[1].value, c[2].value, c[3].value};
    const quat plain = detail::product_simd(a, b);  // = product(a, b) of operations.hpp
    return {c[0].in_range ? c[0].value : plain.w, c[1].in_range ? c[1].value : plain.x,
            c[2].in_range ? c[2].value : plain.y, c[3].in_range ? c[3].value : plain.z};
}

}  // namespace quatref::fast

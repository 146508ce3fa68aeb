// quatref::fast batch — discrete propagation (eqs. 26-27, corrected:
// reference/ERRATA.md E9): q (.) [cos(|w| dt/2), sin(|w| dt/2) w/|w|], as
// fast::propagate, with the vector sin and cos of sincos.hpp. Included by
// kernels.hpp (same namespace and pack as the other kernels).
//
// Per lane, the scalar's operations in the scalar's order (operations.hpp:
// propagate, detail::length, detail::sinc):
//   n2 = wx^2 + wy^2 + wz^2,  h = sqrt(n2) dt / 2,
//   sinc = 1 - h^2/6 if |h| < 2^-26, else sin(h)/h;  f = (dt/2) sinc,
//   out = q (.) [cos h, f wx, f wy, f wz]            (eq. 5, as product()).
// Only sin and cos differ from the scalar (sincos.hpp instead of libm), and,
// on the FMA paths, the roundings of the product (mul_add); on the portable
// path the product is the scalar's, operation for operation.
//
// The lanes a chunk accepts (any other lane sends the chunk to the scalar
// fallback, which is fast::propagate and refuses invalid input by index):
//   - q finite with |qw| + |qx| + |qy| + |qz| <= 2^1022, so that nothing in
//     the product can overflow (|p| <= 1 + 4u below);
//   - n2 in [2^-900, 2^900], the scalar's safe range (its scaling of w by a
//     power of two changes no rounding there), and |h| <= 2^20 (sincos.hpp);
//   - or n2 < 2^-900 (zero, tiny and subnormal rates) with |dt| <= 2^400:
//     then |w| < 2^-449.5 (the squares lost at most 2^-1074 each) and |h| <
//     2^-50, where the scalar's cos h and sinc h are both exactly 1; the
//     kernel takes h = 0 there, which gives the same two 1s (and a well
//     defined h where sqrt(n2) lost its digits). Such lanes are the scalar
//     result bit for bit on the portable path; the padding of a tail chunk
//     (w = 0) is one of them.
//
// ---- Error (normwise, scale |q|, unit u = 2^-53; first order) -------------
// H = |w| dt/2 exact, P = [cos H, sin H w/|w|] (unit), E_c and E_s the errors
// of sincos in ulps (< 1; sin and cos are at most 1 in magnitude, so an ulp
// is at most u).
//   h: sqrt of a sum of three squares 1.5u + u, times dt u, /2 exact:
//      h = H (1 + t), |t| <= 3.5u (the scalar's h exactly).
//   p = [c, f w] against P(h) = [cos h, (dt/2) sinc(h) w] = [cos h, sin h (H/h) n]
//      (n = w/|w|): c is off by E_c u; f w_i by E_s u (sin, divided by h and
//      multiplied by dt/2 |w_i| / |w| <= 1 h-relative) plus three roundings
//      (s/h, times dt/2, times w_i: 3u |sin h|); the series branch is exact
//      to rounding (h^4/120 < 2^-110).
//   P(h) against P: [cos h, sin h n] is P turned by |h - H| <= 3.5u |H|, and
//      the factor H/h adds 3.5u |sin h|.
//   So |p - P| <= (3.5 |H| + 3.5 + 3 + E_c + E_s) u <= (3.5 |H| + 8.5) u.
//   Product (eq. 5): pairwise sums (t0 + t1) + (t2 + t3), every product
//      through at most three roundings (fewer where mul_add fuses it), so at
//      most gamma_3 |q||p| <= 3.0000001 u |q||p|, below the product budget
//      4.03125 u used here.
//   |q (.) (p - P)| = |q||p - P| (the norm is multiplicative), so
//      |out - q (.) P| <= (3.5 |H| + 12.6) u |q|,
// inside propagate's budget 16 + 2 |w| dt = 16 + 4 |H| (vectors/README.md,
// vectors/src/budgets.cpp), and the same bound as the scalar's with libm.
#pragma once

#include "sincos.hpp"

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

inline bool propagate_chunk(const lanes<7, const double*>& a, const lanes<4, double*>& r, const double* param) {
    using trig::abs;
    const double dt = *param;
    const pack qw = load(a.p[0]), qx = load(a.p[1]), qy = load(a.p[2]), qz = load(a.p[3]);
    const pack wx = load(a.p[4]), wy = load(a.p[5]), wz = load(a.p[6]);

    const pack n2 = wx * wx + wy * wy + wz * wz;
    const bool moderate_dt = dt >= -0x1p400 && dt <= 0x1p400;  // false for NaN
    const mask tiny = (n2 < broadcast(0x1p-900)) & trig::splat(moderate_dt ? -1 : 0);
    const pack h = select(tiny, broadcast(0.0), sqrt(n2) * broadcast(dt) / broadcast(2.0));
    const mask rate_ok = (safe_sum_of_squares(n2) & (abs(h) <= broadcast(trig::max_arg))) | tiny;
    const mask q_ok = abs(qw) + abs(qx) + abs(qy) + abs(qz) <= broadcast(0x1p1022);  // false for NaN, inf
    if (!all(rate_ok & q_ok)) return false;

    const trig::sin_cos sc = trig::sincos(h);
    // sinc as the scalar's: the series below 2^-26 (its division only when a
    // lane needs it: zero and tiny rates, the padding); 0/0 in the lanes with
    // h = 0 is discarded by the select.
    const mask series = abs(h) < broadcast(0x1p-26);
    pack sinc = sc.s / h;
    if (!all(~series)) sinc = select(series, broadcast(1.0) - h * h / broadcast(6.0), sinc);
    const pack f = broadcast(dt / 2) * sinc;
    const pack c = sc.c, px = f * wx, py = f * wy, pz = f * wz;

    // q (.) [c, px, py, pz], eq. 5, each component the pairwise sum
    // (t0 + t1) + (t2 + t3) of product() (product_kernels.hpp); mul_add(a, b, s)
    // = s + a b, and s + a b is a b + s, so the portable path is product()'s.
    store(r.p[0], mul_add(-qx, px, qw * c) + mul_add(-qz, pz, (-qy) * py));
    store(r.p[1], mul_add(qx, c, qw * px) + mul_add(-qz, py, qy * pz));
    store(r.p[2], mul_add(-qx, pz, qw * py) + mul_add(qz, px, qy * c));
    store(r.p[3], mul_add(qx, py, qw * pz) + mul_add(qz, c, (-qy) * px));
    return true;
}

void propagate(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[7] = {1, 0, 0, 0, 0, 0, 0};  // w = 0: the tiny-rate lanes above
    drive<7, 4>(n, in, out, param, pad, propagate_chunk, &detail::fallback_propagate);
}

}  // namespace

/// Not part of the API: sin and cos of this ISA's sincos.hpp on n arguments
/// with |x_i| <= 2^20, for the accuracy tests (declared in
/// tests/support/propagate_support.hpp). Not inline, and in the ISA's own
/// namespace: one distinct symbol per ISA, no ODR conflict.
void sincos_probe(std::size_t n, const double* x, double* s, double* c);
void sincos_probe(std::size_t n, const double* x, double* s, double* c) {
    for (std::size_t i = 0; i < n; i += W) {
        alignas(64) double xin[W] = {}, sout[W], cout[W];
        const std::size_t m = n - i < W ? n - i : W;
        for (std::size_t l = 0; l < m; ++l) xin[l] = x[i + l];
        const trig::sin_cos sc = trig::sincos(load(xin));
        store(sout, sc.s), store(cout, sc.c);
        for (std::size_t l = 0; l < m; ++l) s[i + l] = sout[l], c[i + l] = cout[l];
    }
}

}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

// quatref::fast batch — the rotation matrix of ONE quaternion to nearly
// correct rounding, for rotate_one (rotate.hpp): computed once per call by the
// dispatcher in double-double, so that the matrix's own error (u per entry
// instead of to_matrix's 8-11 u) leaves the product R v inside the rotate
// budget. Included by dispatch.cpp only (baseline ISA, -ffp-contract=off):
// never by an ISA translation unit.
#pragma once

#include <quatref/fast/operations.hpp>

namespace quatref::fast::batch::detail {
namespace {

/// hi + lo, |lo| <= ulp(hi)/2.
struct dd {
    double hi, lo;
};
inline dd two_sum(double a, double b) {
    const double s = a + b, bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}
/// |a| >= |b| (or a = 0).
inline dd fast_two_sum(double a, double b) {
    const double s = a + b;
    return {s, b - (s - a)};
}
/// Dekker's product with Veltkamp's splitting: exact for |a|, |b| < 2^995 when
/// no partial product underflows.
inline dd two_prod(double a, double b) {
    constexpr double split = 134217729.0;  // 2^27 + 1
    const double ca = split * a, cb = split * b;
    const double ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
    const double p = a * b;
    return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}
/// Joldes, Muller & Popescu (2017), Alg. 6 (AccurateDWPlusDW): relative error
/// below 3u^2 + 13u^3.
inline dd add(dd x, dd y) {
    const dd s = two_sum(x.hi, y.hi), t = two_sum(x.lo, y.lo);
    const dd v = fast_two_sum(s.hi, s.lo + t.hi);
    return fast_two_sum(v.hi, t.lo + v.lo);
}
inline dd neg(dd x) { return {-x.hi, -x.lo}; }
inline dd twice(dd x) { return {2 * x.hi, 2 * x.lo}; }
/// x / y: q1 = x.hi / y.hi, the remainder x - q1 y (its leading part exact by
/// Sterbenz, the rest rounded at the u^2 level), q2 = remainder / y.hi.
/// |q1 + q2 - x/y| <= 20 u^2 |x/y| (remainder 13 u^2 |x|, y.lo neglected in
/// the second division 2u^2, q2's rounding 3u^2, to first order in u).
inline dd div(dd x, dd y) {
    const double q1 = x.hi / y.hi;
    const dd p = two_prod(q1, y.hi);
    const double r = (((x.hi - p.hi) - p.lo) + x.lo) - q1 * y.lo;
    return fast_two_sum(q1, r / y.hi);
}

/// R(q/|q|) (eq. 20, active, row-major) for a finite non-zero q, each entry
/// within u |R_ij| + 40 u^2 of the exact one: q is scaled by a power of two
/// (exact; max |q_i| in [1, 2), so |q|^2 in [1, 16)), the squares and cross
/// products are exact (two_prod; one that underflows errs by 2^-1074 against
/// |q|^2 >= 1), the numerators N_ij = |q|^2 R_ij and |q|^2 are sums of two or
/// four of them (at most 9 u^2 |q|^2 absolute: three additions of relative
/// error 3 u^2, each partial sum at most |q|^2), the quotient adds 20 u^2 |R_ij|,
/// and the final rounding u |R_ij|: 9 + 9 + 20 + 1 < 40 (|R_ij| <= 1).
inline void accurate_matrix(const quat& q, double* m) {
    const quat s = fast::detail::scaled_unchecked(q).s;
    const dd ww = two_prod(s.w, s.w), xx = two_prod(s.x, s.x), yy = two_prod(s.y, s.y), zz = two_prod(s.z, s.z);
    const dd xy = two_prod(s.x, s.y), xz = two_prod(s.x, s.z), yz = two_prod(s.y, s.z);
    const dd wx = two_prod(s.w, s.x), wy = two_prod(s.w, s.y), wz = two_prod(s.w, s.z);
    const dd n2 = add(add(ww, xx), add(yy, zz));
    const dd entries[9] = {
        add(add(ww, xx), neg(add(yy, zz))), twice(add(xy, neg(wz))), twice(add(xz, wy)),
        twice(add(xy, wz)), add(add(ww, yy), neg(add(xx, zz))), twice(add(yz, neg(wx))),
        twice(add(xz, neg(wy))), twice(add(yz, wx)), add(add(ww, zz), neg(add(xx, yy))),
    };
    for (int k = 0; k < 9; ++k) m[k] = div(entries[k], n2).hi;
}

}  // namespace
}  // namespace quatref::fast::batch::detail

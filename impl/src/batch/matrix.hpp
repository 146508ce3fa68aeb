// quatref::fast batch — quaternion to matrix (eq. 20, active) and matrix to
// quaternion (Shepperd, eqs. 21-22), as fast::to_matrix and
// fast::from_matrix. Included by kernels.hpp.
//
// ---- to_matrix: per lane, fast::to_matrix's operations in its order ----------
//   ww, xx, yy, zz;  n2 = ((ww + xx) + yy) + zz;  d = ww - ((xx + yy) + zz)
//   r = 1 / n2;  R_ii = r (d + 2 v_i^2);  R_ij = r (2 (v_i v_j +- w v_k))
// Portable: bitwise fast::to_matrix. Error: the Gappa proofs of exactly this
// order (vectors/proofs/to_matrix_*.g): 11.05 u per diagonal and 8.04 u per
// off-diagonal entry (budget 12 u, vectors/README.md#to_matrix).
// FMA paths: the diagonal is the same operations (the squares are shared by
// n2, d and R_ii, so they are not fused); the products v_i v_j of the six
// off-diagonal entries are fused wherever they occur (each in two entries,
// which the proof bounds one at a time; w v_k stays rounded and shared): each
// entry is to_matrix_offdiag.g's expression with its product's rounding
// p1 = 0 (kernels.hpp, "FMA"), so the same 8.04 u.
// Lanes: n2 in [2^-900, 2^900] (the scalar's safe_sum_of_squares test on the
// same n2); others go to fast::to_matrix (scaling, or invalid_input).
//
// ---- from_matrix: per lane, fast::from_matrix's fast path -------------------------
//   det by cofactors of the first row (detail::det); unless d in [1/2, 2],
//   the lane goes to the scalar function (projection, refusals);
//   Shepperd on R itself (fast.cpp shepperd_direct): the four candidates
//   4 q_i^2 = 1 + tr, 1 - tr + 2 R_ii; the largest pivot, the first on a tie
//   (the scalar's "if (d[i] > d[p]) p = i"), chosen lane by lane with masks;
//   q_p = sqrt(pivot) / 2, the other three from the sums and differences of
//   opposite off-diagonal entries times 1 / (4 q_p);
//   unless | |q|^2 - 1 | <= 2^-45 (the scalar's test on the same q), the lane
//   goes to the scalar function; q times 1 / sqrt(|q|^2), canonical sign
//   (first non-zero component positive).
// Every operation is the scalar's, in its order, with no mul_add, on every
// ISA: bitwise fast::from_matrix, and the range tests decide exactly as the
// scalar's. Error: the scalar's (budget 16 u, vectors/README.md#from_matrix).
#pragma once

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

[[gnu::always_inline]] inline bool to_matrix_chunk(const lanes<4, const double*>& in, const lanes<9, double*>& out, const double*) {
    const pack w = load(in.p[0]), x = load(in.p[1]), y = load(in.p[2]), z = load(in.p[3]);
    const pack ww = w * w, xx = x * x, yy = y * y, zz = z * z;
    const pack n2 = ((ww + xx) + yy) + zz;
    if (!all(safe_sum_of_squares(n2))) return false;
    const pack d = ww - ((xx + yy) + zz);
    const pack r = broadcast(1.0) / n2;
    const pack two = broadcast(2.0);
    const pack wx = w * x, wy = w * y, wz = w * z;
    store(out.p[0], r * (d + two * xx));
    store(out.p[1], r * (two * mul_add(x, y, -wz)));
    store(out.p[2], r * (two * mul_add(x, z, wy)));
    store(out.p[3], r * (two * mul_add(x, y, wz)));
    store(out.p[4], r * (d + two * yy));
    store(out.p[5], r * (two * mul_add(y, z, -wx)));
    store(out.p[6], r * (two * mul_add(x, z, -wy)));
    store(out.p[7], r * (two * mul_add(y, z, wx)));
    store(out.p[8], r * (d + two * zz));
    return true;
}
void to_matrix(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[4] = {1, 0, 0, 0};
    drive<4, 9>(n, in, out, param, pad, chunk_fn<to_matrix_chunk>{}, &detail::fallback_to_matrix);
}

[[gnu::always_inline]] inline bool from_matrix_chunk(const lanes<9, const double*>& in, const lanes<4, double*>& out, const double*) {
    const pack m00 = load(in.p[0]), m01 = load(in.p[1]), m02 = load(in.p[2]);
    const pack m10 = load(in.p[3]), m11 = load(in.p[4]), m12 = load(in.p[5]);
    const pack m20 = load(in.p[6]), m21 = load(in.p[7]), m22 = load(in.p[8]);
    // detail::det, the same association.
    const pack det = m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) + m02 * (m10 * m21 - m11 * m20);
    const mask proper = (det >= broadcast(0.5)) & (det <= broadcast(2.0));
    if (!all(proper)) return false;
    // shepperd_direct: the candidates, the first largest.
    const pack one = broadcast(1.0), two = broadcast(2.0);
    const pack tr = m00 + m11 + m22;
    const pack d0 = one + tr, d1 = one - tr + two * m00, d2 = one - tr + two * m11, d3 = one - tr + two * m22;
    const mask p1 = d1 > d0;
    const pack best1 = select(p1, d1, d0);
    const mask p2 = d2 > best1;
    const pack best2 = select(p2, d2, best1);
    const mask p3 = d3 > best2;
    const pack pivot = select(p3, d3, best2);
    // The winner: p3 if set, else p2, else p1, else candidate 0.
    const auto pick = [&](pack c0, pack c1, pack c2, pack c3) { return select(p3, c3, select(p2, c2, select(p1, c1, c0))); };
    const pack qp = sqrt(pivot) / two, f = one / (broadcast(4.0) * qp);
    const pack f01 = m21 - m12, f02 = m02 - m20, f03 = m10 - m01;
    const pack f23 = m12 + m21, f31 = m20 + m02, f12 = m01 + m10;
    const pack a01 = f01 * f, a02 = f02 * f, a03 = f03 * f, a23 = f23 * f, a31 = f31 * f, a12 = f12 * f;
    const pack w = pick(qp, a01, a02, a03), x = pick(a01, qp, a12, a31);
    const pack y = pick(a02, a12, qp, a23), z = pick(a03, a31, a23, qp);
    const pack n2 = w * w + x * x + y * y + z * z;
    if (!all(fabs(n2 - one) <= broadcast(0x1p-45))) return false;
    const pack r = one / sqrt(n2);
    const pack uw = w * r, ux = x * r, uy = y * r, uz = z * r;
    // detail::canonical: the first non-zero component positive.
    const pack zero = broadcast(0.0);
    const pack first = select(uw != zero, uw, select(ux != zero, ux, select(uy != zero, uy, uz)));
    const mask flip = first < zero;
    store(out.p[0], select(flip, -uw, uw)), store(out.p[1], select(flip, -ux, ux));
    store(out.p[2], select(flip, -uy, uy)), store(out.p[3], select(flip, -uz, uz));
    return true;
}
void from_matrix(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    drive<9, 4>(n, in, out, param, pad, chunk_fn<from_matrix_chunk>{}, &detail::fallback_from_matrix);
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

// quatref::fast batch — the active rotation v' = q v q^-1 (eq. 18): one
// quaternion per vector (rotate, as fast::rotate), and one quaternion for all
// vectors (rotate_one: its matrix R(q/|q|), eq. 20, made once by the
// dispatcher, applied to each v). Included by kernels.hpp.
//
// ---- rotate: per lane, fast::rotate's fast path (detail::rotate_sandwich) ------
//   n2 = ((w w + x x) + y y) + z z;  qi = (w, -x, -y, -z) / n2 (four divisions)
//   t = q (.) [0, v]:  t.w = -((x vx + y vy) + z vz),
//                      t.x = w vx + (y vz - z vy), and cyclically
//   out = vec(t (.) qi):  out.x = (t.w qi.x + qi.w t.x) + (t.y qi.z - t.z qi.y), ...
// Portable: the scalar's operations in its order: bitwise fast::rotate.
// Error (normwise, scale |v|): vectors/proofs/rotate.g proves this chain
// (the inverse's 5.02 u per component, the two products' per-component bounds
// of product_w.g and product_vec.g, composed): at most 14.68 u |v| per
// component, budget 15 u (vectors/README.md#rotate).
// FMA paths: two of the three products of each component of t and two of the
// four of each output component are fused (mul_add); every product occurs in
// one component only, so each product's bound is its proof's expression with
// those roundings set to 0 (kernels.hpp, "FMA"), the inverse is the same four
// divisions, and the chain's 14.68 u holds unchanged.
// Lanes (as fast::rotate, in its order of operations): n2 in [2^-900, 2^900]
// (detail::safe_sum_of_squares) and |vx| + |vy| + |vz| in [2^-900, 2^900]; any
// other lane (zero, NaN, infinite, extreme) sends the chunk to fast::rotate,
// which refuses or scales.
//
// ---- rotate_one: per lane --------------------------------------------------
//   out_i = (R_i0 v0 + R_i1 v1) + R_i2 v2   (through mul_add)
// with R~ the matrix of the one quaternion from the dispatcher
// (accurate_matrix.hpp: |R~_ij - R_ij| <= u |R_ij| + 40 u^2), so
// |(R~ - R)_i . v| <= (u + 70 u^2)|v| (|R_i| = 1), and the dot product errs
// by at most gamma_3 sum_j |R~_ij||v_j| <= gamma_3 (1 + u + 70 u^2)|v| on both
// paths (the fused products are the same expression with d = 0):
//   |out_i - (R v)_i| <= 4.01 u |v|   (budget 15 u).
// Lanes: |vx| + |vy| + |vz| in [2^-900, 2^900], as fast::rotate.
// param: R~ (9 entries, row-major), then q itself (4), for the fallback.
#pragma once

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

/// fast::rotate's range for v: |vx| + |vy| + |vz| in [2^-900, 2^900].
inline mask rotate_safe_vector(pack vx, pack vy, pack vz) {
    const pack av = (fabs(vx) + fabs(vy)) + fabs(vz);
    return (av >= broadcast(0x1p-900)) & (av <= broadcast(0x1p900));
}

[[gnu::always_inline]] inline bool rotate_chunk(const lanes<7, const double*>& in, const lanes<3, double*>& out, const double*) {
    const pack w = load(in.p[0]), x = load(in.p[1]), y = load(in.p[2]), z = load(in.p[3]);
    const pack vx = load(in.p[4]), vy = load(in.p[5]), vz = load(in.p[6]);
    const pack n2 = ((w * w + x * x) + y * y) + z * z;
    if (!all(safe_sum_of_squares(n2) & rotate_safe_vector(vx, vy, vz))) return false;
    const pack iw = w / n2, ix = -x / n2, iy = -y / n2, iz = -z / n2;
    const pack tw = -mul_add(z, vz, mul_add(y, vy, x * vx));
    const pack tx = mul_add(w, vx, mul_add(y, vz, -(z * vy)));
    const pack ty = mul_add(w, vy, mul_add(z, vx, -(x * vz)));
    const pack tz = mul_add(w, vz, mul_add(x, vy, -(y * vx)));
    store(out.p[0], mul_add(tw, ix, iw * tx) + mul_add(ty, iz, -(tz * iy)));
    store(out.p[1], mul_add(tw, iy, iw * ty) + mul_add(tz, ix, -(tx * iz)));
    store(out.p[2], mul_add(tw, iz, iw * tz) + mul_add(tx, iy, -(ty * ix)));
    return true;
}
void rotate(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[7] = {1, 0, 0, 0, 1, 0, 0};
    drive<7, 3>(n, in, out, param, pad, chunk_fn<rotate_chunk>{}, &detail::fallback_rotate);
}

[[gnu::always_inline]] inline bool rotate_one_chunk(const lanes<3, const double*>& in, const lanes<3, double*>& out, const double* m) {
    const pack vx = load(in.p[0]), vy = load(in.p[1]), vz = load(in.p[2]);
    if (!all(rotate_safe_vector(vx, vy, vz))) return false;
    for (int i = 0; i < 3; ++i) {
        const double* row = m + 3 * i;
        store(out.p[i], mul_add(broadcast(row[2]), vz, mul_add(broadcast(row[1]), vy, broadcast(row[0]) * vx)));
    }
    return true;
}
void rotate_one(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[3] = {1, 0, 0};
    drive<3, 3>(n, in, out, param, pad, chunk_fn<rotate_one_chunk>{}, &detail::fallback_rotate_one);
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

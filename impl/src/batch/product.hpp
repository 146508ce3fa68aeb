// quatref::fast batch — the Hamilton product a (.) b (eq. 5), as
// fast::product. Included by kernels.hpp (same namespace and pack as the
// other kernels).
//
// Per lane, each component is the scalar's pairwise sum of the four signed
// products of eq. 5 (product_kernels.hpp, product_generic): (t0 + t1) +
// (t2 + t3), written mul_add(t1, t0) + mul_add(t3, t2) (mul_add(a, b, s) =
// a b + s; a sign moved onto a factor is exact, and s + (-p) is s - p).
//
// ---- Error (normwise, scale |a||b|, unit u = 2^-53) -------------------------
// Portable: the scalar's operations in its order, so bitwise fast::product.
// In the standard model (fl(x op y) = (x op y)(1 + d), |d| <= u) every t_k
// passes through 3 roundings (its product, its pair's sum, the last sum):
//   |err| <= gamma_3 sum |t_k| <= gamma_3 |a||b| = 3.0000001 u |a||b|,
// since each component pairs every a_i with a different b_j (Cauchy-Schwarz).
// FMA paths: t1 and t3 are fused, i.e. the same expression with their
// product roundings d = 0 (kernels.hpp, "FMA"; no product is used twice):
// the bound above holds for every d in [-u, u], so for these too. Both are
// inside the budget 4.03125 u (vectors/README.md#product). Underflow adds at
// most 2^-1075 absolute per rounding (3.0000001 u |a||b| + 2^-1073).
//
// Range: product has no domain; NaN and infinity propagate. The FMA paths
// send any chunk with a non-finite result component to the scalar fallback,
// so that NaN and overflow come out exactly as fast::product's. (A component
// whose separately rounded product would overflow but whose fused sum does
// not stays finite there, within the bound above; the scalar gives +-inf or
// NaN.) The portable path needs no such test: it is the scalar.
#pragma once

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

struct quat_pack {
    pack w, x, y, z;
};
/// The quaternion in arrays first..first+3 of a chunk (lanes<N, P>::p).
template <class Pointers>
[[gnu::always_inline]] inline quat_pack load_quat(const Pointers& p, int first) {
    return {load(p[first]), load(p[first + 1]), load(p[first + 2]), load(p[first + 3])};
}
template <class Pointers>
[[gnu::always_inline]] inline void store_quat(const Pointers& p, const quat_pack& q) {
    store(p[0], q.w), store(p[1], q.x), store(p[2], q.y), store(p[3], q.z);
}

/// eq. 5 in the scalar's order (see the top of this file).
[[gnu::always_inline]] inline quat_pack hamilton(const quat_pack& a, const quat_pack& b) {
    return {mul_add(-a.x, b.x, a.w * b.w) + mul_add(-a.z, b.z, (-a.y) * b.y),
            mul_add(a.x, b.w, a.w * b.x) + mul_add(-a.z, b.y, a.y * b.z),
            mul_add(-a.x, b.z, a.w * b.y) + mul_add(a.z, b.x, a.y * b.w),
            mul_add(a.x, b.y, a.w * b.z) + mul_add(a.z, b.w, (-a.y) * b.x)};
}

/// Lanes whose four components are all finite: v - v is 0 for a finite v and
/// NaN for +-inf and NaN, and NaN survives the sum.
inline mask finite4(const quat_pack& q) {
    return ((q.w - q.w) + (q.x - q.x)) + ((q.y - q.y) + (q.z - q.z)) == broadcast(0.0);
}

[[gnu::always_inline]] inline bool product_chunk(const lanes<8, const double*>& in, const lanes<4, double*>& out, const double*) {
    const quat_pack r = hamilton(load_quat(in.p, 0), load_quat(in.p, 4));
    if constexpr (fused_mul_add) {
        if (!all(finite4(r))) return false;
    }
    store_quat(out.p, r);
    return true;
}
void product(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[8] = {1, 0, 0, 0, 1, 0, 0, 0};
    drive<8, 4>(n, in, out, param, pad, chunk_fn<product_chunk>{}, &detail::fallback_product);
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

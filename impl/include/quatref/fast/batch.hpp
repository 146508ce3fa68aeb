// quatref::fast::batch — the hot operations over structure-of-arrays spans.
//
// Each component lives in its own contiguous array (quaternions: four arrays
// w, x, y, z; vectors: three; matrices: nine, m[r][c]), so that one SIMD
// register holds the same component of 2, 4 or 8 consecutive elements. The
// kernels are compiled three times — portable (SSE2, any x86-64, or the
// target's baseline elsewhere), AVX2 + FMA (x86-64-v3) and AVX-512
// (x86-64-v4) — and the fastest one the CPU supports is chosen at run time
// on the first call (QUATREF_FAST_ISA=portable|avx2|avx512 in the environment
// or select_isa() overrides it). The binary runs on any x86-64.
//
// Results: every element is what the scalar function of operations.hpp
// returns, within the same budget (vectors/README.md). Bit for bit the scalar
// on every ISA: normalize, product_accurate, from_matrix; on the portable
// path: product, rotate, to_matrix; the AVX2 and AVX-512 paths fuse
// multiply-adds, never past the budget (the bound of each kernel is derived
// next to it, in impl/src/batch/). rotate with one quaternion for all vectors
// applies its matrix, made once to nearly correct rounding: within 4.01 u
// (budget 15 u), not bitwise the scalar. Elements outside the scalar fast
// path's range (extreme magnitudes, zero, NaN, infinity) are handed to the
// scalar function one by one, so the edge behaviour is exactly the scalar one.
//
// Invalid input: where the scalar function throws invalid_input, the batch
// function throws invalid_input whose message names the operation and the
// element's index ("batch::normalize: element 17: normalize: the zero
// quaternion"). Elements before the chunk (of at most 8) that contains the
// offending element are written; later ones are not.
//
// Aliasing: an output may be the very same arrays as an input of the same
// shape (in place: product's out = a or b, rotate's out = v, normalize);
// partial overlap is not allowed.
#pragma once

#include "types.hpp"

#include <cstddef>

namespace quatref::fast::batch {

/// n quaternions as four arrays.
struct quats {
    double *w, *x, *y, *z;
};
struct const_quats {
    const double *w, *x, *y, *z;
    const_quats(const double* w_, const double* x_, const double* y_, const double* z_) : w(w_), x(x_), y(y_), z(z_) {}
    const_quats(const quats& q) : w(q.w), x(q.x), y(q.y), z(q.z) {}  // NOLINT: implicit on purpose
};
/// n vectors as three arrays.
struct vec3s {
    double *x, *y, *z;
};
struct const_vec3s {
    const double *x, *y, *z;
    const_vec3s(const double* x_, const double* y_, const double* z_) : x(x_), y(y_), z(z_) {}
    const_vec3s(const vec3s& v) : x(v.x), y(v.y), z(v.z) {}  // NOLINT: implicit on purpose
};

/// n matrices as nine arrays: m[r][c] holds entry (r, c) of every matrix.
struct mat3s {
    double* m[3][3];
};
struct const_mat3s {
    const double* m[3][3];
    const_mat3s(const double* m00, const double* m01, const double* m02, const double* m10, const double* m11,
                const double* m12, const double* m20, const double* m21, const double* m22)
        : m{{m00, m01, m02}, {m10, m11, m12}, {m20, m21, m22}} {}
    const_mat3s(const mat3s& a)  // NOLINT: implicit on purpose
        : m{{a.m[0][0], a.m[0][1], a.m[0][2]}, {a.m[1][0], a.m[1][1], a.m[1][2]}, {a.m[2][0], a.m[2][1], a.m[2][2]}} {}
};

/// The instruction sets the kernels are compiled for.
enum class isa { portable, avx2_fma, avx512 };
/// "portable", "avx2", "avx512".
const char* isa_name(isa i);
/// Whether this CPU (and its operating system) can run the kernels of i.
bool isa_supported(isa i);
/// The kernels in use: the best supported, unless QUATREF_FAST_ISA or
/// select_isa() chose another.
isa selected_isa();
/// Use the kernels of i from now on (tests and benchmarks); throws
/// std::invalid_argument if the CPU cannot run them.
void select_isa(isa i);

/// out_i = a_i (.) b_i, the Hamilton product (eq. 5; as fast::product). No
/// domain: NaN and infinity propagate as in fast::product.
void product(std::size_t n, const_quats a, const_quats b, quats out);
/// out_i = a_i (.) b_i with every component correctly rounded (as
/// fast::product_accurate, bit for bit). No domain.
void product_accurate(std::size_t n, const_quats a, const_quats b, quats out);
/// out_i = q_i v_i q_i^-1 (eq. 18; as fast::rotate).
void rotate(std::size_t n, const_quats q, const_vec3s v, vec3s out);
/// out_i = q v_i q^-1 for one quaternion q (eq. 18; as fast::rotate, within
/// its budget): q's matrix is made once per call. A q that fast::rotate
/// refuses is reported as element 0 (n > 0).
void rotate(std::size_t n, const quat& q, const_vec3s v, vec3s out);
/// out_i = R(q_i / |q_i|), the active matrix (eq. 20; as fast::to_matrix).
void to_matrix(std::size_t n, const_quats q, mat3s out);
/// out_i = the unit quaternion (canonical sign) of the rotation nearest to
/// m_i (eqs. 21-22; as fast::from_matrix, bit for bit).
void from_matrix(std::size_t n, const_mat3s m, quats out);
/// out_i = q_i / |q_i| (as fast::normalize).
void normalize(std::size_t n, const_quats q, quats out);
/// out_i = fast::propagate(q_i, w_i, dt): one step of eqs. 26-27 per element,
/// all with the same time step.
void propagate(std::size_t n, const_quats q, const_vec3s w, double dt, quats out);

}  // namespace quatref::fast::batch

// quatref::fast batch — the interface between the dispatcher (dispatch.cpp,
// compiled for the baseline ISA) and the kernels (one translation unit per
// ISA). Raw pointers only: the ISA translation units include nothing of the
// public headers, so that no inline function of ours is ever compiled for
// AVX-512 and then picked by the linker for a portable caller.
//
// Array order: a quaternion is 4 arrays (w, x, y, z), a vector 3 (x, y, z), a
// matrix 9 (row-major m[r][c]); `in` lists the inputs' arrays in argument
// order, `out` the outputs'.
#pragma once

#include <cstddef>

namespace quatref::fast::batch::detail {

/// A batch operation on n elements; `param` holds the operation's scalar
/// arguments shared by all elements (e.g. propagate's dt), or is null.
using kernel = void (*)(std::size_t n, const double* const* in, double* const* out, const double* param);
/// The scalar path on elements [first, first + count) of the same arrays.
using fallback = void (*)(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                          const double* param);

struct kernel_table {
    kernel normalize;         ///< in: q (4); out: q (4)
    kernel propagate;         ///< in: q (4), w (3); out: q (4); param: dt
    kernel product;           ///< in: a (4), b (4); out: q (4)
    kernel product_accurate;  ///< in: a (4), b (4); out: q (4)
    kernel rotate;            ///< in: q (4), v (3); out: v (3)
    kernel rotate_one;        ///< in: v (3); out: v (3); param: R~ (9, row-major), q (4)
    kernel to_matrix;         ///< in: q (4); out: m (9)
    kernel from_matrix;       ///< in: m (9); out: q (4)
};

/// The scalar functions of operations.hpp on elements [first, first + count)
/// of the original arrays: the careful path for chunks with a lane outside
/// the fast range, and the error reporting (invalid_input naming the index).
void fallback_normalize(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                        const double* param);
void fallback_propagate(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                        const double* param);
void fallback_product(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                      const double* param);
void fallback_product_accurate(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                               const double* param);
void fallback_rotate(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                     const double* param);
void fallback_rotate_one(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                         const double* param);
void fallback_to_matrix(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                        const double* param);
void fallback_from_matrix(std::size_t first, std::size_t count, const double* const* in, double* const* out,
                          const double* param);

}  // namespace quatref::fast::batch::detail

namespace quatref::fast::batch::portable {
extern const detail::kernel_table table;
}
namespace quatref::fast::batch::avx2 {
extern const detail::kernel_table table;
}
namespace quatref::fast::batch::avx512 {
extern const detail::kernel_table table;
}

// quatref::fast batch — discrete propagation (eqs. 26-27, corrected):
// q (.) [cos(|w| dt/2), sin(|w| dt/2) w/|w|], as fast::propagate.
// Included by kernels.hpp (same namespace and pack as the other kernels).
//
// STUB: every chunk takes the scalar fallback (correct, not fast) until the
// vectorised sin/cos kernel lands.
#pragma once

namespace quatref::fast::batch::QUATREF_BATCH_NS {
namespace {

inline bool propagate_chunk(const lanes<7, const double*>&, const lanes<4, double*>&, const double*) { return false; }
void propagate(std::size_t n, const double* const* in, double* const* out, const double* param) {
    static constexpr double pad[7] = {1, 0, 0, 0, 0, 0, 0};
    drive<7, 4>(n, in, out, param, pad, propagate_chunk, &detail::fallback_propagate);
}

}  // namespace
}  // namespace quatref::fast::batch::QUATREF_BATCH_NS

// The laws instantiated for the reference on MPFR at 60 digits (checked at 120).
#include "runner.hpp"

#include <quatref/properties/reference_ops.hpp>

namespace quatref::prop::detail {

std::vector<law_result> run_on_reference_mpfr(const vec::convention_spec& c, const run_options& o) {
    const reference_ops<ref::mpfr_real_t<60>, ref::mpfr_real_t<120>> ops("reference-mpfr", c);
    return run_laws(ops, o);
}

}  // namespace quatref::prop::detail

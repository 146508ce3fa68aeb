// The laws instantiated for the reference on cpp_bin_float at 60 digits (checked at 120).
#include "runner.hpp"

#include <quatref/properties/reference_ops.hpp>

namespace quatref::prop::detail {

std::vector<law_result> run_on_reference_bin(const vec::convention_spec& c, const run_options& o) {
    const reference_ops<ref::bin_real_t<60>, ref::bin_real_t<120>> ops("reference-cpp_bin_float", c);
    return run_laws(ops, o);
}

}  // namespace quatref::prop::detail

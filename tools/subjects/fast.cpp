// The built-in subject "fast": quatref::fast (impl/) through its static
// adapter (fast_adapter.hpp).
#include "builtin_adapters.hpp"
#include "fast_adapter.hpp"

namespace quatref::vec {

std::unique_ptr<subject> make_fast_subject() { return make_static_subject<fast_subject::fast_adapter>(); }

}  // namespace quatref::vec

// The built-in subject "fast-accurate": quatref::fast with the accurate
// (correctly rounded) Hamilton product, <quatref/fast/accurate.hpp>, as its
// `product`; every other operation is fast's own (error_quaternion and
// derivative keep fast's plain product inside).
#include "builtin_adapters.hpp"
#include "fast_adapter.hpp"

#include <quatref/fast/accurate.hpp>

#include <string>

namespace quatref::vec {

namespace {

struct fast_accurate_adapter : fast_subject::fast_adapter {
    static constexpr const char* name = "fast-accurate";
    static std::string version() { return std::string(quatref::fast::version()) + ", product_accurate"; }
    static quat_d product(const quat_d& a, const quat_d& b) {
        using namespace fast_subject;
        return out(quatref::fast::product_accurate(in(a), in(b)));
    }
};

}  // namespace

std::unique_ptr<subject> make_fast_accurate_subject() { return make_static_subject<fast_accurate_adapter>(); }

}  // namespace quatref::vec

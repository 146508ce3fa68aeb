#include "self_check.hpp"

#include <quatref/reference/scalar.hpp>

#include <mpfr.h>

namespace quatref::verify {

std::vector<check> run_self_check(const options& opt) {
    std::vector<check> all;
    for (auto part : {exact_checks, identity_checks_mpfr, identity_checks_bin_float, backend_agreement_checks}) {
        auto rows = part(opt);
        all.insert(all.end(), rows.begin(), rows.end());
    }
    return all;
}

std::string backend_description() {
    using namespace quatref::ref;
    return "mpfr: GNU MPFR " + std::string(mpfr_get_version()) + ", " +
           std::to_string(std::numeric_limits<mpfr_real>::digits) + " bits (" +
           std::to_string(default_digits10) + " digits); cpp_bin_float: Boost " +
           std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + ", " +
           std::to_string(std::numeric_limits<bin_real>::digits) +
           " bits; rational: cpp_rational, exact (sqrt exact on squares)";
}

}  // namespace quatref::verify

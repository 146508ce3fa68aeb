// The laws instantiated for subjects (double, through quatref::vec::subject).
#include "runner.hpp"

namespace quatref::prop {

std::vector<law_result> run_on_subject(vec::subject& s, const run_options& o) {
    const subject_ops ops(s);
    return detail::run_laws(ops, o);
}

std::vector<law_info> catalogue(bool include_reference_only) {
    std::vector<law_info> r;
    for (const auto& l : detail::all_laws<subject_ops>())
        if (include_reference_only || !l.reference_only) r.push_back(l);
    return r;
}

}  // namespace quatref::prop

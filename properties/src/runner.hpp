// The one template that runs the laws on an Ops (included by the translation
// units that instantiate it: run_subject.cpp, run_reference_*.cpp).
#pragma once

#include <quatref/properties/laws_algebra.hpp>
#include <quatref/properties/laws_cover.hpp>
#include <quatref/properties/laws_kinematics.hpp>
#include <quatref/properties/laws_parameters.hpp>
#include <quatref/properties/laws_rotation.hpp>
#include <quatref/properties/suite.hpp>

#include <algorithm>
#include <sstream>

namespace quatref::prop::detail {

inline std::uint64_t fnv1a64(const std::string& s) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

/// RapidCheck's default listener prints its own configuration and, at exit, a
/// `RC_PARAMS=reproduce=...` line for every failure; our reports carry the
/// seed and level that replay a law, so the run listens to nothing.
class silent_listener final : public rc::detail::TestListener {
public:
    void onTestCaseFinished(const rc::detail::CaseDescription&) override {}
    void onShrinkTried(const rc::detail::CaseDescription&, bool) override {}
    void onTestFinished(const rc::detail::TestMetadata&, const rc::detail::TestResult&) override {}
};

template <class Ops>
std::vector<law<Ops>> all_laws() {
    std::vector<law<Ops>> v;
    laws::algebra<Ops>::add_to(v);
    laws::rotation<Ops>::add_to(v);
    laws::cover<Ops>::add_to(v);
    laws::kinematics<Ops>::add_to(v);
    laws::parameters<Ops>::add_to(v);
    return v;
}

/// A law's need: a catalogue operation, or "prefix*" (at least one operation
/// with that prefix: the Euler laws run on whichever sequences are offered).
template <class Ops>
bool offers(const Ops& ops, const std::string& need) {
    if (need.empty() || need.back() != '*') return ops.has(need);
    const std::string prefix = need.substr(0, need.size() - 1);
    for (const auto& op : vec::operations())
        if (op.name.rfind(prefix, 0) == 0 && ops.has(op.name)) return true;
    return false;
}

template <class Ops>
std::vector<law_result> run_laws(const Ops& ops, const run_options& o) {
    // A binary32 implementation gets binary32 inputs (generators.hpp).
    const gen::drawing_in format(ops.convention().single() ? gen::input_format::binary32 : gen::input_format::binary64);
    std::vector<law_result> out;
    for (const auto& l : all_laws<Ops>()) {
        if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), l.name) == o.only.end()) continue;
        if (l.reference_only && !Ops::is_reference) continue;
        law_result r;
        r.name = l.name, r.group = l.group;
        r.seed = o.seed ^ fnv1a64(l.name);
        std::string missing;
        for (const auto& op : l.needs)
            if (!offers(ops, op)) missing += (missing.empty() ? "" : ", ") + op;
        if (!missing.empty()) {
            r.st = law_result::status::skipped, r.message = "not available: " + missing;
            out.push_back(std::move(r));
            continue;
        }
        rc::detail::TestParams params;  // RapidCheck's defaults (maxSize 100, discard ratio 10), not RC_PARAMS
        const int cases = o.cases > 0 ? o.cases : o.level >= 2 ? 10000 : 100;
        params.maxSuccess = std::max(1, cases / l.cost);
        params.seed = r.seed;
        rc::detail::TestMetadata md;
        md.id = ops.name() + "/" + l.name;
        md.description = l.name;
        const auto body = l.body;
        silent_listener quiet;
        const auto result = rc::detail::checkProperty(rc::detail::toProperty([&ops, body] {
                                                          try {
                                                              body(ops);
                                                          } catch (const refused& e) {
                                                              RC_FAIL(e.what());
                                                          }
                                                      }),
                                                      md, params, quiet, {});
        if (result.template is<rc::detail::SuccessResult>()) {
            r.cases = result.template get<rc::detail::SuccessResult>().numSuccess;
        } else {
            r.st = law_result::status::failed;
            std::ostringstream os;
            rc::detail::printResultMessage(result, os);
            os << "\n  replay: QUATREF_LEVEL=" << o.level << " QUATREF_PROPERTY_SEED=" << o.seed << " (law " << l.name
               << ", RapidCheck seed " << r.seed << ")";
            r.message = os.str();
            if (result.template is<rc::detail::FailureResult>())
                r.cases = result.template get<rc::detail::FailureResult>().numSuccess;
        }
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace quatref::prop::detail

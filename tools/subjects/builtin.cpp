// quatref vectors — the registry of built-in subjects (subject.hpp).
#include "builtin_adapters.hpp"

#include <stdexcept>

namespace quatref::vec {

namespace {

struct entry {
    const char* name;
    std::unique_ptr<subject> (*make)();
};

const entry kBuiltins[] = {
    {reference_double_adapter::name, &make_reference_double_subject},
    {reference_float_adapter::name, &make_reference_float_subject},
    {naive_adapter::name, &make_naive_subject},
    {"fast", &make_fast_subject},
    {"fast-accurate", &make_fast_accurate_subject},
    {"fast-batch", &make_fast_batch_subject},
#ifdef QUATREF_SUBJECT_EIGEN
    {"eigen", &make_eigen_subject},
#endif
#ifdef QUATREF_SUBJECT_GLM
    {"glm", &make_glm_subject},
    {"glm-float", &make_glm_float_subject},
#endif
#ifdef QUATREF_SUBJECT_BOOST_MATH
    {"boost-math", &make_boost_math_subject},
#endif
#ifdef QUATREF_SUBJECT_CERES
    {"ceres", &make_ceres_subject},
#endif
#ifdef QUATREF_SUBJECT_KDL
    {"kdl", &make_kdl_subject},
#endif
#ifdef QUATREF_SUBJECT_BULLET
    {"bullet", &make_bullet_subject},
    {"bullet-float", &make_bullet_float_subject},
#endif
#ifdef QUATREF_SUBJECT_TF2
    {"tf2", &make_tf2_subject},
#endif
};

}  // namespace

std::vector<std::string> builtin_subject_names() {
    std::vector<std::string> names;
    for (const auto& e : kBuiltins) names.emplace_back(e.name);
    return names;
}

std::unique_ptr<subject> make_builtin_subject(const std::string& name) {
    for (const auto& e : kBuiltins)
        if (name == e.name) return apply_mutant(name, e.make());
    std::string known;
    for (const auto& e : kBuiltins) known += (known.empty() ? "" : ", ") + std::string(e.name);
    throw std::invalid_argument("unknown built-in subject '" + name + "' (known: " + known + ")");
}

}  // namespace quatref::vec

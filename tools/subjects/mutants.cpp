// quatref vectors — mutants: a built-in subject broken on purpose, so that
// tests can show the gate fails, and says why (issue 17).
//
// QUATREF_MUTANT=SUBJECT:MUTATION makes make_builtin_subject(SUBJECT) return
// the subject with one operation's answers changed; nothing else changes.
// The mutated subject keeps its name (so that its expectation and baseline
// apply) and says "MUTANT" in its version, which every report prints. The
// mutations model realistic regressions, most of them BELOW the vectors'
// budgets (which only a baseline catches), one far above:
//
//   to_matrix_bias_8u  to_matrix as if r = (1 + 2^-50) / |q|^2: fast computes
//                      every entry as r times a polynomial, so each is scaled by
//                      1 + 2^-50 (8 u; fast's worst is 3.15 u of a 12 u budget)
//   rotate_bias_4u     rotate's answer scaled by 1 + 2^-51 (4 u of |v|; worst
//                      3.18 u of 15 u)
//   slerp_bias_8u      slerp's answer scaled by 1 + 2^-50 (8 u; worst 9.28 u of 36 u)
//   product_bias_2u    product's answer scaled by 1 + 2^-52 (2 u; worst 1.55 u of
//                      4.03 u; the law product_basis_rules, exact, catches it too)
//   product_reversed   product(a, b) answers b (x) a: the other convention, an
//                      O(1) error that the budgets and the laws catch
#include "builtin_adapters.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace quatref::vec {

namespace {

struct mutation {
    const char* name;
    const char* op;
    double factor;  ///< every output component's scale; 0: swap the inputs instead
};

constexpr mutation kMutations[] = {
    {"to_matrix_bias_8u", "to_matrix", 1 + 0x1p-50},
    {"rotate_bias_4u", "rotate", 1 + 0x1p-51},
    {"product_bias_2u", "product", 1 + 0x1p-52},
    {"slerp_bias_8u", "slerp", 1 + 0x1p-50},
    {"product_reversed", "product", 0},
};

class mutant_subject final : public subject {
public:
    mutant_subject(std::unique_ptr<subject> s, const mutation& m) : s_(std::move(s)), m_(m) {}
    std::string name() const override { return s_->name(); }
    std::string version() const override { return s_->version() + " [MUTANT " + m_.name + "]"; }
    convention_spec convention() const override { return s_->convention(); }
    call_result call(const std::string& op, const values& in) override {
        if (op != m_.op) return s_->call(op, in);
        if (m_.factor == 0) return s_->call(op, {in.at(1), in.at(0)});
        call_result r = s_->call(op, in);
        if (r.st != call_result::status::ok) return r;
        for (auto& v : r.outputs)
            for (double& x : v) x *= m_.factor;
        return r;
    }

private:
    std::unique_ptr<subject> s_;
    const mutation& m_;
};

}  // namespace

std::unique_ptr<subject> apply_mutant(const std::string& name, std::unique_ptr<subject> s) {
    const char* env = std::getenv("QUATREF_MUTANT");
    if (env == nullptr || *env == '\0') return s;
    const std::string spec = env;
    const auto colon = spec.find(':');
    std::string known;
    for (const auto& m : kMutations) known += (known.empty() ? "" : ", ") + std::string(m.name);
    if (colon == std::string::npos)
        throw std::invalid_argument("QUATREF_MUTANT=" + spec + ": want SUBJECT:MUTATION (mutations: " + known + ")");
    if (spec.substr(0, colon) != name) return s;
    for (const auto& m : kMutations)
        if (spec.substr(colon + 1) == m.name) return std::make_unique<mutant_subject>(std::move(s), m);
    throw std::invalid_argument("QUATREF_MUTANT=" + spec + ": unknown mutation (known: " + known + ")");
}

}  // namespace quatref::vec

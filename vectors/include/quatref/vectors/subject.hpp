// quatref vectors — subjects: the implementations `quatref check` tests.
//
// In process, a library joins by writing one small static adapter (after
// kindr): a struct whose static functions map the canonical operations to the
// library, in canonical value types, translating only argument layout:
//
//   struct my_adapter {
//       static constexpr const char* name = "mylib";
//       static std::string version() { return "1.2.3"; }
//       static quatref::vec::convention_spec convention() { return {"hamilton", "scalar_first", "active"}; }
//       static quatref::vec::quat_d product(const quat_d& a, const quat_d& b);   // optional
//       static quatref::vec::quat_d normalize(const quat_d& a);                   // optional
//       ...  (every operation of operation_table.hpp, each optional)
//       static quatref::vec::contract_spec contract();  // optional: the inputs it promises to handle
//   };
//   auto s = quatref::vec::make_static_subject<my_adapter>();
//
// An operation the adapter leaves out is reported as "not available", not as a
// failure. An operation that refuses its input reports it by throwing any
// std::exception: that is what `invalid` tests require.
#pragma once

#include "catalogue.hpp"

#include <array>
#include <optional>
#include <type_traits>
#include <utility>
#include <memory>
#include <stdexcept>
#include <string>

namespace quatref::vec {

// quat_d, vec3_d, mat3_d, axis_angle_d: the canonical value types (operation_table.hpp).

struct call_result {
    /// ok: answered; error: refused the input (what `invalid` tests want);
    /// unsupported: the subject lacks the operation; broken: the subject
    /// crashed, hung or answered garbage (always a failure).
    enum class status { ok, error, unsupported, broken };
    status st = status::ok;
    values outputs;       ///< for ok: one vector per output of the operation
    std::string message;  ///< for error: what the subject said
};

/// An implementation under test. Inputs and outputs in canonical order
/// (quaternions scalar-first), whatever the subject's storage convention.
class subject {
public:
    virtual ~subject() = default;
    virtual std::string name() const = 0;
    virtual std::string version() const = 0;
    virtual convention_spec convention() const = 0;
    /// The inputs it promises to handle (catalogue.hpp, contract_spec): by
    /// default any input, as quatref::fast.
    virtual contract_spec contract() const { return {}; }
    virtual call_result call(const std::string& op, const values& inputs) = 0;
};

namespace detail {
inline quat_d to_quat(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }
inline vec3_d to_vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }
inline mat3_d to_mat3(const std::vector<double>& v) {
    mat3_d m;
    for (int i = 0; i < 9; ++i) m.m[i / 3][i % 3] = v[static_cast<std::size_t>(i)];
    return m;
}
inline std::vector<double> flat(const quat_d& q) { return {q.w, q.x, q.y, q.z}; }
inline std::vector<double> flat(const vec3_d& v) { return {v.x, v.y, v.z}; }
inline std::vector<double> flat(const mat3_d& m) {
    std::vector<double> r;
    for (const auto& row : m.m) r.insert(r.end(), row, row + 3);
    return r;
}
inline values outs(const quat_d& q) { return {flat(q)}; }
inline values outs(const vec3_d& v) { return {flat(v)}; }
inline values outs(const mat3_d& m) { return {flat(m)}; }
inline values outs(double s) { return {{s}}; }
inline values outs(const axis_angle_d& a) { return {flat(a.axis), {a.angle}}; }

template <class T>
T from_values(const std::vector<double>& v) {
    if constexpr (std::is_same_v<T, quat_d>) return to_quat(v);
    else if constexpr (std::is_same_v<T, vec3_d>) return to_vec3(v);
    else if constexpr (std::is_same_v<T, mat3_d>) return to_mat3(v);
    else return v[0];
}
/// Calls f with the inputs converted to T...: its answer, or unsupported
/// when f has none (the adapter lacks the operation).
template <class... T, class F, std::size_t... I>
call_result invoke_with(const values& in, const F& f, std::index_sequence<I...>) {
    std::optional<values> r = f(from_values<T>(in[I])...);
    if (!r) return {call_result::status::unsupported, {}, {}};
    return {call_result::status::ok, std::move(*r), {}};
}
template <class... T, class F>
call_result invoke_with(const values& in, const F& f) {
    return invoke_with<T...>(in, f, std::index_sequence_for<T...>{});
}
}  // namespace detail

/// The subject of a static adapter A (see the top of this file).
template <class A>
class static_subject final : public subject {
public:
    std::string name() const override { return A::name; }
    std::string version() const override { return A::version(); }
    convention_spec convention() const override { return A::convention(); }
    contract_spec contract() const override {
        if constexpr (requires { A::contract(); }) return A::contract();
        else return {};
    }

    call_result call(const std::string& op, const values& in) override {
        using namespace detail;
        try {
            // One line per row of the operation table: a static function of the
            // row's name taking its input types, if the adapter has one.
#define QUATREF_ROW(NAME, FAMILY, IN_TYPES, ...)                                                \
    if (op == #NAME)                                                                            \
        return invoke_with<QUATREF_PARENS_OFF IN_TYPES>(in, [](const auto&... a) {              \
            if constexpr (requires { A::NAME(a...); }) return std::optional<values>{outs(A::NAME(a...))}; \
            else return std::optional<values>{};                                                \
        });
            QUATREF_OPERATIONS(QUATREF_ROW)
#undef QUATREF_ROW
            // The 24 Euler sequences: one function each way, given the
            // sequence's name ("intrinsic_zyx"; CONVENTIONS.md section 13).
            if (const std::string seq = euler_sequence_of(op); !seq.empty()) {
                if (op.rfind("from_", 0) == 0) {
                    if constexpr (requires { A::from_euler(seq, to_vec3(in[0])); })
                        return {call_result::status::ok, outs(A::from_euler(seq, to_vec3(in[0]))), {}};
                } else if (op.rfind("matrix_", 0) == 0) {
                    if constexpr (requires { A::matrix_to_euler(seq, to_mat3(in[0])); })
                        return {call_result::status::ok, outs(A::matrix_to_euler(seq, to_mat3(in[0]))), {}};
                } else if constexpr (requires { A::to_euler(seq, to_quat(in[0])); }) {
                    return {call_result::status::ok, outs(A::to_euler(seq, to_quat(in[0]))), {}};
                }
                return {call_result::status::unsupported, {}, {}};
            }
        } catch (const std::exception& e) {
            return {call_result::status::error, {}, e.what()};
        }
        return {call_result::status::unsupported, {}, "unknown operation " + op};
    }
};

template <class A>
std::unique_ptr<subject> make_static_subject() {
    return std::make_unique<static_subject<A>>();
}

/// The built-in subjects: "reference-double" (the reference instantiated at
/// double) and "naive" (textbook formulas). Throws std::invalid_argument for
/// an unknown name.
std::unique_ptr<subject> make_builtin_subject(const std::string& name);
std::vector<std::string> builtin_subject_names();

}  // namespace quatref::vec

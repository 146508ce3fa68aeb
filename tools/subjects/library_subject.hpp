// quatref subjects — the subject of a third-party library's static adapter,
// for libraries that have only some of the 24 Euler sequences.
//
// The static adapter interface (vectors/include/quatref/vectors/subject.hpp) has one function
// each way for all 24 sequences:
//
//     static vec3_d to_euler(const std::string& sequence, const quat_d& q);
//     static quat_d from_euler(const std::string& sequence, const vec3_d& angles);
//
// An adapter whose library offers only some sequences (Eigen's eulerAngles
// has the 12 intrinsic ones, tf2 two, glm one) also declares which, each way:
//
//     static bool supports_to_euler(const std::string& sequence);
//     static bool supports_from_euler(const std::string& sequence);
//
// and is made with make_library_subject<A>() instead of make_static_subject<A>():
// a sequence the predicate rejects is then answered status `unsupported`
// ("n/a" in the check and the audit), never called. Why a predicate and not an
// exception thrown from to_euler: static_subject reports every exception as
// the library *refusing the input* (status error, what `invalid` tests
// require), so a thrown "unsupported" would count as a refusal of every valid
// input; and the predicate lets the audit's fingerprint list a library's
// sequences without calling it. (vectors/include/quatref/vectors/subject.hpp's dispatch is left
// as it is; this wrapper sits in front of it.)
//
// Test: tests/adapters_test.cpp, LibrarySubject.*.
#pragma once

#include <quatref/vectors/subject.hpp>

#include <memory>
#include <string>

namespace quatref::vec {

/// A sequence's name taken apart, for adapters: "extrinsic_zyx" is
/// {false, 2, 1, 0} (axes x = 0, y = 1, z = 2, in the order written).
struct euler_axes {
    bool intrinsic;
    int i, j, k;
};
inline euler_axes parse_euler_axes(const std::string& seq) {
    const std::size_t u = seq.find('_');
    const std::string ax = seq.substr(u + 1);
    return {seq.compare(0, u, "intrinsic") == 0, ax[0] - 'x', ax[1] - 'x', ax[2] - 'x'};
}

template <class A>
class library_subject final : public subject {
public:
    std::string name() const override { return s_.name(); }
    std::string version() const override { return s_.version(); }
    convention_spec convention() const override { return s_.convention(); }
    call_result call(const std::string& op, const values& in) override {
        if (const std::string seq = euler_sequence_of(op); !seq.empty()) {
            const bool from = op.rfind("from_", 0) == 0;
            if constexpr (requires { A::supports_from_euler(seq); })
                if (from && !A::supports_from_euler(seq)) return {call_result::status::unsupported, {}, {}};
            if constexpr (requires { A::supports_to_euler(seq); })
                if (!from && !A::supports_to_euler(seq)) return {call_result::status::unsupported, {}, {}};
        }
        return s_.call(op, in);
    }

private:
    static_subject<A> s_;
};

template <class A>
std::unique_ptr<subject> make_library_subject() {
    return std::make_unique<library_subject<A>>();
}

}  // namespace quatref::vec

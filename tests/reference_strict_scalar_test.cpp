// The whole reference compiles with strict_mpfr, a scalar that cannot be
// constructed from double, float or long double and does not mix with them
// in arithmetic: so no constant in the reference passes through double
// precision. Each operation is also run with strict_mpfr and with plain
// mpfr_real on the same inputs: strict_real forwards to the same MPFR
// numbers, so the results must be bitwise identical — a constant that went
// through double would not compile, and one built differently would differ.
#include <quatref/reference.hpp>
#include <quatref/reference/random.hpp>
#include <quatref/reference/strict_scalar.hpp>

#include "test_seed.hpp"

#include <gtest/gtest.h>

#include <type_traits>

namespace {

using namespace quatref::ref;
using S = strict_mpfr;
using M = mpfr_real;

static_assert(!std::is_constructible_v<S, double>);
static_assert(!std::is_constructible_v<S, float>);
static_assert(!std::is_constructible_v<S, long double>);
static_assert(!std::is_convertible_v<double, S>);
static_assert(!std::is_convertible_v<double, exact_rational>);
static_assert(std::is_convertible_v<int, S>);  // integers are exact
template <class T>
concept mixes_with_double = requires(T a) { a * 0.5; };
static_assert(!mixes_with_double<S>);
static_assert(mixes_with_double<M>);  // (which is why the plain type proves nothing)

/// Results of every operation as a flat list, in the scalar type T.
template <class T>
std::vector<T> every_operation(std::uint64_t seed) {
    splitmix64 g(seed);
    const quat<T> a = random_quat<T>(g), b = random_quat<T>(g);
    const vec3<T> v = random_vec3<T>(g), w = random_vec3<T>(g);
    const T s = uniform_signed<T>(g);
    const quat<T> q = normalize(a), p = normalize(b);
    mat3<T> Mx = active_matrix(q);
    for (auto& r : Mx.m)
        for (auto& e : r) e += uniform_signed<T>(g) / T(1024);
    std::vector<T> out;
    auto put = [&out](const auto& x) {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<X, quat<T>>) out.insert(out.end(), {x.w, x.x, x.y, x.z});
        else if constexpr (std::is_same_v<X, vec3<T>>) out.insert(out.end(), {x.x, x.y, x.z});
        else if constexpr (std::is_same_v<X, mat3<T>>) {
            for (const auto& r : x.m) out.insert(out.end(), r.begin(), r.end());
        } else if constexpr (std::is_same_v<X, mat4<T>>) {
            for (const auto& r : x.m) out.insert(out.end(), r.begin(), r.end());
        } else out.push_back(x);
    };
    put(add(a, b)), put(subtract(a, b)), put(scale(s, a)), put(hamilton(a, b)), put(shuster(a, b));
    put(conjugate(a)), put(inverse(a)), put(norm(a)), put(squared_norm(a)), put(q), put(canonical(a));
    const axis_angle<T> aa = to_axis_angle(a);
    put(aa.axis), put(aa.angle), put(from_axis_angle(v, s)), put(compose(q, p));
    put(rodrigues_compose(s, normalize(quat<T>::pure(v)).vec(), T(2) * s, normalize(quat<T>::pure(w)).vec()));
    put(rotate(a, v)), put(sandwich(a, v)), put(rotate_passive(a, v));
    put(active_matrix(a)), put(passive_matrix(a));
    put(shepperd_active(Mx).q), put(shepperd_passive(Mx).q), put(nearest_rotation(Mx));
    put(quaternion_from_active_matrix(Mx)), put(quaternion_from_passive_matrix(Mx)), put(davenport_quaternion(Mx));
    put(error_quaternion(product_rule::shuster, a, b)), put(error_quaternion(product_rule::hamilton, a, b)), put(omega_matrix(w)), put(xi_matrix(a));
    put(derivative_eq24(a, w)), put(derivative_eq25(a, w)), put(transition_matrix(w, s)), put(propagate(a, w, s));
    put(exp(a)), put(log(a)), put(from_rotation_vector(v)), put(to_rotation_vector(a));
    put(angle_between(a, b)), put(power(q, s)), put(slerp(q, p, s)), put(pi<T>());
    for (const euler_sequence& e : all_euler_sequences()) {
        const vec3<T> angles = to_euler(e, a);
        put(angles), put(from_euler(e, angles)), put(active_matrix_from_euler(e, v)), put(euler_from_active_matrix(e, Mx));
        put(euler_from_matrix_entries(e, active_matrix(q))), put(T(at_gimbal_lock(e, a) ? 1 : 0));
    }
    put(to_rodrigues(a)), put(from_rodrigues(v)), put(compose_rodrigues(v, w)), put(rodrigues_rate(v, w));
    put(to_mrp(a)), put(from_mrp(v)), put(mrp_shadow(v)), put(mrp_rate(v, w));
    for (const convention c : {hamilton_convention, jpl_convention}) {
        put(product(c.product, a, b)), put(matrix(c.sense, a)), put(rotate(c.sense, a, v));
        put(quaternion_from_matrix(c.sense, Mx)), put(compose(c, q, p));
    }
    return out;
}

TEST(StrictScalar, WholeReferenceGivesBitwiseTheSameResultsAsPlainMpfr) {
    const std::uint64_t seed = quatref::test::test_seed();
    for (std::uint64_t k = 0; k < 20; ++k) {
        const std::vector<S> strict = every_operation<S>(seed + k);
        const std::vector<M> plain = every_operation<M>(seed + k);
        ASSERT_EQ(strict.size(), plain.size());
        for (std::size_t i = 0; i < plain.size(); ++i)
            ASSERT_EQ(strict[i].base(), plain[i]) << "result #" << i << " of case " << k;
    }
}

TEST(StrictScalar, PiComesFromBoostConstantsAtFullPrecision) {
    // pi<S>() is built from Boost's decimal string, not from a double: it agrees
    // with MPFR's own pi (mpfr_const_pi, correctly rounded) to the last bit.
    M mpfr_pi;
    mpfr_const_pi(mpfr_pi.backend().data(), MPFR_RNDN);
    EXPECT_EQ(pi<S>().base(), mpfr_pi);
    EXPECT_NE(pi<S>().base(), M(3.141592653589793));  // what a double literal would have given
}

TEST(StrictScalar, ExactRationalSqrtIsExactOrRefuses) {
    EXPECT_EQ(sqrt(exact_rational("49/64")), exact_rational("7/8"));
    EXPECT_THROW(sqrt(exact_rational(2)), std::domain_error);
    EXPECT_THROW(sqrt(exact_rational(-4)), std::domain_error);
}

}  // namespace

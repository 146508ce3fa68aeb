// quatref reference — deterministic random inputs. SplitMix64 (Steele, Lea &
// Flood 2014; the generator of java.util.SplittableRandom) with our own
// integer-to-number mapping, so that a seed gives the same inputs on every
// compiler and library (the <random> distributions are implementation-defined).
#pragma once

#include "algebra.hpp"
#include "splitmix64.hpp"

#include <cstdint>

namespace quatref::ref {

/// Exact conversion of a 64-bit unsigned integer to T, in 32-bit halves so
/// that T needs only an int constructor.
template <class T>
T from_u64(std::uint64_t u) {
    const T hi = T(static_cast<int>(u >> 40)), mid = T(static_cast<int>((u >> 16) & 0xFFFFFF)),
            lo = T(static_cast<int>(u & 0xFFFF));
    return (hi * T(1 << 24) + mid) * T(1 << 16) + lo;
}

/// Uniform in [-1, 1) with `words` x 64 random bits: a dyadic rational, so it
/// is exact in every binary backend with at least 64*words bits.
template <class T>
T uniform_signed(splitmix64& g, int words = 3) {
    const T two64 = from_u64<T>(UINT64_MAX) + T(1);
    T x(0), scale(1);
    for (int i = 0; i < words; ++i) {
        scale /= two64;
        x += from_u64<T>(g.next()) * scale;
    }
    return T(2) * x - T(1);
}

template <class T>
vec3<T> random_vec3(splitmix64& g, int words = 3) {
    const T a = uniform_signed<T>(g, words), b = uniform_signed<T>(g, words), c = uniform_signed<T>(g, words);
    return {a, b, c};
}

/// A quaternion with components uniform in [-1, 1) (not unit).
template <class T>
quat<T> random_quat(splitmix64& g, int words = 3) {
    const T a = uniform_signed<T>(g, words), b = uniform_signed<T>(g, words), c = uniform_signed<T>(g, words),
            d = uniform_signed<T>(g, words);
    return {a, b, c, d};
}

/// A uniform random integer in [-n, n], as T.
template <class T>
T random_small_int(splitmix64& g, int n) {
    return T(static_cast<int>(g.below(2 * static_cast<std::uint64_t>(n) + 1)) - n);
}

/// A unit quaternion with rational components: p (.) p / |p|^2 for a random
/// non-zero integer quaternion p with components in [-n, n] (|p (.) p| = |p|^2).
/// Exact in exact_rational; its matrix is then exactly orthogonal.
template <class T>
quat<T> random_rational_unit(splitmix64& g, int n) {
    quat<T> p;
    do p = {random_small_int<T>(g, n), random_small_int<T>(g, n), random_small_int<T>(g, n), random_small_int<T>(g, n)};
    while (p.w == T(0) && p.x == T(0) && p.y == T(0) && p.z == T(0));
    return scale(T(1) / squared_norm(p), hamilton(p, p));
}

}  // namespace quatref::ref

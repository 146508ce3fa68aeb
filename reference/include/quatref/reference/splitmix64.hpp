// quatref reference — SplitMix64 (Steele, Lea & Flood 2014; the generator of
// java.util.SplittableRandom): the project's one source of pseudo-random bits,
// for the reference's inputs, the vectors' cases, the audit's samples and the
// tests (tests/support/splitmix64.hpp). Dependency-free, so that anything may
// include it. (impl/ shares no code with reference/, so its benchmarks keep
// their own copy: impl/bench/splitmix64.hpp.) Each user maps the integers to
// numbers itself; the <random> distributions are implementation-defined.
#pragma once

#include <cstdint>

namespace quatref::ref {

/// Advances state and returns the next 64 random bits.
constexpr std::uint64_t splitmix64_next(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

class splitmix64 {
public:
    explicit splitmix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() { return splitmix64_next(state_); }
    /// Uniform integer in [0, n), n > 0, by rejection (no modulo bias).
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
        std::uint64_t r;
        do r = next();
        while (r >= limit);
        return r % n;
    }
    std::uint64_t state() const { return state_; }

private:
    std::uint64_t state_;
};

/// The published first outputs for seed 1234567 (the reference implementation
/// of SplittableRandom): a check that this is SplitMix64.
static_assert([] {
    std::uint64_t s = 1234567;
    return splitmix64_next(s) == 6457827717110365317ull && splitmix64_next(s) == 3203168211198807973ull;
}());

}  // namespace quatref::ref

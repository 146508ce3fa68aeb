// The benchmarks' inputs: SplitMix64 (Steele, Lea & Flood 2014), uniform in
// [-1, 1) on a 2^-52 grid. The same generator as quatref/reference/
// splitmix64.hpp, written out again because impl/ shares no code with
// reference/ (tests: impl.independent_of_reference); the benchmarks are its
// only users in impl/.
#pragma once

#include <cstdint>

namespace quatref::bench {

struct signed_unit_source {
    std::uint64_t s = 0x9E3779B97F4A7C15ull;
    double operator()() {
        std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1p-52 - 1.0;
    }
};

}  // namespace quatref::bench

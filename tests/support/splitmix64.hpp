// The tests' random source: SplitMix64 (Steele, Lea & Flood 2014), seeded by
// test_seed(). Test files derive their own samplers from it (adding the
// distributions they need), so that the generator itself is written once.
#pragma once

#include <cstdint>

namespace quatref::test {

struct splitmix64_core {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
};

}  // namespace quatref::test

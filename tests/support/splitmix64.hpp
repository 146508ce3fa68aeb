// The tests' random source: the project's one SplitMix64
// (quatref/reference/splitmix64.hpp), seeded by test_seed(). Test files derive
// their own samplers from splitmix64_core (adding the distributions they
// need), so that the generator itself is written once.
#pragma once

#include <quatref/reference/splitmix64.hpp>

#include <cstdint>

namespace quatref::test {

struct splitmix64_core {
    std::uint64_t s;
    std::uint64_t next() { return quatref::ref::splitmix64_next(s); }
};

}  // namespace quatref::test

// Seeds for randomized tests. Every randomized test calls test_seed(), which
// prints the seed it uses and records it in the GoogleTest XML; to replay a
// failure, run the test with QUATREF_SEED=<that value>. Without QUATREF_SEED
// the seed is a fixed default (so CI is deterministic); QUATREF_SEED=random
// draws a fresh one from std::random_device (and prints it).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <random>
#include <string>

namespace quatref::test {

inline std::uint64_t test_seed(std::uint64_t default_seed = 0x5EED'2026'12'13ull) {
    std::uint64_t seed = default_seed;
    if (const char* env = std::getenv("QUATREF_SEED"); env && *env) {
        if (std::string(env) == "random") {
            std::random_device rd;
            seed = (std::uint64_t(rd()) << 32) ^ rd();
        } else {
            seed = std::strtoull(env, nullptr, 0);
        }
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(seed));
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::printf("[ seed     ] %s.%s: QUATREF_SEED=%s\n", info ? info->test_suite_name() : "?",
                info ? info->name() : "?", buf);
    ::testing::Test::RecordProperty("quatref_seed", buf);
    return seed;
}

}  // namespace quatref::test

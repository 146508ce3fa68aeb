// quatref::fast as a user who builds for x86-64-v3 gets it: the inline
// single calls compiled with -march=x86-64-v3 and the compiler's default
// floating-point contraction (gcc fuses a*b + c into FMAs, which the Gappa
// proofs, written for unfused code, do not cover; impl/README.md). The
// golden vectors still bound every operation: this build must pass every
// level-1 test, as the baseline build does (vectors.fast_passes_level1).
// Runs only on a CPU with AVX2 and FMA (the ctest wrapper skips otherwise).
#include <quatref/vectors/check.hpp>
#include "fast_adapter.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

TEST(FastBuiltForX86_64_v3, PassesEveryLevel1Test) {
#if defined(__FMA__)
    std::printf("[ build    ] -march=x86-64-v3, FMA available to the contraction\n");
#endif
    auto s = quatref::vec::make_static_subject<quatref::vec::fast_subject::fast_adapter>();
    const auto r = quatref::vec::run_check(
        *s, quatref::vec::vector_files(std::filesystem::path(QUATREF_SOURCE_DIR) / "vectors"));
    EXPECT_GT(r.run(), 7000);  // every group of fast's convention was read (7344 at this writing)
    EXPECT_EQ(r.failed(), 0);
    for (std::size_t i = 0; i < r.failures.size() && i < 10; ++i) ADD_FAILURE() << r.failures[i].what;
}

}  // namespace

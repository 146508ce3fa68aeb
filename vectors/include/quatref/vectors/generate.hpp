// quatref vectors — `quatref gen`: builds the cases, evaluates and certifies
// them, and writes one JSON file per operation family (vectors/README.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "catalogue.hpp"

namespace quatref::vec {

inline constexpr const char* generator_version = "0.1.0";
inline constexpr int format_version = 1;

struct gen_options {
    int level = 1;                       ///< 1: the committed set; 2: bulk
    std::uint64_t seed = 0x9E3779B97F4A7C15ull;
    long count = 0;                      ///< random cases per operation and convention (0: the level's default)
    int shard_index = 0, shard_count = 1;  ///< keep the cases whose index % count == index
    std::string commit = "unknown";      ///< the generator's commit, recorded in the provenance
    std::filesystem::path out_dir;
    std::vector<std::string> families;   ///< empty: all
    /// Also the binary32 groups (vectors/README.md, "binary32"): -1 the level's
    /// default (level 1 yes, level 2 no), 0 no, 1 yes, 2 binary32 only.
    int binary32 = -1;
    /// When set: only this convention's groups, each with `count` random cases
    /// (the level-2 audit of one library).
    std::optional<convention_spec> only;
    /// The curated and structured cases too (false: the random ones only; the
    /// level-2 audit's later shards, which differ from the first by their seed).
    bool curated = true;
    std::function<void(long done, long total)> progress;  ///< called as cases are evaluated
};

struct family_summary {
    std::string family;
    long tests = 0;
    long uncertified = 0;  ///< cases left out because certification failed
    std::map<std::string, long> uncertified_reasons;
    std::filesystem::path file;
};

/// Writes <out_dir>/<family>.json for each family, atomically.
std::vector<family_summary> generate(const gen_options& opt);

/// Writes one vector file of the given cases (any operations and conventions:
/// one group per operation and convention, in first-seen order), each
/// evaluated and certified as by `generate`, atomically. Returns each case's
/// test id, "" for a case left out (not certified, or too ill-conditioned).
/// For the audit's findings: a minimal input becomes a test the checker runs.
struct test_case;
std::vector<std::string> write_case_file(const std::filesystem::path& file, const std::string& family,
                                         const std::vector<test_case>& cases, const std::string& provenance_note);

/// The families, in catalogue order.
std::vector<std::string> families();

}  // namespace quatref::vec

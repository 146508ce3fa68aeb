// quatref audit — one library, audited: its conventions probed
// (fingerprint.hpp), the vectors of that convention checked, the laws run,
// its known findings reproduced, all gathered into the JSON report of
// REPORT-FORMAT.md.
#pragma once

#include "fingerprint.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace quatref::audit {

using json = nlohmann::ordered_json;

/// A library the audit knows how to reach.
struct library {
    std::string name;              ///< "eigen", "scipy", ...
    std::string kind;              ///< "in-process" (a built-in subject) or "protocol"
    std::string command;           ///< protocol: the command line
    vec::convention_spec declared; ///< what its adapter declares (compared with the probe)
    std::string unavailable;       ///< non-empty: why it cannot run here
};

/// The libraries: quatref::fast first (the yardstick: its proven bounds go
/// into the summary), then every third-party in-process subject built into
/// this tool and the protocol adapters of tools/adapters/ under `source_dir`,
/// each with `unavailable` set when its runtime is missing.
std::vector<library> known_libraries(const std::filesystem::path& source_dir);

struct audit_options {
    std::filesystem::path vectors;       ///< vector files (folder or file)
    std::filesystem::path findings_dir;  ///< tools/audit/findings
    std::filesystem::path work_dir;      ///< scratch (the findings' vector files)
    int props_level = 1;
    bool shrink = false;                 ///< shrink the failures of each operation (shrink.hpp)
    /// Level 2: instead of `vectors`, stream this many random cases per
    /// operation in the library's probed convention (level-2 vectors made and
    /// checked shard by shard, one shard on disk at a time); 0: level 1.
    long level2_count = 0;
    std::uint64_t level2_seed = 2;
    long shard_cases = 40000;            ///< cases per shard (all operations together)
    double timeout = 10;
};

/// A library started and probed: `canonical` is the subject in the probed
/// storage order, `raw` (protocol only) the unreordered wire it was probed on.
struct opened_library {
    std::unique_ptr<vec::subject> canonical, raw;
    fingerprint fp;
};
/// Throws std::runtime_error when a protocol library cannot be started.
opened_library open_library(const library& lib, double timeout);

/// The report's LIBRARY objects, in the order of `libs`. At level 2 the
/// libraries of one probed convention are checked on the same shards, each
/// made once. Throws std::runtime_error (its message starting with the
/// library's name) when a library cannot be started or breaks the protocol,
/// vec::vector_file_error for a malformed vector file.
std::vector<json> audit_libraries(const std::vector<library>& libs, const audit_options& o);
/// One library: audit_libraries({lib}, o).
json audit_library(const library& lib, const audit_options& o);

/// The report's summary rows for the given LIBRARY objects.
json summary_rows(const json& libraries);

/// A finding of tools/audit/findings/<library>.json, reproduced: the test it
/// becomes, and what the library answered.
struct finding_check {
    std::string id;
    bool confirmed = false;
    std::string observed, expected, error;
};
/// Reproduces every finding of `lib` (none when it has no findings file) on
/// `s`, in convention `c`. Throws std::runtime_error for a malformed file.
std::vector<finding_check> reproduce_findings(vec::subject& s, const vec::convention_spec& c, const std::string& lib,
                                              const audit_options& o, json* findings_out = nullptr);

}  // namespace quatref::audit

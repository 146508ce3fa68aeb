// quatref vectors — MANIFEST.sha256, the list of a vector folder's files with
// their SHA-256 (the format of `sha256sum`: 64 lowercase hex digits, two
// spaces, the file name). A folder that has one is checked against it before a
// single test is read: a file that differs, is missing, or is not listed is
// refused (vector_file_error), so that a corrupted or hand-edited copy of the
// golden vectors cannot pass a gate.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace quatref::vec {

/// SHA-256 (FIPS 180-4) of `bytes`, as 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

/// When `dir` has a MANIFEST.sha256: every file of `files` (paths in `dir`)
/// must be listed with its SHA-256, and every *.json file it lists must exist.
/// Throws vector_file_error naming the file (and the manifest's line for a
/// malformed line). No manifest: nothing is checked.
void verify_manifest(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& files);

}  // namespace quatref::vec

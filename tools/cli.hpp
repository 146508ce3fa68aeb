// quatref command line — the subcommands. Each returns the process exit
// status: 0 success, 1 a check or conformance failure, 2 a usage or input
// error; a usage error is reported by throwing usage_error.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace quatref::cli {

struct usage_error : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// Reads option i's value (argv[i + 1]), advancing i; usage_error if missing.
const char* option_value(int argc, char** argv, int& i);
std::uint64_t parse_u64(const std::string& option, const std::string& text);
long parse_long(const std::string& option, const std::string& text);

int cmd_selftest(int argc, char** argv);
int cmd_gen(int argc, char** argv);
int cmd_check(int argc, char** argv);
int cmd_gate(int argc, char** argv);

}  // namespace quatref::cli

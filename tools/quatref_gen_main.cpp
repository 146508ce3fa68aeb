// quatref-gen — `quatref gen` alone: the vector generator (cmd_gen.cpp) without
// the rest of the tool (the subjects, the laws, the audit), so that CI can
// build it cheaply at -O0 with both compilers and check that it writes the
// committed vectors byte for byte (tests/vectors_drift_test.sh). The same
// options and exit statuses as `quatref gen`.
#include "cli.hpp"

#include <cstdio>
#include <cstring>
#include <exception>

int main(int argc, char** argv) {
    if (argc < 2 || std::strcmp(argv[1], "gen") != 0) {
        std::fputs("usage: quatref-gen gen [the options of quatref gen: quatref gen --help]\n", stderr);
        return 2;
    }
    try {
        return quatref::cli::cmd_gen(argc - 2, argv + 2);
    } catch (const quatref::cli::usage_error& e) {
        std::fprintf(stderr, "quatref-gen gen: %s (quatref gen --help)\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "quatref-gen gen: error: %s\n", e.what());
        return 2;
    }
}

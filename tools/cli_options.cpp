// quatref command line — the option parsers every subcommand shares (cli.hpp).
#include "cli.hpp"

#include <exception>
#include <string>

namespace quatref::cli {

const char* option_value(int argc, char** argv, int& i) {
    if (i + 1 >= argc) throw usage_error(std::string(argv[i]) + " needs a value");
    return argv[++i];
}

std::uint64_t parse_u64(const std::string& option, const std::string& text) {
    std::size_t pos = 0;
    unsigned long long v = 0;
    try {
        v = std::stoull(text, &pos, 0);
    } catch (const std::exception&) {
        pos = 0;
    }
    if (pos == 0 || pos != text.size()) throw usage_error(option + ": '" + text + "' is not a number");
    return v;
}

long parse_long(const std::string& option, const std::string& text) {
    std::size_t pos = 0;
    long v = 0;
    try {
        v = std::stol(text, &pos, 10);
    } catch (const std::exception&) {
        pos = 0;
    }
    if (pos == 0 || pos != text.size()) throw usage_error(option + ": '" + text + "' is not a number");
    return v;
}

}  // namespace quatref::cli

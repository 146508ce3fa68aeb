// quatref vectors — a subject in another process, speaking the line-based
// text protocol of tools/PROTOCOL.md over its stdin and stdout.
#pragma once

#include "subject.hpp"

#include <memory>
#include <string>

namespace quatref::vec {

struct exec_options {
    std::string command;          ///< run with /bin/sh -c
    convention_spec convention;   ///< the subject's convention (--convention)
    double timeout_seconds = 10;  ///< per request; a slower answer is a hang
    int max_restarts = 20;        ///< after that many restarts the subject is given up
};

/// Starts the subject and performs the handshake; throws std::runtime_error
/// if it cannot be started or does not greet correctly.
std::unique_ptr<subject> make_exec_subject(const exec_options& opt);

/// Parses a convention given as words in any order, separated by ',' '/' or
/// spaces: hamilton|shuster, active|passive, scalar_first|scalar_last
/// (missing words keep the defaults). Throws std::invalid_argument.
convention_spec parse_convention(const std::string& spec);

}  // namespace quatref::vec

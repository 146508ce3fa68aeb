// quatref vectors — a subject in another process, speaking the line-based
// text protocol of tools/PROTOCOL.md over its stdin and stdout.
#pragma once

#include "catalogue.hpp"
#include "subject.hpp"

#include <memory>
#include <string>

namespace quatref::vec {

struct exec_options {
    std::string command;          ///< run with /bin/sh -c
    convention_spec convention;   ///< the subject's convention (--convention)
    /// Whether `convention` was stated (--convention). A subject may declare
    /// its convention in its greeting (a word convention=SPEC, PROTOCOL.md):
    /// then the two must agree (else the start fails naming both), and an
    /// unstated `convention` takes the greeting's.
    bool convention_stated = false;
    /// Quaternions passed on unreordered and the greeting's convention not
    /// adopted: the raw wire, on which the storage order is probed.
    bool raw_wire = false;
    double timeout_seconds = 10;  ///< per request; a slower answer is a hang
    int max_restarts = 20;        ///< after that many restarts the subject is given up
};

/// Starts the subject and performs the handshake; throws std::runtime_error
/// if it cannot be started or does not greet correctly.
std::unique_ptr<subject> make_exec_subject(const exec_options& opt);

/// An answer line of the protocol read as a result: "ok" and exactly the
/// operation's number of hex floats (quaternions reordered from `storage` to
/// scalar-first), "error MESSAGE", "unsupported"; anything else is `broken`
/// with a message that says why ("garbage answer: ..."). A NaN or infinity in
/// an ok answer is an answer (the vectors judge it), not a protocol error.
call_result parse_answer(const operation_info& op, const std::string& storage, const std::string& line);
/// Takes a whole word KEY=VALUE (e.g. "contract=") out of a greeting's
/// version text and returns VALUE (empty when absent). A greeting may carry
/// "convention=SPEC" and "contract=SPEC" (tools/PROTOCOL.md).
std::string take_greeting_word(std::string& version, const std::string& key);
/// The greeting "hello NAME VERSION..." (false when the line is not one).
/// A word "convention=SPEC" among the version's words is the subject's
/// declared convention: it goes to `convention` (empty when absent) and is
/// left out of `version`.
bool parse_hello(const std::string& line, std::string& name, std::string& version, std::string& convention);

/// Parses a convention given as words in any order, separated by ',' '/' or
/// spaces: hamilton|shuster, active|passive, scalar_first|scalar_last
/// (missing words keep the defaults). Throws std::invalid_argument.
convention_spec parse_convention(const std::string& spec);

}  // namespace quatref::vec

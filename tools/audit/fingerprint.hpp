// quatref audit — a library's conventions found by probing (never from its
// documentation): a handful of exact questions whose answers differ between
// conventions, asked through the same subject interface the checker uses.
#pragma once

#include <quatref/vectors/subject.hpp>

#include <string>
#include <utility>
#include <vector>

namespace quatref::audit {

struct trait {
    std::string name;      ///< storage, product, rotation, matrix_layout, axis_angle_range, canonical_sign, non_unit
    std::string value;     ///< e.g. "hamilton"; "n/a" when the library lacks every operation that shows it
    std::string evidence;  ///< the question and the answer, in words and numbers
};

/// One Euler-angle operation of a library, probed (fingerprint_euler.cpp).
struct euler_function {
    std::string operation;   ///< "to_euler_intrinsic_zyx", "from_euler_extrinsic_xyz"
    std::string sequence;    ///< the sequence(s) it really computes, "none of the 24"
    bool consistent = true;  ///< the named sequence is among them
    std::string evidence;
    // to_euler only:
    std::pair<double, double> observed[3] = {}, ranges[3] = {};  ///< seen min/max; the usual interval holding it
    bool canonical_ranges = true;  ///< ranges within quatref's (CONVENTIONS.md section 13)
    std::string range_text;
    std::string lock_rule;         ///< "third angle 0", "first angle 0", "turn split ...", "WRONG rotation ...", "NaN or inf"
    std::string gimbal_lock;       ///< every lock probe and its answer
};

struct fingerprint {
    std::vector<trait> traits;
    /// What the audit checks the library against: the probed product, sense
    /// and storage (the declared one where a trait is n/a: no vector of that
    /// trait applies to the library then).
    vec::convention_spec convention;
    bool consistent = true;
    std::vector<std::string> problems;  ///< when not consistent: why, one line each
    /// The problems that are a convention axis probed other than declared
    /// ("storage: the answers look scalar_first; declared scalar_last"), which
    /// `quatref check` refuses to judge (exit 2); the rest are defects the
    /// vectors show.
    std::vector<std::string> contradictions;
    std::vector<euler_function> euler;   ///< the Euler operations the library answers
};

/// The Euler probes alone (called by probe()); a function computing another
/// sequence than the one it is mapped to appends to `problems`.
std::vector<euler_function> probe_euler(vec::subject& s, std::vector<std::string>& problems);

/// Probes a subject. `canonical` answers in the canonical order (w, x, y, z)
/// under its declared storage; `raw`, when not null, is the same library with
/// quaternions passed on unreordered (a protocol subject declared
/// scalar_first), which is what storage order is probed on. For an in-process
/// subject (raw null) the adapter does the reordering, and the probe checks
/// that its canonical identity is the identity.
fingerprint probe(vec::subject& canonical, vec::subject* raw, const vec::convention_spec& declared);

/// The storage order alone, probed on a raw subject: "scalar_first",
/// "scalar_last" or "unknown" (with the evidence).
trait probe_storage(vec::subject& raw);

}  // namespace quatref::audit

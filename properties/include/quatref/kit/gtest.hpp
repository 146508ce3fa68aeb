// quatref kit — gate your own quaternion code with GoogleTest.
//
//   #include <quatref/kit/gtest.hpp>
//   struct my_adapter { ... };           // the static adapter of subject.hpp (its top comment)
//   QUATREF_CONFORMANCE_TESTS(my_adapter)
//
// registers, before main() runs, in suites named after my_adapter::name:
//   <name>_vectors.<file>  one per golden-vector file: every group of the
//                          adapter's declared convention; fails with the first
//                          failures (test id, error against budget, inputs in
//                          hex); skipped when an operation of the file is
//                          missing from the adapter (the message says which,
//                          and what the others passed).
//   <name>_laws.<law>      one per law of the properties (prop::catalogue());
//                          fails with RapidCheck's minimal counterexample (hex)
//                          and the replay line; skipped when the law needs an
//                          operation the adapter lacks.
//
// Environment: QUATREF_VECTORS (a folder of vector files, or one file) instead
// of the default; QUATREF_LEVEL=2 for the nightly property counts, and
// QUATREF_PROPERTY_SEED to replay a failure (prop::options_from_environment).
// The default folder is compiled into the test through quatref::kit's
// QUATREF_KIT_VECTORS_DIR: the installed vectors, or the source tree's.
#pragma once

#include <quatref/properties/suite.hpp>

#include <quatref/vectors/subject.hpp>

#include <memory>
#include <string>

namespace quatref::kit {

using subject_factory = std::unique_ptr<vec::subject> (*)();

/// QUATREF_VECTORS if set and not empty, else `compiled_default` (may be empty).
std::string vectors_location(const char* compiled_default);

/// Registers the tests of the subject `make` returns (testing::RegisterTest);
/// `file`, `line` are where the macro stands. Returns how many were registered.
/// A missing vectors folder registers one failing test that says so, rather
/// than throwing before main.
int register_conformance_tests(subject_factory make, const char* compiled_default_vectors, const char* file,
                               int line);

}  // namespace quatref::kit

#ifndef QUATREF_KIT_VECTORS_DIR
#define QUATREF_KIT_VECTORS_DIR ""  // not linked through quatref::kit: QUATREF_VECTORS must say
#endif

#define QUATREF_KIT_CAT2(a, b) a##b
#define QUATREF_KIT_CAT(a, b) QUATREF_KIT_CAT2(a, b)

/// One line in a test file registers every conformance test of ADAPTER (no
/// semicolon needed; one more is an empty declaration, also fine).
#define QUATREF_CONFORMANCE_TESTS(ADAPTER)                                                                  \
    [[maybe_unused]] static const int QUATREF_KIT_CAT(quatref_kit_registered_, __LINE__) =                \
        ::quatref::kit::register_conformance_tests(&::quatref::vec::make_static_subject<ADAPTER>,          \
                                                   QUATREF_KIT_VECTORS_DIR, __FILE__, __LINE__);

// The user kit on quatref::fast, written as a user would write it
// (properties/example/README.md): the adapter and one macro line. fast
// passes every vector and every law; having every operation, it skips none.
#include <quatref/kit/gtest.hpp>

#include <fast_adapter.hpp>

QUATREF_CONFORMANCE_TESTS(quatref::vec::fast_subject::fast_adapter)

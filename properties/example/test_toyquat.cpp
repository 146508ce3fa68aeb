// toyquat's conformance tests: every golden vector and every law quatref has
// for the operations toyquat implements.
#include "toyquat_adapter.hpp"

QUATREF_CONFORMANCE_TESTS(toyquat_adapter)

# An example consumer of an installed quatref: a user library (toyquat) gated
# by quatref's conformance tests. Standalone:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<quatref prefix> && cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.25)
project(quatref_example CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(quatref 0.1 REQUIRED)
enable_testing()

# The library under test (header-only here; any target works).
add_library(toyquat INTERFACE)
target_include_directories(toyquat INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The one line that gates it: one CTest test per vector file and per law.
quatref_add_conformance_test(NAME toyquat_conformance SOURCES test_toyquat.cpp LIBS toyquat)
target_compile_options(toyquat_conformance PRIVATE -Wall -Wextra)

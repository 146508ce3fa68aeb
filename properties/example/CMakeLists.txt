# An example consumer of quatref: a user library (toyquat) gated by quatref's
# conformance tests. quatref comes from one of (QUATREF_CONSUME):
#   package      an installed quatref:  -DCMAKE_PREFIX_PATH=<quatref prefix>  (the default)
#   fetchcontent FetchContent from git: -DQUATREF_GIT_REPOSITORY=<url or path> -DQUATREF_GIT_TAG=<commit>
#   subdirectory a checkout:            -DQUATREF_SOURCE_DIR=<path>  (add_subdirectory)
# then: cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.25)
project(quatref_example CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(QUATREF_CONSUME package CACHE STRING "package, fetchcontent or subdirectory")
if(QUATREF_CONSUME STREQUAL "package")
  find_package(quatref 0.1 REQUIRED)
elseif(QUATREF_CONSUME STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(quatref GIT_REPOSITORY ${QUATREF_GIT_REPOSITORY} GIT_TAG ${QUATREF_GIT_TAG})
  FetchContent_MakeAvailable(quatref)  # its libraries, the kit and quatref_add_conformance_test()
elseif(QUATREF_CONSUME STREQUAL "subdirectory")
  add_subdirectory(${QUATREF_SOURCE_DIR} quatref EXCLUDE_FROM_ALL)
else()
  message(FATAL_ERROR "QUATREF_CONSUME must be package, fetchcontent or subdirectory, not '${QUATREF_CONSUME}'")
endif()
enable_testing()

# The library under test (header-only here; any target works).
add_library(toyquat INTERFACE)
target_include_directories(toyquat INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# The one line that gates it: one CTest test per vector file and per law.
quatref_add_conformance_test(NAME toyquat_conformance SOURCES test_toyquat.cpp LIBS toyquat)
target_compile_options(toyquat_conformance PRIVATE -Wall -Wextra)

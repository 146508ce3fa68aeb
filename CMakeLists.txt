cmake_minimum_required(VERSION 3.25)
project(quatref VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Built on its own, quatref sets its build type, ccache and tests up; as a
# subproject (add_subdirectory, FetchContent) it leaves those to the parent and
# builds its libraries, the kit and quatref_add_conformance_test() only.
if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
  endif()
  find_program(QUATREF_CCACHE ccache)
  if(QUATREF_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${QUATREF_CCACHE})
  endif()
endif()
option(QUATREF_BUILD_TOOLS "The quatref command line, its subjects, the audit and the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(QUATREF_BUILD_TESTS "quatref's own tests (needs QUATREF_BUILD_TOOLS)" ${PROJECT_IS_TOP_LEVEL})

option(QUATREF_WERROR "Treat warnings as errors" ON)

# QUATREF_SANITIZE=address,undefined builds everything with those sanitizers
# (CI runs the whole suite so: .ci/run). A UBSan report is fatal, not a warning.
set(QUATREF_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
if(QUATREF_SANITIZE)
  add_compile_options(-fsanitize=${QUATREF_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${QUATREF_SANITIZE})
  # g++ 12 with ASan warns "may be used uninitialized" inside libstdc++'s
  # <regex> (the instrumentation changes what it inlines); the warning is kept
  # by every other build, where it is not a false positive.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
add_library(quatref_warnings INTERFACE)
target_compile_options(quatref_warnings INTERFACE -Wall -Wextra $<$<BOOL:${QUATREF_WERROR}>:-Werror>)

# QUATREF_FUZZ=ON (clang): coverage instrumentation and ASan + UBSan for every
# target, and the libFuzzer harnesses of tools/fuzz (tools/fuzz/run).
option(QUATREF_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
if(QUATREF_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every library tools/bootstrap installs is optional for a build (without it a
# subject, a benchmark or a test is left out) but required in CI, where a
# library that CMake does not find would silently remove its checks: with
# QUATREF_REQUIRE_ALL_LIBRARIES (ON by default when the environment has
# CI=true, as .ci/run sets) the configure stops naming each one missing.
if("$ENV{CI}" STREQUAL "true")
  set(QUATREF_REQUIRE_ALL_LIBRARIES_DEFAULT ON)
else()
  set(QUATREF_REQUIRE_ALL_LIBRARIES_DEFAULT OFF)
endif()
option(QUATREF_REQUIRE_ALL_LIBRARIES "Fail the configure when a library that tools/bootstrap installs is not found"
  ${QUATREF_REQUIRE_ALL_LIBRARIES_DEFAULT})
# quatref_optional_library(<what it is for> <found>): records <what> as missing when <found> is false.
function(quatref_optional_library what found)
  if(NOT found)
    set_property(GLOBAL APPEND PROPERTY QUATREF_MISSING_LIBRARIES "${what}")
  endif()
endfunction()

include(GNUInstallDirs)
# quatref_library(): every library target below is made by it, alike.
include(${PROJECT_SOURCE_DIR}/properties/cmake/QuatrefLibrary.cmake)
add_subdirectory(reference)
add_subdirectory(impl)
add_subdirectory(vectors)
add_subdirectory(properties)
add_subdirectory(tools)

if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
endif()
if(QUATREF_BUILD_TESTS AND QUATREF_BUILD_TOOLS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()

get_property(QUATREF_MISSING_LIBRARIES GLOBAL PROPERTY QUATREF_MISSING_LIBRARIES)
if(QUATREF_MISSING_LIBRARIES)
  list(REMOVE_DUPLICATES QUATREF_MISSING_LIBRARIES)
  list(JOIN QUATREF_MISSING_LIBRARIES "; " QUATREF_MISSING_TEXT)
  if(PROJECT_IS_TOP_LEVEL AND QUATREF_REQUIRE_ALL_LIBRARIES)
    message(FATAL_ERROR "quatref: not found, though tools/bootstrap installs them (QUATREF_REQUIRE_ALL_LIBRARIES): "
      "${QUATREF_MISSING_TEXT}")
  endif()
  message(STATUS "quatref: built without ${QUATREF_MISSING_TEXT}")
endif()

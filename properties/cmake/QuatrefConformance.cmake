# quatref_add_conformance_test(NAME <name> SOURCES <file>... [LIBS <target>...])
#
# One executable of GoogleTest tests written with QUATREF_CONFORMANCE_TESTS
# (quatref/kit/gtest.hpp), linked with quatref::kit, gtest_main and LIBS (the
# library under test). CTest discovers one test per vector file and per law,
# labelled `conformance` (`ctest -L conformance`).
#
# Included by quatrefConfig.cmake for users and by properties/CMakeLists.txt
# for this source tree; in both, quatref::kit and GTest::gtest_main exist
# where the function is called (GTest is found by the config or by tests/).
include_guard(GLOBAL)
include(GoogleTest)

function(quatref_add_conformance_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "quatref_add_conformance_test: NAME and SOURCES are required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "quatref_add_conformance_test: unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT TARGET GTest::gtest_main)  # (quatref as a subproject: its GTest is in its own scope)
    find_package(GTest REQUIRED)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE quatref::kit GTest::gtest_main ${ARG_LIBS})
  # The vectors are read when a test runs, not when the tests are listed, so
  # discovery stays fast; a law at level 2 (QUATREF_LEVEL=2) may take minutes.
  gtest_discover_tests(${ARG_NAME} PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)
endfunction()

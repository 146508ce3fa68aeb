find_package(GTest REQUIRED)
include(GoogleTest)

# quatref_add_test(<name> LABELS <label>... SOURCES <file>...)
# One executable per call; its GoogleTest cases are discovered by CTest and
# labelled, so `ctest -L unit` (or property, vectors, ...) selects them.
function(quatref_add_test name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE GTest::gtest_main quatref_warnings ${ARG_LIBS})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()



quatref_add_test(reference_self_check_test LABELS unit reference
  SOURCES reference_self_check_test.cpp LIBS quatref::reference_verify)

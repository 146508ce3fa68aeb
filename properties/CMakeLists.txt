# quatref properties: laws over the whole input space (RapidCheck), run on the
# reference at high precision, on quatref::fast and on any subject.
find_package(rapidcheck REQUIRED)

add_library(quatref_properties STATIC
  src/inputs.cpp src/generators.cpp src/subject_ops.cpp src/suite.cpp
  src/run_subject.cpp src/run_reference_mpfr.cpp src/run_reference_bin.cpp)
add_library(quatref::properties ALIAS quatref_properties)
target_include_directories(quatref_properties PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quatref_properties PUBLIC quatref::vectors quatref::reference rapidcheck PRIVATE quatref_warnings)

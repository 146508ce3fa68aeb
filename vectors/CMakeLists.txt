find_package(nlohmann_json 3.10 REQUIRED)

# The golden-vector machinery: catalogue, numbers, generator and checker.
# -ffp-contract=off: the generator's few double computations must round the
# same with every compiler (no fused multiply-add contraction), so that the
# vectors are byte-identical on gcc and clang.
add_library(quatref_vectors STATIC
  src/catalogue.cpp src/numbers.cpp src/budgets.cpp
  src/cases.cpp src/cases_support.cpp src/cases_algebra.cpp src/cases_rotation.cpp src/cases_kinematics.cpp
  src/cases_euler.cpp src/cases_rodrigues.cpp
  src/euler_metric.cpp src/evaluate.cpp src/exact.cpp src/exact_facts.cpp src/generate.cpp src/check.cpp src/baseline.cpp src/manifest.cpp src/exec_subject.cpp src/expectations.cpp)
add_library(quatref::vectors ALIAS quatref_vectors)
# Its headers are included as <quatref/vectors/NAME.hpp>, in the tree and installed.
target_include_directories(quatref_vectors PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(quatref_vectors PRIVATE -ffp-contract=off)
target_link_libraries(quatref_vectors PUBLIC quatref::reference nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:quatref_warnings>)
set_target_properties(quatref_vectors PROPERTIES EXPORT_NAME vectors)
install(TARGETS quatref_vectors EXPORT quatrefTargets)
# What a user's adapter and the kit need (subject.hpp includes catalogue.hpp).
install(FILES include/quatref/vectors/subject.hpp include/quatref/vectors/catalogue.hpp include/quatref/vectors/check.hpp include/quatref/vectors/baseline.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quatref/vectors)


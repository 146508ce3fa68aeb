find_package(nlohmann_json 3.10 REQUIRED)

# The golden-vector machinery: catalogue, numbers, generator and checker.
# -ffp-contract=off: the generator's few double computations must round the
# same with every compiler (no fused multiply-add contraction), so that the
# vectors are byte-identical on gcc and clang.
quatref_library(vectors EXPORT
  SOURCES src/catalogue.cpp src/numbers.cpp src/budgets.cpp
    src/cases.cpp src/cases_support.cpp src/cases_algebra.cpp src/cases_rotation.cpp src/cases_kinematics.cpp
    src/cases_euler.cpp src/cases_rodrigues.cpp src/cases_two_vectors.cpp
    src/euler_metric.cpp src/evaluate.cpp src/exact.cpp src/exact_facts.cpp src/generate.cpp src/check.cpp
    src/baseline.cpp src/manifest.cpp src/exec_subject.cpp src/expectations.cpp
  # Its headers are included as <quatref/vectors/NAME.hpp>, in the tree and installed.
  INCLUDE include
  LINK PUBLIC quatref::reference nlohmann_json::nlohmann_json
  # What a user's adapter and the kit need (subject.hpp includes catalogue.hpp,
  # which includes operation_table.hpp).
  INSTALL_HEADERS quatref/vectors/subject.hpp quatref/vectors/catalogue.hpp quatref/vectors/operation_table.hpp
    quatref/vectors/check.hpp quatref/vectors/baseline.hpp)
target_compile_options(quatref_vectors PRIVATE -ffp-contract=off)

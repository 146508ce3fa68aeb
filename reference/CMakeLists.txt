# quatref::reference — header-only, templated on the scalar type.
find_package(Boost 1.74 REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

add_library(quatref_reference INTERFACE)
add_library(quatref::reference ALIAS quatref_reference)
target_include_directories(quatref_reference INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(quatref_reference SYSTEM INTERFACE ${Boost_INCLUDE_DIRS} ${MPFR_INCLUDE_DIR})
target_link_libraries(quatref_reference INTERFACE ${MPFR_LIBRARY} ${GMP_LIBRARY})
target_compile_features(quatref_reference INTERFACE cxx_std_20)

# The self-verification suite: compiled once, used by `quatref selftest` and
# by the tests (heavy multiprecision templates live in this one library).
add_library(quatref_reference_verify STATIC
  verify/self_check.cpp verify/identity_checks.cpp verify/agreement_checks.cpp verify/exact_checks.cpp)
add_library(quatref::reference_verify ALIAS quatref_reference_verify)
target_include_directories(quatref_reference_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/verify)
target_link_libraries(quatref_reference_verify PUBLIC quatref::reference PRIVATE quatref_warnings)

# quatref::reference — header-only, templated on the scalar type.
find_package(Boost 1.74 REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

add_library(quatref_reference INTERFACE)
add_library(quatref::reference ALIAS quatref_reference)
target_include_directories(quatref_reference INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(quatref_reference SYSTEM INTERFACE "$<BUILD_INTERFACE:${Boost_INCLUDE_DIRS};${MPFR_INCLUDE_DIR}>")
# Installed, the paths of this machine's Boost, MPFR and GMP are not baked in:
# quatrefConfig.cmake finds them again and defines quatref::mpfr / quatref::gmp.
target_link_libraries(quatref_reference INTERFACE $<BUILD_INTERFACE:${MPFR_LIBRARY}> $<BUILD_INTERFACE:${GMP_LIBRARY}>
  $<INSTALL_INTERFACE:Boost::headers> $<INSTALL_INTERFACE:quatref::mpfr> $<INSTALL_INTERFACE:quatref::gmp>)
target_compile_features(quatref_reference INTERFACE cxx_std_20)
set_target_properties(quatref_reference PROPERTIES EXPORT_NAME reference)
install(TARGETS quatref_reference EXPORT quatrefTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The self-verification suite: compiled once, used by `quatref selftest` and
# by the tests (heavy multiprecision templates live in this one library).
add_library(quatref_reference_verify STATIC
  verify/self_check.cpp verify/identity_checks.cpp verify/agreement_checks.cpp verify/exact_checks.cpp)
add_library(quatref::reference_verify ALIAS quatref_reference_verify)
target_include_directories(quatref_reference_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/verify)
target_link_libraries(quatref_reference_verify PUBLIC quatref::reference PRIVATE quatref_warnings)

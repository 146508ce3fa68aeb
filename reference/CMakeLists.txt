# quatref::reference — header-only, templated on the scalar type.
find_package(Boost 1.74 REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

# Installed, the paths of this machine's Boost, MPFR and GMP are not baked in:
# quatrefConfig.cmake finds them again and defines quatref::mpfr / quatref::gmp.
quatref_library(reference HEADER_ONLY EXPORT INCLUDE include INSTALL_INCLUDE
  LINK INTERFACE $<BUILD_INTERFACE:${MPFR_LIBRARY}> $<BUILD_INTERFACE:${GMP_LIBRARY}>
    $<INSTALL_INTERFACE:Boost::headers> $<INSTALL_INTERFACE:quatref::mpfr> $<INSTALL_INTERFACE:quatref::gmp>)
target_include_directories(quatref_reference SYSTEM INTERFACE "$<BUILD_INTERFACE:${Boost_INCLUDE_DIRS};${MPFR_INCLUDE_DIR}>")
target_compile_features(quatref_reference INTERFACE cxx_std_20)

# The self-verification suite: compiled once, used by `quatref selftest` and
# by the tests (heavy multiprecision templates live in this one library).
quatref_library(reference_verify
  SOURCES verify/self_check.cpp verify/identity_checks.cpp verify/agreement_checks.cpp verify/exact_checks.cpp
  INCLUDE verify LINK PUBLIC quatref::reference)

# quatref properties: laws over the whole input space (RapidCheck), run on the
# reference at high precision, on quatref::fast and on any subject.
find_package(rapidcheck REQUIRED)

quatref_library(properties EXPORT
  SOURCES src/inputs.cpp src/generators.cpp src/subject_ops.cpp src/suite.cpp
    src/run_subject.cpp src/run_reference_mpfr.cpp src/run_reference_bin.cpp
  INCLUDE include INSTALL_INCLUDE LINK PUBLIC quatref::vectors quatref::reference rapidcheck)

# The user kit: QUATREF_CONFORMANCE_TESTS(Adapter) registers GoogleTest tests
# (quatref/kit/gtest.hpp). The vectors' default directory is compiled into the
# user's test: the source tree's vectors/ in this build, the installed copy
# (relative to wherever the package was installed) for users.
find_package(GTest REQUIRED)
quatref_library(kit EXPORT SOURCES kit/gtest.cpp LINK PUBLIC quatref::properties GTest::gtest)
target_compile_definitions(quatref_kit INTERFACE
  "$<BUILD_INTERFACE:QUATREF_KIT_VECTORS_DIR=\"${PROJECT_SOURCE_DIR}/vectors\">"
  "$<INSTALL_INTERFACE:QUATREF_KIT_VECTORS_DIR=\"$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/quatref/vectors\">")
# quatref_add_conformance_test(), for this tree (tests/) as for users.
include(cmake/QuatrefConformance.cmake)

# The CMake package of the whole project (find_package(quatref)): the
# exported targets, their config and version files, the kit's module and the
# level-1 vectors. It lives here, next to its config template, because every
# exported target is defined by now.
include(CMakePackageConfigHelpers)
set(QUATREF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/quatref)
set(QUATREF_VECTORS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/quatref/vectors)
install(EXPORT quatrefTargets NAMESPACE quatref:: DESTINATION ${QUATREF_CMAKE_DIR})
configure_package_config_file(cmake/quatrefConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/quatrefConfig.cmake
  INSTALL_DESTINATION ${QUATREF_CMAKE_DIR} PATH_VARS QUATREF_VECTORS_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quatrefConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quatrefConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/quatrefConfigVersion.cmake
  cmake/QuatrefConformance.cmake DESTINATION ${QUATREF_CMAKE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/vectors/ DESTINATION ${QUATREF_VECTORS_INSTALL_DIR}
  FILES_MATCHING PATTERN "*.json" PATTERN "MANIFEST.sha256" PATTERN "README.md" PATTERN "proofs" EXCLUDE)

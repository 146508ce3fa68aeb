cmake_minimum_required(VERSION 3.25)
project(quatref VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_program(QUATREF_CCACHE ccache)
if(QUATREF_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${QUATREF_CCACHE})
endif()

option(QUATREF_WERROR "Treat warnings as errors" ON)
add_library(quatref_warnings INTERFACE)
target_compile_options(quatref_warnings INTERFACE -Wall -Wextra $<$<BOOL:${QUATREF_WERROR}>:-Werror>)

include(GNUInstallDirs)
add_subdirectory(reference)
add_subdirectory(impl)
add_subdirectory(tools)
add_subdirectory(properties)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

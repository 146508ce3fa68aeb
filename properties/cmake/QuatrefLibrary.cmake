# quatref_library(<short> [HEADER_ONLY] [EXPORT] [SOURCES <file>...] [INCLUDE <dir>]
#                 [LINK <target_link_libraries arguments>...]
#                 [INSTALL_INCLUDE | INSTALL_HEADERS <header>...])
#
# Every library target of this project, made alike: the target quatref_<short>
# (STATIC from SOURCES, or with HEADER_ONLY an INTERFACE library), its alias
# quatref::<short>, INCLUDE (relative to the calling CMakeLists.txt) as its
# PUBLIC (INTERFACE) include directory, LINK passed to target_link_libraries
# as written (PUBLIC ... PRIVATE ...), then the warning flags (quatref_warnings,
# PRIVATE and $<BUILD_INTERFACE:>: for this build only, never exported; not
# for a HEADER_ONLY one, which compiles nothing). (HEADER_ONLY, not INTERFACE:
# LINK takes target_link_libraries' INTERFACE keyword.)
#
# EXPORT: part of the CMake package (find_package(quatref)): EXPORT_NAME
# <short>, installed into the export set quatrefTargets (properties/
# CMakeLists.txt installs the set), INCLUDE given to users as the installed
# include directory (${CMAKE_INSTALL_INCLUDEDIR}); INSTALL_INCLUDE installs
# INCLUDE's whole content there, INSTALL_HEADERS only the headers named
# (paths relative to INCLUDE, each installed at that path). Without EXPORT the
# library is internal to this build: neither exported nor installed.
#
# What one target alone needs (compile options, features and definitions,
# SYSTEM includes, sources found only on some machines) follows the call.
# Included by the top-level CMakeLists.txt before its add_subdirectory calls;
# not installed (users get QuatrefConformance.cmake only).
include_guard(GLOBAL)

function(quatref_library short)
  cmake_parse_arguments(ARG "HEADER_ONLY;EXPORT;INSTALL_INCLUDE" "INCLUDE" "SOURCES;LINK;INSTALL_HEADERS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "quatref_library(${short}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if((ARG_INSTALL_INCLUDE OR ARG_INSTALL_HEADERS) AND (NOT ARG_EXPORT OR NOT ARG_INCLUDE))
    message(FATAL_ERROR "quatref_library(${short}): INSTALL_INCLUDE and INSTALL_HEADERS need EXPORT and INCLUDE")
  endif()
  set(target quatref_${short})
  if(ARG_HEADER_ONLY)
    if(ARG_SOURCES)
      message(FATAL_ERROR "quatref_library(${short}): a HEADER_ONLY library has no SOURCES")
    endif()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(${target} STATIC ${ARG_SOURCES})
    set(scope PUBLIC)
  endif()
  add_library(quatref::${short} ALIAS ${target})
  if(ARG_INCLUDE)
    cmake_path(ABSOLUTE_PATH ARG_INCLUDE BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE include)
    if(ARG_EXPORT)
      target_include_directories(${target} ${scope}
        $<BUILD_INTERFACE:${include}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    else()
      target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${include}>)
    endif()
  endif()
  if(NOT ARG_HEADER_ONLY)
    target_link_libraries(${target} ${ARG_LINK} PRIVATE $<BUILD_INTERFACE:quatref_warnings>)
  elseif(ARG_LINK)
    target_link_libraries(${target} ${ARG_LINK})
  endif()
  if(ARG_EXPORT)
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${short})
    install(TARGETS ${target} EXPORT quatrefTargets)
    if(ARG_INSTALL_INCLUDE)
      install(DIRECTORY ${include}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    endif()
    foreach(header IN LISTS ARG_INSTALL_HEADERS)
      cmake_path(GET header PARENT_PATH subdir)
      install(FILES ${include}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${subdir})
    endforeach()
  endif()
endfunction()

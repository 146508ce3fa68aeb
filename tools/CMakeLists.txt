find_package(nlohmann_json 3.10 REQUIRED)

if(QUATREF_FUZZ)
  add_subdirectory(fuzz)
endif()
# A subproject (QUATREF_BUILD_TOOLS off) needs the libraries of reference/, vectors/ and properties/ and no more.
if(NOT QUATREF_BUILD_TOOLS)
  return()
endif()

quatref_library(subjects
  SOURCES subjects/builtin.cpp subjects/reference_double.cpp subjects/naive.cpp
    subjects/fast.cpp subjects/fast_accurate.cpp subjects/fast_batch.cpp subjects/mutants.cpp
  INCLUDE subjects LINK PUBLIC quatref::vectors PRIVATE quatref::fast)
# Eigen and glm as subjects ("eigen", "glm"), only where the libraries are
# found; QUATREF_SUBJECT_EIGEN / _GLM tell builtin.cpp (and the tests) which.
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(Eigen3_FOUND)
  target_sources(quatref_subjects PRIVATE subjects/eigen.cpp)
  target_link_libraries(quatref_subjects PRIVATE Eigen3::Eigen)
  target_compile_definitions(quatref_subjects PUBLIC QUATREF_SUBJECT_EIGEN)
endif()
quatref_optional_library("Eigen 3.4 (the subject eigen)" "${Eigen3_FOUND}")
find_path(GLM_INCLUDE_DIR glm/glm.hpp)
if(GLM_INCLUDE_DIR)
  target_sources(quatref_subjects PRIVATE subjects/glm.cpp subjects/glm_float.cpp)
  target_include_directories(quatref_subjects SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
  target_compile_definitions(quatref_subjects PUBLIC QUATREF_SUBJECT_GLM)
endif()
quatref_optional_library("glm (the subjects glm, glm-float)" "${GLM_INCLUDE_DIR}")
# More C++ libraries as subjects (issue 6, the audit), each only where it is
# found; QUATREF_SUBJECT_<LIB> tells builtin.cpp (and the tests) which. Their
# headers go in as SYSTEM includes (-Werror does not judge them).
# Boost.Math's quaternion ("boost-math"): header-only.
find_path(BOOST_MATH_QUATERNION_INCLUDE_DIR boost/math/quaternion.hpp)
if(BOOST_MATH_QUATERNION_INCLUDE_DIR)
  target_sources(quatref_subjects PRIVATE subjects/boost_math.cpp)
  target_include_directories(quatref_subjects SYSTEM PRIVATE ${BOOST_MATH_QUATERNION_INCLUDE_DIR})
  target_compile_definitions(quatref_subjects PUBLIC QUATREF_SUBJECT_BOOST_MATH)
endif()
quatref_optional_library("boost/math/quaternion.hpp (the subject boost-math)" "${BOOST_MATH_QUATERNION_INCLUDE_DIR}")
# Ceres Solver's rotation.h ("ceres"): header-only templates; it includes
# glog/logging.h, whose DCHECKs (live without NDEBUG) need libglog.
find_path(CERES_ROTATION_INCLUDE_DIR ceres/rotation.h)
find_path(GLOG_INCLUDE_DIR glog/logging.h)
find_package(glog QUIET)
if(CERES_ROTATION_INCLUDE_DIR AND GLOG_INCLUDE_DIR AND TARGET glog::glog)
  target_sources(quatref_subjects PRIVATE subjects/ceres.cpp)
  target_include_directories(quatref_subjects SYSTEM PRIVATE ${CERES_ROTATION_INCLUDE_DIR} ${GLOG_INCLUDE_DIR})
  target_link_libraries(quatref_subjects PRIVATE glog::glog)
  target_compile_definitions(quatref_subjects PUBLIC QUATREF_SUBJECT_CERES)
endif()
quatref_optional_library("ceres/rotation.h (the subject ceres)" "${CERES_ROTATION_INCLUDE_DIR}")
set(QUATREF_GLOG_FOUND OFF)
if(GLOG_INCLUDE_DIR AND TARGET glog::glog)
  set(QUATREF_GLOG_FOUND ON)
endif()
quatref_optional_library("glog (the subject ceres)" ${QUATREF_GLOG_FOUND})
# orocos KDL ("kdl"): Rotation's quaternion functions live in liborocos-kdl.
find_package(orocos_kdl QUIET)
find_path(KDL_INCLUDE_DIR kdl/frames.hpp)
if(orocos_kdl_FOUND AND KDL_INCLUDE_DIR)
  target_sources(quatref_subjects PRIVATE subjects/kdl.cpp)
  target_include_directories(quatref_subjects SYSTEM PRIVATE ${KDL_INCLUDE_DIR})
  target_link_libraries(quatref_subjects PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(quatref_subjects PUBLIC QUATREF_SUBJECT_KDL)
endif()
set(QUATREF_KDL_FOUND OFF)
if(orocos_kdl_FOUND AND KDL_INCLUDE_DIR)
  set(QUATREF_KDL_FOUND ON)
endif()
quatref_optional_library("orocos KDL (the subject kdl)" ${QUATREF_KDL_FOUND})
# Bullet's LinearMath ("bullet", btScalar = double; "bullet-float", Debian's
# default float build): header-only for btQuaternion and btMatrix3x3, one
# translation unit per precision.
find_path(BULLET_LINEARMATH_INCLUDE_DIR LinearMath/btQuaternion.h PATH_SUFFIXES bullet)
if(BULLET_LINEARMATH_INCLUDE_DIR)
  target_sources(quatref_subjects PRIVATE subjects/bullet.cpp subjects/bullet_float.cpp)
  set_source_files_properties(subjects/bullet.cpp PROPERTIES COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION)
  target_include_directories(quatref_subjects SYSTEM PRIVATE ${BULLET_LINEARMATH_INCLUDE_DIR})
  target_compile_definitions(quatref_subjects PUBLIC QUATREF_SUBJECT_BULLET)
endif()
quatref_optional_library("Bullet's LinearMath (the subjects bullet, bullet-float)" "${BULLET_LINEARMATH_INCLUDE_DIR}")
# tf2's LinearMath ("tf2"): header-only for Quaternion and Matrix3x3; it has
# no version macro, so the Debian package's version is passed in.
find_path(TF2_LINEARMATH_INCLUDE_DIR tf2/LinearMath/Quaternion.h)
find_path(ROS_MACROS_INCLUDE_DIR ros/macros.h)
if(TF2_LINEARMATH_INCLUDE_DIR AND ROS_MACROS_INCLUDE_DIR)
  execute_process(COMMAND dpkg-query -W -f=\${Version} libtf2-dev
    OUTPUT_VARIABLE QUATREF_TF2_VERSION ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT QUATREF_TF2_VERSION)
    set(QUATREF_TF2_VERSION "unknown")
  endif()
  target_sources(quatref_subjects PRIVATE subjects/tf2.cpp)
  set_source_files_properties(subjects/tf2.cpp PROPERTIES COMPILE_DEFINITIONS "QUATREF_TF2_VERSION=\"${QUATREF_TF2_VERSION}\"")
  target_include_directories(quatref_subjects SYSTEM PRIVATE ${TF2_LINEARMATH_INCLUDE_DIR} ${ROS_MACROS_INCLUDE_DIR})
  target_compile_definitions(quatref_subjects PUBLIC QUATREF_SUBJECT_TF2)
endif()
set(QUATREF_TF2_FOUND OFF)
if(TF2_LINEARMATH_INCLUDE_DIR AND ROS_MACROS_INCLUDE_DIR)
  set(QUATREF_TF2_FOUND ON)
endif()
quatref_optional_library("tf2's LinearMath and ros/macros.h (the subject tf2)" ${QUATREF_TF2_FOUND})

# The audit of third-party libraries (tools/audit/README.md).
quatref_library(audit
  SOURCES audit/fingerprint.cpp audit/fingerprint_euler.cpp audit/euler_judge.cpp audit/audit.cpp audit/shrink.cpp
  INCLUDE audit LINK PUBLIC quatref::vectors quatref::subjects quatref::properties)

add_executable(quatref_cli quatref_main.cpp cli_options.cpp cmd_selftest.cpp cmd_gen.cpp cmd_check.cpp cmd_gate.cpp cmd_props.cpp cmd_audit.cpp
  subject_options.cpp)
set_target_properties(quatref_cli PROPERTIES OUTPUT_NAME quatref)
target_compile_definitions(quatref_cli PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" QUATREF_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(quatref_cli PRIVATE quatref::reference_verify quatref::vectors quatref::subjects quatref::properties quatref_audit quatref_audit_render
  quatref_warnings)
# The generator alone (`quatref-gen gen ...`): what .ci/run builds at -O0 with
# both compilers to check that it writes the committed vectors byte for byte.
add_executable(quatref_gen quatref_gen_main.cpp cli_options.cpp cmd_gen.cpp)
set_target_properties(quatref_gen PROPERTIES OUTPUT_NAME quatref-gen)
target_compile_definitions(quatref_gen PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(quatref_gen PRIVATE quatref::vectors quatref_warnings)
# Installed, `quatref check` needs `--vectors <prefix>/share/quatref/vectors`
# (its default is this source tree's vectors/).
install(TARGETS quatref_cli)

# Benchmarks (not tests): generation throughput per backend, check speed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(quatref_vectors_bench bench/vectors_bench.cpp)
  target_compile_definitions(quatref_vectors_bench PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(quatref_vectors_bench PRIVATE quatref::subjects benchmark::benchmark quatref_warnings)
endif()
quatref_optional_library("Google Benchmark (the benchmarks)" "${benchmark_FOUND}")

# The audit report's renderers (tools/audit/render.hpp): Markdown and
# self-contained HTML with inline SVG plots, from the quatref-audit/1 JSON alone.
quatref_library(audit_render
  SOURCES audit/render_util.cpp audit/render_markdown.cpp audit/render_html.cpp audit/svg_plot.cpp
  INCLUDE audit LINK PUBLIC nlohmann_json::nlohmann_json)

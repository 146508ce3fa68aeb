# quatref::fast — the double-precision implementation. Independent of
# reference/ (no include, no shared code), no Boost.
add_library(quatref_fast STATIC src/fast.cpp)
add_library(quatref::fast ALIAS quatref_fast)
target_include_directories(quatref_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(quatref_fast PUBLIC cxx_std_20)
target_link_libraries(quatref_fast PRIVATE quatref_warnings)

# Benchmarks against Eigen and glm (not tests): impl/bench/.
find_package(benchmark QUIET)
find_package(Eigen3 3.4 QUIET NO_MODULE)
find_path(GLM_INCLUDE_DIR glm/glm.hpp)
if(benchmark_FOUND AND Eigen3_FOUND AND GLM_INCLUDE_DIR)
  add_executable(quatref_fast_bench bench/fast_bench.cpp)
  target_include_directories(quatref_fast_bench SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
  target_link_libraries(quatref_fast_bench PRIVATE quatref::fast Eigen3::Eigen benchmark::benchmark)
endif()

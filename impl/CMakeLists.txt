# quatref::fast — the double-precision implementation. Independent of
# reference/ (no include, no shared code), no Boost.
quatref_library(fast EXPORT SOURCES src/fast.cpp src/batch/dispatch.cpp src/batch/portable.cpp
  INCLUDE include INSTALL_INCLUDE)
# The batch kernels (src/batch/): one translation unit per ISA, chosen at run
# time; the library itself stays baseline (any x86-64). -ffp-contract=off:
# fused multiply-adds only where the kernels ask for them (pack.hpp).
set_source_files_properties(src/batch/portable.cpp src/batch/dispatch.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(quatref_fast PRIVATE src/batch/avx2.cpp src/batch/avx512.cpp)
  set_source_files_properties(src/batch/avx2.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3;-ffp-contract=off")
  set_source_files_properties(src/batch/avx512.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64-v4;-ffp-contract=off")
endif()
target_compile_features(quatref_fast PUBLIC cxx_std_20)

# Benchmarks against Eigen and glm (not tests): impl/bench/.
find_package(benchmark QUIET)
find_package(Eigen3 3.4 QUIET NO_MODULE)
find_path(GLM_INCLUDE_DIR glm/glm.hpp)
if(QUATREF_BUILD_TOOLS AND benchmark_FOUND AND Eigen3_FOUND AND GLM_INCLUDE_DIR)
  add_executable(quatref_fast_bench bench/fast_bench.cpp)
  target_include_directories(quatref_fast_bench SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
  target_link_libraries(quatref_fast_bench PRIVATE quatref::fast Eigen3::Eigen benchmark::benchmark)
  # The batch API (SoA, every ISA of this CPU) against Eigen's and the scalar
  # loops, with the streaming bandwidth; impl/bench/report prints the table.
  add_executable(quatref_fast_batch_bench bench/batch_bench.cpp)
  target_link_libraries(quatref_fast_batch_bench PRIVATE quatref::fast Eigen3::Eigen benchmark::benchmark quatref_warnings)
  # Batched propagation against the plain loops (impl/bench/propagate_report prints the table).
  add_executable(quatref_fast_propagate_bench bench/propagate_bench.cpp)
  target_link_libraries(quatref_fast_propagate_bench PRIVATE quatref::fast benchmark::benchmark quatref_warnings)
  # The same benchmark with every library compiled for x86-64-v3 (AVX2, FMA):
  # the single-call functions are inline and follow the caller's target flags.
  # Runs only on such a CPU; the library itself stays baseline.
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    add_executable(quatref_fast_bench_v3 bench/fast_bench.cpp)
    target_compile_options(quatref_fast_bench_v3 PRIVATE -march=x86-64-v3)
    target_include_directories(quatref_fast_bench_v3 SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
    target_link_libraries(quatref_fast_bench_v3 PRIVATE quatref::fast Eigen3::Eigen benchmark::benchmark)
  endif()
endif()

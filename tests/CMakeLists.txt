find_package(GTest REQUIRED)
include(GoogleTest)

# quatref_add_test(<name> LABEL <label> SOURCES <file>... LIBS <target>...)
# One executable per call; its GoogleTest cases are discovered by CTest and
# labelled with the kind of test (unit, property, vectors, ...), so that
# `ctest -L unit` selects them. (One label: gtest_discover_tests splits a
# list-valued property into separate arguments.)
function(quatref_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # (support/splitmix64.hpp uses the reference's dependency-free SplitMix64.)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR}/reference/include)
  target_link_libraries(${name} PRIVATE GTest::gtest_main quatref_warnings ${ARG_LIBS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

quatref_add_test(reference_self_check_test LABEL unit
  SOURCES reference_self_check_test.cpp LIBS quatref::reference_verify)
quatref_add_test(reference_conventions_test LABEL unit
  SOURCES reference_conventions_test.cpp LIBS quatref::reference)
quatref_add_test(reference_exact_test LABEL unit
  SOURCES reference_exact_test.cpp LIBS quatref::reference)
quatref_add_test(reference_errors_test LABEL unit
  SOURCES reference_errors_test.cpp LIBS quatref::reference)
quatref_add_test(reference_euler_test LABEL unit
  SOURCES reference_euler_test.cpp LIBS quatref::reference)
quatref_add_test(reference_parameters_test LABEL unit
  SOURCES reference_parameters_test.cpp LIBS quatref::reference)
quatref_add_test(reference_two_vectors_test LABEL unit
  SOURCES reference_two_vectors_test.cpp LIBS quatref::reference)
quatref_add_test(reference_errata_test LABEL unit
  SOURCES reference_errata_test.cpp LIBS quatref::reference)
quatref_add_test(reference_rotation_test LABEL unit
  SOURCES reference_rotation_test.cpp LIBS quatref::reference)
quatref_add_test(reference_strict_scalar_test LABEL unit
  SOURCES reference_strict_scalar_test.cpp LIBS quatref::reference)

# The command line itself: the report passes, and bad usage is a clean error.
add_test(NAME cli.selftest_passes COMMAND quatref_cli selftest --cases 50)
add_test(NAME cli.gate_passes COMMAND quatref_cli gate)
# Exit status 2 exactly (not a crash, not 1 = "a check failed").
# CI's skip gate (tools/skip-report --allowed, .ci/allowed-skips) on a made-up run.
add_test(NAME cli.skip_report_names_unexpected_skips COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skip_report_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.skip_report_names_unexpected_skips PROPERTIES LABELS cli)
# The include graph runs reference <- vectors <- properties <- tools, impl alone
# (issue 18); the second test shows the checker names planted violations.
add_test(NAME unit.include_direction COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_direction_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME unit.include_direction_names_violations COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_direction_test.py --self-test)
set_tests_properties(unit.include_direction unit.include_direction_names_violations PROPERTIES LABELS unit)
# Every operation checkable in every declarable convention, and "no tests for
# this convention" is exit 2 (issue 18; tests/adapters/convention_subject.py).
add_test(NAME cli.check_derives_every_convention COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/convention_derivation_test.sh
  $<TARGET_FILE:quatref_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.check_derives_every_convention PROPERTIES LABELS cli)
# The operation table is the one list of operations: the docs' tables and the
# protocol adapters' mappings agree with it (issue 18).
add_test(NAME unit.operation_table_matches_docs_and_adapters COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/operation_table_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(unit.operation_table_matches_docs_and_adapters PROPERTIES LABELS unit)
# The gate can fail, and names why: mutants of fast under and over the budgets (issue 17).
add_test(NAME cli.gate_fails_on_mutants COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gate_mutants_test.sh
  $<TARGET_FILE:quatref_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.gate_fails_on_mutants PROPERTIES LABELS cli TIMEOUT 600)
add_test(NAME cli.unknown_command_is_usage_error
  COMMAND sh -c "\"$0\" frobnicate; test $? -eq 2" $<TARGET_FILE:quatref_cli>)
add_test(NAME cli.bad_option_is_usage_error
  COMMAND sh -c "\"$0\" selftest --cases; test $? -eq 2" $<TARGET_FILE:quatref_cli>)
set_tests_properties(cli.selftest_passes cli.gate_passes cli.unknown_command_is_usage_error cli.bad_option_is_usage_error
  PROPERTIES LABELS cli)

quatref_add_test(vectors_protocol_parse_test LABEL unit SOURCES vectors_protocol_parse_test.cpp LIBS quatref::vectors)
quatref_add_test(vectors_numbers_test LABEL unit
  SOURCES vectors_numbers_test.cpp LIBS quatref::vectors)
quatref_add_test(vectors_certification_test LABEL unit
  SOURCES vectors_certification_test.cpp LIBS quatref::vectors)
quatref_add_test(subjects_test LABEL unit
  SOURCES subjects_test.cpp LIBS quatref::subjects)

# The committed vectors are byte-identical to what this build generates.
add_test(NAME vectors.drift COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vectors_drift_test.sh
  $<TARGET_FILE:quatref_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(vectors.drift PROPERTIES LABELS vectors)
# Every committed level-1 test recomputed by a route that shares no code with
# the generator (exact rationals, surds, mpmath; vectors/README.md, "How the
# values are certified"), and proof that it can fail. Label `data` (here and
# on the schema and Gappa tests): it reads committed files only and runs no
# code of ours, so .ci/run runs it once, not again per compiler.
add_test(NAME vectors.recheck COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/recheck_vectors.py
  ${PROJECT_SOURCE_DIR}/vectors --jobs 2)
add_test(NAME vectors.recheck_finds_false_digits COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/recheck_finds_false_digits.sh
  ${PROJECT_SOURCE_DIR})
set_tests_properties(vectors.recheck PROPERTIES LABELS "vectors;data" PROCESSORS 2)
set_tests_properties(vectors.recheck_finds_false_digits PROPERTIES LABELS "vectors;data")
quatref_add_test(vectors_check_test LABEL vectors
  SOURCES vectors_check_test.cpp LIBS quatref::subjects)
target_compile_definitions(vectors_check_test PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The gate's exit status: 0 within budget, 1 a conformance failure, 2 a usage
# or vector-file error.
add_test(NAME cli.check_passes_within_budget
  COMMAND $<TARGET_FILE:quatref_cli> check --impl reference-double --vectors ${PROJECT_SOURCE_DIR}/vectors/product.json --quiet)
# The fast implementation passes every level-1 test (the CI gate of impl/).
# Our own implementations pass every vector and do no worse than their
# committed baselines (impl/baselines/; vectors/README.md, "Baselines").
add_test(NAME vectors.fast_passes_level1 COMMAND $<TARGET_FILE:quatref_cli> check --impl fast --quiet
  --baseline ${PROJECT_SOURCE_DIR}/impl/baselines/fast.tsv)
set_tests_properties(vectors.fast_passes_level1 PROPERTIES LABELS vectors)
# ... and so does it with the accurate product (tools/subjects/fast_accurate.cpp).
add_test(NAME vectors.fast_accurate_passes_level1 COMMAND $<TARGET_FILE:quatref_cli> check --impl fast-accurate --quiet
  --baseline ${PROJECT_SOURCE_DIR}/impl/baselines/fast-accurate.tsv)
set_tests_properties(vectors.fast_accurate_passes_level1 PROPERTIES LABELS vectors)
# ... and so does the batch API (tools/subjects/fast_batch.cpp: n = 1, the padded
# SIMD chunk) on each ISA's kernels; skipped (77) where the CPU lacks the ISA.
foreach(isa portable avx2 avx512)
  add_test(NAME vectors.fast_batch_passes_level1_${isa}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_isa.sh ${isa} $<TARGET_FILE:quatref_cli> check --impl fast-batch --quiet
      --baseline ${PROJECT_SOURCE_DIR}/impl/baselines/fast-batch-${isa}.tsv)
  set_tests_properties(vectors.fast_batch_passes_level1_${isa} PROPERTIES LABELS vectors SKIP_RETURN_CODE 77)
endforeach()
# impl/ shares conventions with reference/, never code.
add_test(NAME impl.independent_of_reference
  COMMAND sh -c "! grep -rnE '#include[[:space:]]*[<\"][^>\"]*(reference|boost)' \"$0\"" ${PROJECT_SOURCE_DIR}/impl)
set_tests_properties(impl.independent_of_reference PROPERTIES LABELS unit)
add_test(NAME cli.check_failure_exits_1
  COMMAND sh -c "\"$0\" check --impl naive --quiet; test $? -eq 1" $<TARGET_FILE:quatref_cli>)
add_test(NAME cli.check_bad_vectors_exits_2
  COMMAND sh -c "printf '{}' > \"$1\"; \"$0\" check --impl naive --vectors \"$1\"; test $? -eq 2"
    $<TARGET_FILE:quatref_cli> ${CMAKE_CURRENT_BINARY_DIR}/bad_vectors.json)
add_test(NAME cli.check_unknown_subject_exits_2
  COMMAND sh -c "\"$0\" check --impl nosuch; test $? -eq 2" $<TARGET_FILE:quatref_cli>)
# A check that reads no test of the subject's convention fails (exit 2), never
# passes vacuously: binary32-only vectors given to a binary64 subject.
add_test(NAME cli.check_with_no_test_of_its_convention_exits_2
  COMMAND sh -c "\"$0\" gen --precision binary32 --family norm --out \"$1\" >/dev/null && \"$0\" check --impl fast --vectors \"$1\"/norm.json 2>\"$1\"/err; test $? -eq 2 && grep -q 'nothing was checked' \"$1\"/err"
    $<TARGET_FILE:quatref_cli> ${CMAKE_CURRENT_BINARY_DIR}/binary32_only)
set_tests_properties(cli.check_passes_within_budget cli.check_failure_exits_1 cli.check_bad_vectors_exits_2
  cli.check_unknown_subject_exits_2 cli.check_with_no_test_of_its_convention_exits_2 PROPERTIES LABELS cli)
# tools/ERRORS.md's table end to end: every class of bad input exits 2 with one
# line naming the file (and line or test id), and leaves no output file.
add_test(NAME cli.bad_input_is_refused_in_one_line
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_cli_test.sh $<TARGET_FILE:quatref_cli> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/bad_input_scratch)
set_tests_properties(cli.bad_input_is_refused_in_one_line PROPERTIES LABELS cli)
add_test(NAME vectors.schema COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vectors_schema_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(vectors.schema PROPERTIES LABELS "vectors;data")
add_test(NAME vectors.check_exec COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_exec_test.py
  $<TARGET_FILE:quatref_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/check_exec_scratch)
set_tests_properties(vectors.check_exec PROPERTIES LABELS vectors TIMEOUT 300)
add_test(NAME vectors.gen_levels COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/gen_levels_test.py
  $<TARGET_FILE:quatref_cli> ${CMAKE_CURRENT_BINARY_DIR}/gen_levels_scratch)
set_tests_properties(vectors.gen_levels PROPERTIES LABELS vectors)
# The Gappa proofs of the polynomial budgets (vectors/proofs/).
add_test(NAME vectors.gappa_proofs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gappa_proofs_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(vectors.gappa_proofs PROPERTIES LABELS "vectors;data" TIMEOUT 900)
add_test(NAME vectors.budgets_match_proofs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/budgets_match_proofs_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(vectors.budgets_match_proofs PROPERTIES LABELS "vectors;data")
quatref_add_test(fast_edge_test LABEL unit SOURCES fast_edge_test.cpp LIBS quatref::fast)
quatref_add_test(fast_batch_test LABEL unit SOURCES fast_batch_test.cpp fast_batch_rotation_test.cpp LIBS quatref::fast)
# Batched propagation and its vector sin/cos against MPFR, the scalar loop and the golden vectors.
quatref_add_test(fast_batch_propagate_test LABEL unit
  SOURCES fast_batch_propagate_test.cpp fast_batch_sincos_test.cpp LIBS quatref::fast quatref::reference quatref::subjects)
target_compile_definitions(fast_batch_propagate_test PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The single-call SIMD paths: baseline (SSE2) and x86-64-v3 (AVX), bit for bit.
quatref_add_test(fast_simd_paths_test LABEL unit SOURCES fast_simd_paths_test.cpp LIBS quatref::fast)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_executable(fast_simd_paths_v3_test fast_simd_paths_test.cpp)
  # -ffp-contract=off: the specification as written (gcc would fuse it with FMA).
  target_compile_options(fast_simd_paths_v3_test PRIVATE -march=x86-64-v3 -ffp-contract=off)
  target_include_directories(fast_simd_paths_v3_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR}/reference/include)
  target_link_libraries(fast_simd_paths_v3_test PRIVATE quatref::fast GTest::gtest_main quatref_warnings)
  add_test(NAME fast_simd_paths_v3_test
    COMMAND sh -c "grep -qw avx2 /proc/cpuinfo || { echo 'no AVX2: skipped'; exit 77; }; exec \"$0\"" $<TARGET_FILE:fast_simd_paths_v3_test>)
  set_tests_properties(fast_simd_paths_v3_test PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
  # fast built for x86-64-v3 with the default contraction passes the vectors too.
  add_executable(fast_v3_vectors_test fast_v3_vectors_test.cpp)
  target_compile_options(fast_v3_vectors_test PRIVATE -march=x86-64-v3)
  target_compile_definitions(fast_v3_vectors_test PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(fast_v3_vectors_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/subjects)
  target_link_libraries(fast_v3_vectors_test PRIVATE quatref::fast quatref::vectors GTest::gtest_main quatref_warnings)
  add_test(NAME vectors.fast_v3_passes_level1
    COMMAND sh -c "grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo || { echo 'no AVX2/FMA: skipped'; exit 77; }; exec \"$0\"" $<TARGET_FILE:fast_v3_vectors_test>)
  set_tests_properties(vectors.fast_v3_passes_level1 PROPERTIES LABELS vectors SKIP_RETURN_CODE 77)
endif()
# The accurate product against the exact product of the reference (tests may
# use reference/, impl/ may not).
quatref_add_test(fast_accurate_test LABEL unit SOURCES fast_accurate_test.cpp LIBS quatref::fast quatref::reference)
quatref_add_test(fast_two_vectors_test LABEL unit SOURCES fast_two_vectors_test.cpp LIBS quatref::fast quatref::reference)
quatref_add_test(fast_parameterizations_test LABEL unit SOURCES fast_parameterizations_test.cpp LIBS quatref::fast)
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(Eigen3_FOUND)
  quatref_add_test(fast_eigen_test LABEL unit SOURCES fast_eigen_test.cpp LIBS quatref::fast Eigen3::Eigen)
endif()

# The laws of properties/ on the reference (both backends, two conventions),
# the reference at double and quatref::fast.
quatref_add_test(properties_test LABEL property
  SOURCES properties_test.cpp LIBS quatref::properties quatref::subjects)
# The laws for binary32 implementations: float inputs, scaled ranges, and
# laws that still catch a float implementation outside its budget.
quatref_add_test(properties_binary32_test LABEL property
  SOURCES properties_binary32_test.cpp LIBS quatref::properties quatref::subjects)

# The user kit (properties/kit, quatref_add_conformance_test) on quatref::fast:
# the macro and the CMake function tested on every run, label `conformance`.
quatref_add_conformance_test(NAME kit_fast_test SOURCES kit_fast_test.cpp LIBS quatref::fast quatref_warnings)
target_include_directories(kit_fast_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/subjects)

# The mutation test of the gate (issue 5): every broken adapter of
# tests/mutants/ is rejected by the golden vectors or the properties,
# and the unbroken quatref::fast by neither.
quatref_add_test(mutation_test LABEL property
  SOURCES mutation_test.cpp mutants/mutants.cpp LIBS quatref::properties quatref::subjects quatref::fast)
target_compile_definitions(mutation_test PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(mutation_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mutants ${PROJECT_SOURCE_DIR}/tools/subjects)

# The property harness: generators, reports, replay, levels; and `quatref props`.
quatref_add_test(properties_harness_test LABEL property
  SOURCES properties_harness_test.cpp LIBS quatref::properties quatref::subjects)
add_test(NAME cli.props_pass_on_fast COMMAND quatref_cli props --impl fast)
add_test(NAME cli.props_fail_on_naive
  COMMAND sh -c "\"$0\" props --impl naive >/dev/null; test $? -eq 1" $<TARGET_FILE:quatref_cli>)
add_test(NAME cli.props_unknown_law_is_usage_error
  COMMAND sh -c "\"$0\" props --impl fast --law no_such_law; test $? -eq 2" $<TARGET_FILE:quatref_cli>)
set_tests_properties(cli.props_pass_on_fast cli.props_fail_on_naive cli.props_unknown_law_is_usage_error PROPERTIES LABELS cli)

# The library adapters of tools/adapters/ (issue 6): handshake, exact layout
# cases and protocol framing per adapter; skipped (77) when the library is not
# there (python3 without scipy; node without tools/adapters/js/node_modules).
foreach(adapter scipy threejs glmatrix-float32 glmatrix-array)
  add_test(NAME vectors.adapter_${adapter}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/protocol_adapters_test.sh ${PROJECT_SOURCE_DIR} ${adapter})
  set_tests_properties(vectors.adapter_${adapter} PROPERTIES LABELS vectors SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()

# The third-party adapters of tools/subjects (issue 6), each where it is built:
# exact cases that catch an adapter's layout mistake (not the library's accuracy).
quatref_add_test(adapters_test LABEL unit SOURCES adapters_test.cpp LIBS quatref::subjects)

# The audit report's renderers (tools/audit/render.hpp) on a synthetic report;
# and the HTML drawn by headless Chromium (skipped, 77, without chromium).
quatref_add_test(audit_render_test LABEL unit SOURCES audit_render_test.cpp LIBS quatref_audit_render)
target_compile_definitions(audit_render_test PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(audit_render_tool audit_render_tool.cpp)
target_link_libraries(audit_render_tool PRIVATE quatref_audit_render quatref_warnings)
add_test(NAME audit.html_renders_in_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/audit_html_chromium_test.sh $<TARGET_FILE:audit_render_tool>
    ${CMAKE_CURRENT_SOURCE_DIR}/data/audit/sample_report.json)
set_tests_properties(audit.html_renders_in_chromium PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 60)

# The audit (tools/audit/): the convention fingerprint on synthetic libraries
# with known conventions, and every recorded finding reproduced against the
# installed library (tools/audit/FINDINGS.md).
quatref_add_test(audit_fingerprint_test LABEL unit SOURCES audit_fingerprint_test.cpp LIBS quatref_audit)
quatref_add_test(audit_findings_test LABEL integration SOURCES audit_findings_test.cpp LIBS quatref_audit)
target_compile_definitions(audit_findings_test PRIVATE QUATREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME cli.audit_exec_probes_the_wire_and_refuses_bad_usage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/audit_cli_test.sh $<TARGET_FILE:quatref_cli> ${PROJECT_SOURCE_DIR})
# (about 25 s; under ASan + UBSan 386 s before its level-2 laws ran at 100 cases)
set_tests_properties(cli.audit_exec_probes_the_wire_and_refuses_bad_usage PROPERTIES LABELS cli TIMEOUT 1500 SKIP_RETURN_CODE 77)
add_test(NAME cli.version_names_the_formats COMMAND sh -c "\"$0\" --version | grep -q 'vector format 1'" $<TARGET_FILE:quatref_cli>)
add_test(NAME cli.each_command_has_its_help
  COMMAND sh -c "for c in gate selftest gen check props audit; do \"$0\" $c --help | head -1 | grep -q \"^usage: quatref $c\" || { echo no help for $c; exit 1; }; done" $<TARGET_FILE:quatref_cli>)
set_tests_properties(cli.version_names_the_formats cli.each_command_has_its_help PROPERTIES LABELS cli)

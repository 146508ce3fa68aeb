# libFuzzer harnesses (clang only), built when QUATREF_FUZZ is on: every
# target of that build is compiled with -fsanitize=fuzzer-no-link,address,
# undefined (the top-level CMakeLists.txt), these three are linked with
# libFuzzer's main. tools/fuzz/run configures, builds and runs them.
foreach(name fuzz_hex_float fuzz_protocol_answer fuzz_vector_file)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE quatref::vectors quatref_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

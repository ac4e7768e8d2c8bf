# libFuzzer targets (SKIDLOC_BUILD_FUZZERS=ON, clang only; scripts/fuzz.sh builds and runs
# them): the robot config, the text inputs of eval/fit and rawlog reading with the allocation
# guard. The libraries are instrumented too (the top-level CMakeLists adds the flags).
set(SKIDLOC_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

function(skidloc_add_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE ${SKIDLOC_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${SKIDLOC_FUZZ_FLAGS})
  _skidloc_common_target_settings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

skidloc_add_fuzzer(fuzz_config)
target_link_libraries(fuzz_config PRIVATE skidloc::io)
skidloc_add_fuzzer(fuzz_text)
target_link_libraries(fuzz_text PRIVATE skidloc::io)
skidloc_add_fuzzer(fuzz_rawlog)
target_link_libraries(fuzz_rawlog PRIVATE skidloc::io skidloc::allocation_guard skidloc::skidloc_mrpt ZLIB::ZLIB)

# libFuzzer targets, built only with -DAGM_BUILD_FUZZ=ON and clang (scripts/fuzz.sh configures
# that build; the top-level CMakeLists compiles every agm library there with AddressSanitizer,
# UndefinedBehaviorSanitizer and fuzzer coverage). Each target's seed corpus is in
# corpus/<target>: small valid files from worlds/, the shared datasets and the tests.
function(agm_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # Without AGM_FUZZ_COVERAGE the libraries carry no coverage; the target's own code (and the
  # header-only agm code it instantiates) still does.
  if(NOT AGM_FUZZ_COVERAGE)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

agm_add_fuzzer(fuzz_insert_scan agm_sensor)
if(TARGET agm_io)
  agm_add_fuzzer(fuzz_agm_file agm_io)
  agm_add_fuzzer(fuzz_carmen_log agm_io)
  agm_add_fuzzer(fuzz_ros_map agm_interop)
endif()
if(TARGET agm_sim)
  agm_add_fuzzer(fuzz_world_file agm_sim)
  agm_add_fuzzer(fuzz_simulation agm_sim)
endif()

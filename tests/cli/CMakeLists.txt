# Tests of the `agm` command. They run its commands in their own process (agm::cli::run, the
# function the binary's main() calls, from agm_cli_lib); a few smoke tests start the binary
# this build made, whose path they get as AGM_CLI_PATH.
include_directories(${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/bad_inputs)

# The bad-input corpus through every command (tests/data/bad/cases.txt). One ctest test for
# the binary, as for test_bad_inputs: it runs the commands 130 times.
find_package(octomap REQUIRED)
if(AGM_BUILD_UNIT_TESTS)
  add_executable(test_cli_bad_inputs test_cli_bad_inputs.cpp)
  target_link_libraries(test_cli_bad_inputs PRIVATE agm_cli_lib agm_warnings GTest::gtest_main)
  target_compile_definitions(test_cli_bad_inputs PRIVATE AGM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME test_cli_bad_inputs COMMAND test_cli_bad_inputs)
  set_tests_properties(test_cli_bad_inputs PROPERTIES LABELS cli)

  # The commands' files, folders, refusals and exit codes, on small_room.yaml; the OctoMap
  # export is read back with OctoMap itself.
  agm_add_test(test_cli SOURCES test_cli_files.cpp test_cli_refusals.cpp
    LIBS agm_cli_lib ${OCTOMAP_LIBRARIES} LABELS cli SHARDS 2 COST 6)
endif()
# The maps the commands make (every tree, model, pose source, the Intel Research Lab log),
# checked against the library fed the same input: whole runs, so a system test (the Release
# build of scripts/test.sh), as the library's own maps are checked cell for cell under the
# sanitizers in test_mapping. Under them these took 53 s of the suite's CPU time.
if(AGM_BUILD_SYSTEM_TESTS)
  agm_add_test(test_cli_maps SOURCES test_cli_map.cpp LIBS agm_cli_lib ${OCTOMAP_LIBRARIES} LABELS cli SHARDS 2 COST 8)
endif()
foreach(test test_cli test_cli_maps)
  if(TARGET ${test})
    target_include_directories(${test} PRIVATE ${OCTOMAP_INCLUDE_DIRS})
    target_compile_definitions(${test} PRIVATE AGM_CLI_PATH="$<TARGET_FILE:agm_cli>")
    add_dependencies(${test} agm_cli)
  endif()
endforeach()

# Tests of the `agm` command. They run its commands in their own process (agm::cli::run, the
# function the binary's main() calls, from agm_cli_lib); a few smoke tests start the binary
# this build made, whose path they get as AGM_CLI_PATH.
include_directories(${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/bad_inputs)

# The bad-input corpus through every command (tests/data/bad/cases.txt). One ctest test for
# the binary, as for test_bad_inputs: it runs the commands 130 times.
add_executable(test_cli_bad_inputs test_cli_bad_inputs.cpp)
target_link_libraries(test_cli_bad_inputs PRIVATE agm_cli_lib agm_warnings GTest::gtest_main)
target_compile_definitions(test_cli_bad_inputs PRIVATE AGM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_cli_bad_inputs COMMAND test_cli_bad_inputs)
set_tests_properties(test_cli_bad_inputs PROPERTIES LABELS cli)

# The commands on small_room.yaml and the Intel Research Lab log, checked against the library
# fed the same input; the OctoMap export is read back with OctoMap itself.
find_package(octomap REQUIRED)
agm_add_test(test_cli SOURCES test_cli_map.cpp test_cli_files.cpp test_cli_refusals.cpp
  LIBS agm_cli_lib ${OCTOMAP_LIBRARIES} LABELS cli SHARDS 4 COST 12)
# (A unity build compiles the three as one translation unit: apart, each parses and instantiates
# cli_test_support.hpp's headers again, 76 s of compiler time instead of 30.)
target_include_directories(test_cli PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(test_cli PRIVATE AGM_CLI_PATH="$<TARGET_FILE:agm_cli>")
add_dependencies(test_cli agm_cli)

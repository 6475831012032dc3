# Tests of the `agm` command: each runs the binary this build made, as a user would. Every
# test in this folder gets its path as AGM_CLI_PATH and the bad-input table's reader; add a
# test with one more agm_add_test(...) line.
add_compile_definitions(AGM_CLI_PATH="$<TARGET_FILE:agm_cli>")
include_directories(${PROJECT_SOURCE_DIR}/tests/bad_inputs)

# The bad-input corpus through every command (tests/data/bad/cases.txt). One ctest test for
# the binary, as for test_bad_inputs: it starts the agm command 130 times.
add_executable(test_cli_bad_inputs test_cli_bad_inputs.cpp)
target_link_libraries(test_cli_bad_inputs PRIVATE agm_warnings GTest::gtest_main)
target_compile_definitions(test_cli_bad_inputs PRIVATE AGM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_bad_inputs agm_cli)
add_test(NAME test_cli_bad_inputs COMMAND test_cli_bad_inputs)
set_tests_properties(test_cli_bad_inputs PROPERTIES LABELS cli)

# The commands on small_room.yaml and the Intel Research Lab log, checked against the library
# fed the same input; the OctoMap export is read back with OctoMap itself.
find_package(octomap REQUIRED)
agm_add_test(test_cli SOURCES test_cli.cpp LIBS agm_io agm_sim ${OCTOMAP_LIBRARIES} LABELS cli)
target_include_directories(test_cli PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(test_cli PRIVATE AGM_CLI_PATH="$<TARGET_FILE:agm_cli>")
add_dependencies(test_cli agm_cli)

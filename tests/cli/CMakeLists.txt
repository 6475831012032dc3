# Tests of the `agm` command: each runs the binary this build made, as a user would. Every
# test in this folder gets its path as AGM_CLI_PATH and the bad-input table's reader; add a
# test with one more agm_add_test(...) line.
add_compile_definitions(AGM_CLI_PATH="$<TARGET_FILE:agm_cli>")
include_directories(${PROJECT_SOURCE_DIR}/tests/bad_inputs)

agm_add_test(test_cli_bad_inputs SOURCES test_cli_bad_inputs.cpp LABELS cli)

# The commands on small_room.yaml and the Intel Research Lab log, checked against the library
# fed the same input; the OctoMap export is read back with OctoMap itself.
find_package(octomap REQUIRED)
agm_add_test(test_cli SOURCES test_cli.cpp LIBS agm_io agm_sim ${OCTOMAP_LIBRARIES} LABELS cli)
target_include_directories(test_cli PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(test_cli PRIVATE AGM_CLI_PATH="$<TARGET_FILE:agm_cli>")
add_dependencies(test_cli agm_cli)

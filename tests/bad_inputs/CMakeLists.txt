# The bad-input corpus (tests/data/bad) against the readers, and the limits that protect the
# machine (tree extent, depth and node budget). Needs both agm::io and agm::sim.
#
# One ctest test runs the whole binary (gtest still prints every case): a process per case, as
# agm_add_test would register them, would spend more time starting than testing.
if(TARGET agm_io AND TARGET agm_sim)
  add_executable(test_bad_inputs test_bad_inputs.cpp)
  target_link_libraries(test_bad_inputs PRIVATE agm_interop agm_sim agm_warnings GTest::gtest_main)
  target_compile_definitions(test_bad_inputs PRIVATE AGM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME test_bad_inputs COMMAND test_bad_inputs)
  set_tests_properties(test_bad_inputs PROPERTIES LABELS reliability)
endif()

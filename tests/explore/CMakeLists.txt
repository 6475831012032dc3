if(AGM_BUILD_SYSTEM_TESTS)
  agm_add_test(test_explore SOURCES test_explorer.cpp LIBS agm_explore LABELS "explore;slow")
endif()

# One real run of `agm explore` on the small room (the loop itself is tested in-process above).
if(AGM_BUILD_UNIT_TESTS AND TARGET agm_cli)
  add_test(NAME cli_explore_small_room
           COMMAND agm_cli explore ${PROJECT_SOURCE_DIR}/worlds/small_room.yaml
                   -o ${CMAKE_CURRENT_BINARY_DIR}/explore_small_room --max-time 600)
  set_tests_properties(cli_explore_small_room PROPERTIES LABELS "explore;cli"
                       PASS_REGULAR_EXPRESSION "small_room: explored in .* coverage 100%, 0 collisions")
endif()

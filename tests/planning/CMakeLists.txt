agm_add_test(test_planning SOURCES
  test_clearance.cpp test_smooth_path.cpp test_plan_path.cpp test_frontiers.cpp
  LIBS agm_planning LABELS planning SHARDS 2 COST 10)
target_include_directories(test_planning PRIVATE ${PROJECT_SOURCE_DIR}/bench ${CMAKE_CURRENT_SOURCE_DIR})

agm_add_test(test_matching SOURCES test_scan_matcher.cpp test_pose_tracker.cpp test_point_map.cpp test_trajectory_alignment.cpp test_pose_graph.cpp
  LIBS agm_matching LABELS matching SHARDS 2)

agm_add_test(test_sensor SOURCES
  test_ray_traversal.cpp test_cast_ray.cpp test_paper_model.cpp test_beam_model.cpp
  test_cell_update_set.cpp test_cell_stamps.cpp test_scan_marks.cpp test_scan_inserter.cpp test_pose2d.cpp test_ray_update.cpp
  LIBS agm_sensor LABELS sensor)

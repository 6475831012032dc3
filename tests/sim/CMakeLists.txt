# One test binary for agm::sim (a test file per header), and the whole simulated tours of every
# world apart, labelled 'slow'.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
if(AGM_BUILD_UNIT_TESTS)
  agm_add_test(test_sim SOURCES
    test_random.cpp test_geometry.cpp test_odometry.cpp test_lidar.cpp test_box2d_world.cpp
    test_robot.cpp test_waypoint_follower.cpp test_world_file.cpp test_simulator.cpp
    test_image_obstacles.cpp
    LIBS agm_sim opencv_core opencv_imgcodecs LABELS sim SHARDS 2)
endif()
if(AGM_BUILD_SYSTEM_TESTS)
  agm_add_test(test_worlds SOURCES test_worlds.cpp LIBS agm_sim LABELS slow)
endif()
if(TARGET agm_io)
  foreach(test test_sim test_worlds)
    if(TARGET ${test})
      target_compile_definitions(${test} PRIVATE AGM_TEST_HAVE_IO=1)
    endif()
  endforeach()
endif()

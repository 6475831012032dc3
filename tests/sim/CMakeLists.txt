# One test binary per agm::sim header.
agm_add_test(test_random SOURCES test_random.cpp LIBS agm_sim LABELS sim)
agm_add_test(test_geometry SOURCES test_geometry.cpp LIBS agm_sim LABELS sim)
agm_add_test(test_odometry SOURCES test_odometry.cpp LIBS agm_sim LABELS sim)
agm_add_test(test_lidar SOURCES test_lidar.cpp LIBS agm_sim LABELS sim)
agm_add_test(test_box2d_world SOURCES test_box2d_world.cpp LIBS agm_sim LABELS sim)
agm_add_test(test_robot SOURCES test_robot.cpp LIBS agm_sim LABELS sim)
agm_add_test(test_waypoint_follower SOURCES test_waypoint_follower.cpp LIBS agm_sim LABELS sim)
# The world file tests write small ROS maps (and a JPEG) with OpenCV.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
agm_add_test(test_world_file SOURCES test_world_file.cpp
             LIBS agm_sim opencv_core opencv_imgcodecs LABELS sim)
agm_add_test(test_simulator SOURCES test_simulator.cpp LIBS agm_sim LABELS sim)
agm_add_test(test_image_obstacles SOURCES test_image_obstacles.cpp LIBS agm_sim LABELS sim)
# Simulates every world's whole tour: a few seconds in all. agm_add_test passes one label
# through gtest_discover_tests intact, not a list, so this one is only 'slow'.
agm_add_test(test_worlds SOURCES test_worlds.cpp LIBS agm_sim LABELS slow)
# Image worlds read ROS maps through agm::io; without it their tests skip.
if(TARGET agm_io)
  foreach(test test_world_file test_image_obstacles test_worlds)
    target_compile_definitions(${test} PRIVATE AGM_TEST_HAVE_IO=1)
  endforeach()
endif()

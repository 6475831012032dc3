# agm::sim: a Box2D simulator of a differential-drive robot with a 2D lidar, and the world
# files it runs. It knows nothing of maps: it produces poses and LaserScans.
find_package(box2d REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(agm_sim
  box2d_world.cpp
  geometry.cpp
  image_obstacles.cpp
  lidar.cpp
  odometry.cpp
  random.cpp
  robot.cpp
  simulator.cpp
  waypoint_follower.cpp
  world.cpp
  world_file.cpp)
add_library(agm::sim ALIAS agm_sim)
set_target_properties(agm_sim PROPERTIES EXPORT_NAME sim)
target_include_directories(agm_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# Box2D is public because box2d_world.hpp, lidar.hpp and robot.hpp expose b2World and b2Body.
# agm_warnings is build-only: it is not installed, and consumers get no warning flags from agm.
# yaml-cpp (world files) and OpenCV (tracing image outlines) stay inside the library.
target_link_libraries(agm_sim
  PUBLIC agm_sensor box2d::box2d
  PRIVATE yaml-cpp opencv_core opencv_imgproc opencv_imgcodecs $<BUILD_INTERFACE:agm_warnings>)
target_compile_features(agm_sim PUBLIC cxx_std_17)

# Worlds built from ROS map_server maps read them through agm::interop. src/interop is added
# after src/sim, so its target does not exist yet here; the name is resolved at generate time.
if(AGM_BUILD_IO AND EXISTS ${PROJECT_SOURCE_DIR}/src/interop/CMakeLists.txt)
  target_link_libraries(agm_sim PRIVATE agm_interop)
  target_compile_definitions(agm_sim PRIVATE AGM_SIM_HAVE_IO=1)
endif()

# The heavy headers once for the whole library, not once a file.
agm_precompile_headers(agm_sim <Eigen/Core> <Eigen/Geometry> <box2d/box2d.h> <string> <vector>)

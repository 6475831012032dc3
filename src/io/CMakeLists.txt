# agm::io: reading and writing files (ROS maps, CARMEN logs, .agm maps, pictures, OctoMap
# export), on OpenCV for images, yaml-cpp for ROS map YAML and OctoMap for .bt files.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(octomap REQUIRED)

# One source per job; add new readers and writers to this list.
set(AGM_IO_SOURCES
  agm_file.cpp
  atomic_file.cpp
  carmen_log.cpp
  crc32.cpp
  file_checks.cpp
  format.cpp
  map_image.cpp
  octomap_export.cpp
  report.cpp
  ros_export.cpp
  ros_map.cpp
  uniform_file.cpp
)

add_library(agm_io ${AGM_IO_SOURCES})
add_library(agm::io ALIAS agm_io)
set_target_properties(agm_io PROPERTIES EXPORT_NAME io)
target_include_directories(agm_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# OpenCV is PUBLIC because RosMap holds a cv::Mat; yaml-cpp stays an implementation detail
# (but a static agm_io still makes consumers link it, so agmConfig must find yaml-cpp).
# agm_warnings is for building agm only, hence BUILD_INTERFACE: it is never exported.
target_link_libraries(agm_io
  PUBLIC agm_sensor opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE yaml-cpp $<BUILD_INTERFACE:agm_warnings>)
# OctoMap is private too: only octomap_export.cpp includes it, never a public header.
target_link_libraries(agm_io PRIVATE ${OCTOMAP_LIBRARIES})
target_include_directories(agm_io PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_features(agm_io PUBLIC cxx_std_17)

# The heavy headers once for the whole library, not once a file.
target_precompile_headers(agm_io PRIVATE <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp> <string> <vector>)

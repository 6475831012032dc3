# agm::interop: agm's maps to and from other tools' formats: ROS map_server maps (PGM/PNG +
# YAML), pictures (PNG through OpenCV), videos of a map growing (Motion-JPEG AVI through
# OpenCV's VideoWriter), and OctoMap .bt files.
# On agm::io, OpenCV, yaml-cpp and OctoMap.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)
find_package(octomap REQUIRED)

set(AGM_INTEROP_SOURCES
  map_image.cpp
  map_video.cpp
  octomap_export.cpp
  ros_export.cpp
  ros_map.cpp
)

add_library(agm_interop ${AGM_INTEROP_SOURCES})
add_library(agm::interop ALIAS agm_interop)
set_target_properties(agm_interop PROPERTIES EXPORT_NAME interop)
# OpenCV is PUBLIC because RosMap and the pictures are cv::Mat; yaml-cpp stays an
# implementation detail (but a static library still makes consumers link it, so agmConfig
# must find yaml-cpp). OctoMap is private too: only octomap_export.cpp includes it.
target_link_libraries(agm_interop
  PUBLIC agm_io opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
  PRIVATE yaml-cpp ${OCTOMAP_LIBRARIES} $<BUILD_INTERFACE:agm_warnings>)
# The checked whole-file reader is agm::io's (src/io/read_file.hpp), one for every format.
target_include_directories(agm_interop PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/src/io)
target_compile_features(agm_interop PUBLIC cxx_std_17)

agm_precompile_headers(agm_interop <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp> <string> <vector>)

cmake_minimum_required(VERSION 3.16)
project(agm_consumer LANGUAGES CXX)
find_package(agm 0.1 REQUIRED COMPONENTS core io interop mapping)

# The tree alone.
add_executable(agm_consumer main.cpp)
target_link_libraries(agm_consumer PRIVATE agm::core)

# Saving and loading .agm maps with agm::io: no OpenCV, yaml-cpp or OctoMap may reach the link.
add_executable(agm_io_consumer io_main.cpp)
target_link_libraries(agm_io_consumer PRIVATE agm::io)
get_target_property(io_links agm::io INTERFACE_LINK_LIBRARIES)
if(io_links MATCHES "opencv|yaml|octomap|octomath")
  message(FATAL_ERROR "agm::io links ${io_links}; expected the standard library and Eigen only")
endif()

# A ROS map through agm::interop (OpenCV's cv::Mat in its API).
add_executable(agm_interop_consumer interop_main.cpp)
target_link_libraries(agm_interop_consumer PRIVATE agm::interop)

# The mapping pipeline (agm::mapping: the simulator's scans streamed into the maps).
add_executable(agm_mapping_consumer mapping_main.cpp)
target_link_libraries(agm_mapping_consumer PRIVATE agm::mapping)

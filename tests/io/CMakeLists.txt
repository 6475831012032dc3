# One test binary for agm::io and agm::interop (a test file per header); the tests read the shared datasets
# through AGM_SHARED_DIR, and the OctoMap test reads the exported .bt back with OctoMap itself.
find_package(octomap REQUIRED)
agm_add_test(test_io SOURCES
  test_ros_map.cpp test_carmen_log.cpp test_atomic_file.cpp test_agm_file.cpp test_crc32.cpp
  test_map_image.cpp test_map_video.cpp test_ros_export.cpp test_octomap_export.cpp test_format.cpp
  LIBS agm_interop ${OCTOMAP_LIBRARIES} LABELS io SHARDS 2 COST 6)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/src/io ${OCTOMAP_INCLUDE_DIRS})

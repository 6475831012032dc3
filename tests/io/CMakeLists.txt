# One test binary per agm::io header; they read the shared datasets through AGM_SHARED_DIR.
agm_add_test(test_ros_map SOURCES test_ros_map.cpp LIBS agm_io LABELS io)
agm_add_test(test_carmen_log SOURCES test_carmen_log.cpp LIBS agm_io LABELS io)
agm_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS agm_io LABELS io)
agm_add_test(test_agm_file SOURCES test_agm_file.cpp LIBS agm_io LABELS io)
target_include_directories(test_agm_file PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
agm_add_test(test_crc32 SOURCES test_crc32.cpp LIBS agm_io LABELS io)
target_include_directories(test_crc32 PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
agm_add_test(test_map_image SOURCES test_map_image.cpp LIBS agm_io LABELS io)
agm_add_test(test_ros_export SOURCES test_ros_export.cpp LIBS agm_io LABELS io)
# The OctoMap test reads the exported .bt back with OctoMap itself.
find_package(octomap REQUIRED)
agm_add_test(test_octomap_export SOURCES test_octomap_export.cpp
             LIBS agm_io ${OCTOMAP_LIBRARIES} LABELS io)
target_include_directories(test_octomap_export PRIVATE ${OCTOMAP_INCLUDE_DIRS})
agm_add_test(test_format SOURCES test_format.cpp LIBS agm_io LABELS io)
agm_add_test(test_report SOURCES test_report.cpp LIBS agm_io LABELS io)

# One test binary per agm::io header; they read the shared datasets through AGM_SHARED_DIR.
agm_add_test(agm_io_ros_map_test SOURCES ros_map_test.cpp LIBS agm::io LABELS io)
agm_add_test(agm_io_carmen_log_test SOURCES carmen_log_test.cpp LIBS agm::io LABELS io)
# atomic_file.hpp is private to agm_io, so its test looks into src/io.
agm_add_test(agm_io_atomic_file_test SOURCES atomic_file_test.cpp LIBS agm::io LABELS io)
target_include_directories(agm_io_atomic_file_test PRIVATE ${PROJECT_SOURCE_DIR}/src/io)

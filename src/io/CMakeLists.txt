# agm::io: the files agm reads and writes with the standard library alone: .agm maps and the
# flat-grid file, CARMEN logs, atomic writes, CRC-32, the SI number format. A consumer that only
# saves and loads maps links this and nothing else (no OpenCV, yaml-cpp or OctoMap); the
# adapters to those are agm::interop (src/interop).

# One source per job; add new readers and writers to this list.
set(AGM_IO_SOURCES
  agm_file.cpp
  atomic_file.cpp
  carmen_log.cpp
  crc32.cpp
  file_checks.cpp
  format.cpp
  uniform_file.cpp
)

add_library(agm_io ${AGM_IO_SOURCES})
add_library(agm::io ALIAS agm_io)
set_target_properties(agm_io PROPERTIES EXPORT_NAME io)
target_include_directories(agm_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# agm_warnings is for building agm only, hence BUILD_INTERFACE: it is never exported.
target_link_libraries(agm_io PUBLIC agm_sensor PRIVATE $<BUILD_INTERFACE:agm_warnings>)
target_compile_features(agm_io PUBLIC cxx_std_17)

# The heavy headers once for the whole library, not once a file.
agm_precompile_headers(agm_io <Eigen/Core> <Eigen/Geometry> <string> <vector>)

# agm::mapping: the mapping pipeline (runs from the simulator and from logs, the maps a request
# asks for built in one pass, Table 1's figures, the output folder). On agm::io, agm::interop
# (pictures), agm::matching (matched poses) and agm::sim (simulated runs).
add_library(agm_mapping STATIC
  build_maps.cpp
  mapping_folder.cpp
  report.cpp
  runs.cpp)
add_library(agm::mapping ALIAS agm_mapping)
set_target_properties(agm_mapping PROPERTIES EXPORT_NAME mapping POSITION_INDEPENDENT_CODE ON)
target_link_libraries(agm_mapping PUBLIC agm_interop agm_sim agm_matching PRIVATE $<BUILD_INTERFACE:agm_warnings>)
target_compile_features(agm_mapping PUBLIC cxx_std_17)

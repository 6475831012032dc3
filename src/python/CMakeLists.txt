# The 'agm' Python module: pybind11 bindings of the grids, the scan inserter, the queries, the
# files, the simulator, the planner and the explorer. One source per job.
pybind11_add_module(agm_python MODULE
  module.cpp
  convert.cpp
  grid_bindings.cpp
  io_bindings.cpp
  sim_bindings.cpp
  bench_bindings.cpp)
# 'import agm' loads agm<suffix>.so, so the file is named after the module, not the target.
set_target_properties(agm_python PROPERTIES OUTPUT_NAME agm
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(agm_python PRIVATE agm_core agm_sensor agm_planning agm_io agm_sim
                      agm_explore agm_warnings)
# The static libraries the module links must be position independent (agm_explore already is).
set_property(TARGET agm_io agm_sim PROPERTY POSITION_INDEPENDENT_CODE ON)

# Where Debian's python3 looks for packages under the install prefix (/usr/local:
# /usr/local/lib/python3.11/dist-packages is on its sys.path; lib/python3/dist-packages is not).
set(AGM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where 'cmake --install' puts the agm Python module, relative to the prefix")
if(AGM_INSTALL)
  install(TARGETS agm_python LIBRARY DESTINATION ${AGM_PYTHON_INSTALL_DIR})
endif()

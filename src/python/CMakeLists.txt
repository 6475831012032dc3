# The 'agm' Python module: pybind11 bindings of the grids, the scan inserter, the queries, the
# files, the simulator, the planner and the explorer. One source per job.
# NO_EXTRAS: without pybind11's link-time optimisation, which doubles the module's build time
# (a serial LTO link of a minute on this 2-core machine) for no measured gain: the hot code is
# agm's header templates, compiled into the module either way (bench/python_bench.py).
pybind11_add_module(agm_python MODULE NO_EXTRAS
  module.cpp
  convert.cpp
  scan_bindings.cpp
  grid_bindings.cpp
  query_bindings.cpp
  matching_bindings.cpp
  io_bindings.cpp
  sim_bindings.cpp
  mapping_bindings.cpp
  bench_bindings.cpp)
# 'import agm' loads agm<suffix>.so, so the file is named after the module, not the target.
set_target_properties(agm_python PROPERTIES OUTPUT_NAME agm
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(agm_python PRIVATE AGM_VERSION="${PROJECT_VERSION}")
target_link_libraries(agm_python PRIVATE agm_core agm_sensor agm_planning agm_matching agm_io agm_interop agm_sim agm_mapping
                      agm_explore agm_warnings)
# The static libraries the module links must be position independent (agm_explore already is).
set_property(TARGET agm_io agm_interop agm_sim PROPERTY POSITION_INDEPENDENT_CODE ON)

# Where Debian's python3 looks for packages under the install prefix (/usr/local:
# /usr/local/lib/python3.11/dist-packages is on its sys.path; lib/python3/dist-packages is not).
set(AGM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where 'cmake --install' puts the agm Python module, relative to the prefix")
if(AGM_INSTALL)
  install(TARGETS agm_python LIBRARY DESTINATION ${AGM_PYTHON_INSTALL_DIR})
endif()

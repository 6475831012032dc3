# The agm command-line mapper: agm map | log | info | render | export | import | explore | plan.
find_package(CLI11 REQUIRED)

# The commands as a library (agm::cli::run in cli.hpp), so that the tests run them in their own
# process; the binary is main.cpp alone.
add_library(agm_cli_lib STATIC
  cli.cpp
  progress_bar.cpp
  mapping_session.cpp
  command_map.cpp
  command_log.cpp
  command_info.cpp
  command_render.cpp
  command_export.cpp
  command_import.cpp
  command_explore.cpp
  command_plan.cpp)
# `agm --version` prints the project's version, from project(agm VERSION ...).
target_compile_definitions(agm_cli_lib PRIVATE AGM_VERSION="${PROJECT_VERSION}")
target_include_directories(agm_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agm_cli_lib PUBLIC agm_mapping agm_explore CLI11::CLI11
                      PRIVATE agm_warnings)

add_executable(agm_cli main.cpp)
set_target_properties(agm_cli PROPERTIES OUTPUT_NAME agm)
target_link_libraries(agm_cli PRIVATE agm_cli_lib agm_warnings)
install(TARGETS agm_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# CLI11 is header-only and slow to parse: once for every command file.
agm_precompile_headers(agm_cli_lib <CLI/CLI.hpp> <Eigen/Core> <Eigen/Geometry> <string> <vector>)
# The progress bar needs neither CLI11 nor Eigen: loading the 140 MB header image would take
# it from 0.3 s to 6 s.
set_source_files_properties(progress_bar.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

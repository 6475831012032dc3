cmake_minimum_required(VERSION 3.16)
project(agm VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Adaptive 2D occupancy grid maps on a multiway tree")

# Options default to ON only when agm is the top-level project, so a parent
# project that adds agm with add_subdirectory() builds the library alone.
set(AGM_MASTER_PROJECT OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(AGM_MASTER_PROJECT ON)
endif()
option(AGM_BUILD_TESTS "Build the agm tests" ${AGM_MASTER_PROJECT})
option(AGM_BUILD_BENCH "Build the agm benchmarks" ${AGM_MASTER_PROJECT})
option(AGM_BUILD_TOOLS "Build the agm command-line mapper" ${AGM_MASTER_PROJECT})
option(AGM_BUILD_SIM "Build agm::sim (Box2D simulator)" ON)
option(AGM_BUILD_IO "Build agm::io (.agm, CARMEN logs) and agm::interop (ROS maps, images, OctoMap)" ON)
option(AGM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(AGM_INSTALL "Generate the install target" ${AGM_MASTER_PROJECT})
option(AGM_BUILD_FUZZ "Build the libFuzzer targets (clang only; instruments every target)" OFF)
# Unity builds: each target's sources compiled as one translation unit (AGM_UNITY_BATCH 0; n
# compiles them n at a time), so the heavy headers (Eigen, OpenCV, CLI11, pybind11, GoogleTest)
# are parsed, and the inline code every file uses (the tree, Eigen, GoogleTest's) instantiated
# and optimised, once a target, not once a file. A clean build takes about 40% less time than
# file by file; one unit a target took the sanitizer build from 554 s to 457 s of compiler time
# against batches of 4 (test_sensor's 8 files: 45 s in three units, 35 s in one).
option(AGM_UNITY_BUILD "Compile each target's sources in batches of AGM_UNITY_BATCH" ON)
set(AGM_UNITY_BATCH 0 CACHE STRING "Sources per unity translation unit (0: all of a target's)")
if(AGM_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${AGM_UNITY_BATCH})
endif()
# agm_precompile_headers(target headers...): the heavy headers precompiled once for a target
# that compiles as several translation units. A target compiled as one (a unity build's
# default) would only pay for the precompiled header's own compile, 3-4 s a target.
function(agm_precompile_headers target)
  if(NOT AGM_UNITY_BUILD OR NOT AGM_UNITY_BATCH EQUAL 0)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# The Python module (src/python) is built when pybind11 is found, with Debian's interpreter:
# the 'python3' on PATH may be another one (a pyenv shim) that cannot see Debian's NumPy.
# The fuzz build never builds it (an extension does not load into an instrumented process).
if(NOT DEFINED AGM_BUILD_PYTHON OR AGM_BUILD_PYTHON)
  if(NOT AGM_BUILD_FUZZ)
    if(EXISTS /usr/bin/python3)
      set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the agm module is built for")
      set(PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "The Python the agm module is built for")
    endif()
    find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
    if(Python_FOUND)
      find_package(pybind11 2.6 CONFIG QUIET)
    endif()
  endif()
endif()
if(pybind11_FOUND AND NOT AGM_BUILD_FUZZ)
  option(AGM_BUILD_PYTHON "Build the 'agm' Python module (pybind11, NumPy)" ON)
elseif(NOT DEFINED CACHE{AGM_BUILD_PYTHON})
  # Not cached, so that a later configure (after installing pybind11-dev) looks again.
  set(AGM_BUILD_PYTHON OFF)
  if(NOT AGM_BUILD_FUZZ)
    message(STATUS "agm: pybind11 or the Python development files not found; the Python module is not built")
  endif()
else()
  option(AGM_BUILD_PYTHON "Build the 'agm' Python module (pybind11, NumPy)" OFF)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# The fuzz build (scripts/fuzz.sh) compiles every agm library with the sanitizers and the
# fuzzer's coverage too, so a bug anywhere under a fuzz target is found and reported.
if(AGM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AGM_BUILD_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # AGM_FUZZ_COVERAGE=OFF (scripts/test.sh, whose fuzz runs are a few seconds of smoke) leaves
  # the libraries without the fuzzer's coverage: 10% less compile time, faster tests, and
  # libFuzzer then steers by the fuzz targets' own coverage only.
  option(AGM_FUZZ_COVERAGE "Instrument every agm library for the fuzzer's coverage too" ON)
  if(AGM_FUZZ_COVERAGE)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Warnings apply to agm's own targets only, never to its consumers.
add_library(agm_warnings INTERFACE)
# (clang's -Wpedantic also rejects GoogleTest's own TYPED_TEST_SUITE(Suite, Types) expansion.)
target_compile_options(agm_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<CXX_COMPILER_ID:Clang>:-Wno-gnu-zero-variadic-macro-arguments>
                       $<$<BOOL:${AGM_WARNINGS_AS_ERRORS}>:-Werror>)

# agm::core: the tree, codes and log-odds. Header-only; standard library and Eigen.
add_library(agm_core INTERFACE)
add_library(agm::core ALIAS agm_core)
set_target_properties(agm_core PROPERTIES EXPORT_NAME core)
target_include_directories(agm_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(agm_core INTERFACE Eigen3::Eigen)
target_compile_features(agm_core INTERFACE cxx_std_17)

# agm::sensor: scans, inverse sensor models, ray traversal. Header-only, on agm::core.
add_library(agm_sensor INTERFACE)
add_library(agm::sensor ALIAS agm_sensor)
set_target_properties(agm_sensor PROPERTIES EXPORT_NAME sensor)
target_link_libraries(agm_sensor INTERFACE agm_core)

# agm::planning: clearance, path planning, frontiers. Header-only, on agm::core and agm::sensor.
add_library(agm_planning INTERFACE)
add_library(agm::planning ALIAS agm_planning)
set_target_properties(agm_planning PROPERTIES EXPORT_NAME planning)
target_link_libraries(agm_planning INTERFACE agm_sensor)

# agm::matching: scan-to-map matching (branch and bound, Gauss-Newton). Header-only, on
# agm::core and agm::sensor.
add_library(agm_matching INTERFACE)
add_library(agm::matching ALIAS agm_matching)
set_target_properties(agm_matching PROPERTIES EXPORT_NAME matching)
target_link_libraries(agm_matching INTERFACE agm_core agm_sensor)

# Three export sets, by what their consumers must have installed: the standard library and
# Eigen (agmTargets), OpenCV, yaml-cpp and OctoMap (agmInteropTargets), Box2D as well
# (agmSimTargets). agmConfig.cmake loads the last two only when those packages are found, so
# a consumer of agm::io alone needs none of them.
set(AGM_EXPORTED_TARGETS agm_core agm_sensor agm_planning agm_matching)
set(AGM_INTEROP_TARGETS "")
set(AGM_SIM_TARGETS "")
if(AGM_BUILD_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/CMakeLists.txt)
  add_subdirectory(src/sim)
  add_subdirectory(src/explore)
  set(AGM_SIM_TARGETS agm_sim agm_explore)
endif()
if(AGM_BUILD_IO AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/CMakeLists.txt)
  add_subdirectory(src/io)
  add_subdirectory(src/interop)
  list(APPEND AGM_EXPORTED_TARGETS agm_io)
  set(AGM_INTEROP_TARGETS agm_interop)
  if(AGM_BUILD_SIM)
    add_subdirectory(src/mapping)
    list(APPEND AGM_SIM_TARGETS agm_mapping)
  endif()
endif()
if(AGM_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "AGM_BUILD_PYTHON is ON but pybind11 (Debian: pybind11-dev) or Python "
                        "development files (python3-dev) were not found")
  endif()
  if(NOT AGM_BUILD_SIM OR NOT AGM_BUILD_IO)
    message(FATAL_ERROR "AGM_BUILD_PYTHON needs AGM_BUILD_SIM and AGM_BUILD_IO")
  endif()
  add_subdirectory(src/python)
endif()
if(AGM_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(AGM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AGM_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(AGM_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(AGM_INSTALL)
  include(CMakePackageConfigHelpers)
  set(AGM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/agm)
  install(DIRECTORY include/agm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  foreach(export_set agmTargets agmInteropTargets agmSimTargets)
    if(export_set STREQUAL "agmTargets")
      set(targets ${AGM_EXPORTED_TARGETS})
    elseif(export_set STREQUAL "agmInteropTargets")
      set(targets ${AGM_INTEROP_TARGETS})
    else()
      set(targets ${AGM_SIM_TARGETS})
    endif()
    if(targets)
      install(TARGETS ${targets} EXPORT ${export_set}
              ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
              LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
              RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
      install(EXPORT ${export_set} NAMESPACE agm:: DESTINATION ${AGM_CMAKE_DIR})
    endif()
  endforeach()
  configure_package_config_file(cmake/agmConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/agmConfig.cmake INSTALL_DESTINATION ${AGM_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/agmConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/agmConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/agmConfigVersion.cmake
          DESTINATION ${AGM_CMAKE_DIR})
endif()

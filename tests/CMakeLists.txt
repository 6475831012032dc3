find_package(GTest REQUIRED)
# Two sets of tests, chosen apart so that scripts/test.sh compiles each once: its sanitizer
# build has the unit tests only (AGM_BUILD_SYSTEM_TESTS=OFF), its Release build everything else
# (AGM_BUILD_UNIT_TESTS=OFF). Compiling the unit tests in both was a third of its time.
#  - unit: each library folder's binary, the bad-input corpus, the CLI's files, folders and
#    refusals; quick.
#  - system: whole simulated tours (label 'slow'), the CLI's whole maps and the README's examples. The Python tests
#    (AGM_BUILD_PYTHON) and the installed package's (AGM_INSTALL) have their own switches.
option(AGM_BUILD_UNIT_TESTS "Build the unit tests (library folders, bad inputs, the CLI)" ON)
option(AGM_BUILD_SYSTEM_TESTS "Build the system tests (whole simulated tours, the README's examples)" ON)
include(GoogleTest)

# ctest runs each gtest case as its own process by default (a failure names its case). With
# AGM_TEST_EACH_CASE=OFF (scripts/test.sh) it runs each binary once, in SHARDS processes
# (GoogleTest's GTEST_TOTAL_SHARDS), so that a binary's cases share what it makes once (a
# simulated run) and the suite does not start ~360 processes, each loading OpenCV.
option(AGM_TEST_EACH_CASE "Register every gtest case as its own ctest test" ON)

# agm_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [SHARDS n] [COST seconds]) builds one test
# binary from a folder's test files (one file per header under test) and registers its gtest
# cases with ctest. COST (the seconds a shard takes, roughly) lets `ctest -j` start the long
# ones first on a fresh build folder, which has no timings of its own yet.
# One binary a folder, instead of one a file: the build links and parses GoogleTest and Eigen
# a few times, not forty (precompiled for it when it compiles as several units).
function(agm_add_test name)
  cmake_parse_arguments(ARG "" "SHARDS;COST" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} agm_warnings GTest::gtest_main)
  list(LENGTH ARG_SOURCES source_count)
  if(source_count GREATER 1)
    agm_precompile_headers(${name} <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
                              <string> <vector> <functional>)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    AGM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AGM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  if(AGM_TEST_EACH_CASE)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS "${ARG_LABELS}")
  else()
    if(NOT ARG_SHARDS)
      set(ARG_SHARDS 1)
    endif()
    math(EXPR last "${ARG_SHARDS} - 1")
    foreach(shard RANGE ${last})
      set(test_name ${name})
      if(ARG_SHARDS GREATER 1)
        set(test_name ${name}_${shard})
      endif()
      add_test(NAME ${test_name} COMMAND ${name})
      set_tests_properties(${test_name} PROPERTIES LABELS "${ARG_LABELS}"
        ENVIRONMENT "GTEST_TOTAL_SHARDS=${ARG_SHARDS};GTEST_SHARD_INDEX=${shard}")
      if(ARG_COST)
        set_tests_properties(${test_name} PROPERTIES COST ${ARG_COST})
      endif()
    endforeach()
  endif()
endfunction()

if(AGM_BUILD_UNIT_TESTS)
  add_subdirectory(core)
  add_subdirectory(sensor)
  add_subdirectory(planning)
  add_subdirectory(mapping)
  add_subdirectory(matching)
  if(AGM_BUILD_IO)
    add_subdirectory(io)
  endif()
  add_subdirectory(bad_inputs)
endif()
# cli holds unit tests (refusals, files, the bad-input corpus) and whole maps (system); its
# CMakeLists chooses.
if(AGM_BUILD_TOOLS)
  add_subdirectory(cli)
endif()
# sim and explore hold unit tests and slow ones; their CMakeLists choose.
if(AGM_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(explore)
endif()
if(AGM_BUILD_SYSTEM_TESTS)
  add_subdirectory(readme)
endif()
if(AGM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(AGM_INSTALL)
  add_subdirectory(package)
endif()

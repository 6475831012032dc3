# Google Benchmark comparisons: the same scans into every map type, in one binary, with
# OctoMap's quadtree slice built beside ours (Bonxai's benchmark_octomap.cpp pattern).
find_package(benchmark REQUIRED)
find_package(octomap REQUIRED)

# The textbook grid's insertion, compiled apart from agm's code: its object changes only with
# the two small headers it reads, and its functions start on a page, so the low twelve bits of its code's
# addresses (what cache sets and branch predictors index by) stay put however the link moves
# it. Aligned to 64 bytes only, it still ran 3% to 4% slower in one of two binaries whose agm
# code differed (textbook_grid.cpp).
add_library(agm_bench_textbook STATIC textbook_grid.cpp)
target_include_directories(agm_bench_textbook PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agm_bench_textbook PUBLIC agm_sensor PRIVATE agm_warnings)
set_target_properties(agm_bench_textbook PROPERTIES UNITY_BUILD OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(agm_bench_textbook PRIVATE -falign-functions=4096)
endif()

add_library(agm_bench_support STATIC
  datasets.cpp
  octomap_slice.cpp
  map_runs.cpp)
target_include_directories(agm_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(agm_bench_support PUBLIC agm_mapping agm_bench_textbook ${OCTOMAP_LIBRARIES}
                      PRIVATE agm_warnings)
target_compile_definitions(agm_bench_support PUBLIC
  AGM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AGM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(agm_bench bench_insert.cpp bench_queries.cpp bench_planning.cpp bench_matching.cpp)
target_link_libraries(agm_bench PRIVATE agm_bench_support agm_planning agm_matching benchmark::benchmark_main agm_warnings)

add_executable(agm_table1 table1.cpp)
target_link_libraries(agm_table1 PRIVATE agm_bench_support agm_warnings)

# The tree-guided explorer against Yamauchi's nearest-frontier explorer on a flat grid.
add_executable(agm_explore_compare explore_compare.cpp flat_explorer.cpp)
target_link_libraries(agm_explore_compare PRIVATE agm_explore agm_warnings)

if(AGM_BUILD_TESTS)
  # A quick filtered run keeps the benchmarks compiling and running; the full run is not CI's.
  add_test(NAME bench_smoke COMMAND agm_bench --benchmark_filter=small_room
           --benchmark_min_time=0.01)
  add_test(NAME table1_smoke COMMAND agm_table1 --world ${PROJECT_SOURCE_DIR}/worlds/small_room.yaml
           --out ${CMAKE_CURRENT_BINARY_DIR}/table1_smoke --repeats 1)
  # The tables in bench/README.md are bench_table.py's output for the recorded results.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  foreach(doc bench/README.md README.md)
    string(MAKE_C_IDENTIFIER ${doc} doc_name)
    add_test(NAME bench_tables_${doc_name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_table.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/results/bench.json --check ${PROJECT_SOURCE_DIR}/${doc})
    set_tests_properties(bench_tables_${doc_name} PROPERTIES LABELS bench)
  endforeach()
  set_tests_properties(bench_smoke table1_smoke PROPERTIES LABELS bench)
  # A benchmark that checks its answers (the textbook grid's queries against UniformGrid's)
  # reports a mismatch with SkipWithError, which Google Benchmark prints but does not exit on.
  set_tests_properties(bench_smoke PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
  set_tests_properties(table1_smoke PROPERTIES PASS_REGULAR_EXPRESSION "adaptive N=9")
  # Both explorers map the small room completely.
  add_test(NAME explore_compare_smoke COMMAND agm_explore_compare --max-time 600
           ${PROJECT_SOURCE_DIR}/worlds/small_room.yaml)
  set_tests_properties(explore_compare_smoke PROPERTIES LABELS bench PASS_REGULAR_EXPRESSION
    "small_room \\| tree N=9 \\(agm::explore\\) \\| 100\\.00%.*small_room \\| flat nearest frontier \\| 100\\.00%")
endif()

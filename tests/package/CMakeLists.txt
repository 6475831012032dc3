# Proves the installed package works: install agm into a staging prefix, then configure,
# build and run a separate consumer project that only does find_package(agm).
set(AGM_STAGE ${CMAKE_CURRENT_BINARY_DIR}/stage)
set(AGM_CONSUMER_BUILD ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
add_test(NAME package_install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${AGM_STAGE})
# The consumer is built as agm was (its generator, compiler and Release flags: -O1 in
# scripts/test.sh, where CMake's -O3 made this the Release suite's second-longest test),
# afresh each time (a build folder made by an earlier generator is not reused).
set(AGM_CONSUMER_FRESH)
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.24)
  set(AGM_CONSUMER_FRESH --fresh)
endif()
add_test(NAME package_consumer_configure
         COMMAND ${CMAKE_COMMAND} ${AGM_CONSUMER_FRESH} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -B ${AGM_CONSUMER_BUILD} -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_PREFIX_PATH=${AGM_STAGE} -DCMAKE_BUILD_TYPE=Release
                 "-DCMAKE_CXX_FLAGS_RELEASE=${CMAKE_CXX_FLAGS_RELEASE}")
add_test(NAME package_consumer_build COMMAND ${CMAKE_COMMAND} --build ${AGM_CONSUMER_BUILD})
add_test(NAME package_consumer_run COMMAND ${AGM_CONSUMER_BUILD}/agm_consumer)
# COST: the consumer's build is long; its chain starts first.
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP agm_stage LABELS package COST 20)
set_tests_properties(package_consumer_configure PROPERTIES FIXTURES_REQUIRED agm_stage
                     FIXTURES_SETUP agm_consumer_cfg LABELS package)
set_tests_properties(package_consumer_build PROPERTIES FIXTURES_REQUIRED agm_consumer_cfg
                     FIXTURES_SETUP agm_consumer_bin LABELS package)
set_tests_properties(package_consumer_run PROPERTIES FIXTURES_REQUIRED agm_consumer_bin
                     PASS_REGULAR_EXPRESSION "consumer ok" LABELS package)
# The .agm round trip through agm::io alone (its consumer's configure fails if OpenCV, yaml-cpp
# or OctoMap reach agm::io's link), and a ROS map through agm::interop.
add_test(NAME package_io_consumer_run COMMAND ${AGM_CONSUMER_BUILD}/agm_io_consumer
                                              ${AGM_CONSUMER_BUILD}/io_consumer.agm)
set_tests_properties(package_io_consumer_run PROPERTIES FIXTURES_REQUIRED agm_consumer_bin
                     PASS_REGULAR_EXPRESSION "io consumer ok" LABELS package)
add_test(NAME package_interop_consumer_run COMMAND ${AGM_CONSUMER_BUILD}/agm_interop_consumer)
set_tests_properties(package_interop_consumer_run PROPERTIES FIXTURES_REQUIRED agm_consumer_bin
                     PASS_REGULAR_EXPRESSION "interop consumer ok" LABELS package)
add_test(NAME package_mapping_consumer_run COMMAND ${AGM_CONSUMER_BUILD}/agm_mapping_consumer
                                                   ${PROJECT_SOURCE_DIR}/worlds/small_room.yaml)
set_tests_properties(package_mapping_consumer_run PROPERTIES FIXTURES_REQUIRED agm_consumer_bin
                     PASS_REGULAR_EXPRESSION "mapping consumer ok" LABELS package)

# The Python module's pytest suite, run by the interpreter the module was built for
# (Debian's /usr/bin/python3), against the module in the build tree. agm_py_reference does
# the same work through the C++ API, for the tests to compare with.
add_executable(agm_py_reference reference.cpp)
target_link_libraries(agm_py_reference PRIVATE agm_sensor agm_planning agm_matching agm_io agm_interop agm_sim agm_warnings)

add_test(NAME python_tests
         COMMAND ${Python_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# COST: the longest test of the Release suite, started first.
set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 900 COST 30 ENVIRONMENT
  "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=$<TARGET_FILE_DIR:agm_python>;AGM_PY_REFERENCE=$<TARGET_FILE:agm_py_reference>;AGM_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared;AGM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The installed module: tests/package installs agm into a staging prefix (fixture agm_stage);
# the module must be in that prefix's dist-packages and import from there.
if(AGM_INSTALL)
  set(AGM_STAGED_PYTHON ${PROJECT_BINARY_DIR}/tests/package/stage/${AGM_PYTHON_INSTALL_DIR})
  add_test(NAME python_installed
           COMMAND ${Python_EXECUTABLE} -c
                   "import sys, agm; assert agm.__file__.startswith(sys.argv[1]), agm.__file__; print('installed agm', agm.__version__, 'at', agm.__file__)"
                   ${AGM_STAGED_PYTHON})
  set_tests_properties(python_installed PROPERTIES FIXTURES_REQUIRED agm_stage LABELS "python;package"
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${AGM_STAGED_PYTHON}"
                       PASS_REGULAR_EXPRESSION "installed agm")
endif()

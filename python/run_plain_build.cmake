# Builds the Python module alone in a plain Release tree and runs its pytest suite there (for a sanitized
# build, which cannot load the module into Python). -DSOURCE_DIR, -DBUILD_DIR, -DGENERATOR. Says "the Python
# suite is skipped" (the test's skip expression) when the configure step found no Python with pybind11 and numpy.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BUILD_DIR} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
                        -DACDA_BUILD_APPS=OFF -DACDA_BUILD_TESTS=OFF -DACDA_BUILD_BENCHMARKS=OFF
                        -DACDA_WITH_CERES=OFF -DACDA_WITH_NLOPT=OFF -DACDA_SANITIZE=OFF
                RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "configuring the plain build of the Python module failed")
endif()
load_cache(${BUILD_DIR} READ_WITH_PREFIX cached_ ACDA_PYTHON_MODULE)
if(NOT cached_ACDA_PYTHON_MODULE)
  message("no Python 3 with pybind11 and numpy: the Python suite is skipped (scripts/setup installs them)")
  return()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target acda_python RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "building the Python module failed")
endif()
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${BUILD_DIR} -L python --output-on-failure
                RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "the Python suite failed")
endif()

# The Python module `acda` (pybind11, from Debian's pybind11-dev), for an interpreter that has numpy: the
# first of $ACDA_PYTHON, /usr/bin/python3 and python3 on PATH that imports pybind11 and numpy. Without one
# the module is skipped, and said so. The package is built into <build>/python/acda (import it with
# PYTHONPATH=<build>/python) and installed into the interpreter's purelib layout under the prefix.
# Under ACDA_SANITIZE the module links the sanitizers' shared runtime, and the suite runs the interpreter with
# that runtime preloaded (an interpreter not built with it cannot load it later), leak detection off (the
# interpreter's own allocations at exit are not ours).
set(candidates)
if(DEFINED ENV{ACDA_PYTHON})
  list(APPEND candidates $ENV{ACDA_PYTHON})
endif()
list(APPEND candidates /usr/bin/python3 python3)
set(ACDA_PYTHON_INTERPRETER "")
foreach(candidate IN LISTS candidates)
  find_program(found_${candidate} NAMES ${candidate} NO_CACHE)
  if(found_${candidate})
    execute_process(COMMAND ${found_${candidate}} -c "import pybind11, numpy" RESULT_VARIABLE missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(ACDA_PYTHON_INTERPRETER ${found_${candidate}})
      break()
    endif()
  endif()
endforeach()
if(NOT ACDA_PYTHON_INTERPRETER)
  message(STATUS "acda: no Python 3 with pybind11 and numpy (scripts/setup installs Debian's): the Python module is not built")
  return()
endif()
set(Python_EXECUTABLE ${ACDA_PYTHON_INTERPRETER})
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "acda: pybind11's CMake package not found (Debian: pybind11-dev): the Python module is not built")
  return()
endif()
message(STATUS "acda: the Python module for ${ACDA_PYTHON_INTERPRETER}")


set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/acda)
if(NOT TARGET acda_app)
  message(STATUS "acda: the Python module needs the command line's library (ACDA_BUILD_APPS): not built")
  return()
endif()
pybind11_add_module(acda_python MODULE src/module.cpp src/bind_uq.cpp src/bind_config_sim.cpp src/bind_control.cpp
                    src/bind_model.cpp src/bind_estimation.cpp src/bind_studies.cpp src/study_tables.cpp
                    src/bind_maneuver_process.cpp src/bind_uq_compare.cpp src/python_expectation.cpp src/bind_uq_backends.cpp
                    src/bind_network.cpp src/bind_python_estimator.cpp)
# The suite compares simulate() with `acda simulate` when it is told where the command is, and the tutorial's
# printed numbers with the page's when the build is the page's (ACDA_BUILD: compiler, build type, sanitizers).
set(build_description "${CMAKE_CXX_COMPILER_ID} ${CMAKE_BUILD_TYPE}")
if(ACDA_SANITIZE)
  string(APPEND build_description " sanitized")
endif()
set(suite_environment PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1
                      ACDA_EXECUTABLE=$<TARGET_FILE:acda> "ACDA_BUILD=${build_description}")
if(ACDA_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_link_options(acda_python PRIVATE -shared-libasan)
    set(runtime_name libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
  else()
    set(runtime_name libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime_name} OUTPUT_VARIABLE sanitizer_runtime
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND suite_environment LD_PRELOAD=${sanitizer_runtime} ASAN_OPTIONS=detect_leaks=0)
endif()
set_target_properties(acda_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# The config file's keys and messages are the command line's (acda_app); the libraries are built
# position-independent for it (CMakeLists.txt).
target_link_libraries(acda_python PRIVATE acda_app acda_warnings)
target_compile_definitions(acda_python PRIVATE ACDA_VERSION="${PROJECT_VERSION}")
# pybind11's headers, which every binding file includes, parsed once for the module instead of once per file.
target_precompile_headers(acda_python PRIVATE <pybind11/pybind11.h> <pybind11/stl.h> <pybind11/numpy.h>
                          <pybind11/eigen.h> <pybind11/functional.h>)
# The package: the module, its __init__.py and its stubs (acda_python_package, what scripts/build builds).
add_custom_command(OUTPUT ${package_dir}/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/acda/__init__.py ${package_dir}/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/acda/__init__.py)
set(package_outputs ${package_dir}/__init__.py)

# The interpreter's purelib directory under a prefix: lib/python3.X/site-packages, or on Debian, whose default
# scheme adds local/ (for pip), lib/python3.X/dist-packages, which is on sys.path for the prefix /usr/local.
execute_process(COMMAND ${ACDA_PYTHON_INTERPRETER} -c [=[
import sysconfig
scheme = sysconfig.get_default_scheme()
path = sysconfig.get_path("purelib", scheme, vars={"base": "", "platbase": ""}).lstrip("/")
print(path[len("local/"):] if scheme == "posix_local" and path.startswith("local/") else path)
]=] OUTPUT_VARIABLE python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS acda_python LIBRARY DESTINATION ${python_site}/acda)
install(FILES acda/__init__.py DESTINATION ${python_site}/acda)

# The type stubs (.pyi), written from the built package by mypy's stubgen (Debian: mypy) whenever it changes.
execute_process(COMMAND ${ACDA_PYTHON_INTERPRETER} -c "import mypy.stubgen" RESULT_VARIABLE no_stubgen OUTPUT_QUIET
                ERROR_QUIET)
if(no_stubgen EQUAL 0)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/stubs.stamp
                     COMMAND ${CMAKE_COMMAND} -E env ${suite_environment} ${ACDA_PYTHON_INTERPRETER}
                             ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py ${CMAKE_CURRENT_BINARY_DIR}
                     COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/stubs.stamp
                     DEPENDS acda_python ${package_dir}/__init__.py ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py
                     COMMENT "Type stubs of the Python module")
  list(APPEND package_outputs ${CMAKE_CURRENT_BINARY_DIR}/stubs.stamp)
  install(DIRECTORY ${package_dir}/ DESTINATION ${python_site}/acda FILES_MATCHING PATTERN "*.pyi")
else()
  message(STATUS "acda: ${ACDA_PYTHON_INTERPRETER} has no mypy (Debian: mypy): the module gets no type stubs")
endif()
add_custom_target(acda_python_package ALL DEPENDS acda_python ${package_outputs})


# The pytest suite, label "python": against the built package, with the same interpreter.
execute_process(COMMAND ${ACDA_PYTHON_INTERPRETER} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET
                ERROR_QUIET)
if(no_pytest EQUAL 0)
  add_test(NAME python_suite
           COMMAND ${CMAKE_COMMAND} -E env ${suite_environment} ${ACDA_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_suite PROPERTIES LABELS python)
  # examples/python, as a user runs it (fewer realisations), where the interpreter has matplotlib.
  execute_process(COMMAND ${ACDA_PYTHON_INTERPRETER} -c "import matplotlib" RESULT_VARIABLE no_matplotlib
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_matplotlib EQUAL 0)
    add_test(NAME python_example
             COMMAND ${CMAKE_COMMAND} -E env ${suite_environment} ${ACDA_PYTHON_INTERPRETER}
                     ${PROJECT_SOURCE_DIR}/examples/python/first_study.py --realizations 8
                     --out ${CMAKE_CURRENT_BINARY_DIR}/example)
    set_tests_properties(python_example PROPERTIES LABELS python)
  endif()
else()
  message(STATUS "acda: ${ACDA_PYTHON_INTERPRETER} has no pytest (Debian: python3-pytest): no Python tests")
endif()

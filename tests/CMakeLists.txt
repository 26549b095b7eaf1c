# One GoogleTest executable per folder of tests/ (test_<folder>), mirroring lib/ modules, solvers and apps.
# A folder named after a lib module links that module alone (acda_<module>), so a test also checks the
# module's place in the layering.
find_package(GTest REQUIRED)
include(GoogleTest)

# Suites whose tests all read one study computed once per process (a function-local static): ctest runs
# each of them as one test, one process, instead of one process per test computing the study again.
set(ACDA_SHARED_STUDY_SUITES EstimationStudy TableOne TableTwo ReproduceRun PositionBoundStudy)
list(TRANSFORM ACDA_SHARED_STUDY_SUITES APPEND ".*" OUTPUT_VARIABLE shared_study_patterns)
list(JOIN shared_study_patterns ":" shared_study_filter)
# The quick tier (./scripts/test quick): the test executables, built by this target; ctest runs the unit tests
# of every module and leaves out the labels apps (end to end), statistical (the shared studies), fuzz and
# consumer.
add_custom_target(acda_quick_tests)
file(GLOB ACDA_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${ACDA_TEST_DIRS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(folder ${dir} NAME)
  if(folder STREQUAL "fuzz")
    continue()  # tests/fuzz/CMakeLists.txt, below
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  if(folder STREQUAL "apps")
    if(NOT TARGET acda)
      continue()
    endif()
    set(under_test acda_app)
  elseif(folder STREQUAL "hardening")
    set(under_test acda_sim)  # bad measurement streams through every estimator and controller
  elseif(TARGET acda_${folder})
    set(under_test acda_${folder})
  elseif(TARGET acda_solvers_${folder})
    set(under_test acda_solvers_${folder})
  else()
    message(STATUS "tests/${folder}: nothing to test against (not built), skipped")
    continue()
  endif()
  add_executable(test_${folder} ${sources})
  # GoogleTest's and Eigen's headers parsed once per test executable instead of once per file: under the
  # sanitizers of scripts/build test they are about 40 % of a test file's compile time.
  target_precompile_headers(test_${folder} PRIVATE <gtest/gtest.h> <Eigen/Core>)
  target_link_libraries(test_${folder} PRIVATE ${under_test} GTest::gtest GTest::gmock GTest::gtest_main acda_warnings)
  if(folder STREQUAL "hardening" AND TARGET acda_solvers_newton)
    target_link_libraries(test_${folder} PRIVATE acda_solvers_newton)  # a real fitter behind the controller
  endif()
  if(folder STREQUAL "studies" OR folder STREQUAL "apps")
    # The studies name their solvers: every test sees the back-ends registered, as the acda executable does.
    target_sources(test_${folder} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/registered_solvers.cpp)
    target_link_libraries(test_${folder} PRIVATE acda_solvers)
  endif()
  if(folder STREQUAL "apps")
    target_compile_definitions(test_${folder} PRIVATE ACDA_EXECUTABLE="$<TARGET_FILE:acda>"
                               ACDA_PUBLISHED_TOML="${PROJECT_SOURCE_DIR}/papers/liu2020/published.toml")
    add_dependencies(test_${folder} acda)
  endif()
  add_dependencies(acda_quick_tests test_${folder})  # test_apps too: built, so that ctest knows its tests
  gtest_discover_tests(test_${folder} TEST_FILTER "-${shared_study_filter}" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${folder})
  foreach(suite ${ACDA_SHARED_STUDY_SUITES})
    foreach(source ${sources})
      file(STRINGS ${source} suite_tests REGEX "^TEST(_F)?\\(${suite},")
      if(suite_tests)
        add_test(NAME ${suite}.all COMMAND test_${folder} --gtest_filter=${suite}.*)
        # The longest tests: started first, so that they do not run alone at the end (ctest --parallel).
        set_tests_properties(${suite}.all PROPERTIES LABELS "${folder};statistical" COST 1000)
        break()
      endif()
    endforeach()
  endforeach()
endforeach()

# Every public header compiles on its own: one generated translation unit per header, built with the tests.
file(GLOB_RECURSE ACDA_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/lib/include/acda/*.hpp ${PROJECT_SOURCE_DIR}/solvers/*/include/acda/*.hpp)
set(ACDA_HEADER_UNITS)
foreach(header ${ACDA_PUBLIC_HEADERS})
  string(REGEX REPLACE "^(lib|solvers/[a-z]+)/include/" "" include_path ${header})
  string(MAKE_C_IDENTIFIER ${include_path} unit)
  set(unit_file ${CMAKE_CURRENT_BINARY_DIR}/header_units/${unit}.cpp)
  file(CONFIGURE OUTPUT ${unit_file} CONTENT "#include \"${include_path}\"\n")
  list(APPEND ACDA_HEADER_UNITS ${unit_file})
endforeach()
add_library(acda_header_check OBJECT ${ACDA_HEADER_UNITS})
target_link_libraries(acda_header_check PRIVATE acda::core acda::solvers acda_warnings)
# The check is that each header compiles on its own: no optimisation, sanitizer or debug information is needed
# for that, and without them the units compile in about half the time.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(acda_header_check PRIVATE -O0 -g0 -fno-sanitize=all)
endif()
foreach(backend newton ceres nlopt)
  if(TARGET acda_solvers_${backend})
    target_link_libraries(acda_header_check PRIVATE acda_solvers_${backend})
  endif()
endforeach()

# Nothing of Ceres or NLopt in acda::core's interface: no lib header includes them.
add_test(NAME core_headers_include_no_solver
         COMMAND ${CMAKE_COMMAND} -DHEADER_DIR=${PROJECT_SOURCE_DIR}/lib/include -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_no_solver_includes.cmake)

# The API reference (docs/Doxyfile, as ./scripts/docs builds it) has no doxygen warning: every public name is
# documented and every comment is well formed. Only where doxygen is installed.
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  add_test(NAME api_reference_has_no_warnings COMMAND ${DOXYGEN_EXECUTABLE} docs/Doxyfile
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(api_reference_has_no_warnings PROPERTIES LABELS docs
                       ENVIRONMENT ACDA_DOCS_OUT=${CMAKE_CURRENT_BINARY_DIR}/api_reference)
endif()

# Fuzzing of the text acda reads from users (config files, distribution specs): tests/fuzz/CMakeLists.txt.
add_subdirectory(fuzz)

# The installed package, used from outside: `cmake --install` of this tree into a fresh prefix, then an example
# configured (find_package(acda)), built with the same compiler, generator, build type and sanitizer flags,
# and run (tests/consumer/run_consumer.cmake). examples/consumer uses the library (a flight, an MPCM mean, a filter, a Ceres fit); examples/framework extends
# it (its own backend and controller, registered by name, in the library's studies). Each prints what its
# expected_output.txt matches.
if(TARGET acda_solvers_ceres)
  string(REPLACE ";" " " consumer_flags "${ACDA_SANITIZE_FLAGS}")
  foreach(example consumer framework)
    set(executable acda_consumer)
    if(example STREQUAL "framework")
      set(executable acda_framework_example)
    endif()
    add_test(NAME ${example}_example_installed
             COMMAND ${CMAKE_COMMAND} -DEXAMPLE=${example} -DEXECUTABLE=${executable} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                     -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${example}
                     "-DGENERATOR=${CMAKE_GENERATOR}" -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                     -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCXX_FLAGS=${consumer_flags}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
    set_tests_properties(${example}_example_installed PROPERTIES LABELS consumer TIMEOUT 900 COST 500)
  endforeach()
endif()


# docs/cli.md and docs/config.md are current: generated from the program's tables (tests/check_reference_docs.cmake).
if(TARGET acda-reference)
  add_test(NAME reference_docs_are_current
           COMMAND ${CMAKE_COMMAND} -DREFERENCE=$<TARGET_FILE:acda-reference> -DDOCS_DIR=${PROJECT_SOURCE_DIR}/docs
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/reference_docs -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reference_docs.cmake)
  set_tests_properties(reference_docs_are_current PROPERTIES LABELS docs)
  add_dependencies(acda_quick_tests acda-reference)
endif()

# The programs of the documentation, built against this tree's targets (as an outside project builds them against
# the installed package) and run (tests/run_example.cmake): examples/extending/, a program per extension point of
# docs/extending.md, each printing what examples/extending/expected/<name>.txt matches; examples/tutorial/ and
# examples/readme/, the programs of docs/tutorial.md and README.md (a program without an expected/ file is checked
# by its exit status). Each page's ```cpp blocks are its programs' code, character for character
# (tests/check_doc_excerpts.cmake): docs/library.md's are examples/framework's, which the consumer tests build.
if(TARGET acda_solvers_ceres AND TARGET acda_solvers_nlopt AND TARGET acda_solvers_newton)
  set(documented_programs extending/backend extending/estimator extending/controller extending/fitter
                          extending/optimizer extending/maneuver_process extending/network_predictor tutorial/first_flight
                          readme/first_table)
  foreach(program ${documented_programs})
    get_filename_component(name ${program} NAME)
    get_filename_component(folder ${program} DIRECTORY)
    set(target example_${folder}_${name})
    add_executable(${target} ${PROJECT_SOURCE_DIR}/examples/${program}.cpp)
    target_link_libraries(${target} PRIVATE acda::core acda::solvers acda_warnings)
    add_dependencies(acda_quick_tests ${target})
    set(expected ${PROJECT_SOURCE_DIR}/examples/${folder}/expected/${name}.txt)
    if(NOT EXISTS ${expected})
      set(expected "")
    endif()
    add_test(NAME ${target} COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}> "-DEXPECTED=${expected}"
                                    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
    set_tests_properties(${target} PROPERTIES LABELS examples)
  endforeach()
endif()
foreach(page_and_programs docs/extending.md:extending docs/tutorial.md:tutorial README.md:readme
                          docs/library.md:framework)
  string(REPLACE ":" ";" page_and_programs ${page_and_programs})
  list(GET page_and_programs 0 page)
  list(GET page_and_programs 1 programs)
  string(MAKE_C_IDENTIFIER ${page} page_name)
  add_test(NAME ${page_name}_shows_its_programs_code
           COMMAND ${CMAKE_COMMAND} -DPAGE=${PROJECT_SOURCE_DIR}/${page} -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples/${programs}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_excerpts.cmake)
  set_tests_properties(${page_name}_shows_its_programs_code PROPERTIES LABELS docs)
endforeach()

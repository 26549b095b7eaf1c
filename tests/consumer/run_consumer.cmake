# The library as an outside project sees it: installs this build tree into a fresh prefix, configures and builds
# examples/<EXAMPLE> against it (find_package(acda), same compiler, generator and build type; the sanitizer
# flags too when the tree was built with them) and runs its program EXECUTABLE, checking that what it prints
# has a line matching each line of examples/<EXAMPLE>/expected_output.txt (regular expressions).
#
# cmake -DEXAMPLE=... -DEXECUTABLE=... -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=...
#       -DMAKE_PROGRAM=... -DCXX_COMPILER=... -DBUILD_TYPE=... -DCXX_FLAGS=... -P run_consumer.cmake
foreach(variable EXAMPLE EXECUTABLE BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${variable} OR "${${variable}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${variable}=... is required")
  endif()
endforeach()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer: ${what} failed (${status}):\n${output}")
  endif()
  set(step_output "${output}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/lib/cmake/acda/acdaConfig.cmake AND NOT EXISTS ${prefix}/lib64/cmake/acda/acdaConfig.cmake)
  message(FATAL_ERROR "consumer: no acdaConfig.cmake under ${prefix}")
endif()

set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/${EXAMPLE} -B ${consumer_build} -G ${GENERATOR}
              -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix})
if(MAKE_PROGRAM)
  list(APPEND configure -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
if(BUILD_TYPE)
  list(APPEND configure -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
endif()
if(CXX_FLAGS)
  list(APPEND configure "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CXX_FLAGS}")
endif()
run_step("configuring examples/${EXAMPLE}" ${configure})
run_step("building examples/${EXAMPLE}" ${CMAKE_COMMAND} --build ${consumer_build})

find_program(program ${EXECUTABLE} PATHS ${consumer_build} NO_DEFAULT_PATH REQUIRED)
run_step("running ${EXECUTABLE}" ${program})
message(STATUS "${EXECUTABLE} printed:\n${step_output}")

include(${CMAKE_CURRENT_LIST_DIR}/../expected_output.cmake)
check_expected_output("${step_output}" ${SOURCE_DIR}/examples/${EXAMPLE}/expected_output.txt ${EXAMPLE})

# Runs one example program built in this tree and checks what it prints against its expected output: exit
# status 0, and a match for each line (a regular expression) of EXPECTED (expected_output.cmake).
#
# cmake -DPROGRAM=<example> -DEXPECTED=<file of regular expressions> -P run_example.cmake
foreach(variable PROGRAM EXPECTED)
  if(NOT DEFINED ${variable} OR "${${variable}}" STREQUAL "")
    message(FATAL_ERROR "run_example.cmake: -D${variable}=... is required")
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/expected_output.cmake)
execute_process(COMMAND ${PROGRAM} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} failed (${status}):\n${output}${errors}")
endif()
message(STATUS "${PROGRAM} printed:\n${output}")
check_expected_output("${output}" ${EXPECTED} ${PROGRAM})

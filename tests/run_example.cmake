# Runs one example program built in this tree and checks what it prints against its expected output: exit
# status 0, and, when EXPECTED names a file, a match for each of its lines (regular expressions;
# expected_output.cmake).
#
# cmake -DPROGRAM=<example> [-DEXPECTED=<file of regular expressions>] -P run_example.cmake
if(NOT PROGRAM)
  message(FATAL_ERROR "run_example.cmake: -DPROGRAM=... is required")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/expected_output.cmake)
execute_process(COMMAND ${PROGRAM} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} failed (${status}):\n${output}${errors}")
endif()
message(STATUS "${PROGRAM} printed:\n${output}")
if(EXPECTED)
  check_expected_output("${output}" ${EXPECTED} ${PROGRAM})
endif()

# check_expected_output(OUTPUT EXPECTED_FILE WHAT): fails unless OUTPUT (a program's standard output) has a
# match for each line of EXPECTED_FILE, each line a CMake regular expression. Included by run_consumer.cmake
# and run_example.cmake.
function(check_expected_output output expected_file what)
  file(STRINGS ${expected_file} expected)
  foreach(pattern ${expected})
    if(NOT output MATCHES "${pattern}")
      message(FATAL_ERROR "${what}: the output has no line matching `${pattern}`:\n${output}")
    endif()
  endforeach()
endfunction()

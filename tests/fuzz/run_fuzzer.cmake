# Runs one libFuzzer target for SECONDS on a fresh working corpus grown from CORPORA (the seeds, the generated
# seeds, the regressions), and fails with the crashing input's path when it finds anything.
# DICTIONARY: an optional libFuzzer dictionary.
# cmake -DFUZZER=... -DNAME=... -DSECONDS=... -DWORK_DIR=... -DCORPORA=dir;dir -DREGRESSIONS=dir [-DDICTIONARY=file]
#       -P run_fuzzer.cmake
set(dictionary)
if(DICTIONARY)
  set(dictionary -dict=${DICTIONARY})
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus)
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1
          ${dictionary} -artifact_prefix=${WORK_DIR}/ ${WORK_DIR}/corpus ${CORPORA}
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" runs "${output}")
string(REGEX MATCH "DONE +cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*" coverage "${output}")
if(NOT status EQUAL 0)
  file(GLOB artifacts ${WORK_DIR}/crash-* ${WORK_DIR}/leak-* ${WORK_DIR}/timeout-* ${WORK_DIR}/oom-*)
  string(LENGTH "${output}" length)
  if(length GREATER 20000)
    math(EXPR from "${length} - 20000")
    string(SUBSTRING "${output}" ${from} -1 output)
  endif()
  message(FATAL_ERROR "fuzz_${NAME}: a finding (exit ${status}):\n${output}\n"
                      "The input: ${artifacts}\nMake it a regression test: fix the cause, then copy the input "
                      "into ${REGRESSIONS}/ (fuzz_${NAME}_replay replays it in every test run).")
endif()
message(STATUS "fuzz_${NAME}: ${SECONDS} s, no finding; ${runs}; last: ${coverage}")

# Fuzzing of the text acda reads from users: the config loader (fuzz_config: TOML -> app::Config), the
# distribution specs of `acda uq rule --dist` (fuzz_distribution) and the settings file of `acda uq compare
# --config` (fuzz_compare_settings). The app reads no other user text: no CSV or JSON reader (it writes them);
# the command-line options are CLI11's.
#
# Always, with any compiler: fuzz_<name>_replay, the target with a plain main(), replays the seed corpus
# (seeds/<name>/, plus the embedded default config) and every input the fuzzer crashed on (regressions/<name>/)
# as the ctest test fuzz_<name>_replay, under the build's sanitizers.
# With clang's libFuzzer and ACDA_SANITIZE (scripts/build test): fuzz_<name>, coverage-guided, ASan + UBSan,
# run for ACDA_FUZZ_SECONDS_<name> as the ctest test fuzz_<name> (run_fuzzer.cmake); else that test is skipped.
set(ACDA_FUZZ_TARGETS config distribution compare_settings)
set(ACDA_FUZZ_LINKS_config acda_app)
set(ACDA_FUZZ_LINKS_distribution acda_uq)
set(ACDA_FUZZ_LINKS_compare_settings acda_app)
set(ACDA_FUZZ_SECONDS_config 30 CACHE STRING "Seconds the config fuzzer runs in ctest")
set(ACDA_FUZZ_SECONDS_distribution 15 CACHE STRING "Seconds the distribution fuzzer runs in ctest")
set(ACDA_FUZZ_SECONDS_compare_settings 15 CACHE STRING "Seconds the uq compare settings fuzzer runs in ctest")
# The parsers whose coverage guides the fuzzers (toml++ is header-only: its parser is compiled into
# config_file.cpp). Only these get coverage instrumentation; the rest of the build is left as it is.
set(ACDA_FUZZ_COVERED_apps config_file.cpp config_value.cpp config_keys.cpp control_arms.cpp uq_comparison.cpp)
set(ACDA_FUZZ_COVERED_lib uq/parse_distribution.cpp)

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
check_cxx_source_compiles(
  "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
  ACDA_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
set(ACDA_FUZZ_SKIP_REASON)
if(NOT ACDA_HAVE_LIBFUZZER)
  set(ACDA_FUZZ_SKIP_REASON "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} cannot link -fsanitize=fuzzer "
                            "(needs clang and its compiler-rt: Debian's clang, libclang-rt-14-dev)")
elseif(NOT ACDA_SANITIZE)
  set(ACDA_FUZZ_SKIP_REASON "the fuzzers are built only with ACDA_SANITIZE=ON (scripts/build test)")
endif()

if(NOT ACDA_FUZZ_SKIP_REASON)
  # The ASan runtime every binary of this build links has weak no-op definitions of the coverage hooks, so
  # the acda executable and test_apps, which share these objects, link as before.
  foreach(dir apps lib)
    foreach(source ${ACDA_FUZZ_COVERED_${dir}})
      set_source_files_properties(${PROJECT_SOURCE_DIR}/${dir}/src/${source} DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}
                                  PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
    endforeach()
  endforeach()
endif()

foreach(name ${ACDA_FUZZ_TARGETS})
  set(links ${ACDA_FUZZ_LINKS_${name}})
  if(NOT TARGET ${links})
    message(STATUS "tests/fuzz: fuzz_${name} needs ${links}, not built; skipped")
    continue()
  endif()
  set(corpora ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})  # a new folder there needs a re-configure
    list(APPEND corpora ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  set(default_config)
  if(name STREQUAL "config")
    # The embedded defaults, every key, as `acda config` prints them: a seed generated at build time.
    set(default_config ${CMAKE_CURRENT_BINARY_DIR}/generated_seeds/config/default.toml)
    add_custom_command(OUTPUT ${default_config} COMMAND ${CMAKE_COMMAND} -E make_directory generated_seeds/config
                       COMMAND acda config > ${default_config} DEPENDS acda
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} COMMENT "Seed: acda config")
    add_custom_target(fuzz_config_default_seed ALL DEPENDS ${default_config})
    list(APPEND corpora ${CMAKE_CURRENT_BINARY_DIR}/generated_seeds/config)
  endif()

  add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${links} acda_warnings)
  add_test(NAME fuzz_${name}_replay COMMAND fuzz_${name}_replay ${corpora})
  set_tests_properties(fuzz_${name}_replay PROPERTIES LABELS fuzz)

  if(ACDA_FUZZ_SKIP_REASON)
    add_test(NAME fuzz_${name} COMMAND ${CMAKE_COMMAND} -E echo "fuzz_${name}: skipped: ${ACDA_FUZZ_SKIP_REASON}")
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz SKIP_REGULAR_EXPRESSION "skipped:")
    continue()
  endif()
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${links} acda_warnings)
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${name}> -DNAME=${name}
                   -DSECONDS=${ACDA_FUZZ_SECONDS_${name}} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/${name}
                   "-DCORPORA=${corpora}" -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
                   -DDICTIONARY=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  # Long, so ctest starts it first; each fuzzer is one process.
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 300 COST 1000)
endforeach()

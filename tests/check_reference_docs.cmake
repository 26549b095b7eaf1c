# docs/cli.md and docs/config.md are what acda-reference prints now: the reference pages are current with the
# program's own option and key tables (apps/src/reference_docs.hpp). ./scripts/docs rewrites them.
#
# cmake -DREFERENCE=<acda-reference> -DDOCS_DIR=<source>/docs -DWORK_DIR=<scratch dir> -P check_reference_docs.cmake
foreach(variable REFERENCE DOCS_DIR WORK_DIR)
  if(NOT DEFINED ${variable} OR "${${variable}}" STREQUAL "")
    message(FATAL_ERROR "check_reference_docs.cmake: -D${variable}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK_DIR})
foreach(page cli config)
  execute_process(COMMAND ${REFERENCE} ${page} OUTPUT_FILE ${WORK_DIR}/${page}.md RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "acda-reference ${page} failed (${status})")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/${page}.md ${DOCS_DIR}/${page}.md
                  RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "docs/${page}.md is not what the program prints now (${WORK_DIR}/${page}.md): "
                        "run ./scripts/docs to rewrite it, and commit it")
  endif()
endforeach()

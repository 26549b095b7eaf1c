# Numerical back-ends behind interfaces that lib/ declares; one folder (and target) per back-end.
# Each folder is added when it holds a CMakeLists.txt; its target acda_solvers_<name> is installed and
# exported with acda's package (headers under <name>/include/acda/solvers/<name>/).
set(ACDA_EXPORTED_SOLVERS)
foreach(backend newton ceres nlopt)
  string(TOUPPER ${backend} upper)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${backend}/CMakeLists.txt)
    if(NOT DEFINED ACDA_WITH_${upper} OR ACDA_WITH_${upper})
      add_subdirectory(${backend})
    endif()
  endif()
  if(TARGET acda_solvers_${backend})
    list(APPEND ACDA_EXPORTED_SOLVERS ${backend})
    install(TARGETS acda_solvers_${backend} EXPORT acdaTargets)
    install(DIRECTORY ${backend}/include/acda DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
set(ACDA_EXPORTED_SOLVERS ${ACDA_EXPORTED_SOLVERS} PARENT_SCOPE)

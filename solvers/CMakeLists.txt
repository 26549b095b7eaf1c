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

# acda::solvers: acda::solvers::register_solvers() puts every back-end of this build into the library's
# registries; for a back-end left out it registers that back-end's names as "not available in this build"
# (registration/src/no_<name>.cpp), so that no call site needs to know what was built.
add_library(acda_solvers STATIC registration/src/register_solvers.cpp)
add_library(acda::solvers ALIAS acda_solvers)
target_include_directories(acda_solvers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/registration/include>
                                               $<INSTALL_INTERFACE:include>)
target_link_libraries(acda_solvers PUBLIC acda_control acda_learning PRIVATE acda_warnings)
set_target_properties(acda_solvers PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME solvers)
foreach(backend newton ceres nlopt)
  if(TARGET acda_solvers_${backend})
    target_link_libraries(acda_solvers PUBLIC acda_solvers_${backend})
  else()
    target_sources(acda_solvers PRIVATE registration/src/no_${backend}.cpp)
    target_include_directories(acda_solvers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${backend}/include)
  endif()
endforeach()
if(NOT TARGET acda_solvers_nlopt)
  target_sources(acda_solvers PRIVATE nlopt/src/nlopt_algorithm_names.cpp)  # the names, without NLopt
endif()
install(TARGETS acda_solvers EXPORT acdaTargets)
install(DIRECTORY registration/include/acda DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Numerical back-ends behind interfaces that lib/ declares; one folder (and target) per back-end.
# Each folder is added when it holds a CMakeLists.txt.
foreach(backend newton ceres nlopt)
  string(TOUPPER ${backend} upper)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${backend}/CMakeLists.txt)
    if(NOT DEFINED ACDA_WITH_${upper} OR ACDA_WITH_${upper})
      add_subdirectory(${backend})
    endif()
  endif()
endforeach()

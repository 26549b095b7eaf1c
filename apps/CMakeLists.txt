# The acda command line. No algorithm lives here: subcommands, config files, output files.
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB ACDA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM ACDA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
# Everything but main() goes into a library, so tests can call the loaders directly.
add_library(acda_app STATIC ${ACDA_APP_SOURCES})
target_include_directories(acda_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(acda_app PUBLIC acda::core CLI11::CLI11 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                               PRIVATE acda_warnings)
# The solver back-ends that were built: `acda control` and `acda compare-solvers` offer them (ACDA_HAVE_<NAME>).
foreach(backend newton ceres nlopt)
  if(TARGET acda_solvers_${backend})
    string(TOUPPER ${backend} upper)
    target_link_libraries(acda_app PUBLIC acda_solvers_${backend})
    target_compile_definitions(acda_app PUBLIC ACDA_HAVE_${upper})
  endif()
endforeach()
add_executable(acda src/main.cpp)
target_link_libraries(acda PRIVATE acda_app acda_warnings)

# The acda command line. No algorithm lives here: subcommands, config files, output files.
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB ACDA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM ACDA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
# The paper's published numbers and the plot script, compiled in (embedded_files.hpp).
set(ACDA_EMBEDDED_INPUTS ${PROJECT_SOURCE_DIR}/papers/liu2020/published.toml ${PROJECT_SOURCE_DIR}/papers/liu2020/plot_figures.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ACDA_EMBEDDED_INPUTS})
file(READ ${PROJECT_SOURCE_DIR}/papers/liu2020/published.toml ACDA_PUBLISHED_TOML)
file(READ ${PROJECT_SOURCE_DIR}/papers/liu2020/plot_figures.py ACDA_PLOT_SCRIPT)
foreach(content ACDA_PUBLISHED_TOML ACDA_PLOT_SCRIPT)
  string(FIND "${${content}}" ")acda_embedded" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${content} contains the raw-string delimiter )acda_embedded")
  endif()
endforeach()
configure_file(embedded_files.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp @ONLY)
list(APPEND ACDA_APP_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
# Everything but main() goes into a library, so tests can call the loaders directly.
add_library(acda_app STATIC ${ACDA_APP_SOURCES})
target_include_directories(acda_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(acda_app PUBLIC acda::core CLI11::CLI11 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                               PRIVATE acda_warnings)
# The solver back-ends that were built, by name through the library's registries (acda::solvers).
target_link_libraries(acda_app PUBLIC acda::solvers)
# ACDA_WITH_MPI: the realisations of reproduce, estimate, control and compare-solvers spread over the ranks of mpirun
# (Debian: libopenmpi-dev openmpi-bin); src/processes.hpp.
option(ACDA_WITH_MPI "Spread the realisations of acda reproduce, estimate, control and compare-solvers over MPI ranks" OFF)
if(ACDA_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(acda_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(acda_app PUBLIC ACDA_HAVE_MPI)
endif()
add_executable(acda src/main.cpp)
target_link_libraries(acda PRIVATE acda_app acda_warnings)
# docs/cli.md and docs/config.md, printed from the same tables (apps/src/reference_docs.hpp).
add_executable(acda-reference reference/main.cpp)
target_link_libraries(acda-reference PRIVATE acda_app acda_warnings)

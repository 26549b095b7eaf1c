cmake_minimum_required(VERSION 3.25)
project(acda VERSION 0.3.0 DESCRIPTION "Directional antenna control for UAV-to-UAV links" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ACDA_BUILD_APPS "Build the acda command line" ON)
option(ACDA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ACDA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ACDA_WITH_CERES "Build the Ceres solver back-end" ON)
option(ACDA_WITH_NLOPT "Build the NLopt solver back-end" ON)
option(ACDA_BUILD_PYTHON "Build the Python module acda (pybind11, where a Python 3 with numpy has it)" ON)
option(ACDA_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (any report aborts)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The Python module (python/) links the static libraries into a shared object.
if(ACDA_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(GNUInstallDirs)

# ccache (Debian's; scripts/setup installs it) when present: a build of a fresh clone reuses every object an
# earlier build on this machine compiled from the same source and flags. The paths under the source tree are
# hashed relative to it, so another clone's objects serve too; the precompiled headers are cached as well
# (clang: without the PCH's timestamp).
option(ACDA_CCACHE "Compile through ccache when it is installed" ON)
if(ACDA_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(ACDA_CCACHE_PROGRAM ccache)
  if(ACDA_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${ACDA_CCACHE_PROGRAM})
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      add_compile_options("SHELL:-Xclang -fno-pch-timestamp")
    endif()
  endif()
endif()

# ASan + UBSan for every target of this build (scripts/build test turns it on, so the whole suite runs under
# both). -fno-sanitize-recover=all: a UBSan report aborts the test like an ASan one instead of printing and going
# on. The flags are not exported: a consumer of an installed sanitized tree passes them itself.
if(ACDA_SANITIZE)
  set(ACDA_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${ACDA_SANITIZE_FLAGS})
  add_link_options(${ACDA_SANITIZE_FLAGS})
endif()

# Warnings for every target of ours, linked PRIVATE. It is in the export set only because static libraries
# name their private links there ($<LINK_ONLY:...>); it carries no flags to a consumer.
add_library(acda_warnings INTERFACE)
target_compile_options(acda_warnings INTERFACE $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic>)
install(TARGETS acda_warnings EXPORT acdaTargets)

add_subdirectory(lib)
add_subdirectory(solvers)
if(ACDA_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(ACDA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ACDA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ACDA_BUILD_PYTHON)
  enable_testing()
  add_subdirectory(python)
endif()

# The CMake package: find_package(acda) gives acda::core (and acda::<module>, acda::solvers_<name>).
include(CMakePackageConfigHelpers)
set(ACDA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/acda)
install(EXPORT acdaTargets NAMESPACE acda:: DESTINATION ${ACDA_CMAKE_DIR})
configure_package_config_file(cmake/acdaConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/acdaConfig.cmake
                              INSTALL_DESTINATION ${ACDA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/acdaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/acdaConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/acdaConfigVersion.cmake
        DESTINATION ${ACDA_CMAKE_DIR})

# acda::core: models, uncertainty, estimation, learning, control, simulation, studies. Public interface: Eigen
# only.
#
# Each module is its own library (acda_<module>), linked only to the modules below it, so the one-way
# arrows of ARCHITECTURE.md (studies -> sim -> control -> {estimation, learning} -> {uq, model}) are enforced by the
# linker: a module that calls upwards does not link. acda::core is all of them together.
set(ACDA_MODULES uq model estimation learning control sim studies)
# model builds its maneuver pdfs on uq's distributions; uq is generic and knows nothing of model.
set(ACDA_DEPS_uq)
set(ACDA_DEPS_model acda_uq)
set(ACDA_DEPS_estimation acda_model acda_uq)
set(ACDA_DEPS_learning acda_model acda_uq)
set(ACDA_DEPS_control acda_estimation acda_learning acda_model acda_uq)
# sim runs realisations on threads (acda/sim/parallel.hpp).
set(ACDA_DEPS_sim acda_control acda_estimation acda_learning acda_model acda_uq Threads::Threads)
# studies: the paper's protocols and acda's comparisons, specs in and results out.
set(ACDA_DEPS_studies acda_sim acda_control acda_estimation acda_learning acda_model acda_uq)

# PCG (libpcg-cpp-dev, header-only): the engine of acda::Rng, part of the public interface (acda/random.hpp).
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)
# Boost.Random (header-only): distributions and the Sobol sequence, used inside lib/src only.
find_package(Boost 1.71 REQUIRED)
# SLEEF (libsleef-dev): the vectorised cos / sin of acda/uq/batch_math.hpp, inside lib/src/uq only. Its AVX2 and
# AVX-512F kernels are compiled for those instruction sets in files of their own and chosen at run time from
# what the CPU has. Off (or off x86-64): the batch functions are scalar loops of std::cos / std::sin.
option(ACDA_WITH_SLEEF "Vectorised cos/sin (SLEEF) for batch mappings of acda::uq" ON)
if(ACDA_WITH_SLEEF)
  find_path(SLEEF_INCLUDE_DIR sleef.h)
  find_library(SLEEF_LIBRARY sleef)
  if(NOT SLEEF_INCLUDE_DIR OR NOT SLEEF_LIBRARY)
    message(FATAL_ERROR "ACDA_WITH_SLEEF: SLEEF not found (Debian: libsleef-dev, which scripts/setup installs); "
                        "configure with -DACDA_WITH_SLEEF=OFF for scalar cos/sin instead")
  endif()
endif()
find_package(Threads REQUIRED)

add_library(acda_core INTERFACE)
add_library(acda::core ALIAS acda_core)
set_target_properties(acda_core PROPERTIES EXPORT_NAME core)

# SLEEF's x86 kernels, compiled for their instruction sets in files of their own.
set(x86_kernels OFF)
if(ACDA_WITH_SLEEF AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(x86_kernels ON)
endif()

set(ACDA_MODULES_TARGETS)
foreach(module ${ACDA_MODULES})
  list(APPEND ACDA_MODULES_TARGETS acda_${module})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp)
  if(sources)
    add_library(acda_${module} STATIC ${sources})
    target_link_libraries(acda_${module} PUBLIC ${ACDA_DEPS_${module}} Eigen3::Eigen PRIVATE acda_warnings)
    # acda never reads errno: without it, loops over std::sqrt vectorise (otherwise GCC and Clang keep a
    # scalar call for a negative argument's errno). The values are the same.
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(acda_${module} PRIVATE -fno-math-errno)
    endif()
    set_target_properties(acda_${module} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${module})
    set(scope PUBLIC)
  else()
    add_library(acda_${module} INTERFACE)
    target_link_libraries(acda_${module} INTERFACE ${ACDA_DEPS_${module}} Eigen3::Eigen)
    set_target_properties(acda_${module} PROPERTIES EXPORT_NAME ${module})
    set(scope INTERFACE)
  endif()
  target_include_directories(acda_${module} ${scope} $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
  target_include_directories(acda_${module} SYSTEM ${scope} $<BUILD_INTERFACE:${PCG_INCLUDE_DIR}>)
  target_compile_features(acda_${module} ${scope} cxx_std_20)
  if(scope STREQUAL "PUBLIC")
    target_include_directories(acda_${module} SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
  endif()
  add_library(acda::${module} ALIAS acda_${module})
  if(module STREQUAL "uq" AND ACDA_WITH_SLEEF)
    target_compile_definitions(acda_uq PRIVATE ACDA_HAVE_SLEEF)
    target_include_directories(acda_uq SYSTEM PRIVATE ${SLEEF_INCLUDE_DIR})
    target_link_libraries(acda_uq PRIVATE $<BUILD_INTERFACE:${SLEEF_LIBRARY}> $<INSTALL_INTERFACE:sleef>)
    if(x86_kernels)
      set_source_files_properties(src/uq/batch_math_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
      set_source_files_properties(src/uq/batch_math_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
    endif()
  endif()
  # Loops compiled a second time for AVX2 (src/model/*_avx2.cpp: the batch RSSI with SLEEF's AVX2 cos and log;
  # src/estimation/*_avx2.cpp: the particle filter's motion), chosen at run time where uq runs SLEEF's AVX2
  # kernel: -mavx2 without -mfma, so that they round as the portable loops do.
  if(x86_kernels AND module MATCHES "^(model|estimation)$")
    file(GLOB avx2_loops CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*_avx2.cpp)
    set_source_files_properties(${avx2_loops} PROPERTIES COMPILE_OPTIONS "-mavx2")
    target_compile_definitions(acda_${module} PRIVATE ACDA_AVX2_LOOPS)
    if(module STREQUAL "model")
      target_include_directories(acda_model SYSTEM PRIVATE ${SLEEF_INCLUDE_DIR})
      target_link_libraries(acda_model PRIVATE $<BUILD_INTERFACE:${SLEEF_LIBRARY}> $<INSTALL_INTERFACE:sleef>)
    endif()
  endif()
  target_link_libraries(acda_core INTERFACE acda_${module})
endforeach()

install(TARGETS acda_core ${ACDA_MODULES_TARGETS} EXPORT acdaTargets)
install(DIRECTORY include/acda DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# acda::solvers_nlopt: NLopt's algorithms behind control::PolicyOptimizer (policy improvement, eq. 27).
# NLopt appears in this folder's sources only; the public header is NLopt-free.
find_package(NLopt 2.7 REQUIRED)
add_library(acda_solvers_nlopt STATIC src/nlopt_policy_optimizer.cpp src/nlopt_algorithm_names.cpp src/register_nlopt.cpp)
add_library(acda::solvers_nlopt ALIAS acda_solvers_nlopt)
target_include_directories(acda_solvers_nlopt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
# NLopt's C library (the C++ header nlopt.hpp is not used: its wrapper swallows the objective's exceptions).
if(TARGET NLopt::nlopt)
  set(ACDA_NLOPT_TARGET NLopt::nlopt)
else()
  set(ACDA_NLOPT_TARGET NLopt::nlopt_cxx)
endif()
target_link_libraries(acda_solvers_nlopt PUBLIC acda_control PRIVATE ${ACDA_NLOPT_TARGET} acda_warnings)
set_target_properties(acda_solvers_nlopt PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME solvers_nlopt)

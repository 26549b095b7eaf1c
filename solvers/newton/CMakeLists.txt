# acda::solvers_newton: the paper's learning method (Section III-A2), Newton's method on three samples.
add_library(acda_solvers_newton STATIC src/newton_fitter.cpp src/register_newton.cpp)
add_library(acda::solvers_newton ALIAS acda_solvers_newton)
target_include_directories(acda_solvers_newton PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:include>)
target_link_libraries(acda_solvers_newton PUBLIC acda_learning PRIVATE acda_warnings)
set_target_properties(acda_solvers_newton PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME solvers_newton)

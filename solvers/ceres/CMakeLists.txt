# acda::solvers_ceres: least-squares environment fitting over a sliding window with Ceres Solver.
# Ceres appears in this folder's sources only; the public header is Ceres-free.
find_package(Ceres 2.1 REQUIRED)
add_library(acda_solvers_ceres STATIC src/ceres_fitter.cpp src/ceres_pan_tilt_fitter.cpp src/ceres_solve.cpp
                                      src/register_ceres.cpp)
add_library(acda::solvers_ceres ALIAS acda_solvers_ceres)
target_include_directories(acda_solvers_ceres PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
target_link_libraries(acda_solvers_ceres PUBLIC acda_learning PRIVATE Ceres::ceres acda_warnings)
set_target_properties(acda_solvers_ceres PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME solvers_ceres)

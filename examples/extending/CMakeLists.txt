# One program per extension point of acda (docs/extending.md): a component of your own, registered by name
# and run in the library's own studies. Each is a complete outside project's program; configure with
# -DCMAKE_PREFIX_PATH=<acda's install prefix>. The test command builds and runs them in acda's own tree.
cmake_minimum_required(VERSION 3.25)
project(acda_extending_examples LANGUAGES CXX)

find_package(acda 0.3 REQUIRED)

foreach(example backend estimator controller fitter optimizer maneuver_process network_predictor)
  add_executable(extend_${example} ${example}.cpp)
  target_compile_features(extend_${example} PRIVATE cxx_std_20)
  target_link_libraries(extend_${example} PRIVATE acda::core acda::solvers)
endforeach()

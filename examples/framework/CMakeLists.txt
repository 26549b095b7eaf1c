# An outside project that extends acda: its own uncertainty backend and antenna controller, registered by
# name and run in the library's own studies beside the built-ins. Configure with
# -DCMAKE_PREFIX_PATH=<acda's install prefix>.
cmake_minimum_required(VERSION 3.25)
project(acda_framework_example LANGUAGES CXX)

find_package(acda 0.3 REQUIRED)

add_executable(acda_framework_example main.cpp)
target_compile_features(acda_framework_example PRIVATE cxx_std_20)
target_link_libraries(acda_framework_example PRIVATE acda::core acda::solvers)

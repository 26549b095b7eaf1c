# An outside project that uses an installed acda: configure with -DCMAKE_PREFIX_PATH=<acda's install prefix>.
cmake_minimum_required(VERSION 3.25)
project(acda_consumer LANGUAGES CXX)

find_package(acda 0.3 REQUIRED)

add_executable(acda_consumer main.cpp)
target_link_libraries(acda_consumer PRIVATE acda::core acda::solvers_ceres)

# Google Benchmark programs: one executable per bench/*.cpp (bench_<name>). Every performance claim lives here.
find_package(benchmark REQUIRED)
file(GLOB ACDA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${ACDA_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE acda::core benchmark::benchmark_main acda_warnings)
endforeach()

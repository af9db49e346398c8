# Google Benchmark targets: built with the project, never run by ctest (a benchmark is not a
# test). Run them with build/release/tests/benchmarks/<name>. Peer comparisons (Boost Graph, KDL)
# are optional and compiled only when the peer is found.
find_package(benchmark REQUIRED)
file(GLOB benchmark_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp")
foreach(source ${benchmark_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wrench_balancing::wrench_balancing benchmark::benchmark
                        benchmark::benchmark_main)
endforeach()

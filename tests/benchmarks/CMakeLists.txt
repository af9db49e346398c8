# Google Benchmark targets: built with the project, never run by ctest (a benchmark is not a
# test). Run them from build/release/tests/benchmarks/. A benchmark that needs more (a peer
# library such as Boost Graph or KDL) has a <name>_benchmark.cmake beside it, included after the
# target is created; peers are optional and compiled in only when found.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "wrench_balancing: the benchmarks are not built: Google Benchmark "
                 "(libbenchmark-dev) is missing")
  return()
endif()
file(GLOB benchmark_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp")
foreach(source ${benchmark_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wrench_balancing::sim benchmark::benchmark
                        benchmark::benchmark_main)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${name}.cmake")
    set(WRENCH_BALANCING_BENCHMARK_TARGET ${name})
    include("${CMAKE_CURRENT_SOURCE_DIR}/${name}.cmake")
  endif()
endforeach()

# Boost Graph as the peer of our Dijkstra (same CSR graph, same run). Optional: compiled in only
# when found (Debian: libboost-graph-dev).
find_package(Boost 1.70 QUIET COMPONENTS graph)
if(NOT Boost_FOUND)
  find_package(Boost 1.70 QUIET)  # Boost Graph's Dijkstra is header-only
endif()
if(Boost_FOUND AND EXISTS "${Boost_INCLUDE_DIRS}/boost/graph/compressed_sparse_row_graph.hpp")
  target_include_directories(${WRENCH_BALANCING_BENCHMARK_TARGET} SYSTEM PRIVATE
                             ${Boost_INCLUDE_DIRS})
  target_compile_definitions(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE
                             WRENCH_BALANCING_HAVE_BOOST_GRAPH=1)
  message(STATUS "dmg_benchmark: Boost Graph ${Boost_VERSION} found, peer benchmark enabled")
else()
  message(STATUS "dmg_benchmark: Boost Graph not found, peer benchmark disabled")
endif()

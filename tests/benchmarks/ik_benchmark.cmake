# KDL's joint-limited Newton-Raphson IK (ChainIkSolverPos_NR_JL) and FK/Jacobian solvers as the
# peer of the motion layer's IK, on the same chain and targets in the same binary. Optional:
# compiled in only when liborocos-kdl-dev is installed.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(${WRENCH_BALANCING_BENCHMARK_TARGET} SYSTEM PRIVATE
                             ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE
                             WRENCH_BALANCING_HAVE_KDL=1)
  message(STATUS "ik_benchmark: comparing with orocos KDL")
else()
  message(STATUS "ik_benchmark: orocos KDL not found, peer benchmarks skipped")
endif()

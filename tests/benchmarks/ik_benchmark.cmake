# KDL's joint-limited Newton-Raphson IK (ChainIkSolverPos_NR_JL) and FK/Jacobian solvers as the
# peer of the motion layer's IK, on the same chain and targets in the same binary. Optional:
# compiled in only when liborocos-kdl-dev is installed.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  # KDL's config lists ${Boost_INCLUDE_DIRS}, which is "...-NOTFOUND" here when dmg_benchmark's
  # search for Boost failed (no libboost-dev): KDL does not need it, so drop it.
  set(kdl_include_dirs ${orocos_kdl_INCLUDE_DIRS})
  list(FILTER kdl_include_dirs EXCLUDE REGEX "NOTFOUND$")
  target_include_directories(${WRENCH_BALANCING_BENCHMARK_TARGET} SYSTEM PRIVATE
                             ${kdl_include_dirs})
  target_link_libraries(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE
                             WRENCH_BALANCING_HAVE_KDL=1)
  message(STATUS "ik_benchmark: comparing with orocos KDL")
else()
  message(STATUS "ik_benchmark: orocos KDL not found, peer benchmarks skipped")
endif()
# The UR5e arm of examples/robots/dual_ur5e.urdf beside the YuMi's: optional, compiled in only
# when the URDF loader is built (WRENCH_BALANCING_BUILD_URDF).
if(WRENCH_BALANCING_BUILD_URDF AND TARGET wrench_balancing::urdf)
  target_link_libraries(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE wrench_balancing::urdf)
  target_compile_definitions(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE
    WRENCH_BALANCING_HAVE_URDF=1
    WRENCH_BALANCING_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/examples/robots")
  message(STATUS "ik_benchmark: the UR5e of examples/robots/dual_ur5e.urdf beside the YuMi")
else()
  message(STATUS "ik_benchmark: the URDF loader is not built, UR5e benchmarks skipped")
endif()

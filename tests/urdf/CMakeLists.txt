# Tests of wrench_balancing::urdf: the loader's behaviour and error messages, examples/robots/
# yumi.urdf against the built-in YuMi model, dual_ur5e.urdf against UR's DH table, and both
# against KDL (liborocos-kdl-dev) composing the same files independently.
if(NOT TARGET wrench_balancing_urdf)
  return()
endif()
find_package(orocos_kdl CONFIG QUIET)
if(NOT orocos_kdl_FOUND)
  message(WARNING "urdf tests skipped: they compare with orocos KDL (liborocos-kdl-dev)")
  return()
endif()
wrench_balancing_add_tests(urdf AREAS urdf LIBRARIES wrench_balancing::urdf
  urdfdom::urdfdom_model console_bridge::console_bridge ${orocos_kdl_LIBRARIES})
target_include_directories(urdf_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(urdf_test PRIVATE
  WRENCH_BALANCING_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/examples/robots")

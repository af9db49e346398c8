# OMPL's idea: install the package into a temporary prefix and build a small consumer project
# against it with find_package(wrench_balancing 0.1 REQUIRED).
# The packaging is the same whatever the compiler flags, so it is checked once, in the
# unsanitized builds (about a minute: an install and two consumer projects).
if(NOT WRENCH_BALANCING_INSTALL OR WRENCH_BALANCING_SANITIZE)
  return()
endif()
set(consumer_flags "")
add_test(NAME cmake_export.InstallAndConsume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DBUILD_TYPE=$<CONFIG>
    "-DCONSUMER_CXX_FLAGS=${consumer_flags}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(cmake_export.InstallAndConsume PROPERTIES LABELS cmake_export TIMEOUT 600)

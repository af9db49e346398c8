include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(WRENCH_BALANCING_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/wrench_balancing")

install(TARGETS wrench_balancing_core wrench_balancing
  EXPORT wrench_balancingTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/wrench_balancing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT wrench_balancingTargets
  NAMESPACE wrench_balancing::
  DESTINATION ${WRENCH_BALANCING_CMAKE_DIR})

# The optional YuMi adapter has its own export file, loaded by the config only when a consumer
# asks for COMPONENTS yumi, so that plain consumers never need protobuf or libcurl.
if(TARGET wrench_balancing_yumi)
  install(TARGETS wrench_balancing_yumi
    EXPORT wrench_balancing_yumiTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT wrench_balancing_yumiTargets
    NAMESPACE wrench_balancing::
    DESTINATION ${WRENCH_BALANCING_CMAKE_DIR})
  set(WRENCH_BALANCING_YUMI_INSTALLED TRUE)
else()
  set(WRENCH_BALANCING_YUMI_INSTALLED FALSE)
endif()

get_target_property(_wb_type wrench_balancing TYPE)
if(_wb_type STREQUAL "STATIC_LIBRARY")
  set(WRENCH_BALANCING_STATIC_LIBRARY TRUE)
else()
  set(WRENCH_BALANCING_STATIC_LIBRARY FALSE)
endif()
configure_package_config_file(cmake/wrench_balancingConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/wrench_balancingConfig.cmake"
  INSTALL_DESTINATION ${WRENCH_BALANCING_CMAKE_DIR})
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/wrench_balancingConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/wrench_balancingConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/wrench_balancingConfigVersion.cmake"
  DESTINATION ${WRENCH_BALANCING_CMAKE_DIR})
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

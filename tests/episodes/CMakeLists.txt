# Episode-level tests: whole simulated runs of the mock cell through the Balancer (seconds of
# simulated time each; one test runs 100 episodes). The simulation's Eigen code is ~50x slower at
# -O0, so this area compiles its own optimised copy of the library sources instead of linking the
# Debug library. Assertions stay on (no NDEBUG), and the sanitizer flags of an ASan build apply.
file(GLOB episode_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
file(GLOB_RECURSE library_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*.cpp")
list(FILTER library_sources EXCLUDE REGEX "/src/yumi/")
add_executable(episodes_test ${episode_tests} ${library_sources})
target_include_directories(episodes_test PRIVATE
  "${PROJECT_SOURCE_DIR}/include" "${WRENCH_BALANCING_TESTS_DIR}")
target_compile_features(episodes_test PRIVATE cxx_std_17)
target_link_libraries(episodes_test PRIVATE
  Eigen3::Eigen ${WRENCH_BALANCING_NLOPT_TARGET} yaml-cpp GTest::gtest GTest::gtest_main)
target_compile_definitions(episodes_test PRIVATE
  WRENCH_BALANCING_VERSION_STRING="${PROJECT_VERSION}"
  WRENCH_BALANCING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wrench_balancing_use_warnings(episodes_test)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(episodes_test PRIVATE -O2)
endif()
gtest_discover_tests(episodes_test
  TEST_PREFIX "episodes."
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS episodes)

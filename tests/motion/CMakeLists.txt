# The motion tests run Eigen-heavy IK loops (2 x 1000 random poses) that are ~400x slower at
# -O0. Keep the Debug build's assertions (no NDEBUG) but optimise the test executable so that
# the whole area stays within the 30 s Debug / 90 s sanitizer budget.
wrench_balancing_add_test_area(motion)
if(TARGET motion_test AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(motion_test PRIVATE -O2)
endif()

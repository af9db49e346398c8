# The scenario tests read the example scenario files from the source tree.
wrench_balancing_add_test_area(scenario)
target_compile_definitions(scenario_test PRIVATE
  WRENCH_BALANCING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

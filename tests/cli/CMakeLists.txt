# The command-line tool's tests run the real binary and parse its JSON.
if(NOT TARGET wrench_balancing_cli)
  return()
endif()
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
wrench_balancing_add_test_area(cli nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE
  WRENCH_BALANCING_CLI_PATH="$<TARGET_FILE:wrench_balancing_cli>"
  WRENCH_BALANCING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test wrench_balancing_cli)

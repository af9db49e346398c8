# The command-line tool `wrench_balancing`: one file per subcommand (cmd_*.cpp), each registering
# itself with the command registry.
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

file(GLOB WB_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(wrench_balancing_cli ${WB_CLI_SOURCES})
set_target_properties(wrench_balancing_cli PROPERTIES
  OUTPUT_NAME wrench_balancing
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
target_link_libraries(wrench_balancing_cli PRIVATE
  wrench_balancing::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
wrench_balancing_use_warnings(wrench_balancing_cli)
# simulate --backend yumi-loopback, when the adapter and its fakes' libraries are there.
if(TARGET wrench_balancing_loopback)
  target_link_libraries(wrench_balancing_cli PRIVATE wrench_balancing_loopback)
  target_compile_definitions(wrench_balancing_cli PRIVATE WRENCH_BALANCING_HAVE_LOOPBACK=1)
else()
  target_compile_definitions(wrench_balancing_cli PRIVATE WRENCH_BALANCING_HAVE_LOOPBACK=0)
endif()
# One translation unit for the whole tool: every subcommand instantiates the same CLI11 and
# nlohmann::json templates, which cost most of each file's compile time; compiled together they
# are instantiated once. (A precompiled header does not help: GCC replays its pending
# instantiations in every file.)
set_target_properties(wrench_balancing_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
if(WRENCH_BALANCING_INSTALL)
  install(TARGETS wrench_balancing_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

# The command-line tool: one file per subcommand (cli/cmd_*.cpp), each registering itself.
file(GLOB WRENCH_BALANCING_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(wrench_balancing_cli ${WRENCH_BALANCING_CLI_SOURCES})
set_target_properties(wrench_balancing_cli PROPERTIES OUTPUT_NAME wrench_balancing)
target_link_libraries(wrench_balancing_cli PRIVATE
  wrench_balancing::wrench_balancing CLI11::CLI11 nlohmann_json::nlohmann_json)
wrench_balancing_use_warnings(wrench_balancing_cli)
if(WRENCH_BALANCING_INSTALL)
  install(TARGETS wrench_balancing_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Small example programs, each teaching one thing. CI builds and runs every one of them.
file(GLOB WRENCH_BALANCING_EXAMPLE_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*_example.cpp")
foreach(source ${WRENCH_BALANCING_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE wrench_balancing::wrench_balancing)
  wrench_balancing_use_warnings(${name})
  if(WRENCH_BALANCING_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()

# Small example programs, each teaching one thing. CI builds and runs every one of them.
file(GLOB WB_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_example.cpp")
foreach(source ${WB_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  # The Balancer example drives the mock cell, which lives in the simulation component; the
  # others need only the library a controller links.
  if(name STREQUAL "balancer_example")
    target_link_libraries(${name} PRIVATE wrench_balancing::sim)
  else()
    target_link_libraries(${name} PRIVATE wrench_balancing::wrench_balancing)
  endif()
  wrench_balancing_use_warnings(${name})
  if(WRENCH_BALANCING_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()

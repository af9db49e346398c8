find_package(GTest 1.10 REQUIRED)
include(GoogleTest)
set(WRENCH_BALANCING_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# One test executable per area: tests/<area>/*_test.cpp -> <area>_test. An area that needs more
# (extra libraries, data files) keeps its own tests/<area>/CMakeLists.txt, which is used instead.
function(wrench_balancing_add_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS "${WRENCH_BALANCING_TESTS_DIR}/${area}/*_test.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${area}_test ${sources})
  target_link_libraries(${area}_test PRIVATE
    wrench_balancing::wrench_balancing GTest::gtest GTest::gtest_main ${ARGN})
  target_include_directories(${area}_test PRIVATE "${WRENCH_BALANCING_TESTS_DIR}")
  wrench_balancing_use_warnings(${area}_test)
  gtest_discover_tests(${area}_test
    TEST_PREFIX "${area}."
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${area})
endfunction()

file(GLOB area_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(area ${area_dirs})
  if(NOT IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${area}" OR area STREQUAL "benchmarks"
     OR area STREQUAL "support")
    continue()
  endif()
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  else()
    wrench_balancing_add_test_area(${area})
  endif()
endforeach()

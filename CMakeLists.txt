cmake_minimum_required(VERSION 3.21)
project(wrench_balancing
  VERSION 0.1.0
  DESCRIPTION "Wrench balancing for dual-arm robots carrying a tray by discrete bimanual sliding"
  LANGUAGES CXX)

# Options default to ON only when this is the top-level project, so that a parent that
# add_subdirectory()s us gets the libraries and nothing else.
option(WRENCH_BALANCING_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_BUILD_EXAMPLES "Build the examples and the command-line tool"
       ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_BUILD_BENCHMARKS "Build the Google Benchmark targets (not run by ctest)"
       ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(WRENCH_BALANCING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(WrenchBalancingDependencies)
include(WrenchBalancingCompileOptions)

# ---------------------------------------------------------------------------------------------
# wrench_balancing::core — header-only math (core, model, estimation, planning, motion).
add_library(wrench_balancing_core INTERFACE)
add_library(wrench_balancing::core ALIAS wrench_balancing_core)
set_target_properties(wrench_balancing_core PROPERTIES EXPORT_NAME core)
target_include_directories(wrench_balancing_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(wrench_balancing_core INTERFACE cxx_std_17)
target_link_libraries(wrench_balancing_core INTERFACE Eigen3::Eigen)

# ---------------------------------------------------------------------------------------------
# wrench_balancing::wrench_balancing — compiled parts (optimisation with NLopt, scenario files,
# pipeline, mock backend). Every source file under src/ except the optional adapters.
file(GLOB_RECURSE WRENCH_BALANCING_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(FILTER WRENCH_BALANCING_SOURCES EXCLUDE REGEX "/src/yumi/")
add_library(wrench_balancing ${WRENCH_BALANCING_SOURCES})
add_library(wrench_balancing::wrench_balancing ALIAS wrench_balancing)
set_target_properties(wrench_balancing PROPERTIES
  EXPORT_NAME wrench_balancing
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(wrench_balancing PUBLIC cxx_std_17)
target_link_libraries(wrench_balancing
  PUBLIC wrench_balancing::core
  PRIVATE ${WRENCH_BALANCING_NLOPT_TARGET} yaml-cpp)
wrench_balancing_use_warnings(wrench_balancing)
target_compile_definitions(wrench_balancing PRIVATE
  WRENCH_BALANCING_VERSION_STRING="${PROJECT_VERSION}")

# ---------------------------------------------------------------------------------------------
if(WRENCH_BALANCING_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(WRENCH_BALANCING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(WRENCH_BALANCING_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

if(WRENCH_BALANCING_INSTALL)
  include(WrenchBalancingInstall)
endif()

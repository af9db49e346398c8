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
# wrench_balancing::yumi — optional adapter for the real ABB YuMi: EGM joint streaming (UDP +
# protobuf), Robot Web Services (libcurl), SmartGripper over RWS, OptoForce F/T sensors (UDP).
# Its headers do not include protobuf or curl (pimpl), so consumers need neither.
option(WRENCH_BALANCING_BUILD_YUMI "Build the ABB YuMi adapter (needs protobuf and libcurl)"
       ${WRENCH_BALANCING_YUMI_DEPENDENCIES_FOUND})
if(WRENCH_BALANCING_BUILD_YUMI AND NOT WRENCH_BALANCING_YUMI_DEPENDENCIES_FOUND)
  message(FATAL_ERROR "WRENCH_BALANCING_BUILD_YUMI is ON but these are missing: "
                      "${WRENCH_BALANCING_YUMI_MISSING}")
elseif(NOT WRENCH_BALANCING_BUILD_YUMI AND NOT WRENCH_BALANCING_YUMI_DEPENDENCIES_FOUND)
  message(STATUS "wrench_balancing: the YuMi adapter is not built; missing: "
                 "${WRENCH_BALANCING_YUMI_MISSING}")
endif()
if(WRENCH_BALANCING_BUILD_YUMI)
  # Generated EGM messages: an OBJECT library compiled without our warnings (protoc's output
  # does not pass -Wconversion/-Werror), folded into wrench_balancing_yumi.
  add_library(wrench_balancing_yumi_proto OBJECT "${CMAKE_CURRENT_SOURCE_DIR}/src/yumi/egm.proto")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/generated/yumi")
  protobuf_generate(TARGET wrench_balancing_yumi_proto LANGUAGE cpp APPEND_PATH
    PROTOC_OUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated/yumi")
  target_include_directories(wrench_balancing_yumi_proto PUBLIC
    "${CMAKE_CURRENT_BINARY_DIR}/generated/yumi")
  target_link_libraries(wrench_balancing_yumi_proto PUBLIC protobuf::libprotobuf)
  set_target_properties(wrench_balancing_yumi_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(WRENCH_BALANCING_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(wrench_balancing_yumi_proto PRIVATE
      -fsanitize=address,undefined -fno-omit-frame-pointer)
  endif()

  file(GLOB WRENCH_BALANCING_YUMI_SOURCES CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/src/yumi/*.cpp")
  add_library(wrench_balancing_yumi ${WRENCH_BALANCING_YUMI_SOURCES}
    $<TARGET_OBJECTS:wrench_balancing_yumi_proto>)
  add_library(wrench_balancing::yumi ALIAS wrench_balancing_yumi)
  add_dependencies(wrench_balancing_yumi wrench_balancing_yumi_proto)
  set_target_properties(wrench_balancing_yumi PROPERTIES
    EXPORT_NAME yumi
    POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(wrench_balancing_yumi PRIVATE
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated/yumi>")
  target_link_libraries(wrench_balancing_yumi
    PUBLIC wrench_balancing::wrench_balancing
    PRIVATE protobuf::libprotobuf CURL::libcurl Threads::Threads)
  wrench_balancing_use_warnings(wrench_balancing_yumi)
endif()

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

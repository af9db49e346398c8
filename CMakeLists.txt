cmake_minimum_required(VERSION 3.21)
project(wrench_balancing
  VERSION 0.1.0
  DESCRIPTION "Wrench balancing for dual-arm robots carrying a tray by discrete bimanual sliding"
  LANGUAGES CXX)

# Options default to ON only when this is the top-level project, so that a parent that
# add_subdirectory()s us gets the libraries and nothing else. BUILD_TESTING=OFF (CTest's switch)
# turns the tests off whatever WRENCH_BALANCING_BUILD_TESTS says.
option(WRENCH_BALANCING_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_BUILD_CLI "Build the wrench_balancing command-line tool"
       ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_BUILD_EXAMPLES "Build the short example programs" ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_BUILD_BENCHMARKS "Build the Google Benchmark targets (not run by ctest)"
       OFF)
option(WRENCH_BALANCING_INSTALL "Generate the install rules" ${PROJECT_IS_TOP_LEVEL})
option(WRENCH_BALANCING_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(WRENCH_BALANCING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WRENCH_BALANCING_FUZZ
       "Build the libFuzzer harnesses of tests/fuzz (clang; every target instrumented for them)" OFF)
# Optional components: AUTO builds one when its dependencies are found (a STATUS line says what
# is missing otherwise), ON fails when they are missing, OFF never builds it.
set(WRENCH_BALANCING_WITH_YUMI AUTO CACHE STRING
    "ABB YuMi adapter (protobuf, protoc, libcurl): AUTO, ON or OFF")
set(WRENCH_BALANCING_WITH_MUJOCO AUTO CACHE STRING
    "MuJoCo physics backend (libmujoco-dev, libqhull-dev): AUTO, ON or OFF")
set(WRENCH_BALANCING_WITH_URDF AUTO CACHE STRING
    "URDF loader (liburdfdom-dev): AUTO, ON or OFF")
set_property(CACHE WRENCH_BALANCING_WITH_YUMI PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE WRENCH_BALANCING_WITH_URDF PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE WRENCH_BALANCING_WITH_MUJOCO PROPERTY STRINGS AUTO ON OFF)
if(DEFINED BUILD_TESTING AND NOT BUILD_TESTING)
  set(WRENCH_BALANCING_BUILD_TESTS OFF)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(WrenchBalancingCompileOptions)
include(WrenchBalancingDependencies)

set(WB_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")
# Sources of the listed src/ folders.
function(wrench_balancing_sources out)
  set(files "")
  foreach(dir ${ARGN})
    file(GLOB dir_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp")
    list(APPEND files ${dir_files})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# ---------------------------------------------------------------------------------------------
# wrench_balancing::core — header-only math: core types, the wrench model, the Kalman filter
# and F/T preprocessing, the balancing cost, small geometry (docs/architecture.md).
add_library(wrench_balancing_core INTERFACE)
add_library(wrench_balancing::core ALIAS wrench_balancing_core)
set_target_properties(wrench_balancing_core PROPERTIES EXPORT_NAME core)
target_include_directories(wrench_balancing_core INTERFACE
  $<BUILD_INTERFACE:${WB_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(wrench_balancing_core INTERFACE cxx_std_17)
target_link_libraries(wrench_balancing_core INTERFACE Eigen3::Eigen)

# ---------------------------------------------------------------------------------------------
# wrench_balancing::wrench_balancing — what a controller links: tool calibration, the optimiser
# (NLopt), the DMG planner, the motion layer, SVG output and the pipeline (Balancer,
# StandardPlanner). No simulator, no file formats beyond SVG.
wrench_balancing_sources(WB_LIBRARY_SOURCES core model estimation optimization planning motion io
                         pipeline)
add_library(wrench_balancing ${WB_LIBRARY_SOURCES})
add_library(wrench_balancing::wrench_balancing ALIAS wrench_balancing)
wrench_balancing_library_properties(wrench_balancing wrench_balancing)
# Threads: the Balancer plans on a worker thread (pipeline/plan_worker.hpp).
find_package(Threads REQUIRED)
target_link_libraries(wrench_balancing
  PUBLIC wrench_balancing::core Threads::Threads
  PRIVATE ${WRENCH_BALANCING_NLOPT_TARGET})
target_compile_definitions(wrench_balancing PRIVATE
  WRENCH_BALANCING_VERSION_STRING="${PROJECT_VERSION}")

# ---------------------------------------------------------------------------------------------
# wrench_balancing::mujoco — optional physics backend (src/mujoco/); see docs/mujoco.md.
if(WRENCH_BALANCING_BUILD_MUJOCO AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/mujoco")
  wrench_balancing_sources(WB_MUJOCO_SOURCES mujoco)
  add_library(wrench_balancing_mujoco ${WB_MUJOCO_SOURCES})
  add_library(wrench_balancing::mujoco ALIAS wrench_balancing_mujoco)
  wrench_balancing_library_properties(wrench_balancing_mujoco mujoco)
  target_link_libraries(wrench_balancing_mujoco
    PUBLIC wrench_balancing::wrench_balancing
    PRIVATE mujoco::mujoco)
endif()

# ---------------------------------------------------------------------------------------------
# wrench_balancing::urdf — optional: arm chains from URDF robot descriptions (urdfdom, private);
# see docs/bring_your_own_robot.md.
if(WRENCH_BALANCING_BUILD_URDF)
  wrench_balancing_sources(WB_URDF_SOURCES urdf)
  add_library(wrench_balancing_urdf ${WB_URDF_SOURCES})
  add_library(wrench_balancing::urdf ALIAS wrench_balancing_urdf)
  wrench_balancing_library_properties(wrench_balancing_urdf urdf)
  # The motion layer's chains and cell kinematics are compiled into the library.
  target_link_libraries(wrench_balancing_urdf
    PUBLIC wrench_balancing::wrench_balancing
    PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge)
endif()

# ---------------------------------------------------------------------------------------------
# wrench_balancing::sim — experiments: the simulated cells (backend/, mock/, MuJoCo when built),
# scenario files (yaml-cpp, private) and the episode runner (sim/).
wrench_balancing_sources(WB_SIM_SOURCES backend mock scenario sim)
add_library(wrench_balancing_sim ${WB_SIM_SOURCES})
add_library(wrench_balancing::sim ALIAS wrench_balancing_sim)
wrench_balancing_library_properties(wrench_balancing_sim sim)
target_link_libraries(wrench_balancing_sim
  PUBLIC wrench_balancing::wrench_balancing
  PRIVATE yaml-cpp)
# Scenarios with `robot.urdf` load their robot through the URDF component.
if(TARGET wrench_balancing_urdf)
  target_link_libraries(wrench_balancing_sim PUBLIC wrench_balancing::urdf)
  target_compile_definitions(wrench_balancing_sim PRIVATE WRENCH_BALANCING_HAVE_URDF=1)
else()
  target_compile_definitions(wrench_balancing_sim PRIVATE WRENCH_BALANCING_HAVE_URDF=0)
endif()
if(TARGET wrench_balancing_mujoco)
  target_link_libraries(wrench_balancing_sim PUBLIC wrench_balancing::mujoco)
  target_compile_definitions(wrench_balancing_sim PRIVATE WRENCH_BALANCING_HAVE_MUJOCO=1)
else()
  target_compile_definitions(wrench_balancing_sim PRIVATE WRENCH_BALANCING_HAVE_MUJOCO=0)
endif()

# ---------------------------------------------------------------------------------------------
# wrench_balancing::yumi — optional adapter for the real ABB YuMi: EGM joint streaming (UDP +
# protobuf), Robot Web Services (libcurl), SmartGripper over RWS, OptoForce F/T sensors (UDP).
# Its headers do not include protobuf or curl (pimpl), so consumers need neither.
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
  wrench_balancing_use_sanitizers(wrench_balancing_yumi_proto)

  wrench_balancing_sources(WB_YUMI_SOURCES yumi)
  add_library(wrench_balancing_yumi ${WB_YUMI_SOURCES}
    $<TARGET_OBJECTS:wrench_balancing_yumi_proto>)
  add_library(wrench_balancing::yumi ALIAS wrench_balancing_yumi)
  add_dependencies(wrench_balancing_yumi wrench_balancing_yumi_proto)
  wrench_balancing_library_properties(wrench_balancing_yumi yumi)
  target_include_directories(wrench_balancing_yumi PRIVATE
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated/yumi>")
  target_link_libraries(wrench_balancing_yumi
    PUBLIC wrench_balancing::wrench_balancing
    PRIVATE protobuf::libprotobuf CURL::libcurl Threads::Threads)
endif()

# ---------------------------------------------------------------------------------------------
# wrench_balancing_loopback — the `yumi-loopback` backend: a fake YuMi controller on 127.0.0.1
# (EGM, RWS with digest authentication, OptoForce DAQs) driven by the mock cell, and the real
# adapter against it (docs/yumi.md). A test double and a CLI backend: static, not installed. Its
# fake RWS server needs cpp-httplib and OpenSSL's MD5, which the adapter's tests use too. Only
# the tests and the command-line tool use it.
if(TARGET wrench_balancing_yumi AND (WRENCH_BALANCING_BUILD_TESTS OR WRENCH_BALANCING_BUILD_CLI))
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(WB_CPPHTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
  endif()
  find_package(OpenSSL QUIET COMPONENTS Crypto)
  if(WB_CPPHTTPLIB_FOUND AND TARGET OpenSSL::Crypto)
    wrench_balancing_sources(WB_LOOPBACK_SOURCES loopback)
    add_library(wrench_balancing_loopback STATIC ${WB_LOOPBACK_SOURCES})
    wrench_balancing_library_properties(wrench_balancing_loopback loopback)
    # One translation unit: both files parse the same heavy headers (Eigen, the pipeline, the
    # adapter); compiled together they are parsed once (CI time is short).
    set_target_properties(wrench_balancing_loopback PROPERTIES
      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    # src/ for the fakes' private headers ("loopback/fake_rws_server.hpp"), which the adapter's
    # tests share; the generated EGM messages, whose code lives in wrench_balancing_yumi.
    target_include_directories(wrench_balancing_loopback
      PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>"
      PRIVATE "$<TARGET_PROPERTY:wrench_balancing_yumi_proto,INTERFACE_INCLUDE_DIRECTORIES>")
    add_dependencies(wrench_balancing_loopback wrench_balancing_yumi_proto)
    target_link_libraries(wrench_balancing_loopback
      PUBLIC wrench_balancing::sim wrench_balancing::yumi PkgConfig::WB_CPPHTTPLIB OpenSSL::Crypto
             Threads::Threads
      PRIVATE protobuf::libprotobuf)
  else()
    message(STATUS "wrench_balancing: no yumi-loopback backend (it needs cpp-httplib: "
                   "libcpp-httplib-dev, pkg-config, and libssl-dev)")
  endif()
endif()


# ---------------------------------------------------------------------------------------------
if(WRENCH_BALANCING_BUILD_CLI)
  add_subdirectory(src/cli)
endif()

# Before the examples: each example is also a test, which needs testing enabled first.
if(WRENCH_BALANCING_BUILD_TESTS)
  enable_testing()
endif()

if(WRENCH_BALANCING_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(WRENCH_BALANCING_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The fuzz harnesses: replayed over their corpora by ctest, or built for libFuzzer
# (docs/fuzzing.md). They need no GoogleTest.
if(WRENCH_BALANCING_BUILD_TESTS OR WRENCH_BALANCING_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(WRENCH_BALANCING_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

if(WRENCH_BALANCING_INSTALL)
  include(WrenchBalancingInstall)
endif()

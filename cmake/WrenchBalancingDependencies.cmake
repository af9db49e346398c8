# Finds the libraries of the project and decides which optional components are built.
include_guard(GLOBAL)
include(GNUInstallDirs)

# Eigen: Debian 12 ships 3.4.0, whose version file rejects a range such as 3.3...5, so find it
# without a version and check the version ourselves.
find_package(Eigen3 REQUIRED NO_MODULE)
if(Eigen3_VERSION VERSION_LESS 3.3)
  message(FATAL_ERROR "wrench_balancing needs Eigen 3.3 or newer; found ${Eigen3_VERSION}")
endif()

# NLopt: the C++ header nlopt.hpp comes from Debian's libnlopt-cxx-dev. Debian installs two
# configs named NLopt (cmake/nlopt and cmake/nlopt_cxx); whichever is found first defines either
# NLopt::nlopt or NLopt::nlopt_cxx. Both libraries export the C API nlopt.hpp calls.
find_package(NLopt 2.4 REQUIRED CONFIG)
if(TARGET NLopt::nlopt_cxx)
  set(WRENCH_BALANCING_NLOPT_TARGET NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(WRENCH_BALANCING_NLOPT_TARGET NLopt::nlopt)
else()
  message(FATAL_ERROR "NLopt was found in ${NLopt_DIR} but defines neither NLopt::nlopt nor "
                      "NLopt::nlopt_cxx")
endif()
find_path(WRENCH_BALANCING_NLOPT_HPP nlopt.hpp)
if(NOT WRENCH_BALANCING_NLOPT_HPP)
  message(FATAL_ERROR "nlopt.hpp not found: install Debian's libnlopt-cxx-dev")
endif()

# yaml-cpp: scenario files (private to wrench_balancing::sim).
find_package(yaml-cpp 0.6 REQUIRED)

# Decides whether an optional component is built from its AUTO/ON/OFF setting and the list of
# what is missing; sets <out> to ON or OFF.
function(wrench_balancing_decide_component out setting name missing)
  string(TOUPPER "${${setting}}" value)
  if(NOT value MATCHES "^(AUTO|ON|OFF|TRUE|FALSE|YES|NO|1|0)$")
    message(FATAL_ERROR "${setting} = '${${setting}}': expected AUTO, ON or OFF")
  endif()
  if(value MATCHES "^(OFF|FALSE|NO|0)$")
    set(${out} OFF PARENT_SCOPE)
    message(STATUS "wrench_balancing: the ${name} is not built (${setting}=OFF)")
  elseif(missing)
    if(value STREQUAL "AUTO")
      set(${out} OFF PARENT_SCOPE)
      message(STATUS "wrench_balancing: the ${name} is not built; missing: ${missing}")
    else()
      message(FATAL_ERROR "${setting}=ON but the ${name} needs what is missing: ${missing}")
    endif()
  else()
    set(${out} ON PARENT_SCOPE)
    message(STATUS "wrench_balancing: building the ${name}")
  endif()
endfunction()

# The ABB YuMi adapter (wrench_balancing::yumi): protobuf with protoc (EGM messages) and libcurl
# (Robot Web Services). Debian 12: libprotobuf-dev protobuf-compiler libcurl4-openssl-dev.
set(_wb_missing "")
string(TOUPPER "${WRENCH_BALANCING_WITH_YUMI}" _wb_yumi)
if(NOT _wb_yumi MATCHES "^(OFF|FALSE|NO|0)$")
  find_package(Threads QUIET)
  find_package(Protobuf QUIET)
  find_package(CURL QUIET)
  if(NOT Protobuf_FOUND OR NOT TARGET protobuf::libprotobuf)
    list(APPEND _wb_missing "protobuf (libprotobuf-dev)")
  endif()
  if(NOT Protobuf_PROTOC_EXECUTABLE)
    list(APPEND _wb_missing "protoc (protobuf-compiler)")
  endif()
  if(NOT CURL_FOUND OR NOT TARGET CURL::libcurl)
    list(APPEND _wb_missing "libcurl (libcurl4-openssl-dev)")
  endif()
  if(NOT Threads_FOUND)
    list(APPEND _wb_missing "threads")
  endif()
endif()
wrench_balancing_decide_component(WRENCH_BALANCING_BUILD_YUMI WRENCH_BALANCING_WITH_YUMI
                                  "YuMi adapter" "${_wb_missing}")

# The MuJoCo backend (wrench_balancing::mujoco): Debian 12's libmujoco-dev 2.2.2. Its CMake
# config lists qhull's include folder, so libqhull-dev must be installed too.
set(_wb_missing "")
string(TOUPPER "${WRENCH_BALANCING_WITH_MUJOCO}" _wb_mujoco)
if(NOT _wb_mujoco MATCHES "^(OFF|FALSE|NO|0)$")
  find_package(mujoco QUIET)
  if(NOT mujoco_FOUND OR NOT TARGET mujoco::mujoco)
    list(APPEND _wb_missing "MuJoCo (libmujoco-dev)")
  else()
    get_target_property(_wb_mj_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    foreach(_wb_dir ${_wb_mj_includes})
      if(NOT EXISTS "${_wb_dir}")
        list(APPEND _wb_missing "qhull headers (libqhull-dev; MuJoCo's config lists ${_wb_dir})")
        break()
      endif()
    endforeach()
  endif()
endif()
wrench_balancing_decide_component(WRENCH_BALANCING_BUILD_MUJOCO WRENCH_BALANCING_WITH_MUJOCO
                                  "MuJoCo backend" "${_wb_missing}")
# The URDF loader (wrench_balancing::urdf): Debian 12's urdfdom 3.0 (liburdfdom-dev) installs a
# CMake config with imported targets; it needs console_bridge, which it pulls in.
set(_wb_missing "")
string(TOUPPER "${WRENCH_BALANCING_WITH_URDF}" _wb_urdf)
if(NOT _wb_urdf MATCHES "^(OFF|FALSE|NO|0)$")
  find_package(urdfdom CONFIG QUIET)
  find_package(console_bridge CONFIG QUIET)
  if(NOT urdfdom_FOUND OR NOT TARGET urdfdom::urdfdom_model)
    list(APPEND _wb_missing "urdfdom (liburdfdom-dev)")
  endif()
  if(NOT console_bridge_FOUND OR NOT TARGET console_bridge::console_bridge)
    list(APPEND _wb_missing "console_bridge (libconsole-bridge-dev)")
  endif()
endif()
wrench_balancing_decide_component(WRENCH_BALANCING_BUILD_URDF WRENCH_BALANCING_WITH_URDF
                                  "URDF loader" "${_wb_missing}")
unset(_wb_missing)

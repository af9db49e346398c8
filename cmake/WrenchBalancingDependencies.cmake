# Finds the libraries every consumer of the package needs, and checks their versions.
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

# yaml-cpp: scenario files (private to the compiled library).
find_package(yaml-cpp 0.6 REQUIRED)

# Optional: the ABB YuMi adapter (wrench_balancing::yumi) needs protobuf with protoc (EGM
# messages) and libcurl (Robot Web Services). Debian 12: libprotobuf-dev protobuf-compiler
# libcurl4-openssl-dev. WRENCH_BALANCING_YUMI_MISSING lists what was not found.
find_package(Threads QUIET)
find_package(Protobuf QUIET)
find_package(CURL QUIET)
set(WRENCH_BALANCING_YUMI_MISSING "")
if(NOT Protobuf_FOUND OR NOT TARGET protobuf::libprotobuf)
  list(APPEND WRENCH_BALANCING_YUMI_MISSING "protobuf (libprotobuf-dev)")
endif()
if(NOT Protobuf_PROTOC_EXECUTABLE)
  list(APPEND WRENCH_BALANCING_YUMI_MISSING "protoc (protobuf-compiler)")
endif()
if(NOT CURL_FOUND OR NOT TARGET CURL::libcurl)
  list(APPEND WRENCH_BALANCING_YUMI_MISSING "libcurl (libcurl4-openssl-dev)")
endif()
if(NOT Threads_FOUND)
  list(APPEND WRENCH_BALANCING_YUMI_MISSING "threads")
endif()
if(WRENCH_BALANCING_YUMI_MISSING)
  set(WRENCH_BALANCING_YUMI_DEPENDENCIES_FOUND OFF)
else()
  set(WRENCH_BALANCING_YUMI_DEPENDENCIES_FOUND ON)
endif()

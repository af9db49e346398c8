# Tests of the YuMi adapter against loopback fakes: a scripted EGM robot (UDP), a fake OptoForce
# DAQ (UDP) and a fake Robot Web Services server (cpp-httplib, with a real digest challenge). The
# DAQ and the RWS server are the ones of the yumi-loopback backend (src/loopback/), whose library
# brings cpp-httplib and OpenSSL.
if(NOT TARGET wrench_balancing_yumi)
  return()
endif()
if(NOT TARGET wrench_balancing_loopback)
  message(WARNING "yumi tests skipped: they need cpp-httplib (libcpp-httplib-dev) and OpenSSL's "
                  "libcrypto (libssl-dev, pulled in by libcpp-httplib-dev) for the fake RWS server")
  return()
endif()
wrench_balancing_add_tests(yumi AREAS yumi LIBRARIES wrench_balancing_loopback
  protobuf::libprotobuf Threads::Threads)
# The fakes build EgmRobot / parse EgmSensor with the generated messages; their code lives in
# wrench_balancing_yumi, only the header directory is needed here.
target_include_directories(yumi_test PRIVATE
  $<TARGET_PROPERTY:wrench_balancing_yumi_proto,INTERFACE_INCLUDE_DIRECTORIES>)
add_dependencies(yumi_test wrench_balancing_yumi_proto)


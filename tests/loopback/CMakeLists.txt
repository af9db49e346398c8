# The yumi-loopback backend: the Balancer through the real adapter against the fake controller,
# and faults on the wire. Wall-clock tests: each runs seconds, not milliseconds (docs/yumi.md).
if(NOT TARGET wrench_balancing_loopback)
  return()
endif()
wrench_balancing_add_tests(loopback AREAS loopback LIBRARIES wrench_balancing_loopback)

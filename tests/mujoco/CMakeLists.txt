# Tests of wrench_balancing::mujoco, the physics backend: their truths come from physics
# (weights, equilibrium, distances), never from the wrench model (docs/mujoco.md).
if(NOT TARGET wrench_balancing_mujoco)
  return()
endif()
wrench_balancing_add_tests(mujoco AREAS mujoco
                           LIBRARIES wrench_balancing::mujoco wrench_balancing::sim mujoco::mujoco)

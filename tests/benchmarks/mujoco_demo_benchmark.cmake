# The MuJoCo demo benchmark needs the optional MuJoCo backend; it also times raw mj_step on the
# generated model, so it includes MuJoCo's header. Without the backend it reports a skip.
if(TARGET wrench_balancing_mujoco)
  target_link_libraries(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE wrench_balancing::mujoco
                        mujoco::mujoco)
  target_compile_definitions(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE
                             WRENCH_BALANCING_HAVE_MUJOCO=1)
else()
  target_compile_definitions(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE
                             WRENCH_BALANCING_HAVE_MUJOCO=0)
endif()

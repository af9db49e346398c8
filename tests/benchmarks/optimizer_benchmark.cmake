# Optional peer of optimizer_benchmark: scipy's SLSQP through Debian's /usr/bin/python3
# (python3-scipy). Compiled in only when that interpreter imports scipy.
find_program(WRENCH_BALANCING_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(WRENCH_BALANCING_SYSTEM_PYTHON3)
  execute_process(COMMAND ${WRENCH_BALANCING_SYSTEM_PYTHON3} -c "import scipy.optimize"
                  RESULT_VARIABLE wb_scipy_rc OUTPUT_QUIET ERROR_QUIET)
  if(wb_scipy_rc EQUAL 0)
    target_compile_definitions(${WRENCH_BALANCING_BENCHMARK_TARGET} PRIVATE
      WRENCH_BALANCING_SCIPY_PYTHON="${WRENCH_BALANCING_SYSTEM_PYTHON3}"
      WRENCH_BALANCING_SCIPY_PEER="${CMAKE_CURRENT_SOURCE_DIR}/scipy_slsqp_peer.py")
  endif()
endif()

# cmake -P script: install BUILD_DIR to WORK_DIR/prefix, then configure, build and run the
# consumer project in WORK_DIR/consumer against that prefix only.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

run_step(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")

# The installed config must not point back into this build machine's folders.
file(GLOB_RECURSE configs "${prefix}/*.cmake")
foreach(config ${configs})
  file(READ "${config}" text)
  string(FIND "${text}" "${BUILD_DIR}" at_build)
  if(NOT at_build EQUAL -1)
    message(FATAL_ERROR "${config} embeds the build folder ${BUILD_DIR}")
  endif()
endforeach()

function(consume name)
  run_step(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/${name}"
           -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
           -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
           "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_CXX_FLAGS}" ${ARGN})
  run_step(${CMAKE_COMMAND} --build "${WORK_DIR}/${name}")
endfunction()

# A controller: the library alone, with yaml-cpp hidden from find_package.
consume(pipeline_only -DPIPELINE_ONLY=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON)
run_step("${WORK_DIR}/pipeline_only/consumer")
# Everything that was installed: the simulation component and the optional adapters.
consume(full)
run_step("${WORK_DIR}/full/consumer_sim")
if(EXISTS "${WORK_DIR}/full/consumer_yumi")
  run_step("${WORK_DIR}/full/consumer_yumi")
endif()
message(STATUS "installed package consumed successfully from ${prefix}")

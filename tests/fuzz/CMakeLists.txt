# Fuzz harnesses (docs/fuzzing.md): one libFuzzer entry point, LLVMFuzzerTestOneInput, per reader
# of outside data, built one of two ways:
# - WRENCH_BALANCING_FUZZ=ON (the `fuzz` preset, clang): fuzz_<name>, linked with libFuzzer and
#   run by scripts/fuzz;
# - otherwise, with the tests: fuzz_replay_<name>, linked with replay_main.cpp, and the ctest
#   fuzz_replay.<name>, which runs every file of corpus/<name>/ through the harness once.
set(WB_FUZZ_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

#   wrench_balancing_add_fuzzer(<name> SOURCES <file>... LIBRARIES <target>...
#                               [INCLUDES <dir>...])
function(wrench_balancing_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;INCLUDES" ${ARGN})
  if(WRENCH_BALANCING_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${ARG_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} ${ARG_SOURCES} "${WB_FUZZ_DIR}/replay_main.cpp")
    add_test(NAME fuzz_replay.${name} COMMAND ${target} "${WB_FUZZ_DIR}/corpus/${name}")
    # The leak suppressions matter under the asan preset (lsan.supp says why).
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz_replay TIMEOUT 120
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${WB_FUZZ_DIR}/lsan.supp")
  endif()
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES})
  target_include_directories(${target} PRIVATE "${WB_FUZZ_DIR}" ${ARG_INCLUDES})
  wrench_balancing_use_warnings(${target})
  set(WB_FUZZ_TARGET ${target} PARENT_SCOPE)
endfunction()

wrench_balancing_add_fuzzer(scenario SOURCES fuzz_scenario.cpp LIBRARIES wrench_balancing::sim)

# The CSV reader belongs to the command-line tool; its one source is compiled in (no CLI11).
wrench_balancing_add_fuzzer(samples_csv
  SOURCES fuzz_samples_csv.cpp "${PROJECT_SOURCE_DIR}/src/cli/samples_csv.cpp"
  LIBRARIES wrench_balancing::wrench_balancing
  INCLUDES "${PROJECT_SOURCE_DIR}/src")

if(TARGET wrench_balancing_yumi)
  # The EGM harness parses the datagram and the codec's reply with the generated messages, whose
  # code is in wrench_balancing_yumi; only their headers are needed here.
  wrench_balancing_add_fuzzer(egm_codec SOURCES fuzz_egm_codec.cpp
    LIBRARIES wrench_balancing::yumi protobuf::libprotobuf
    INCLUDES $<TARGET_PROPERTY:wrench_balancing_yumi_proto,INTERFACE_INCLUDE_DIRECTORIES>)
  add_dependencies(${WB_FUZZ_TARGET} wrench_balancing_yumi_proto)
  wrench_balancing_add_fuzzer(optoforce_record SOURCES fuzz_optoforce_record.cpp
    LIBRARIES wrench_balancing::yumi)
  wrench_balancing_add_fuzzer(rws_response SOURCES fuzz_rws_response.cpp
    LIBRARIES wrench_balancing::yumi)
endif()

if(TARGET wrench_balancing_urdf)
  wrench_balancing_add_fuzzer(urdf SOURCES fuzz_urdf.cpp LIBRARIES wrench_balancing::urdf)
endif()

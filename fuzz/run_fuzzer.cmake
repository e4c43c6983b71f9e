# One bounded fuzzing run (fuzz/CMakeLists.txt): first every kept regression
# input of this target once, then SECONDS of fuzzing from the seeds. Fails on
# any finding, naming the input libFuzzer kept.
# RSS_MB and INPUT_TIMEOUT: libFuzzer's -rss_limit_mb and -timeout (s) an
# input. Runs in WORK_DIR/scratch: whatever a target writes stays there.
file(MAKE_DIRECTORY "${WORK_DIR}/corpus" "${WORK_DIR}/artifacts" "${WORK_DIR}/scratch")
if(NOT RSS_MB)
  set(RSS_MB 2048)
endif()
if(NOT INPUT_TIMEOUT)
  set(INPUT_TIMEOUT 20)
endif()
file(GLOB regressions "${REGRESSIONS}/*")
if(regressions)
  execute_process(COMMAND ${FUZZER} -runs=1 -timeout=${INPUT_TIMEOUT} -rss_limit_mb=${RSS_MB} ${regressions}
    WORKING_DIRECTORY "${WORK_DIR}/scratch" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fuzz_${NAME}: a kept regression input fails again\n${out}")
  endif()
  list(LENGTH regressions n)
  message("fuzz_${NAME}: ${n} regression inputs pass")
endif()
string(REPLACE ";" " " seed_list "${SEEDS}")
file(MAKE_DIRECTORY "${WORK_DIR}/seeds")
foreach(s ${SEEDS})
  file(COPY "${s}" DESTINATION "${WORK_DIR}/seeds")
endforeach()
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=${INPUT_TIMEOUT} -rss_limit_mb=${RSS_MB} -dict=${DICT}
          -artifact_prefix=${WORK_DIR}/artifacts/ -print_final_stats=1
          "${WORK_DIR}/corpus" "${WORK_DIR}/seeds"
  WORKING_DIRECTORY "${WORK_DIR}/scratch" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" runs "${out}")
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${out}")
string(REGEX MATCH "fuzz_world: [^\n]*" reach "${out}")
message("fuzz_${NAME}: ${done}s (${runs}) ${reach}")
if(NOT rc EQUAL 0)
  file(GLOB found "${WORK_DIR}/artifacts/*")
  message(FATAL_ERROR "fuzz_${NAME} found a problem (exit ${rc}); input kept as ${found}\n"
                      "Copy it into fuzz/regressions/${NAME}/ with the fix.\n${out}")
endif()

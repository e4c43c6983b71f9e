# A replay that carries a whole match (version 2: cars joining and leaving,
# impulses, rain, an obstacle dropped in; neutral saves recorded) through
# traction run's options, each in its own process: --synctest 8 ends at the
# plain run's hash, and a state saved mid-match (after a car joined, before
# one leaves) and resumed by another process ends there too.
function(run_traction out_var)
  execute_process(COMMAND ${TRACTION} run ${REPLAY} ${ARGN}
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "traction run ${ARGN}: exit ${rc}\n${out}${err}")
  endif()
  string(REGEX MATCH "state hash ([0-9a-f]+)" m "${out}")
  if(NOT m)
    message(FATAL_ERROR "no state hash in:\n${out}")
  endif()
  set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

run_traction(plain)
run_traction(sync --synctest 8)
if(NOT sync STREQUAL plain)
  message(FATAL_ERROR "--synctest 8 ended at ${sync}, a plain run at ${plain}")
endif()
run_traction(saved --save-state 700 ${WORK}/match_state.bin)
run_traction(resumed --resume ${WORK}/match_state.bin)
if(NOT resumed STREQUAL plain)
  message(FATAL_ERROR "resumed from tick 700 in another process: ${resumed}, a plain run ${plain}")
endif()
message("synctest and a mid-match resume end at ${plain}")

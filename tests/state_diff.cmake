# traction diff A.state B.state (issue 31): two states saved at one tick by
# two processes agree in every field (exit 0); a state one tick on differs,
# and the diff names the tick and each car's fields by name (exit 1); a state
# against a replay is refused (exit 2).
function(traction out_var expect_rc)
  execute_process(COMMAND ${TRACTION} ${ARGN} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "traction ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

traction(ignored 0 run ${REPLAY} --save-state 600 ${WORK}/diff_a.state)
traction(ignored 0 run ${REPLAY} --save-state 600 ${WORK}/diff_a2.state)
traction(ignored 0 run ${REPLAY} --save-state 601 ${WORK}/diff_b.state)
traction(same 0 diff ${WORK}/diff_a.state ${WORK}/diff_a2.state)
if(NOT same MATCHES "^agree in all [0-9]+ fields\n$")
  message(FATAL_ERROR "two saves of tick 600:\n${same}")
endif()
traction(differ 1 diff ${WORK}/diff_a.state ${WORK}/diff_b.state)
foreach(line "fields differ\n" "\n  tick: 600 against 601\n" "\n  car 1: state.position.x: "
             "\n  car 1: state.tyre front_left.load_n: " "\n  race 1: last_position.x: ")
  string(FIND "${differ}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "tick 600 against 601 lacks \"${line}\":\n${differ}")
  endif()
endforeach()
traction(mixed 2 diff ${WORK}/diff_a.state ${REPLAY})
if(NOT mixed MATCHES "a state file is compared with another state file")
  message(FATAL_ERROR "a state against a replay:\n${mixed}")
endif()
message("traction diff of states: ${same}")

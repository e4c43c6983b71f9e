# A track made with the track tool (traction edit --new OUT --script
# track_tool.txt) passes traction check --strict and the autopilot laps it.
file(REMOVE ${OUT})
execute_process(COMMAND ${TRACTION} edit --new ${OUT} --script ${SCRIPT} --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "edit exited ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${TRACTION} check --strict ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check --strict exited ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${TRACTION} autodrive ${OUT} --out ${OUT}.replay.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "1 of 1 laps" OR NOT out MATCHES "1 lap in [0-9.]+ s")
  message(FATAL_ERROR "autodrive exited ${rc}\n${out}\n${err}")
endif()
message("${out}")

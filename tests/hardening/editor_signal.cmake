# A headless editor ends on SIGTERM (issue 24): SDL's handlers had turned it
# into a quit event no script loop reads, so a long script ran on. Starts
# `traction edit city --script long.txt` (100,000 frames: minutes), sends
# SIGTERM after a second, and expects the shell's 143 (128 + SIGTERM) within
# a few seconds.
execute_process(
  COMMAND sh -c "\"${COMMAND}\" edit city --script long.txt >/dev/null 2>&1 & pid=$!; sleep 1; kill -TERM $pid; wait $pid; echo $?"
  WORKING_DIRECTORY ${RUN_DIR}
  OUTPUT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE
  TIMEOUT 15)
if(NOT rc STREQUAL "143")
  message(FATAL_ERROR "the editor did not end on SIGTERM: the shell saw \"${rc}\" (143 expected)")
endif()

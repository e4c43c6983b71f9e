# Shared by the level, replay and render tests.
# Runs COMMAND with ARGS (separated by "|", as a ";" would split the -D
# argument itself) and fails unless it exits with EXPECT_EXIT and its output
# (stdout and stderr) contains EXPECT_OUTPUT literally. ENV ("|"-separated
# cmake -E env arguments, e.g. --unset=DISPLAY) sets the environment first;
# RUN_DIR, when set, is the folder COMMAND runs in.
# ctest's WILL_FAIL would also pass on a crash; this pins the exit code.
string(REPLACE "|" ";" args "${ARGS}")
set(prefix)
if(DEFINED ENV_ARGS)
  string(REPLACE "|" ";" env_args "${ENV_ARGS}")
  set(prefix ${CMAKE_COMMAND} -E env ${env_args})
endif()
# MEMORY_KB, when set, is the address-space limit (ulimit -v) COMMAND runs under.
if(DEFINED MEMORY_KB AND NOT "${MEMORY_KB}" STREQUAL "")
  set(prefix ${prefix} sh -c "ulimit -v ${MEMORY_KB} && exec \"$0\" \"$@\"")
endif()
set(run_dir)
if(DEFINED RUN_DIR)
  set(run_dir WORKING_DIRECTORY ${RUN_DIR})
endif()
execute_process(COMMAND ${prefix} ${COMMAND} ${args} ${run_dir}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_EXIT}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${out}${err}" "${EXPECT_OUTPUT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "output lacks \"${EXPECT_OUTPUT}\"\nstdout: ${out}\nstderr: ${err}")
endif()
message("${out}${err}")

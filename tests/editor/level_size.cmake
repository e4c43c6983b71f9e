# traction edit --new OUT --level-size 400x260: the new level's walled
# square is 400 m x 260 m (the JSON the editor saves), its spawn half way up.
file(REMOVE ${OUT})
execute_process(COMMAND ${TRACTION} edit --new ${OUT} --level-size 400x260 --script ${SCRIPT} --out ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "edit exited ${rc}\n${out}\n${err}")
endif()
file(READ ${OUT} json)
string(FIND "${json}" "{\"points\": [[0, 0], [400, 0], [400, 260], [0, 260]], \"loop\": true}" at)
string(FIND "${json}" "\"position\": [20, 130]" spawn)
if(at EQUAL -1 OR spawn EQUAL -1)
  message(FATAL_ERROR "not a 400 m x 260 m square with its spawn at (20, 130):\n${json}")
endif()

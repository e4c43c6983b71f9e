# Streamed outputs are atomic (issue 24): `traction run --telemetry OUT.csv`
# and `traction render` (its PNG pictures) killed mid-write by a file-size
# limit (`ulimit -f`: SIGXFSZ, as a full disk or a kill would stop them) leave
# the old file whole under its name, never a part; the next write replaces it
# and removes the killed writer's temporary. Runs in a scratch folder OUT.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/pictures)

function(count_temporaries dir name out)
  file(GLOB found LIST_DIRECTORIES false "${dir}/.${name}.*")
  list(LENGTH found n)
  set(${out} ${n} PARENT_SCOPE)
endfunction()

# Telemetry: a CSV of 100 bytes a tick runs past a 64 KB limit.
file(WRITE ${OUT}/telemetry.csv "the old telemetry\n")
execute_process(COMMAND sh -c "ulimit -f 64; exec \"${TRACTION}\" run \"${REPLAY}\" --telemetry \"${OUT}/telemetry.csv\""
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 60)
if(rc EQUAL 0)
  message(FATAL_ERROR "run under a 64 KB file limit succeeded: the test needs a longer replay")
endif()
file(READ ${OUT}/telemetry.csv kept)
if(NOT kept STREQUAL "the old telemetry\n")
  message(FATAL_ERROR "the old telemetry was not kept whole after a killed write: ${kept}")
endif()
count_temporaries(${OUT} telemetry.csv left)
if(NOT left EQUAL 1)
  message(FATAL_ERROR "expected the killed writer's one temporary beside telemetry.csv, found ${left}")
endif()
execute_process(COMMAND "${TRACTION}" run "${REPLAY}" --telemetry "${OUT}/telemetry.csv"
  RESULT_VARIABLE rc OUTPUT_QUIET TIMEOUT 60)
file(SIZE ${OUT}/telemetry.csv size)
count_temporaries(${OUT} telemetry.csv left)
if(NOT rc EQUAL 0 OR size LESS 65536 OR NOT left EQUAL 0)
  message(FATAL_ERROR "the second run: exit ${rc}, ${size} bytes, ${left} temporaries left (0, more than 64 KB, 0 expected)")
endif()

# A picture: level.png of 2000x2000 past a 4 KB limit.
file(WRITE ${OUT}/pictures/level.png "the old picture")
execute_process(COMMAND sh -c "ulimit -f 4; exec \"${TRACTION}\" render city --out \"${OUT}/pictures\" --size 2000x2000"
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 60)
file(READ ${OUT}/pictures/level.png kept)
if(rc EQUAL 0 OR NOT kept STREQUAL "the old picture")
  message(FATAL_ERROR "render under a 4 KB limit: exit ${rc}; the old picture kept: \"${kept}\"")
endif()
execute_process(COMMAND "${TRACTION}" render city --out "${OUT}/pictures" --size 200x200
  RESULT_VARIABLE rc OUTPUT_QUIET TIMEOUT 60)
count_temporaries(${OUT}/pictures level.png left)
file(READ ${OUT}/pictures/level.png head LIMIT 4 HEX)
if(NOT rc EQUAL 0 OR NOT head STREQUAL "89504e47" OR NOT left EQUAL 0)
  message(FATAL_ERROR "the second render: exit ${rc}, starts ${head}, ${left} temporaries left")
endif()

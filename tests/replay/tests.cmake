# Replays: loading and its errors, determinism, recording; and every replay in
# tests/replays/ played by the tool, its expect block deciding.
add_executable(replay_tests
  replay/replay_determinism_test.cpp
  replay/replay_errors_test.cpp
  replay/replay_format_test.cpp
  replay/lifetime_test.cpp
  replay/match_replay_test.cpp
  replay/race_test.cpp
  replay/standings_replay_test.cpp
  replay/race_resume_test.cpp
  replay/state_test.cpp)
target_link_libraries(replay_tests PRIVATE traction::replay GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
target_compile_definitions(replay_tests PRIVATE
  TRACTION_REPLAYS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/replays"
  TRACTION_BUNDLED_REPLAYS_DIR="${PROJECT_SOURCE_DIR}/levels/replays"
  TRACTION_REPLAY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/replay/data"
  TRACTION_DRIVER_LEVELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/driver/levels")
gtest_discover_tests(replay_tests DISCOVERY_TIMEOUT 60)

# The bundled replays (a lap of each level, in levels/replays/) and the test
# replays (braking and drifting runs, in tests/replays/).
file(GLOB replay_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/levels/replays/*.json
                                         ${CMAKE_CURRENT_SOURCE_DIR}/replays/*.json)
foreach(replay ${replay_files})
  get_filename_component(name ${replay} NAME_WE)
  add_test(NAME replay.${name} COMMAND traction_cli run ${replay})
endforeach()

# Two processes, with and without telemetry, give the same state hash.
add_test(NAME replay.determinism_across_processes
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DREPLAY=${PROJECT_SOURCE_DIR}/levels/replays/offroad_lap.json
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/determinism
    -P ${CMAKE_CURRENT_SOURCE_DIR}/replay/determinism.cmake)

# A failed expectation exits 1, bad input 2.
add_test(NAME replay.failed_expect_exits_1
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=run|${CMAKE_CURRENT_SOURCE_DIR}/replay/data/wrong_expect.json" -DEXPECT_EXIT=1
    "-DEXPECT_OUTPUT=FAIL cars/0/laps: expected 2, got 0"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME replay.bad_input_exits_2
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=run|${CMAKE_CURRENT_SOURCE_DIR}/replay/data/throttle_out_of_range.json" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=throttle_out_of_range.json: /cars/0/inputs/0/throttle: must be within [0, 1], got 1.5"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME replay.batch_of_replays
  COMMAND traction_cli run --jobs 2 --quiet
    ${CMAKE_CURRENT_SOURCE_DIR}/replays/city_brake.json
    ${CMAKE_CURRENT_SOURCE_DIR}/replays/offroad_drift.json
    ${CMAKE_CURRENT_SOURCE_DIR}/replays/snow_brake.json
    --summary ${CMAKE_CURRENT_BINARY_DIR}/batch_summary.json)

# The driver layer: the racing line and the speed plan as pure functions (no
# World), then the AI driver in a World: laps against the plan's prediction on
# the bundled levels and on the test levels of tests/driver/levels/ (none has a
# driving line), getting out of walls and mud, rain.
add_executable(driver_tests
  ${CMAKE_CURRENT_LIST_DIR}/racing_line_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/speed_plan_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/driver_lap_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recovery_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recovery_path_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/driver_state_test.cpp)
target_link_libraries(driver_tests PRIVATE traction::driver GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
target_include_directories(driver_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(driver_tests PRIVATE
  TRACTION_DRIVER_LEVELS_DIR="${CMAKE_CURRENT_LIST_DIR}/levels")
gtest_discover_tests(driver_tests DISCOVERY_TIMEOUT 60)

# Its own binary: it replaces the global operator new to count allocations.
add_executable(driver_alloc_tests ${CMAKE_CURRENT_LIST_DIR}/driver_alloc_test.cpp)
target_link_libraries(driver_alloc_tests PRIVATE traction::driver GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(driver_alloc_tests DISCOVERY_TIMEOUT 60)

# The commands: traction laptime prints the prediction in its fixed form (a
# game's build scripts may read it); traction race runs, writes a replay that
# traction run plays back to the same hash (its expect block), and refuses bad input.
add_test(NAME cli.laptime_prints_the_prediction COMMAND traction_cli laptime city --vehicle buggy --vehicle boxster_s)
set_tests_properties(cli.laptime_prints_the_prediction PROPERTIES
  PASS_REGULAR_EXPRESSION "\npredicted lap: [0-9]+\\.[0-9][0-9] s\n.*\npredicted lap: [0-9]+\\.[0-9][0-9] s\n")
add_test(NAME cli.laptime_level_without_driving_line
  COMMAND traction_cli laptime ${CMAKE_CURRENT_LIST_DIR}/levels/twisty.json)
set_tests_properties(cli.laptime_level_without_driving_line PROPERTIES PASS_REGULAR_EXPRESSION "predicted lap: ")
add_test(NAME cli.race_writes_a_replay
  COMMAND traction_cli race city --cars 6 --laps 1 --out ${CMAKE_CURRENT_BINARY_DIR}/race_city.json
    --summary ${CMAKE_CURRENT_BINARY_DIR}/race_city_summary.json)
set_tests_properties(cli.race_writes_a_replay PROPERTIES FIXTURES_SETUP race_replay
  PASS_REGULAR_EXPRESSION "played back: the same state hash")
add_test(NAME cli.race_replay_plays_back COMMAND traction_cli run ${CMAKE_CURRENT_BINARY_DIR}/race_city.json)
set_tests_properties(cli.race_replay_plays_back PROPERTIES FIXTURES_REQUIRED race_replay)
add_test(NAME cli.race_unfinished_exits_1
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=race|city|--cars|2|--laps|1|--max-seconds|10"
    -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=car 1 did not finish: 0 of 1 laps after 10 s, at ("
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME cli.race_bad_level_exits_2
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=race|no_such_level" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=no_such_level" -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME cli.race_bad_option_exits_2
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=race|city|--cars|0" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=--cars" -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
if(TRACTION_BUILD_RENDER)
  add_test(NAME cli.laptime_draws_the_racing_line
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
      "-DARGS=laptime|offroad|--out|${CMAKE_CURRENT_BINARY_DIR}/laptime_offroad" -DEXPECT_EXIT=0
      "-DEXPECT_OUTPUT=racing_line.png" -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
endif()

# A race saved by one process and resumed by another (issue 31).
add_test(NAME cli.race_save_state_and_resume
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DREPLAY=${PROJECT_SOURCE_DIR}/levels/replays/city_lap.json
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/race_state
    -P ${CMAKE_CURRENT_LIST_DIR}/race_state_cli.cmake)

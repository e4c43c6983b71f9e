# Level tests (owned by the levels work): loading, validation messages, the
# painted ground and its grid, checkpoints, and the three bundled levels.
add_executable(level_tests
  ${CMAKE_CURRENT_LIST_DIR}/level_geometry_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_ground_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_io_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_errors_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_save_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_extras_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_drivability_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/checkpoint_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/self_intersection_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bundled_levels_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/track_shape_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_generate_test.cpp)
target_link_libraries(level_tests PRIVATE traction::level GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
target_compile_definitions(level_tests PRIVATE
  TRACTION_LEVEL_TEST_DATA_DIR="${CMAKE_CURRENT_LIST_DIR}/data")
gtest_discover_tests(level_tests DISCOVERY_TIMEOUT 60)

# Its own binary: it replaces the global operator new to count allocations,
# which must not hide other tests' new/delete mismatches from AddressSanitizer.
add_executable(level_ground_alloc_tests ${CMAKE_CURRENT_LIST_DIR}/level_ground_alloc_test.cpp)
target_link_libraries(level_ground_alloc_tests PRIVATE traction::level GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(level_ground_alloc_tests DISCOVERY_TIMEOUT 60)

# `traction check` passes on every bundled level...
foreach(level city offroad snow)
  add_test(NAME cli.check.${level} COMMAND traction_cli check ${PROJECT_SOURCE_DIR}/levels/${level}.json)
  set_tests_properties(cli.check.${level} PROPERTIES PASS_REGULAR_EXPRESSION "driving line: .* a lap")
endforeach()
# ...and exits exactly 2 with the message on a bad one, and without arguments.
add_test(NAME cli.check.bad_level
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=check|${CMAKE_CURRENT_LIST_DIR}/data/bad_spawn.json"
    -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=bad_spawn.json: /spawns/0/position: is 1 m from wall /walls/0; a spawn needs 2.5 m of clearance"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME cli.check.no_arguments
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> -DARGS=check -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=usage: traction check LEVEL.json"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
# Bundled names work like paths; drivability warnings are printed, and fail
# only with --strict.
add_test(NAME cli.check.bundled_name COMMAND traction_cli check city --quiet)
add_test(NAME cli.check.warning
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=check|${CMAKE_CURRENT_LIST_DIR}/data/backwards_spawn.json"
    -DEXPECT_EXIT=0
    "-DEXPECT_OUTPUT=backwards_spawn.json: warning: /spawns/0/heading_deg: faces 180° away from the first checkpoint"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME cli.check.strict
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=check|--strict|${CMAKE_CURRENT_LIST_DIR}/data/backwards_spawn.json"
    -DEXPECT_EXIT=1
    "-DEXPECT_OUTPUT=faces 180° away from the first checkpoint"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)

# `traction generate`: a level from a seed that `check --strict` passes; the
# same arguments the same bytes (the table in level_generate_test.cpp pins
# them for every compiler); bad arguments exit 2 naming the option.
add_test(NAME cli.generate.writes_a_level_check_strict_passes
  COMMAND sh -c "'$<TARGET_FILE:traction_cli>' generate --seed 12 --style rally --out gen_rally_12.json && '$<TARGET_FILE:traction_cli>' check --strict gen_rally_12.json"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.generate.writes_a_level_check_strict_passes PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote gen_rally_12.json: rally 12, 12 checkpoints, 8 spawns.*spawns: 8")
add_test(NAME cli.generate.same_bytes_twice
  COMMAND sh -c "'$<TARGET_FILE:traction_cli>' generate --seed 18446744073709551615 --style city --length 750 --out - > gen_a.json && '$<TARGET_FILE:traction_cli>' generate --seed 18446744073709551615 --style city --length 750 --out gen_b.json >/dev/null && cmp gen_a.json gen_b.json && grep -c '\"_generated\": {\"generator\":1,\"length_m\":750,\"seed\":18446744073709551615,\"style\":\"city\"}' gen_a.json"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.generate.same_bytes_twice PROPERTIES PASS_REGULAR_EXPRESSION "^1\n$")
foreach(bad "seed|-1|--seed must be a whole number" "seed|18446744073709551616|--seed must be below 2^64"
            "seed|1.5|--seed must be a whole number" "style|hills|--style must be circuit, rally or city"
            "length|100|--length" "length|nan|--length")
  string(REPLACE "|" ";" parts "${bad}")
  list(GET parts 0 option)
  list(GET parts 1 value)
  list(GET parts 2 message)
  set(args "generate|--seed|1|--out|-")
  if(option STREQUAL "seed")
    set(args "generate|--seed|${value}|--out|-")
  else()
    set(args "generate|--seed|1|--${option}|${value}|--out|-")
  endif()
  add_test(NAME "cli.generate.bad_${option}_${value}_exits_2"
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=${args}" -DEXPECT_EXIT=2
      "-DEXPECT_OUTPUT=${message}" -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
endforeach()
add_test(NAME cli.generate.needs_a_seed
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=generate|--out|x.json" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=generate needs --seed S" -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
# The optional sections in the summary: scenery by kind, the target times.
add_test(NAME cli.check.scenery_and_targets
  COMMAND traction_cli check ${CMAKE_CURRENT_LIST_DIR}/data/scenery_and_targets.json)
set_tests_properties(cli.check.scenery_and_targets PROPERTIES PASS_REGULAR_EXPRESSION
  "scenery: 5 \\(no contact\\): 1 tree 1 stand 2 tyre_stack 1 building\n  target times: gold 44.50 s, silver 50.40 s, bronze 63.00 s \\(from a predicted lap of 41.98 s with buggy\\)")

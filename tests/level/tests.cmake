# Level tests (owned by the levels work): loading, validation messages, the
# painted ground and its grid, checkpoints, and the three bundled levels.
add_executable(level_tests
  ${CMAKE_CURRENT_LIST_DIR}/level_geometry_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_ground_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_io_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_errors_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_save_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_drivability_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/checkpoint_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/self_intersection_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bundled_levels_test.cpp)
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

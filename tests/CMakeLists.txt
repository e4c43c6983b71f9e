find_package(GTest REQUIRED)
include(GoogleTest)

# Each layer's tests link only that layer (docs/architecture.md): a call into a
# higher one would not link. Pure-model tests: traction::physics, no Box2D.
add_executable(physics_tests
  physics/assists_test.cpp
  physics/portable_math_test.cpp
  physics/braking_test.cpp
  physics/drag_and_resistance_test.cpp
  physics/differential_test.cpp
  physics/drivetrain_test.cpp
  physics/gearbox_test.cpp
  physics/rpm_model_test.cpp
  physics/straight_line_test.cpp
  physics/torque_curve_test.cpp
  physics/traction_budget_test.cpp
  physics/turning_test.cpp
  physics/tyre_curve_test.cpp
  physics/vehicle_dynamics_test.cpp
  physics/wheel_dynamics_test.cpp
  physics/weight_transfer_test.cpp)
target_link_libraries(physics_tests PRIVATE traction::physics GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(physics_tests DISCOVERY_TIMEOUT 60)

add_executable(defs_tests
  defs/vehicle_io_test.cpp
  defs/vehicle_errors_test.cpp
  defs/data_paths_test.cpp
  defs/atomic_file_test.cpp)
target_link_libraries(defs_tests PRIVATE traction::defs GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
target_compile_definitions(defs_tests PRIVATE TRACTION_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(defs_tests DISCOVERY_TIMEOUT 60)

# The tool's main job runs and prints its tables.
add_test(NAME cli.demo COMMAND traction_cli demo)
set_tests_properties(cli.demo PROPERTIES PASS_REGULAR_EXPRESSION "299\\.3 km/h")
# The validation report (docs/validation.md is its output): it runs, and the
# report it writes, and the one committed, have both sections, and every row
# a band, a cited source and a verdict (tests/validation_report.cmake).
add_test(NAME cli.validate
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/validation.md
    -P ${CMAKE_CURRENT_SOURCE_DIR}/validation_report.cmake)
add_test(NAME docs.validation_report_is_a_report
  COMMAND ${CMAKE_COMMAND} -DREPORT=${PROJECT_SOURCE_DIR}/docs/validation.md
    -P ${CMAKE_CURRENT_SOURCE_DIR}/validation_report.cmake)
add_test(NAME cli.unknown_command COMMAND traction_cli frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES WILL_FAIL TRUE)
# Every command answers --help with its usage (exit 0), and `traction help` lists them.
set(cli_commands demo check run diff autodrive laptime generate race validate import-tiled export-tiled)
if(TRACTION_BUILD_RENDER)
  list(APPEND cli_commands render play)
endif()
if(TRACTION_BUILD_EDITOR)
  list(APPEND cli_commands edit)
endif()
foreach(c ${cli_commands})
  add_test(NAME cli.help.${c}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=${c}|--help" -DEXPECT_EXIT=0
      "-DEXPECT_OUTPUT=usage: traction ${c} " -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endforeach()
string(REPLACE ";" "|" cli_command_list "${cli_commands}")
add_test(NAME cli.run.state_options
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DREPLAY=${PROJECT_SOURCE_DIR}/levels/replays/city_lap.json
    -DOTHER_REPLAY=${PROJECT_SOURCE_DIR}/levels/replays/offroad_lap.json -DWORK=${CMAKE_CURRENT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/state_cli.cmake)
# --synctest says that it passed, and in how many ticks (issue 31).
add_test(NAME cli.run.synctest_prints_its_pass
  COMMAND traction_cli run ${CMAKE_CURRENT_SOURCE_DIR}/replays/match_events.json --synctest 8 --quiet)
set_tests_properties(cli.run.synctest_prints_its_pass PROPERTIES PASS_REGULAR_EXPRESSION "^synctest 8: passed, 1200 ticks\n$")
add_test(NAME cli.diff.states_field_by_field
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DREPLAY=${PROJECT_SOURCE_DIR}/levels/replays/city_lap.json -DWORK=${CMAKE_CURRENT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/state_diff.cmake)
add_test(NAME cli.run.match_replay_state_options
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DREPLAY=${CMAKE_CURRENT_SOURCE_DIR}/replays/match_events.json -DWORK=${CMAKE_CURRENT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/match_cli.cmake)
add_test(NAME tools.gallery
  COMMAND ${CMAKE_COMMAND} -DGALLERY=${PROJECT_SOURCE_DIR}/tools/gallery.sh -DWORK=${CMAKE_CURRENT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/gallery.cmake)
add_test(NAME docs.readme_licence
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_licence.cmake)
add_test(NAME cli.readme_lists_every_option
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -DREADME=${PROJECT_SOURCE_DIR}/README.md
    "-DCOMMANDS=${cli_command_list}" -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_usage.cmake)
add_test(NAME cli.help.overview
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> -DARGS=help -DEXPECT_EXIT=0
    "-DEXPECT_OUTPUT=  autodrive     lap a level's driving line" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.usage_error_prints_the_commands_usage
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=run|--frobnicate" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=traction run: unknown option \"--frobnicate\"" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# A state or hash file that is a device or a folder is refused by name (a
# device was read without end, or taken for an empty hash file).
add_test(NAME cli.run.resume_from_a_device
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=run|${PROJECT_SOURCE_DIR}/levels/replays/city_lap.json|--resume|/dev/zero" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=/dev/zero: is not a regular file" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.diff.hash_file_that_is_a_folder
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=diff|${PROJECT_SOURCE_DIR}/levels|${PROJECT_SOURCE_DIR}/levels" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=levels: is a folder, not a file" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# Separate CMake projects find the installed package (tests/install/,
# run_consumer.cmake): the core alone with SDL2 and the other components'
# packages disabled, its data found from the install prefix (and a moved one)
# with the source levels/ out of reach; the components; and the config's
# answers for a missing dependency, an optional component and an unknown one.
# Each installs into its own scratch folder, so they run in parallel.
list(JOIN TRACTION_SANITIZER_FLAGS "|" consumer_flags)
set(install_tests core consumer components -)  # components: no project of its own
if(TRACTION_BUILD_RENDER)
  list(APPEND install_tests render render_consumer)
endif()
while(install_tests)
  list(POP_FRONT install_tests mode consumer_dir)
  set(name install.${mode})
  if(mode STREQUAL "core")
    set(name install.consumer)
  elseif(mode STREQUAL "render")
    set(name install.consumer_render)
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND}
      -DMODE=${mode}
      -DTRACTION_BINARY_DIR=${PROJECT_BINARY_DIR}
      -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/${consumer_dir}
      -DSOURCE_LEVELS_DIR=${PROJECT_SOURCE_DIR}/levels
      -DWITH_RENDER=${TRACTION_BUILD_RENDER}
      -DWITH_EDITOR=${TRACTION_BUILD_EDITOR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_${mode}
      -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
      # The consumer builds with this build's compiler and sanitizer flags, so
      # it links the sanitized library (and runs in the sanitizer stage too).
      -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      "-DCONSUMER_FLAGS=${consumer_flags}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS slow)
endwhile()

# Level loading, painting and surface queries.
include(${CMAKE_CURRENT_SOURCE_DIR}/level/tests.cmake)

# Tiled maps in and out.
include(${CMAKE_CURRENT_SOURCE_DIR}/tiled/tests.cmake)

# The Box2D world: scripted drives.
include(${CMAKE_CURRENT_SOURCE_DIR}/world/tests.cmake)

# The racing AI: line, speed plan, driver.
include(${CMAKE_CURRENT_SOURCE_DIR}/driver/tests.cmake)

# Race standings.
include(${CMAKE_CURRENT_SOURCE_DIR}/race/tests.cmake)

# Replays and headless runs.
include(${CMAKE_CURRENT_SOURCE_DIR}/replay/tests.cmake)

# Hostile files and calls (issue 12): reproducers, limits, the NaN guard.
include(${CMAKE_CURRENT_SOURCE_DIR}/hardening/tests.cmake)

# The layers keep their order: the include and link checks, and their own tests.
include(${CMAKE_CURRENT_SOURCE_DIR}/layers/tests.cmake)

# The SDL2 renderer, render and play commands.
if(TRACTION_BUILD_RENDER)
  include(${CMAKE_CURRENT_SOURCE_DIR}/render/tests.cmake)
endif()

# The level editor and traction edit.
if(TRACTION_BUILD_EDITOR)
  include(${CMAKE_CURRENT_SOURCE_DIR}/editor/tests.cmake)
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

# Each layer's tests link only that layer (docs/architecture.md): a call into a
# higher one would not link. Pure-model tests: traction::physics, no Box2D.
add_executable(physics_tests
  physics/assists_test.cpp
  physics/portable_math_test.cpp
  physics/braking_test.cpp
  physics/aligning_moment_test.cpp
  physics/drag_and_resistance_test.cpp
  physics/differential_test.cpp
  physics/drivetrain_test.cpp
  physics/flight_test.cpp
  physics/gearbox_test.cpp
  physics/rpm_model_test.cpp
  physics/straight_line_test.cpp
  physics/torque_curve_test.cpp
  physics/traction_budget_test.cpp
  physics/turning_test.cpp
  physics/tyre_curve_test.cpp
  physics/magic_formula_test.cpp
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
set(cli_commands demo check run diff autodrive laptime generate race validate import-tiled export-tiled list)
if(TRACTION_BUILD_RENDER)
  list(APPEND cli_commands render play)
endif()
if(TRACTION_BUILD_EDITOR)
  list(APPEND cli_commands edit)
endif()
if(TRACTION_BUILD_NETPLAY)
  list(APPEND cli_commands netplay)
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
add_test(NAME docs.front_page
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_front_page.cmake)
add_test(NAME docs.readme_licence
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_licence.cmake)
add_test(NAME cli.docs_list_every_option
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -DDOC=${PROJECT_SOURCE_DIR}/docs/cli.md
    "-DCOMMANDS=${cli_command_list}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_doc_usage.cmake)
add_test(NAME cli.help.overview
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> -DARGS=help -DEXPECT_EXIT=0
    "-DEXPECT_OUTPUT=  autodrive     lap a level's driving line" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli.usage_error_prints_the_commands_usage
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=run|--frobnicate" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=traction run: unknown option \"--frobnicate\"" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# The command line's shared reading (tools/traction/cli_args.*) and its progress line.
add_executable(cli_args_tests cli/cli_args_test.cpp cli/progress_line_test.cpp ${PROJECT_SOURCE_DIR}/tools/traction/cli_args.cpp
  ${PROJECT_SOURCE_DIR}/tools/traction/progress_line.cpp)
target_include_directories(cli_args_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/traction)
target_link_libraries(cli_args_tests PRIVATE traction::defs GTest::gtest_main $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(cli_args_tests TEST_PREFIX cli. DISCOVERY_TIMEOUT 60)

# The CLI basics: `list`, "did you mean" for commands, options and names,
# --opt=value, bundled replays by name, a bundled "NAME.json" (issue 38).
# cli_expect(NAME EXIT OUTPUT ARG...): `traction ARG...` exits EXIT and its
# output holds OUTPUT (expect_exit.cmake).
function(cli_expect name exit_code output)
  list(JOIN ARGN "|" args)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=${args}" -DEXPECT_EXIT=${exit_code}
      "-DEXPECT_OUTPUT=${output}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()
cli_expect(cli.list 0 "  city_lap     city, 1 car, 72.2 s" list)
cli_expect(cli.list.vehicles 0 "vehicles:\n  boxster_s  1355 kg, rear drive, 6 gears" list vehicles)
cli_expect(cli.list.did_you_mean 2 "list takes levels, vehicles or replays, got \"levls\"; did you mean \"levels\"?"
  list levls)
cli_expect(cli.did_you_mean.command 2 "traction: unknown command \"rnu\"; did you mean \"run\"?" rnu)
cli_expect(cli.did_you_mean.option 2 "traction race: unknown option \"--lpas\"; did you mean \"--laps\"?"
  race city --lpas 1)
cli_expect(cli.race.aggression_one_a_car 2 "--aggression gives 1 values for 2 cars (--cars): one a car"
  race city --cars 2 --aggression 0.3)
cli_expect(cli.race.rain_at_out_of_range 2 "--rain-at" race city --rain-at=-5)
cli_expect(cli.did_you_mean.level 2
  "ctiy.json: no bundled level of that name; did you mean \"city\"? (bundled: city, offroad, snow; searched "
  check ctiy)
cli_expect(cli.did_you_mean.vehicle 2 "vehicles/bugy.json: no bundled vehicle of that name; did you mean \"buggy\"?"
  laptime city --vehicle=bugy)
cli_expect(cli.option_equals_value 0 "Frozen lake, drift (skill 0.50): racing line"
  laptime --vehicle=drift --skill=0.5 snow)
cli_expect(cli.flag_given_a_value 2 "traction check: --quiet takes no value" check --quiet=yes city)
cli_expect(cli.run.bundled_replay_by_name 0 "snow_lap.json: 6639 ticks at 60 Hz" run snow_lap)
cli_expect(cli.bundled_level_as_a_json_name 0 "offroad.json: \"Off-road\"" check offroad.json)
set_tests_properties(cli.bundled_level_as_a_json_name PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The version, from project(VERSION) alone (python.core checks Python's against it).
add_test(NAME cli.version
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> -DARGS=--version -DEXPECT_EXIT=0
    "-DEXPECT_OUTPUT=traction ${PROJECT_VERSION}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# The start-up: `traction` maps neither SDL2 nor FFmpeg, the renderer's
# program not FFmpeg (the video plugin alone links it).
if(TRACTION_BUILD_RENDER)
  add_test(NAME cli.startup_links
    COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -DRENDERER=$<TARGET_FILE:traction_render_cli>
      -DPLUGIN=$<TARGET_FILE:traction_video> -P ${CMAKE_CURRENT_SOURCE_DIR}/startup_links.cmake)
else()
  add_test(NAME cli.startup_links
    COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -P ${CMAKE_CURRENT_SOURCE_DIR}/startup_links.cmake)
endif()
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
# A C consumer of the sanitized (C++) library links UBSan's C++ runtime and
# libstdc++ itself: clang adds them only to a C++ link.
set(consumer_link_flags "")
if(TRACTION_SANITIZE)
  set(consumer_link_flags "-fsanitize-link-c++-runtime|-lstdc++")
endif()
set(install_tests core consumer components - c c_consumer)  # components: no project of its own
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
  elseif(mode STREQUAL "c")
    set(name install.c_consumer)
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
      -DCONSUMER_C_COMPILER=${CMAKE_C_COMPILER}
      "-DCONSUMER_FLAGS=${consumer_flags}"
      "-DCONSUMER_LINK_FLAGS=${consumer_link_flags}"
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

# The C API.
include(${CMAKE_CURRENT_SOURCE_DIR}/c/tests.cmake)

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

# Netplay (docs/netplay.md; ctest -L netplay): the layer's units, and
# matches of `traction netplay` processes on loopback, each bounded by
# run_match.py's deadline (it kills its children by pid) under ctest's TIMEOUT.
if(TRACTION_BUILD_NETPLAY)
  add_executable(netplay_tests netplay/netplay_test.cpp)
  target_include_directories(netplay_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(netplay_tests PRIVATE traction::netplay GTest::gtest_main $<BUILD_INTERFACE:traction_build_flags>)
  gtest_discover_tests(netplay_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS netplay)

  add_executable(netplay_hostile netplay/hostile_peer.cpp)
  target_include_directories(netplay_hostile PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(netplay_hostile PRIVATE traction::netplay $<BUILD_INTERFACE:traction_build_flags>)

  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(netplay_match ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/netplay/run_match.py $<TARGET_FILE:traction_cli>)
  set(netplay_link "--fast --link-delay-ms 80 --link-jitter-ms 20 --link-loss 0.05")
  # The issue's match: a host and two joiners, three players and a bot; the
  # second joiner comes at tick 600 and takes a car; 80 ± 20 ms, 5 % loss.
  add_test(NAME netplay.late_joiner COMMAND ${netplay_match} --timeout 80
    --host "--players 3 --bots 1 --ticks 1800 --fast --ai"
    --join "--ai ${netplay_link} --seed 1"
    --join "@0.3 --ai --join-at 600 --verbose ${netplay_link} --seed 2"
    --expect-min-rollbacks 1 --expect-seat 4:bot
    --expect-text "join2:restored the host's state of tick")
  # Eight cars from four processes: four players and four bots.
  add_test(NAME netplay.eight_cars COMMAND ${netplay_match} --timeout 80
    --host "--players 4 --bots 4 --ticks 1200 --fast --ai"
    --join "--ai ${netplay_link} --seed 3"
    --join "@0.2 --ai ${netplay_link} --seed 4"
    --join "@0.4 --ai ${netplay_link} --seed 5"
    --expect-seat 8:bot)
  # A player leaves mid-race: its car goes on as a bot on every peer; a
  # spectator served the state at tick 900 ends at the same hash.
  add_test(NAME netplay.leaver_becomes_bot COMMAND ${netplay_match} --timeout 80
    --host "--players 3 --ticks 1500 --fast --ai --spectators 1"
    --join "--ai ${netplay_link} --seed 6"
    --join "@0.3 --ai --leave-at 700 ${netplay_link} --seed 7"
    --join "@0.6 --spectate --join-at 900 --verbose ${netplay_link} --seed 14"
    --no-hash-check join2 --expect-seat 3:bot
    "--expect-text" "join3:restored the host's state of tick [1-9]")
  # The handshake refuses by name: a joiner whose level is not the host's
  # (--level names another file for it) says so and exits 2; a host without
  # its port is a usage error.
  add_test(NAME netplay.content_refused COMMAND ${netplay_match} --timeout 60
    --host "--players 2 --ticks 600 --fast --timeout 6"
    --join "--fast --level snow"
    --expect-exit host:1 --expect-exit join1:2
    "--expect-text" "join1:the host's level \"city\" is not mine \\(content hash [0-9a-f]+ there, [0-9a-f]+ here\\)")
  add_test(NAME netplay.usage_no_port
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=netplay|host|--players|2" -DEXPECT_EXIT=2
      "-DEXPECT_OUTPUT=host needs --port P" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  # A desync (a bug one peer has): both sides find it at its frame and dump their states.
  add_test(NAME netplay.desync_found COMMAND ${netplay_match} --timeout 80
    --host "--players 2 --ticks 900 --fast --ai"
    --join "--ai ${netplay_link} --seed 13 --inject-desync-at 300"
    --expect-exit host:1 --expect-exit join1:1
    "--expect-text" "host:DESYNC at frame 300: my hash [0-9a-f]+, seat 2's [0-9a-f]+; my state after it dumped to .*desync-tick301-host.state"
    "--expect-text" "join1:DESYNC at frame 300: my hash [0-9a-f]+, the host's [0-9a-f]+; my state after it dumped to .*desync-tick301-seat2.state"
    "--expect-text" "host:^netplay host: desync dump .*desync-tick301-host.state")
  # Hostile peers (issue 37, point 8; ../shared/hardening/v3/netplay's attacks
  # on the new layer): datagrams from a process with no connection, each
  # counted as dropped; messages out of place and refused handshakes over a
  # real connection; a player that forges other seats' inputs, tokens and the
  # host's messages; and a flood while a joiner dies: the host still hears its
  # silence and its car goes on as a bot. Every honest peer ends at one hash.
  set(netplay_hostile_run --hostile-bin $<TARGET_FILE:netplay_hostile>)
  add_test(NAME netplay.hostile_datagrams COMMAND ${netplay_match} --timeout 80 ${netplay_hostile_run}
    --host "--players 2 --ticks 1500 --fast --ai"
    --join "--ai ${netplay_link} --seed 8"
    --hostile garbage:1500 --hostile oversized:200 --hostile bad_header:800 --hostile spoof:800 --hostile forged:800)
  add_test(NAME netplay.hostile_connection COMMAND ${netplay_match} --timeout 80 ${netplay_hostile_run}
    --host "--players 2 --ticks 1200 --fast --ai"
    --join "--ai ${netplay_link} --seed 9"
    --hostile before_hello:400 --hostile wrong_build:1 --hostile spectator:1
    "--expect-text" "hostile_wrong_build:^hostile: refused: this build steps the World differently from the host's"
    "--expect-text" "hostile_spectator:^hostile: refused: this match takes no spectators"
    "--expect-text" "hostile_spectator:^hostile: got 1 messages"
    "--expect-text" "host:out of place [1-9][0-9][0-9]")
  add_test(NAME netplay.hostile_player COMMAND ${netplay_match} --timeout 80 ${netplay_hostile_run}
    --host "--players 3 --ticks 1500 --fast --ai"
    --join "--ai ${netplay_link} --seed 10"
    --hostile player:280
    "--expect-text" "host:forged [1-9][0-9]*, out of place [1-9]"
    "--expect-text" "hostile_player:^hostile: played seat [23] and sent 280 forged messages")
  add_test(NAME netplay.flood_and_silence COMMAND ${netplay_match} --timeout 80 ${netplay_hostile_run}
    --host "--players 3 --ticks 1500 --fast --ai --silence 1"
    --join "--ai ${netplay_link} --seed 11"
    --join "@0.3 --ai --vanish-at 500 ${netplay_link} --seed 12"
    --hostile flood:120000
    --expect-exit join2:3 --expect-seat 3:bot)
  set_tests_properties(netplay.late_joiner netplay.eight_cars netplay.leaver_becomes_bot netplay.desync_found
    netplay.content_refused netplay.usage_no_port netplay.hostile_datagrams
    netplay.hostile_connection netplay.hostile_player netplay.flood_and_silence PROPERTIES LABELS netplay TIMEOUT 100)
endif()

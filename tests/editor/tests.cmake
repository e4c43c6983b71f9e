# The level editor: scripted sessions through the real UI (headless).
add_executable(editor_tests
  ${CMAKE_CURRENT_LIST_DIR}/editor_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_raster_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lap_trace_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_tracks_test.cpp)
# White-box: the raster is the editor's own (src/editor/level_raster.hpp).
target_include_directories(editor_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/editor)
# SDL itself for the clipboard test (SDL_SetClipboardText: text that is not a level).
find_package(SDL2 REQUIRED)
target_link_libraries(editor_tests PRIVATE traction::editor SDL2::SDL2 GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(editor_tests DISCOVERY_TIMEOUT 60)

# traction edit on the command line: usage, bad files and scripts (exit 2
# with the message), no display, a headless picture, and the round trip of
# every bundled level through open and save.
set(edit_data ${CMAKE_CURRENT_LIST_DIR}/data)
add_test(NAME edit.cli.help COMMAND traction_cli edit --help)
set_tests_properties(edit.cli.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: traction edit LEVEL.json\\|NAME")
add_test(NAME edit.cli.not_json
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=edit|${edit_data}/not_json.json|--script|${edit_data}/no_edits.txt"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=not_json.json: 3:3: not valid JSON"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME edit.cli.bad_script
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=edit|city|--script|${edit_data}/bad_script.txt"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=bad_script.txt:2: unknown command \"frobnicate\""
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME edit.cli.new_over_a_file
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=edit|--new|${edit_data}/no_edits.txt"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=no_edits.txt: exists already"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME edit.cli.no_display
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> -DARGS=edit|city
    "-DENV_ARGS=--unset=DISPLAY|--unset=WAYLAND_DISPLAY|--unset=SDL_VIDEODRIVER"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=traction edit: no display"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME edit.cli.screenshot
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=edit|snow|--screenshot|${CMAKE_CURRENT_BINARY_DIR}/edit_snow.png"
    -DEXPECT_EXIT=0 -DEXPECT_OUTPUT=
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
foreach(level city offroad snow)
  add_test(NAME edit.cli.round_trip.${level}
    COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -DLEVEL=${level}
      -DSCRIPT=${edit_data}/no_edits.txt -DOUT=${CMAKE_CURRENT_BINARY_DIR}/edit_round_trip_${level}.json
      -P ${CMAKE_CURRENT_LIST_DIR}/round_trip.cmake)
endforeach()
add_test(NAME edit.cli.track_tool
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -DSCRIPT=${edit_data}/track_tool.txt
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/edit_track_tool.json
    -P ${CMAKE_CURRENT_LIST_DIR}/track_tool.cmake)
add_test(NAME edit.cli.level_size
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -DSCRIPT=${edit_data}/no_edits.txt
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/edit_level_size.json
    -P ${CMAKE_CURRENT_LIST_DIR}/level_size.cmake)
add_test(NAME edit.cli.level_size_out_of_range
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=edit|--new|${CMAKE_CURRENT_BINARY_DIR}/edit_level_size_bad.json|--level-size|10x260"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--level-size 10x260: width 10 m is out of range; each side must be 20..5000 m"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME edit.cli.level_size_without_new
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=edit|city|--level-size|400x260"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--level-size sizes a --new level"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)

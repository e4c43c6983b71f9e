# Renderer tests (owned by the renderer work): pictures read back pixel by
# pixel (car, surfaces, skid marks, the overview's path, plot axes), the play
# session, and the render and play commands. Frames are small: the whole
# suite takes a few seconds.
add_executable(render_tests
  ${CMAKE_CURRENT_LIST_DIR}/canvas_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangulate_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/polygon_fill_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pictures_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/play_session_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/race_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/camera_frames_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/video_decode.cpp
  ${CMAKE_CURRENT_LIST_DIR}/video_test.cpp)
# The video tests read what was written back through libavformat, as a player would.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
target_link_libraries(render_tests PRIVATE traction::render traction::traction GTest::gtest_main nlohmann_json::nlohmann_json
  PkgConfig::LIBAV $<BUILD_INTERFACE:traction_build_flags>)
target_compile_definitions(render_tests PRIVATE
  TRACTION_RENDER_TEST_DATA_DIR="${CMAKE_CURRENT_LIST_DIR}/data"
  TRACTION_REPLAY_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/replays")
# Prefixed, so `ctest -R render` selects the whole suite.
gtest_discover_tests(render_tests TEST_PREFIX render. DISCOVERY_TIMEOUT 60)

set(render_data ${CMAKE_CURRENT_LIST_DIR}/data)
set(render_out ${CMAKE_CURRENT_BINARY_DIR}/render_cli)

# `traction render` writes what it says, where it says.
add_test(NAME render.cli.replay
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DINPUT=${render_data}/ice_brake.json -DOUT=${render_out}/ice_brake
    "-DARGS=--size|160x90|--every|240"
    "-DFILES=frame_000000.png|frame_000240.png|frame_000960.png|overview.png|plot_speed.png|plot_friction_circle.png|plot_tyre_curve.png"
    -P ${CMAKE_CURRENT_LIST_DIR}/render_files.cmake)
add_test(NAME render.cli.overview_camera
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DINPUT=${render_data}/ice_brake.json -DOUT=${render_out}/ice_brake_overview
    "-DARGS=--size|160x90|--every|480|--camera|overview|--plot-size|320x200"
    "-DFILES=frame_000480.png|overview.png|plot_speed.png"
    -P ${CMAKE_CURRENT_LIST_DIR}/render_files.cmake)
add_test(NAME render.cli.level
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DINPUT=${render_data}/ice_pad.json -DOUT=${render_out}/ice_pad
    "-DARGS=--size|320x180" -DFILES=level.png
    -P ${CMAKE_CURRENT_LIST_DIR}/render_files.cmake)

# Bad input: a clear message and exit 2.
set(expect ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
add_test(NAME render.cli.size_zero
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--out|${render_out}/never|--size|0x720" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=--size 0x720: width 0 is out of range; each side must be 1..8192 pixels"
    -P ${expect})
add_test(NAME render.cli.size_huge
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--out|${render_out}/never|--size|100000x100000" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=--size 100000x100000: width 100000 is out of range; each side must be 1..8192 pixels"
    -P ${expect})
# A folder below a regular file cannot be made, not even by root.
add_test(NAME render.cli.unwritable_folder
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--out|${render_data}/ice_pad.json/frames" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=ice_pad.json/frames: cannot create the output folder"
    -P ${expect})
add_test(NAME render.cli.invalid_replay
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/bad_replay.json|--out|${render_out}/never" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=bad_replay.json: /cars/0/inputs/0/throttle"
    -P ${expect})
add_test(NAME render.cli.no_out
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=render needs REPLAY.json or LEVEL.json, and --out DIR"
    -P ${expect})
add_test(NAME render.cli.bad_camera
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--out|${render_out}/never|--camera|sideways" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=--camera must be follow, look-ahead, chase, leader, overview or split" -P ${expect})

# `traction play`: injected keys drive the car; `traction run` replays the
# recording to the same state hash. And without a display it says so.
add_test(NAME play.cli.replays_to_same_hash
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DLEVEL=${render_data}/ice_pad.json -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/play_cli
    -P ${CMAKE_CURRENT_LIST_DIR}/play_roundtrip.cmake)
add_test(NAME play.cli.race_replays_to_same_hash
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli>
    -DLEVEL=city "-DEXTRA_ARGS=--opponents;3;--laps;1" -DCARS=4
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/play_race_cli
    -P ${CMAKE_CURRENT_LIST_DIR}/play_roundtrip.cmake)
add_test(NAME play.cli.too_many_opponents
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=play|city|--opponents|5" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=--opponents 5 after spawn 0: the level has 4 spawns" -P ${expect})
add_test(NAME play.cli.no_display
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=play|${render_data}/ice_pad.json"
    "-DENV_ARGS=--unset=DISPLAY|--unset=WAYLAND_DISPLAY|--unset=SDL_VIDEODRIVER"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=traction play: no display" -P ${expect})
add_test(NAME play.cli.bad_script
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=play|${render_data}/ice_pad.json|--script|0:down:NoSuchKey" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=unknown key \"NoSuchKey\"" -P ${expect})

# `traction render --video`: the clip, its frames and length said; bad video options refused.
file(MAKE_DIRECTORY ${render_out})
add_test(NAME render.cli.video
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--video|${render_out}/ice_brake.mp4|--size|160x90|--fps|30|--preset|ultrafast"
    -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=ice_brake.mp4: 481 frames of 160x90 at 30 frames/s, 16.03 s" -P ${expect})
add_test(NAME render.cli.video_odd_size
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--video|${render_out}/never.mp4|--size|161x90" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=never.mp4: a video's sides must be even and at least 2 px, got 161x90" -P ${expect})
add_test(NAME render.cli.video_bad_preset
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--video|${render_out}/never.mp4|--preset|warp" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=--preset must be an x264 preset" -P ${expect})
add_test(NAME render.cli.video_unwritable
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--video|${render_data}/ice_pad.json/run.mp4" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=ice_pad.json/run.mp4: cannot write" -P ${expect})
# The video plugin named by TRACTION_VIDEO_PLUGIN and not there: the error
# says so, nothing is written (video_encoder.cpp).
add_test(NAME render.cli.video_plugin_missing
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=render|${render_data}/ice_brake.json|--video|${render_out}/never.mp4|--size|160x90"
    "-DENV_ARGS=TRACTION_VIDEO_PLUGIN=/nonexistent/libtraction_video.so" -DEXPECT_EXIT=2
    "-DEXPECT_OUTPUT=never.mp4: cannot write the video: the video plugin TRACTION_VIDEO_PLUGIN names cannot be used: /nonexistent/libtraction_video.so: cannot open shared object file"
    -P ${expect})
# `traction race --video`: the race drawn as it ran (5 s: the cars do not finish, exit 1),
# then its results card for 4 s (240 frames).
add_test(NAME render.cli.race_video
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=race|city|--cars|2|--laps|1|--max-seconds|5|--video|${render_out}/race.mp4|--size|160x90|--camera|split|--preset|ultrafast"
    -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=race.mp4: 541 frames of 160x90 at 60 frames/s, 9.02 s" -P ${expect})
add_test(NAME render.cli.race_video_no_such_car
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli>
    "-DARGS=race|city|--cars|2|--laps|1|--max-seconds|2|--video|${render_out}/never.mp4|--camera|follow|--car|5"
    -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=car 5: the replay has 2 cars" -P ${expect})

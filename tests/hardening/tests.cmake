# Hostile inputs from the hardening audit (issue 12): each reproducer in
# repros/ (copied from the audit's shared folder; its README lists what each
# did before) must now end with exactly this exit code and message, run from
# that folder as the audit ran it. Before the fixes they aborted inside Box2D,
# hung, ran for minutes, grew memory without end or exited 0 on a NaN world.
set(hardening_dir ${CMAKE_CURRENT_LIST_DIR}/repros)

# hardening_case(NAME EXIT OUTPUT ARG...): `traction ARG...` in repros/.
function(hardening_case name exit_code output)
  list(JOIN ARGN "|" args)
  add_test(NAME hardening.${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=${args}"
      -DEXPECT_EXIT=${exit_code} "-DEXPECT_OUTPUT=${output}" -DRUN_DIR=${hardening_dir}
      -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
  # Each used to take seconds to minutes, or forever: now well under one.
  set_tests_properties(hardening.${name} PROPERTIES TIMEOUT 20 LABELS hardening)
endfunction()

set(extent "must be within [-10000, 10000]")
hardening_case(01_tiny_dynamic_rect 2
  "01_tiny_dynamic_rect.level.json: /obstacles/0/rect/size/0: must be within [0.05, 20000], got 0.0001"
  check 01_tiny_dynamic_rect.level.json)
hardening_case(01_tiny_dynamic_rect_run 2
  "traction run: 01_tiny_dynamic_rect.replay.json: /level: cannot load level \"01_tiny_dynamic_rect.level.json\": 01_tiny_dynamic_rect.level.json: /obstacles/0/rect/size/0: must be within [0.05, 20000], got 0.0001"
  run 01_tiny_dynamic_rect.replay.json)
hardening_case(02_float_collapse_wall 2
  "02_float_collapse_wall.level.json: /walls/1/points/0/0: ${extent}, got 10000000"
  check 02_float_collapse_wall.level.json)
hardening_case(02_float_collapse_wall_run 2
  "02_float_collapse_wall.level.json: /walls/1/points/0/0: ${extent}, got 10000000"
  run 02_float_collapse_wall.replay.json)
hardening_case(03_tiny_dynamic_circle 2
  "03_tiny_dynamic_circle.level.json: /obstacles/0/circle/radius: must be within [0.05, 20000], got 1e-20"
  check 03_tiny_dynamic_circle.level.json)
hardening_case(03_tiny_dynamic_circle_run 2
  "03_tiny_dynamic_circle.level.json: /obstacles/0/circle/radius: must be within [0.05, 20000], got 1e-20"
  run 03_tiny_dynamic_circle.replay.json)
hardening_case(05_far_wall_point 2
  "05_far_wall_point.level.json: /walls/1/points/2/0: ${extent}, got 100000000"
  check 05_far_wall_point.level.json)
hardening_case(06_level_dev_zero 2
  "traction run: 06_level_dev_zero.replay.json: /level: cannot load level \"/dev/zero\": /dev/zero: is not a regular file (a device, a pipe or a socket); give a file"
  run 06_level_dev_zero.replay.json)
hardening_case(06_check_dev_zero 2
  "/dev/zero: is not a regular file (a device, a pipe or a socket); give a file"
  check /dev/zero)
hardening_case(07_number_overflow 2
  "07_number_overflow.level.json: 36:23: not valid JSON: number overflow parsing '1e400'"
  check 07_number_overflow.level.json)
hardening_case(07_number_overflow_run 2
  "traction run: 07_number_overflow.replay.json: /level: cannot load level \"07_number_overflow.level.json\": 07_number_overflow.level.json: 36:23: not valid JSON: number overflow parsing '1e400'"
  run 07_number_overflow.replay.json)
hardening_case(08_shift_wraps 2
  "traction run: 08_shift_wraps.replay.json: /cars/0/inputs/0/shift: must be within [-1, 1], got 18446744073709551615"
  run 08_shift_wraps.replay.json)
hardening_case(09_duplicate_keys 2
  "09_duplicate_keys.level.json: 3:20: duplicate key \"version\" (first at 3:2); each key may appear once in an object"
  check 09_duplicate_keys.level.json)
hardening_case(11_day_of_ticks 2
  "traction run: 11_day_of_ticks.replay.json: /ticks: 172800000 ticks at 2000 Hz is 86400 s; a replay may run at most 3600 s (7200000 ticks; traction run --max-seconds raises it)"
  run 11_day_of_ticks.replay.json)
hardening_case(12_huge_vehicle 2
  "12_huge_vehicle.vehicle.json: /body/length_m: must be within [0.1, 100], got 1.8446744073709552e+19"
  run 12_huge_vehicle.replay.json)
hardening_case(13b_peak_mu_huge 2
  "13b_peak_mu_huge.vehicle.json: /tyres/peak_mu: must be within (0, 10], got 3.5e+38"
  run 13b_peak_mu_huge_fuzzcase.replay.json)
hardening_case(14_tick_hz_10000 2
  "traction run: 14_tick_hz_10000.replay.json: /tick_hz: must be within [30, 2000], got 10000"
  run 14_tick_hz_10000.replay.json)
hardening_case(15_level_is_directory 2
  "traction run: 15_level_is_directory.replay.json: /level: cannot load level \".\": .: is a folder, not a file"
  run 15_level_is_directory.replay.json)
hardening_case(15_check_directory 2
  ".: is a folder, not a file"
  check .)
hardening_case(16_mass_1e300 2
  "16_mass_1e300.vehicle.json: /body/mass_kg: must be within [1, 100000], got 1e+300"
  run 16_mass_1e300.replay.json)
hardening_case(17_huge_bounds 2
  "17_huge_bounds.level.json: /walls/0/points/0/0: ${extent}, got -1e+300"
  check 17_huge_bounds.level.json)
hardening_case(17_huge_bounds_run 2
  "17_huge_bounds.level.json: /walls/0/points/0/0: ${extent}, got -1e+300"
  run 17_huge_bounds.replay.json)
hardening_case(18_nan_car_laps 2
  "18_nan_car_laps.level.json: /obstacles/10/circle/radius: must be within [0.05, 20000], got 1e-20"
  run 18_nan_car_laps.replay.json)

# The library's side: the two generated reproducers (a 100,000-point
# polygon, 10,000 cars), reading files, the JSON reader, limits, the World's
# argument checks and its NaN guard.
add_executable(hardening_tests
  ${CMAKE_CURRENT_LIST_DIR}/files_and_json_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/limits_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/world_guard_test.cpp)
target_link_libraries(hardening_tests PRIVATE traction::traction GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
target_compile_definitions(hardening_tests PRIVATE
  TRACTION_HARDENING_DIR="${hardening_dir}"
  TRACTION_HARDENING_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/hardening_work")
gtest_discover_tests(hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hardening)

# The third campaign (issue 24): repros_v2/ holds the files of
# ../shared/hardening/v2 that a loader now refuses by name (its README says
# what each did before). Each case runs in its own folder, as the campaign did.
# hardening_repro_case(vN NAME EXIT OUTPUT DIR ARG...): hardening.vN.NAME runs
# `traction ARG...` in repros_vN/DIR and expects EXIT with OUTPUT in its output.
# A variable hardening_memory_kb set when it is called runs the case under
# that address-space limit (ulimit -v), but not under the sanitizers (their
# shadow memory reserves terabytes of address space).
function(hardening_repro_case campaign name exit_code output dir)
  list(JOIN ARGN "|" args)
  set(memory)
  if(DEFINED hardening_memory_kb AND NOT TRACTION_SANITIZE)
    set(memory -DMEMORY_KB=${hardening_memory_kb})
  endif()
  add_test(NAME hardening.${campaign}.${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> "-DARGS=${args}"
      -DEXPECT_EXIT=${exit_code} "-DEXPECT_OUTPUT=${output}" -DRUN_DIR=${CMAKE_CURRENT_LIST_DIR}/repros_${campaign}/${dir}
      ${memory} -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
  set_tests_properties(hardening.${campaign}.${name} PROPERTIES TIMEOUT 20 LABELS hardening)
endfunction()


hardening_repro_case(v2 vehicle-0518 2
  "vehicle.json: /transmission/final_drive: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0518 demo vehicle.json)
hardening_repro_case(v2 vehicle-0518_run 2
  "vehicle.json: /transmission/final_drive: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0518 run drive.json)
hardening_repro_case(v2 vehicle-0541 2
  "vehicle.json: /transmission/efficiency: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0541 demo vehicle.json)
hardening_repro_case(v2 vehicle-0541_run 2
  "vehicle.json: /transmission/efficiency: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0541 run drive.json)
hardening_repro_case(v2 vehicle-0559 2
  "vehicle.json: /tyres/peak_mu: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0559 demo vehicle.json)
hardening_repro_case(v2 vehicle-0559_run 2
  "vehicle.json: /tyres/peak_mu: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0559 run drive.json)
hardening_repro_case(v2 vehicle-0565 2
  "vehicle.json: /tyres/peak_slip_deg: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0565 demo vehicle.json)
hardening_repro_case(v2 vehicle-0565_run 2
  "vehicle.json: /tyres/peak_slip_deg: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0565 run drive.json)
hardening_repro_case(v2 vehicle-0591 2
  "vehicle.json: /steering/rate_deg_per_s: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0591 demo vehicle.json)
hardening_repro_case(v2 vehicle-0591_run 2
  "vehicle.json: /steering/rate_deg_per_s: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0591 run drive.json)
hardening_repro_case(v2 vehicle-0597 2
  "vehicle.json: /transmission/gears/0: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0597 demo vehicle.json)
hardening_repro_case(v2 vehicle-0597_run 2
  "vehicle.json: /transmission/gears/0: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  vehicle_denormals/vehicle-0597 run drive.json)
hardening_repro_case(v2 vehicle-0606 2
  "vehicle.json: /transmission/launch_rpm: must be within the engine's idle_rpm (800) and redline_rpm (6500), got 100"
  vehicle_denormals/vehicle-0606 demo vehicle.json)
hardening_repro_case(v2 vehicle-0606_run 2
  "vehicle.json: /transmission/launch_rpm: must be within the engine's idle_rpm (800) and redline_rpm (6500), got 100"
  vehicle_denormals/vehicle-0606 run drive.json)
hardening_repro_case(v2 engine-0349 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /torque_curve/0/0: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  engine_nonsense/engine-0349 demo vehicle.json)
hardening_repro_case(v2 engine-0349_run 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /torque_curve/0/0: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  engine_nonsense/engine-0349 run drive.json)
hardening_repro_case(v2 engine-0350 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /torque_curve: lies wholly below idle_rpm (800): its last point is at 300 rpm"
  engine_nonsense/engine-0350 demo vehicle.json)
hardening_repro_case(v2 engine-0350_run 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /torque_curve: lies wholly below idle_rpm (800): its last point is at 300 rpm"
  engine_nonsense/engine-0350 run drive.json)
hardening_repro_case(v2 engine-0351 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /torque_curve: lies wholly above redline_rpm (6500): its first point is at 7000 rpm"
  engine_nonsense/engine-0351 demo vehicle.json)
hardening_repro_case(v2 engine-0351_run 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /torque_curve: lies wholly above redline_rpm (6500): its first point is at 7000 rpm"
  engine_nonsense/engine-0351 run drive.json)
hardening_repro_case(v2 engine-0355 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /idle_rpm: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  engine_nonsense/engine-0355 demo vehicle.json)
hardening_repro_case(v2 engine-0355_run 2
  "vehicle.json: /engine: cannot load engine \"eng.json\": eng.json: /idle_rpm: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  engine_nonsense/engine-0355 run drive.json)
hardening_repro_case(v2 region_circle_radius_1e-320 2
  "region_circle_radius_1e-320.json: /regions/8/circle/radius: must be at least 1e-09 (smaller means nothing here), got 1e-320"
  level_misc check region_circle_radius_1e-320.json)

# The editor (issue 24): a zoom refused is not kept (the grid loop then spun
# for ever), and script numbers are range-checked before any cast.
if(TARGET traction_editor)
  hardening_repro_case(v2 editor_negative_zoom 2 "script.txt:1: the zoom must be > 0 px/m"
    editor_view_negative_zoom_hang edit city --script script.txt --out out_never_written.json)
  hardening_repro_case(v2 editor_zero_zoom 2 "script_zero.txt:1: the zoom must be > 0 px/m"
    editor_view_negative_zoom_hang edit city --script script_zero.txt --out out_never_written.json)
  hardening_repro_case(v2 editor_frame_1e10 2
    "frame_1e10.txt:1: frame's count must be a whole number within [0, 100000], got 1e10"
    editor_script_casts edit city --script frame_1e10.txt)
  hardening_repro_case(v2 editor_wheel_1e10 2
    "wheel_1e10.txt:1: wheel's steps must be a whole number within [-1000, 1000], got 1e10"
    editor_script_casts edit city --script wheel_1e10.txt)
  hardening_repro_case(v2 editor_pixel_click_1e10 2
    "pixel_click_1e10.txt:1: a pixel must be a whole number within [-100000, 100000], got 1e10"
    editor_script_casts edit city --script pixel_click_1e10.txt)
  hardening_repro_case(v2 editor_expect_selection_minus_1 2
    "expect_selection_minus_1.txt:1: the count must be a whole number within [0, 1000000000], got -1"
    editor_script_casts edit city --script expect_selection_minus_1.txt)
endif()

# Tiled maps (issue 24): a gid past 32 bits wrapped onto a real tile, a tile
# listed twice painted the last entry's surface, a denormal ellipse was a
# region, and a level import-tiled wrote could not be loaded.
set(v2_out ${CMAKE_CURRENT_BINARY_DIR}/hardening_v2_never_written.json)
hardening_repro_case(v2 tmj_gid_past_32_bits 2
  "gid_2pow32_plus1_wraps.tmj: /layers/0/data: layer \"ground\": tile id 4294967297 is past 32 bits (4294967295, the flip flags included)"
  tmj_misc import-tiled gid_2pow32_plus1_wraps.tmj --out ${v2_out})
hardening_repro_case(v2 tmj_duplicate_tile_id 2
  "duplicate_tile_id.tmj: /tilesets/0/tiles/1/id: tile 0 of tileset \"ground\" is listed twice (also at /tilesets/0/tiles/0)"
  tmj_misc import-tiled duplicate_tile_id.tmj --out ${v2_out})
hardening_repro_case(v2 tmj_ellipse_denormal 2
  "ellipse_1e-320.tmj: /layers/0/objects/2: object 3 in layer \"regions\": must be at least 1e-09 (smaller means nothing here)"
  tmj_misc import-tiled ellipse_1e-320.tmj --out ${v2_out})
hardening_repro_case(v2 tmj_note_62_deep 2
  "object_note_62_deep.tmj: the level it makes would not load, not written"
  tmj_misc import-tiled object_note_62_deep.tmj --out ${v2_out})

# Budgets before work (issue 24): a tile layer's cells before they are
# decoded, its regions before they are built (these took 3.5-8.6 GB and up
# to 101 s; now a fraction of a second).
foreach(map alt_4000x4000_gzip declared_30000x30000 declared_46341x46341)
  hardening_repro_case(v2 tmj_${map} 2 "${map}.tmj: /layers/0/width: layer \"ground\": "
    tmj_tile_runs import-tiled ${map}.tmj --out ${v2_out})
endforeach()
hardening_repro_case(v2 tmj_alt_2000x2000_zlib 2
  "alt_2000x2000_zlib.tmj: /layers/0/data: layer \"ground\": its runs of tiles would make 4000000 regions, more than a level may have (100000)"
  tmj_tile_runs import-tiled alt_2000x2000_zlib.tmj --out ${v2_out})

# Accepted means bounded (issue 24): dynamic props that overlap at the start
# (1000 or 5000 on the city: check passed them, run took minutes and GBs).
foreach(n 1000 5000)
  hardening_repro_case(v2 props_overlapping_${n} 2
    "level_${n}.json: /obstacles/11: a dynamic prop overlaps the one at /obstacles/10 at the start; props must start apart"
    props_overlapping check level_${n}.json)
  hardening_repro_case(v2 props_overlapping_${n}_run 2
    "level_${n}.json: /obstacles/11: a dynamic prop overlaps the one at /obstacles/10 at the start; props must start apart"
    props_overlapping run drive_${n}_60ticks.json)
endforeach()

if(TARGET traction_editor)
  add_test(NAME hardening.v2.editor_sigterm
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:traction_cli> -DRUN_DIR=${CMAKE_CURRENT_LIST_DIR}/repros_v2/editor_signals
      -P ${CMAKE_CURRENT_LIST_DIR}/editor_signal.cmake)
  set_tests_properties(hardening.v2.editor_sigterm PROPERTIES TIMEOUT 30 LABELS hardening)
endif()

# Streamed outputs (telemetry CSV, PNG pictures) through the atomic writer,
# killed mid-write by a file-size limit (issue 24).
add_test(NAME hardening.v2.streamed_outputs_atomic
  COMMAND ${CMAKE_COMMAND} -DTRACTION=$<TARGET_FILE:traction_cli> -DREPLAY=${PROJECT_SOURCE_DIR}/levels/replays/city_lap.json
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/streamed_outputs -P ${CMAKE_CURRENT_LIST_DIR}/streamed_outputs.cmake)
set_tests_properties(hardening.v2.streamed_outputs_atomic PROPERTIES TIMEOUT 120 LABELS hardening)

# The fourth campaign (issue 37): repros_v3/ holds files of ../shared/hardening/v3
# (its README says what each did before), each case run in its own folder.

hardening_repro_case(v3 nul_after_the_json 2
  "city_nul_garbage.json: 1:4148: a NUL byte (\\0), which JSON never holds: the file is not one JSON value"
  nul check city_nul_garbage.json)
hardening_repro_case(v3 nul_in_a_string_printed 2
  "/level: cannot load level \"city\\0/../x\""
  nul run nul_in_string.replay.json)
hardening_repro_case(v3 inline_definition_engine_beside_the_replay 0
  "inline_def_engine_path.replay.json: 600 ticks at 60 Hz"
  inline_engine run inline_def_engine_path.replay.json)
hardening_repro_case(v3 laptime_line_misses_checkpoints 2
  "the racing line for buggy misses checkpoints 1, 2 (/checkpoints/0, /checkpoints/1): no lap to predict"
  laptime laptime laptime_misses_checkpoints.json)
# (The maze's racing line takes ~14 s to compute, more under the sanitizers.)
set_tests_properties(hardening.v3.laptime_line_misses_checkpoints PROPERTIES TIMEOUT 180)

# Static geometry bounded by cost (issue 37, point 1): piles of identical walls,
# circles and boxes on the city, from a Tiled map and through a replay's
# events took 8-40 s and up to 2.8 GB for one tick, and died (SIGSEGV) under a
# 2 GB limit. Each now plays in both modes under a 1 GB address-space limit in
# well under a second (a copy is made once; statics never pair among themselves).
set(hardening_memory_kb 1048576)
foreach(mode default neutral)
  set(flag)
  if(mode STREQUAL neutral)
    set(flag --neutral)
  endif()
  foreach(replay r_wall_pile_10000.replay.json r_static_pile_10000.replay.json box_pile_10000_1tick.replay.json)
    hardening_repro_case(v3 static_pile_${replay}_${mode} 0 "${replay}: 1 ticks at 60 Hz"
      static_piles run ${replay} ${flag})
  endforeach()
  hardening_repro_case(v3 static_pile_r_tiled_wall_pile_${mode} 0 "r_tiled_wall_pile.json: 1 ticks at 60 Hz"
    static_piles run r_tiled_wall_pile.json ${flag})
  # A car driven into 10,000 walls, 20,000 circles or 20,000 boxes (ten spots)
  # added at tick 1: 300 ticks.
  foreach(replay ev_walls_10k.replay.json ev_circles_20k_at_spawn_row.replay.json ev_boxes_20k_on_car.replay.json)
    hardening_repro_case(v3 static_pile_${replay}_${mode} 0 "${replay}: 300 ticks at 60 Hz"
      static_piles run ${replay} ${flag})
  endforeach()
endforeach()
hardening_repro_case(v3 static_pile_check_warns_of_copies 0
  "city_wall_pile_10000.json: warning: /walls/7: 9992 copies of it follow in the level (the same points): a copy stops nothing more, and the World makes its shape once"
  static_piles check city_wall_pile_10000.json)
hardening_repro_case(v3 static_pile_check_warns_of_copied_obstacles 0
  "city_static_pile_10000.json: warning: /obstacles/10: 9989 copies of it follow in the level (the same shape)"
  static_piles check city_static_pile_10000.json)
hardening_repro_case(v3 static_pile_tiled_import 0 "tiled_wall_pile.tmj: \"Square\": 1 regions, 9001 walls" static_piles
  import-tiled tiled_wall_pile.tmj --out ${CMAKE_CURRENT_BINARY_DIR}/hardening_v3_tiled_wall_pile.json)

# Spawns that fit (issue 37, point 2): 256 cars on one spawn (57 ended outside
# the city's outer wall) and a 100 m car on a 2.5 m spawn (it started through
# the wall) are refused by name.
hardening_repro_case(v3 cars_256_on_one_spawn 2
  "cars_256_same_spawn.replay.json: /cars/1/spawn: car 2 (buggy, 4.8 x 2.1 m) does not fit at spawn 0: it overlaps car 1 (/cars/0); each car must start clear of the walls, the obstacles and the other cars"
  spawns run cars_256_same_spawn.replay.json)
hardening_repro_case(v3 car_larger_than_its_spawn 2
  "mass_1_huge.replay.json: /cars/0/spawn: car 1 (buggy, 100 x 100 m) does not fit at spawn 0: it overlaps the level's wall /walls/0 and 4 more; each car must start clear"
  spawns run mass_1_huge.replay.json)
unset(hardening_memory_kb)

# State bytes tied to their run (issue 37, point 6): --resume does what a
# plain run does, restore checks each number, bytes of another run are refused.
hardening_repro_case(v3 resume_checks_the_expect_block 1
  "FAIL cars/0/laps: expected 5, got 1"
  state run city_lap_expect5.json --resume base_city_lap_tick600.state)
hardening_repro_case(v3 resume_prints_the_summary 0
  "city_lap.json: 4334 ticks at 60 Hz (72.2 s), state hash 597f1e61e3480f8e\n  car 1 buggy: ends at (53.7, 11.2)"
  state run city_lap.json --resume base_city_lap_tick600.state)
hardening_repro_case(v3 resume_nan_game_force 2
  "traction run: nan_game_force.state: World::restoreStateBytes: car 1: the game's force or torque not finite"
  state run city_lap.json --resume nan_game_force.state)
hardening_repro_case(v3 resume_laps_int_max 2
  "traction run: laps_int_max.state: World::restoreStateBytes: car 1: 2147483647 laps (lap begun at tick 0) at tick 600: more than a World could have driven"
  state run city_lap.json --resume laps_int_max.state)
hardening_repro_case(v3 resume_next_id_max 2
  "traction run: next_id_max.state: World::restoreStateBytes: next vehicle id 4294967295: ids run from 1 to 4294967294"
  state run city_lap.json --resume next_id_max.state)
hardening_repro_case(v3 resume_no_cars 2
  "traction run: cars_0.state: the bytes are of another run than city_lap.json: they hold 0 cars at tick 600, the replay has 1 then"
  state run city_lap.json --resume cars_0.state)
hardening_repro_case(v3 resume_a_definition_with_a_nul 2
  "traction run: definition_nul_garbage.state: state bytes: car definition 0: 105:1: a NUL byte (\\0), which JSON never holds"
  state run city_lap.json --resume definition_nul_garbage.state)
hardening_repro_case(v3 resume_a_match_into_the_city_lap 2
  "traction run: match_events_tick600.state: the bytes are of another run than city_lap.json: they hold 3 cars at tick 600, the replay has 1 then"
  state run city_lap.json --resume match_events_tick600.state)
hardening_repro_case(v3 resume_the_city_lap_into_a_match 2
  "traction run: base_city_lap_tick600.state: the bytes are of another run than match_events.json: they hold 1 car at tick 600, the replay has 3 then"
  state run match_events.json --resume base_city_lap_tick600.state)

# demo (issue 37): the top speed against drag counts the transmission's
# efficiency (at 1e-9 the car never moves; demo said 192.6 km/h, the buggy's at
# 1.0), and the drag constant is printed as the size the vehicle file gives
# (it printed -0.829).
hardening_repro_case(v3 demo_counts_the_efficiency 0
  "drag constant 0.829 N·s²/m² forward; top speed against drag and rolling resistance: 0.0 km/h"
  vehicle demo efficiency_tiny.vehicle.json)

# libFuzzer targets, one per entry point (level, vehicle, engine, replay and
# Tiled map text, World state bytes), a structure-aware one that edits valid levels and vehicles and
# steps a World with them (fuzz_world), one for Tiled tile layers with a
# structure-aware mutator (fuzz_tiled_layer) and one for editor scripts
# (fuzz_editor_script, when the editor is built). Built with clang's -fsanitize=fuzzer
# (Debian: clang-14, libfuzzer-14-dev) in the sanitizer build
# (tools/sanitize.sh); each runs for TRACTION_FUZZ_SECONDS as a ctest test,
# from a seed corpus of the bundled files and with fuzz/traction.dict.
set(fuzz_targets level vehicle engine replay world tiled state tiled_layer)
if(TARGET traction_netplay)
  list(APPEND fuzz_targets netplay_wire)  # the netplay messages (issue 37, point 8)
endif()
if(TARGET traction_editor)
  list(APPEND fuzz_targets editor_script)
endif()
set(seeds_level ${PROJECT_SOURCE_DIR}/levels/city.json ${PROJECT_SOURCE_DIR}/levels/offroad.json
                ${PROJECT_SOURCE_DIR}/levels/snow.json)
file(GLOB seeds_vehicle ${PROJECT_SOURCE_DIR}/levels/vehicles/*.json)
file(GLOB seeds_engine ${PROJECT_SOURCE_DIR}/levels/vehicles/engines/*.json)
file(GLOB seeds_replay ${PROJECT_SOURCE_DIR}/levels/replays/*.json ${PROJECT_SOURCE_DIR}/tests/replays/*.json)
file(GLOB seeds_world ${CMAKE_CURRENT_SOURCE_DIR}/seeds/world/*)
file(GLOB seeds_tiled ${PROJECT_SOURCE_DIR}/tests/tiled/data/*.tmj)
# State bytes: the target damages a city race's own bytes; the seeds are offsets.
file(GLOB seeds_state ${CMAKE_CURRENT_SOURCE_DIR}/seeds/state/*)
file(GLOB seeds_tiled_layer ${CMAKE_CURRENT_SOURCE_DIR}/seeds/tiled_layer/*)
file(GLOB seeds_netplay_wire ${CMAKE_CURRENT_SOURCE_DIR}/seeds/netplay_wire/*)
file(GLOB seeds_editor_script ${CMAKE_CURRENT_SOURCE_DIR}/seeds/editor_script/*)
# Per-input limits (issue 24): the importers' and the editor's budgets are
# checked by a memory limit and a time limit an input, so a budget that does
# not hold fails CI. The older targets keep the limits they were tuned with.
foreach(t level vehicle engine replay world state)
  set(fuzz_rss_${t} 2048)
  set(fuzz_timeout_${t} 20)
endforeach()
foreach(t tiled tiled_layer editor_script netplay_wire)
  set(fuzz_rss_${t} 1024)
  set(fuzz_timeout_${t} 5)
endforeach()

foreach(t ${fuzz_targets})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE traction::traction nlohmann_json::nlohmann_json
    $<BUILD_INTERFACE:traction_build_flags>)
  if(t STREQUAL "tiled" OR t STREQUAL "tiled_layer")
    target_link_libraries(fuzz_${t} PRIVATE traction::tiled)
  endif()
  if(t STREQUAL "netplay_wire")
    target_link_libraries(fuzz_${t} PRIVATE traction::netplay)
  endif()
  if(t STREQUAL "tiled_layer")
    find_package(ZLIB REQUIRED)
    target_link_libraries(fuzz_${t} PRIVATE ZLIB::ZLIB)
    target_compile_definitions(fuzz_${t} PRIVATE TRACTION_FUZZ_TILED_MAP="${PROJECT_SOURCE_DIR}/tests/tiled/data/tiles.tmj")
  endif()
  if(t STREQUAL "editor_script")
    find_package(SDL2 REQUIRED)
    target_link_libraries(fuzz_${t} PRIVATE traction::editor SDL2::SDL2)
  endif()
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${t} PRIVATE
    TRACTION_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/levels"
    TRACTION_FUZZ_REPLAY_DIR="${PROJECT_SOURCE_DIR}/levels/replays")
  # A bounded run; a finding fails the test and leaves its input in
  # build/fuzz/<target>/artifacts (keep it in fuzz/regressions/<target>/).
  add_test(NAME fuzz.${t}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${t}> -DNAME=${t}
      -DSECONDS=${TRACTION_FUZZ_SECONDS} -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/traction.dict
      "-DSEEDS=${seeds_${t}}" -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${t}
      -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}
      -DRSS_MB=${fuzz_rss_${t}} -DINPUT_TIMEOUT=${fuzz_timeout_${t}}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  math(EXPR fuzz_timeout "${TRACTION_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${t} PROPERTIES TIMEOUT ${fuzz_timeout} LABELS fuzz)
endforeach()

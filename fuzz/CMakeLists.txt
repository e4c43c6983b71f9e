# libFuzzer targets, one per entry point (level, vehicle, engine, replay and
# Tiled map text, World state bytes) and a structure-aware one that edits valid levels and vehicles and
# steps a World with them (fuzz_world). Built with clang's -fsanitize=fuzzer
# (Debian: clang-14, libfuzzer-14-dev) in the sanitizer build
# (tools/sanitize.sh); each runs for TRACTION_FUZZ_SECONDS as a ctest test,
# from a seed corpus of the bundled files and with fuzz/traction.dict.
set(fuzz_targets level vehicle engine replay world tiled state)
set(seeds_level ${PROJECT_SOURCE_DIR}/levels/city.json ${PROJECT_SOURCE_DIR}/levels/offroad.json
                ${PROJECT_SOURCE_DIR}/levels/snow.json)
file(GLOB seeds_vehicle ${PROJECT_SOURCE_DIR}/levels/vehicles/*.json)
file(GLOB seeds_engine ${PROJECT_SOURCE_DIR}/levels/vehicles/engines/*.json)
file(GLOB seeds_replay ${PROJECT_SOURCE_DIR}/levels/replays/*.json ${PROJECT_SOURCE_DIR}/tests/replays/*.json)
file(GLOB seeds_world ${CMAKE_CURRENT_SOURCE_DIR}/seeds/world/*)
file(GLOB seeds_tiled ${PROJECT_SOURCE_DIR}/tests/tiled/data/*.tmj)
# State bytes: the target damages a city race's own bytes; the seeds are offsets.
file(GLOB seeds_state ${CMAKE_CURRENT_SOURCE_DIR}/seeds/state/*)

foreach(t ${fuzz_targets})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE traction::traction nlohmann_json::nlohmann_json
    $<BUILD_INTERFACE:traction_build_flags>)
  if(t STREQUAL "tiled")
    target_link_libraries(fuzz_${t} PRIVATE traction::tiled)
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
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  math(EXPR fuzz_timeout "${TRACTION_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${t} PROPERTIES TIMEOUT ${fuzz_timeout} LABELS fuzz)
endforeach()

# Examples a game developer can copy (README "Examples"): each builds against
# the library as a game would (traction::traction) and runs as a ctest that
# fails when the example's own check does.
foreach(example hello game_loop race custom_ground rollback)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE traction::traction $<BUILD_INTERFACE:traction_build_flags>)
  add_test(NAME examples.${example} COMMAND example_${example})
  set_tests_properties(examples.${example} PROPERTIES LABELS examples TIMEOUT 120)
endforeach()

# Example 6, in C (examples/c_race.c, docs/c-api.md): two AI cars through the
# C API's shared library, saved and restored into a second world that ends at
# the same hash. The build tree's library has no share/traction beside it.
add_executable(example_c_race c_race.c)
set_target_properties(example_c_race PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(example_c_race PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(example_c_race PRIVATE traction::c)
if(TRACTION_SANITIZE)
  # The library is C++ built with UBSan's C++ checks: clang links their
  # runtime (and libstdc++) only into a C++ link.
  set_target_properties(example_c_race PROPERTIES LINKER_LANGUAGE CXX)
endif()
add_test(NAME examples.c_race COMMAND example_c_race)
set_tests_properties(examples.c_race PROPERTIES LABELS examples TIMEOUT 120
  ENVIRONMENT "TRACTION_DATA_DIR=${PROJECT_SOURCE_DIR}/levels"
  PASS_REGULAR_EXPRESSION "the same after 1800 ticks: state hash [0-9a-f]+ in both worlds")

# Online play is a layer, not an example: traction::netplay, `traction netplay
# host|join` and its ctests (label netplay; docs/netplay.md).

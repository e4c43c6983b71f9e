# Examples a game developer can copy (README "Examples"): each builds against
# the library as a game would (traction::traction) and runs as a ctest that
# fails when the example's own check does.
foreach(example game_loop race custom_ground rollback)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE traction::traction $<BUILD_INTERFACE:traction_build_flags>)
  add_test(NAME examples.${example} COMMAND example_${example})
  set_tests_properties(examples.${example} PROPERTIES LABELS examples TIMEOUT 120)
endforeach()

# Online play is a layer, not an example: traction::netplay, `traction netplay
# host|join` and its ctests (label netplay; docs/netplay.md).

# Examples a game developer can copy (README "Examples"): each builds against
# the library as a game would (traction::traction) and runs as a ctest that
# fails when the example's own check does.
foreach(example hello game_loop race custom_ground rollback)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE traction::traction $<BUILD_INTERFACE:traction_build_flags>)
  add_test(NAME examples.${example} COMMAND example_${example})
  set_tests_properties(examples.${example} PROPERTIES LABELS examples TIMEOUT 120)
endforeach()

# Example 5, netplay (examples/netplay/main.cpp, docs/embedding.md "Netplay"):
# processes over UDP on loopback with prediction, rollback and a simulated
# link. One test plays 60 s of game time with a late joiner and checks that
# every confirmed hash agrees; the other injects a desync and checks that it
# is found and both state dumps restore. Each parent kills its children at
# its own watchdog (--timeout) before ctest's TIMEOUT would.
add_executable(example_netplay
  netplay/main.cpp netplay/peer.cpp netplay/joiner.cpp netplay/rollback.cpp netplay/desync.cpp
  netplay/link.cpp netplay/wire.cpp netplay/udp.cpp netplay/match.cpp netplay/results.cpp)
target_link_libraries(example_netplay PRIVATE traction::traction $<BUILD_INTERFACE:traction_build_flags>)
add_test(NAME examples.netplay
  COMMAND example_netplay --ticks 3600 --join-at 600 --timeout 90 --out ${CMAKE_CURRENT_BINARY_DIR}/netplay_run)
# GGPO's frame delay: inputs played 4 frames after they are chosen hide most
# of the link's 6 frames, so fewer are predicted and rolled back.
add_test(NAME examples.netplay_input_delay
  COMMAND example_netplay --ticks 1800 --join-at 0 --input-delay 4 --timeout 90
          --out ${CMAKE_CURRENT_BINARY_DIR}/netplay_input_delay)
add_test(NAME examples.netplay_desync
  COMMAND example_netplay --ticks 900 --join-at 0 --inject-desync-at 300 --timeout 90
          --out ${CMAKE_CURRENT_BINARY_DIR}/netplay_desync)
set_tests_properties(examples.netplay examples.netplay_desync examples.netplay_input_delay PROPERTIES LABELS "examples;netplay" TIMEOUT 120)

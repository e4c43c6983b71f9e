# The race layer: standings from a World (positions, finishes, gaps, wrong
# way, off track, the nearest point on the track).
add_executable(race_tests
  ${CMAKE_CURRENT_LIST_DIR}/standings_test.cpp)
target_link_libraries(race_tests PRIVATE traction::race GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(race_tests DISCOVERY_TIMEOUT 60)

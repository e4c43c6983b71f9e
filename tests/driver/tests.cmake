# The driver layer: the racing line and the speed plan as pure functions (no
# World), then the AI driver in a World: laps against the plan's prediction on
# the bundled levels and on the test levels of tests/driver/levels/ (none has a
# driving line), getting out of walls and mud, rain.
add_executable(driver_tests
  ${CMAKE_CURRENT_LIST_DIR}/racing_line_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/speed_plan_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/driver_lap_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recovery_test.cpp)
target_link_libraries(driver_tests PRIVATE traction::driver GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
target_compile_definitions(driver_tests PRIVATE
  TRACTION_DRIVER_LEVELS_DIR="${CMAKE_CURRENT_LIST_DIR}/levels")
gtest_discover_tests(driver_tests DISCOVERY_TIMEOUT 60)

# Its own binary: it replaces the global operator new to count allocations.
add_executable(driver_alloc_tests ${CMAKE_CURRENT_LIST_DIR}/driver_alloc_test.cpp)
target_link_libraries(driver_alloc_tests PRIVATE traction::driver GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(driver_alloc_tests DISCOVERY_TIMEOUT 60)

# Box2D world tests: scripted drives that check outcomes.
add_executable(world_tests
  world/assists_test.cpp
  world/contact_events_test.cpp
  world/embedding_events_test.cpp
  world/dynamics_v2_test.cpp
  world/embedding_test.cpp
  world/jump_test.cpp
  world/level_world_test.cpp
  world/scenery_test.cpp
  world/low_speed_test.cpp
  world/neutral_statics_test.cpp
  world/proving_ground_test.cpp
  world/robustness_test.cpp
  world/straight_line_test.cpp
  world/race_physics_test.cpp
  world/turning_test.cpp
  world/vehicle_bodies_test.cpp)
# vehicle_bodies_test looks inside (src/world/vehicle_runtime.hpp, Box2D).
target_include_directories(world_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(world_tests PRIVATE traction::world box2d::box2d GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(world_tests DISCOVERY_TIMEOUT 60)

# Its own binary: it replaces the global operator new to count allocations.
add_executable(world_alloc_tests ${CMAKE_CURRENT_LIST_DIR}/world_alloc_test.cpp)
target_link_libraries(world_alloc_tests PRIVATE traction::world GTest::gtest_main
  $<BUILD_INTERFACE:traction_build_flags>)
gtest_discover_tests(world_alloc_tests DISCOVERY_TIMEOUT 60)

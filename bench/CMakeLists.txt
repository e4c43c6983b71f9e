# Google Benchmark targets (libbenchmark-dev). Speed is measured here, never
# in timed tests; figures go to docs/performance.md. Not run by ctest.
find_package(benchmark REQUIRED)

add_executable(traction_bench
  physics_bench.cpp
  world_bench.cpp
  replay_bench.cpp
  driver_bench.cpp
  netplay_bench.cpp
  race_bench.cpp)
target_compile_definitions(traction_bench PRIVATE
  TRACTION_BENCH_DRIVER_LEVELS="${PROJECT_SOURCE_DIR}/tests/driver/levels")
# world_bench builds the bare-Box2D baseline from the library's own internal
# VehicleRuntime, so both sides have exactly the same bodies and joints.
target_include_directories(traction_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(traction_bench PRIVATE traction::traction box2d::box2d benchmark::benchmark
  $<BUILD_INTERFACE:traction_build_flags>)

include(${CMAKE_CURRENT_SOURCE_DIR}/level_bench.cmake)
if(TRACTION_BUILD_RENDER)
  include(${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cmake)
endif()
if(TRACTION_BUILD_EDITOR)
  include(${CMAKE_CURRENT_SOURCE_DIR}/editor_bench.cmake)
endif()

# Start-up as whole processes (startup_bench.cpp): `traction --help` and a
# one-tick `traction run` beside the smallest Box2D program (bare_box2d.cpp).
add_executable(bare_box2d bare_box2d.cpp)
target_link_libraries(bare_box2d PRIVATE box2d::box2d)
if(TARGET traction_cli)
  add_executable(startup_bench startup_bench.cpp)
  target_link_libraries(startup_bench PRIVATE benchmark::benchmark $<BUILD_INTERFACE:traction_build_flags>)
  target_compile_definitions(startup_bench PRIVATE TRACTION_CLI="$<TARGET_FILE:traction_cli>"
    TRACTION_BARE_BOX2D="$<TARGET_FILE:bare_box2d>" TRACTION_SOURCE_LEVELS_DIR="${PROJECT_SOURCE_DIR}/levels")
  add_dependencies(startup_bench traction_cli bare_box2d)
endif()

# Google Benchmark targets (libbenchmark-dev). Speed is measured here, never
# in timed tests; figures go to docs/performance.md. Not run by ctest.
find_package(benchmark REQUIRED)

add_executable(traction_bench
  physics_bench.cpp)
target_link_libraries(traction_bench PRIVATE traction::traction benchmark::benchmark
  $<BUILD_INTERFACE:traction_build_flags>)

include(${CMAKE_CURRENT_SOURCE_DIR}/level_bench.cmake)

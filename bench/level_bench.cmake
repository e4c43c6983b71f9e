# Level benchmarks (owned by the levels work): the surface query behind the
# grid with 10 and 10,000 random regions. Figures in docs/performance.md, "Levels".
add_executable(level_bench
  ${CMAKE_CURRENT_LIST_DIR}/level_bench.cpp)
target_link_libraries(level_bench PRIVATE traction::traction benchmark::benchmark
  $<BUILD_INTERFACE:traction_build_flags>)

# A generated track and the World on it (RaceEnv's random reset).
add_executable(generate_bench ${CMAKE_CURRENT_LIST_DIR}/generate_bench.cpp)
target_link_libraries(generate_bench PRIVATE traction::traction benchmark::benchmark
  $<BUILD_INTERFACE:traction_build_flags>)

# traction_build_flags: warnings and floating-point settings for the project's
# own targets. Linked PRIVATE (build interface only), so nothing leaks into a
# consumer's flags.
add_library(traction_build_flags INTERFACE)
target_compile_options(traction_build_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast>
  # Determinism: no fused multiply-add contraction, no fast-math, so a replay
  # hashes the same on every run of the same build (docs/replay-format.md).
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off -fno-fast-math>)

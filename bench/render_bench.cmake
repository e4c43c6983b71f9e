# Renderer benchmarks.

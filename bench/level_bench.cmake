# Level benchmarks.

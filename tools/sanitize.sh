#!/usr/bin/env bash
# The sanitizer and fuzzing stage CI runs after the test command (.ci/run):
#   bash tools/sanitize.sh
# a clang-14 build with AddressSanitizer and UndefinedBehaviorSanitizer
# (float-cast-overflow included) of everything, the whole test suite on it
# (the hardening reproducers and the install-consumer test among them, with
# the same flags), and each libFuzzer target for FUZZ_SECONDS (default 20).
# BUILD_DIR (default: build-sanitize) and JOBS (default: nproc) may be set.
# Any sanitizer report, Box2D assertion or fuzzer finding fails it.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${BUILD_DIR:-build-sanitize}
jobs=${JOBS:-$(nproc)}
fuzz_seconds=${FUZZ_SECONDS:-20}

bash tools/build.sh deps-ci
start=$(date +%s)
# -O1 and line tables only: ASan's recommended optimisation, symbolised
# reports, and about a third less compile time than -O2 -g on 2 cores.
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DTRACTION_SANITIZE=ON -DTRACTION_BUILD_FUZZERS=ON -DTRACTION_BUILD_BENCHMARKS=OFF \
  -DTRACTION_FUZZ_SECONDS="$fuzz_seconds"
cmake --build "$build_dir" -j "$jobs"
built=$(date +%s)
# halt_on_error: the first report fails the test that made it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -LE fuzz
tested=$(date +%s)
set +e
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" -L fuzz -V >"$build_dir/fuzz.log" 2>&1
rc=$?
set -e
grep -E "fuzz_[a-z_]+: " "$build_dir/fuzz.log" | sed 's/^[0-9]*: //' || true
tail -n 4 "$build_dir/fuzz.log"
if ((rc)); then
  grep -E -B2 -A40 "found a problem|fails again" "$build_dir/fuzz.log" || tail -n 100 "$build_dir/fuzz.log"
  exit "$rc"
fi
done_at=$(date +%s)
echo "sanitizer stage: build $((built - start)) s, tests $((tested - built)) s, fuzzing $((done_at - tested)) s"

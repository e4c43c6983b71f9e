#!/usr/bin/env bash
# One entry point for people and CI, on a fresh Debian 12 machine as root:
#   bash tools/build.sh main     install what the main job needs, build, run it
#   bash tools/build.sh test     install what the tests need, build, run every test
#   bash tools/build.sh deps     only install what the tests need (deps-main: the main job's)
#   bash tools/build.sh deps-ci  the tests' packages and the sanitizer and fuzzing
#                                toolchain (clang-14, libFuzzer): CI (.ci/run) calls
#                                it before tools/sanitize.sh
#   bash tools/build.sh deps-train  the tests' packages and PyTorch (python3-torch) for
#                                examples/python/train_ppo.py; no test needs it
# BUILD_DIR (default: build) and JOBS (default: nproc) may be set.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-main}
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}

# What building the library, the tool, the renderer, the editor and the
# Python package needs: the main job builds these and runs them.
main_packages=(build-essential cmake pkg-config libbox2d-dev libsdl2-dev libsdl2-image-dev
               nlohmann-json3-dev libimgui-dev libstb-dev libpng-dev zlib1g-dev
               libenet-dev  # netplay's transport: ENet (docs/netplay.md)
               libavcodec-dev libavformat-dev libswscale-dev  # video out: H.264 in MP4 (docs/rendering.md)
               libwebp-dev                                    # and animated WebP (the README's hero)
               python3-dev python3-pybind11)  # building the Python package (python/, docs/python.md)
# What the tests and benchmarks add.
test_packages=(googletest libgtest-dev libbenchmark-dev
               python3-numpy python3-pytest python3-distributed python3-dask  # the Python tests; Dask batch runs
               tiled)  # the Tiled 1.8 map editor, for the test that round-trips maps through it (it skips without)
# What the sanitizer and fuzzing stage adds (tools/sanitize.sh; libclang-rt-14-dev
# has the ASan/UBSan runtimes).
ci_packages=(clang-14 libfuzzer-14-dev libclang-rt-14-dev)

case "$mode" in
  main|deps-main) packages=("${main_packages[@]}") ;;
  test|deps) packages=("${main_packages[@]}" "${test_packages[@]}") ;;
  deps-ci) packages=("${main_packages[@]}" "${test_packages[@]}" "${ci_packages[@]}") ;;
  # The reference PPO training script's PyTorch (Debian's, CPU; about 1 GB with
  # its libraries): only deps-train installs it, and no test needs it.
  deps-train) packages=("${main_packages[@]}" "${test_packages[@]}" python3-torch) ;;
  *)
    echo "usage: bash tools/build.sh [main|test|deps|deps-main|deps-ci|deps-train]" >&2
    exit 2
    ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

case "$mode" in deps|deps-main|deps-ci|deps-train) exit 0 ;; esac

if [ "$mode" = main ]; then
  # The main job builds no tests or benchmarks (nor needs GoogleTest or
  # Google Benchmark); the test command turns them on again in the same folder.
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DTRACTION_BUILD_BENCHMARKS=OFF
else
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON -DTRACTION_BUILD_BENCHMARKS=ON
fi
cmake --build "$build_dir" -j "$jobs"

case "$mode" in
  main)
    # What the data predicts, then the bundled levels' replays played headless.
    "$build_dir/tools/traction" demo
    "$build_dir/tools/traction" run levels/replays/*.json --summary "$build_dir/replay_summaries.json"
    echo "replay summaries: $build_dir/replay_summaries.json"
    # The validation report: scenarios against reference values (docs/validation.md).
    # Exit 1 means verification rows fail: the report says which; the job goes
    # on (the tests hold each guarantee). Any other failure stops it.
    rc=0
    "$build_dir/tools/traction" validate --out docs/validation.md || rc=$?
    if [ "$rc" -eq 1 ]; then
      echo "traction validate: verification rows fail, listed in docs/validation.md's summary"
    elif [ "$rc" -ne 0 ]; then
      exit "$rc"
    fi
    # Pictures: each level with its legend, each replay's overview and plots.
    for level in city offroad snow; do
      "$build_dir/tools/traction" render "levels/$level.json" --out "$build_dir/pictures/$level"
      # The racing AI's line and speed plan for the level (docs/ai.md): racing_line.png.
      "$build_dir/tools/traction" laptime "$level" --out "$build_dir/pictures/$level"
    done
    for replay in levels/replays/*_lap.json tests/replays/*.json; do
      "$build_dir/tools/traction" render "$replay" --no-frames \
        --out "$build_dir/pictures/$(basename "$replay" .json)"
    done
    # The level editor's own pictures (headless: a script of events, then --screenshot).
    TRACTION="$build_dir/tools/traction" bash tools/editor_pictures.sh "$build_dir/pictures/editor"
    echo "pictures: $build_dir/pictures/<level>/{level,racing_line}.png," \
         "$build_dir/pictures/<replay>/{overview,plot_speed,plot_friction_circle,plot_tyre_curve,plot_dynamics,plot_gg}.png and" \
         "$build_dir/pictures/editor/editor_*.png"
    # Videos (docs/rendering.md, "Video" and "Looks"): a race of four AI
    # drivers on city, one lap, as the leader camera sees it in the game look
    # (exit 1 would mean a car did not finish: the table says which, the job
    # goes on), then the same race split 2x2 and from above (flat, with the
    # racing line); a race on the off-road course and one on the snow, in the
    # game look, at 960x540; each video with a poster frame beside it for the
    # gallery (NAME_poster.png).
    t="$build_dir/tools/traction"
    race="$build_dir/pictures/race"
    mkdir -p "$race"
    rc=0
    "$t" race city --cars 4 --laps 1 --out "$race/race.json" --video "$race/race_leader.mp4" --look game \
      --view-height 60 || rc=$?
    [ "$rc" -le 1 ] || exit "$rc"
    "$t" render "$race/race.json" --camera split --look game --fps 30 --video "$race/race_split.mp4"
    # The overview camera's frames every 10 s beside its video, and the race's overview and plots.
    "$t" render "$race/race.json" --camera overview --every 600 --out "$race" \
      --fps 30 --video "$race/race_overview.mp4"
    # Frames of play with the HUD: the leader, closer in; and the split's.
    "$t" render "$race/race.json" --camera leader --look game --view-height 60 --every 600 \
      --no-pictures --out "$race/leader_frames"
    "$t" render "$race/race.json" --camera split --look game --every 1200 --no-pictures --out "$race/split_frames"
    cp "$race/leader_frames/frame_000600.png" "$race/race_leader_poster.png"
    cp "$race/split_frames/frame_001200.png" "$race/race_split_poster.png"
    cp "$race/frame_001800.png" "$race/race_overview_poster.png"
    for level in offroad snow; do
      out="$build_dir/pictures/race_$level"
      mkdir -p "$out"
      camera=leader
      [ "$level" = snow ] && camera=chase
      rc=0
      "$t" race "$level" --cars 4 --laps 1 --out "$out/race.json" >/dev/null || rc=$?
      [ "$rc" -le 1 ] || exit "$rc"
      "$t" render "$out/race.json" --camera "$camera" --look game --view-height 50 --size 960x540 --fps 30 \
        --every 900 --no-pictures --out "$out" --video "$out/race_${level}_${camera}.mp4"
      cp "$out/frame_000900.png" "$out/race_${level}_${camera}_poster.png"
    done
    # The README's hero: 8 s of the off-road race in the game look, as a
    # looping WebP a page shows as an image (README, top).
    "$t" render "$build_dir/pictures/race_offroad/race.json" --camera leader --look game --view-height 40 \
      --size 640x360 --fps 12 --from 16 --to 24 --quality 40 --preset medium --video docs/images/hero.webp
    cp docs/images/hero.webp "$build_dir/pictures/race_offroad/race_offroad_hero.webp"
    cp "$build_dir/pictures/editor/editor_overview.png" docs/images/editor_overview.png
    echo "README pictures: docs/images/hero.webp, docs/images/editor_overview.png"
    # One page with everything above.
    echo "gallery: $(bash tools/gallery.sh "$build_dir/pictures")"
    ;;
  test)
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
    ;;
esac

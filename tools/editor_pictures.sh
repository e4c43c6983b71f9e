#!/usr/bin/env bash
# The editor's pictures, made by the editor itself (headless, --script and
# --screenshot): docs/images/editor_*.png come from
#   bash tools/editor_pictures.sh docs/images
# and the main job writes the same into build/pictures/editor.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: tools/editor_pictures.sh OUT_DIR}
traction=${TRACTION:-build/tools/traction}
mkdir -p "$out"
shot() {  # level, script name
  "$traction" edit "$1" --script "docs/editor/$2.txt" --screenshot "$out/editor_$2.png" >/dev/null
  echo "$out/editor_$2.png"
}
shot offroad overview
shot city drawing
shot city layers
shot city check
shot snow drive
shot docs/editor/blank.json track
shot offroad lap

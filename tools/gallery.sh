#!/usr/bin/env bash
# The gallery of what the main job drew: DIR/index.html, a static page (no
# script, nothing fetched from elsewhere) with every picture (*.png) and video
# (*.mp4) under DIR, grouped by folder, each with a caption saying what it is.
#   bash tools/gallery.sh build/pictures
# A file whose name has no caption here fails the gallery (exit 1, naming
# it): a new kind of picture in the main job gets its caption with it.
set -euo pipefail
dir=${1:?usage: tools/gallery.sh DIR}
cd "$dir"

# caption FILE: what the file shows, from its name (its folder names the level or replay).
caption() {
  local name folder
  name=$(basename "$1")
  folder=$(basename "$(dirname "$1")")
  case "$name" in
    level.png) echo "$folder: the level, its surfaces' legend, spawns, checkpoints and driving line" ;;
    racing_line.png) echo "$folder: the AI's racing line, coloured by the speed plan, braking zones in white" ;;
    overview.png) echo "$folder: every car's path coloured by speed, braking and sliding marked, checkpoints crossed" ;;
    plot_speed.png) echo "$folder: speed, engine rpm and gear against time" ;;
    plot_friction_circle.png) echo "$folder: each tyre's force as a share of its traction budget (the friction circle)" ;;
    plot_tyre_curve.png) echo "$folder: the tyre curve mu(slip angle) and the slip angles the run visited" ;;
    plot_dynamics.png) echo "$folder: yaw rate, body slip and lateral acceleration against time" ;;
    plot_gg.png) echo "$folder: the g-g diagram, a point a tick coloured by speed" ;;
    frame_[0-9]*.png)
      local tick=${name#frame_}
      tick=$((10#${tick%.png}))
      echo "$folder: the frame at tick $tick, as traction render draws it (HUD, positions)" ;;
    editor_*.png)
      local what=${name#editor_}
      echo "the level editor: ${what%.png} (docs/editor.md)" ;;
    readme_*.png) echo "a README picture: ${name%.png}" ;;
    *_leader.mp4) echo "$folder: video, the camera following whoever leads" ;;
    *_split.mp4) echo "$folder: video, four cars split 2x2" ;;
    *_overview.mp4) echo "$folder: video, the whole level with every car and the racing line" ;;
    *_follow.mp4) echo "$folder: video, the camera following car 1" ;;
    *_chase.mp4) echo "$folder: video, the chase camera, turned with car 1" ;;
    *) return 1 ;;
  esac
}

# By folder, then by name, alphabetical (LC_ALL=C), so a rerun writes the same page.
mapfile -t files < <(find . -type f \( -name '*.png' -o -name '*.mp4' \) -printf '%h\t%f\n' |
  LC_ALL=C sort -t $'\t' -k1,1 -k2,2 | sed -e 's|^\.\t||' -e 's|^\./||' -e 's|\t|/|')
page=index.html.tmp
{
  echo '<!DOCTYPE html>'
  echo '<html lang="en"><head><meta charset="utf-8"><title>traction: what the main job drew</title>'
  echo '<style>body{font-family:sans-serif;background:#222;color:#eee;margin:2em}'
  echo 'figure{display:inline-block;margin:0 1em 1.5em 0;vertical-align:top;max-width:660px}'
  echo 'img,video{max-width:640px;border:1px solid #555}figcaption{font-size:90%;margin-top:.3em}'
  echo 'a{color:#9cf}</style></head><body>'
  echo "<h1>traction: what the main job drew</h1>"
  echo "<p>${#files[@]} files: pictures and videos under this folder, by folder. Each links to the file itself.</p>"
  folder=""
  for f in "${files[@]}"; do
    d=$(dirname "$f")
    if [ "$d" != "$folder" ]; then
      folder=$d
      echo "<h2>$folder</h2>"
    fi
    if ! c=$(caption "$f"); then
      echo "tools/gallery.sh: $dir/$f: no caption for this kind of file (add one to tools/gallery.sh)" >&2
      rm -f "$page"
      exit 1
    fi
    if [[ $f == *.mp4 ]]; then
      echo "<figure><video src=\"$f\" controls preload=\"metadata\"></video><figcaption><a href=\"$f\">$f</a>: $c</figcaption></figure>"
    else
      echo "<figure><a href=\"$f\"><img src=\"$f\" alt=\"$c\" loading=\"lazy\"></a><figcaption><a href=\"$f\">$f</a>: $c</figcaption></figure>"
    fi
  done
  echo '</body></html>'
} > "$page"
mv "$page" index.html
echo "$dir/index.html"

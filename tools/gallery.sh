#!/usr/bin/env bash
# The gallery of what the main job drew: DIR/index.html, a static landing
# page (no script, nothing fetched from elsewhere) with every picture (*.png)
# and video (*.mp4, *.webp clips) under DIR, in sections, videos first:
#   races (the videos, each with its poster: NAME_poster.png beside NAME.mp4),
#   frames of play, levels and racing lines, replays and their physics plots,
#   the editor; a contents list at the top and a sentence for each scenario.
#   bash tools/gallery.sh build/pictures
# A file whose name has no caption here fails the gallery (exit 1, naming
# it): a new kind of picture in the main job gets its caption with it.
set -euo pipefail
dir=${1:?usage: tools/gallery.sh DIR}
cd "$dir"

# scenario FOLDER: what the run or level in that folder is (a sentence);
# FOLDER as under DIR (race/leader_frames).
scenario() {
  case "$1" in
    */leader_frames) echo "The same race as the leader camera follows whoever leads, closer in, in the game look: a frame every 10 s." ;;
    */split_frames) echo "The same race split 2x2, a quarter for each car, in the game look: a frame every 20 s." ;;
    */*) scenario "$(basename "$1")" ;;
    city) echo "The city: six walled blocks, streets of asphalt and concrete, a cobbled stretch, puddles." ;;
    offroad) echo "The off-road course: a dirt track through grass and forest, a gravel straight, mud pits." ;;
    snow) echo "The frozen lake: packed snow round a forest, powder off the track, an ice sheet to cross straight." ;;
    city_lap) echo "A lap of the city by the autopilot (the bundled replay levels/replays/city_lap.json)." ;;
    offroad_lap) echo "A lap of the off-road course by the autopilot, through dirt, gravel and mud." ;;
    snow_lap) echo "A lap of the frozen lake by the autopilot: slow in the snow, straight across the ice." ;;
    city_brake) echo "Full throttle along the city's south street for 5 s, then an emergency stop on dry asphalt." ;;
    snow_brake) echo "Up to speed on asphalt, then a full stop on packed snow without ABS: the wheels lock." ;;
    offroad_drift) echo "A handbrake turn on gravel: the tail steps out, the body slips past 30 degrees." ;;
    match_events) echo "A match a game drove: a car joins and one leaves, a boost, a tow, a respawn, rain, a barrier dropped in." ;;
    race) echo "Four AI drivers race a lap of the city (traction race city --cars 4 --laps 1)." ;;
    race_offroad) echo "Four AI drivers race a lap of the off-road course, drawn in the game look." ;;
    race_snow) echo "Four AI drivers race a lap of the frozen lake, the chase camera turned with car 1, in the game look." ;;
    *) echo "The run $1." ;;
  esac
}

# caption FILE: what the file shows, from its name (its folder names the level, run or race).
caption() {
  local name folder
  name=$(basename "$1")
  folder=$(basename "$(dirname "$1")")
  case "$name" in
    level.png) echo "the level with the legend of its surfaces, its spawns, checkpoints and driving line" ;;
    racing_line.png) echo "the AI's racing line coloured by the planned speed, braking zones in white" ;;
    overview.png) echo "each car's path coloured by speed, braking and sliding marked, the checkpoints it crossed" ;;
    plot_speed.png) echo "speed, engine rpm and gear against time" ;;
    plot_friction_circle.png) echo "each tyre's force as a share of its traction budget (the friction circle)" ;;
    plot_tyre_curve.png) echo "the tyre curve mu(slip angle) and the slip angles the run visited" ;;
    plot_dynamics.png) echo "yaw rate, body slip and lateral acceleration against time" ;;
    plot_gg.png) echo "the g-g diagram, a point a tick coloured by speed" ;;
    frame_[0-9]*.png)
      local tick=${name#frame_}
      tick=$((10#${tick%.png}))
      echo "the frame at $((tick / 60)) s (tick $tick), as traction render draws it: HUD and positions" ;;
    editor_*.png)
      local what=${name#editor_}
      echo "the level editor: ${what%.png} (docs/editor.md)" ;;
    readme_*.png) echo "a README picture: ${name%.png}" ;;
    *_leader.mp4) echo "the leader camera, following whoever leads, to the results card" ;;
    *_split.mp4) echo "four cars at once, split 2x2, the positions in a strip below" ;;
    *_overview.mp4) echo "the whole level, every car and the racing line" ;;
    *_follow.mp4) echo "the camera following car 1" ;;
    *_chase.mp4) echo "the chase camera, turned with car 1" ;;
    *.webp) echo "a looping clip (an animated WebP a page shows as an image)" ;;
    *) return 1 ;;
  esac
}

# section FILE: where the file goes on the page.
section() {
  case "$(basename "$1")" in
    *.mp4|*.webp) echo races ;;
    frame_[0-9]*.png) echo frames ;;
    level.png|racing_line.png) echo levels ;;
    overview.png|plot_*.png) echo runs ;;
    editor_*.png) echo editor ;;
    *) echo other ;;
  esac
}

# The order inside a folder: videos, overview, then the plots that move most first.
rank() {
  case "$(basename "$1")" in
    level.png) echo 0 ;; racing_line.png) echo 1 ;;
    overview.png) echo 0 ;; plot_dynamics.png) echo 1 ;; plot_speed.png) echo 2 ;; plot_gg.png) echo 3 ;;
    plot_friction_circle.png) echo 4 ;; plot_tyre_curve.png) echo 5 ;;
    *) echo 9 ;;
  esac
}

# Every file but the posters (shown with their video), by folder and order, so a rerun writes the same page.
mapfile -t files < <(find . -type f \( -name '*.png' -o -name '*.mp4' -o -name '*.webp' \) ! -name '*_poster.png' \
  -printf '%h/%f\n' | sed 's|^\./||' | while read -r f; do printf '%s\t%s\t%s\n' "$(dirname "$f")" "$(rank "$f")" "$f"; done |
  LC_ALL=C sort -t $'\t' -k1,1 -k2,2n -k3,3 | cut -f3)
titles=(races "Races: videos" frames "Frames of play" levels "Levels and racing lines"
        runs "Replays and their physics plots" editor "The level editor" other "Other pictures")
page=index.html.tmp
{
  echo '<!DOCTYPE html>'
  echo '<html lang="en"><head><meta charset="utf-8"><title>traction: the gallery</title>'
  echo '<style>body{font-family:sans-serif;background:#1c1c20;color:#eee;margin:2em auto;max-width:1400px;padding:0 1em}'
  echo 'h2{border-bottom:1px solid #444;padding-bottom:.2em;margin-top:2em}h3{margin:1.2em 0 .3em}'
  echo 'p.what{color:#bbb;margin:.2em 0 .8em}figure{display:inline-block;margin:0 1em 1.5em 0;vertical-align:top;width:640px}'
  echo 'img,video{width:640px;border:1px solid #555;background:#000}figcaption{font-size:90%;margin-top:.3em;color:#ccc}'
  echo 'nav li{margin:.2em 0}a{color:#9cf}</style></head><body>'
  echo "<h1>traction: the gallery</h1>"
  echo "<p>What the main job (<code>bash tools/build.sh main</code>) drew with this build: races as the cameras see"
  echo "them, levels with their racing lines, replays with the plots of what the tyres did, and the level editor."
  echo "${#files[@]} pictures and videos; each links to its file.</p>"
  echo '<nav><ul>'
  for ((i = 0; i < ${#titles[@]}; i += 2)); do
    for f in "${files[@]}"; do
      if [ "$(section "$f")" = "${titles[i]}" ]; then
        echo "<li><a href=\"#${titles[i]}\">${titles[i + 1]}</a></li>"
        break
      fi
    done
  done
  echo '</ul></nav>'
  for ((i = 0; i < ${#titles[@]}; i += 2)); do
    want=${titles[i]}
    heading_done="" folder=""
    for f in "${files[@]}"; do
      [ "$(section "$f")" = "$want" ] || continue
      if [ -z "$heading_done" ]; then
        echo "<h2 id=\"$want\">${titles[i + 1]}</h2>"
        heading_done=1
      fi
      d=$(dirname "$f")
      if [ "$d" != "$folder" ] && [ "$d" != . ] && [ "$want" != editor ] && [ "$want" != other ]; then
        folder=$d
        echo "<h3>$d</h3><p class=\"what\">$(scenario "$d")</p>"
      fi
      if ! c=$(caption "$f"); then
        echo "tools/gallery.sh: $dir/$f: no caption for this kind of file (add one to tools/gallery.sh)" >&2
        rm -f "$page"
        exit 1
      fi
      case "$f" in
        *.mp4)
          poster=${f%.mp4}_poster.png
          attr=""
          [ -f "$poster" ] && attr=" poster=\"$poster\""
          echo "<figure><video src=\"$f\"$attr controls preload=\"none\"></video><figcaption><a href=\"$f\">$f</a>: $c</figcaption></figure>" ;;
        *)
          echo "<figure><a href=\"$f\"><img src=\"$f\" alt=\"$c\" loading=\"lazy\"></a><figcaption><a href=\"$f\">$f</a>: $c</figcaption></figure>" ;;
      esac
    done
  done
  echo '</body></html>'
} > "$page"
mv "$page" index.html
echo "$dir/index.html"

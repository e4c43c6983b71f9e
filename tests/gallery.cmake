# tools/gallery.sh: the main job's gallery (build/pictures/index.html) lists
# every picture and video under the folder, each once with a caption, and
# fetches nothing from elsewhere; a file it has no caption for fails it.
# The fixture holds a file of every kind the main job writes (tools/build.sh),
# in the folders it writes them to, and one at the top.
set(dir "${WORK}/gallery")
file(REMOVE_RECURSE "${dir}")
set(files
  city/level.png city/racing_line.png
  city_lap/overview.png city_lap/plot_speed.png city_lap/plot_friction_circle.png
  city_lap/plot_tyre_curve.png city_lap/plot_dynamics.png city_lap/plot_gg.png
  editor/editor_overview.png editor/editor_drive.png
  race/frame_000000.png race/frame_001800.png race/overview.png
  race/race_leader.mp4 race/race_split.mp4 race/race_overview.mp4
  race/leader_frames/frame_000600.png race/split_frames/frame_001200.png
  race_snow/race_snow_chase.mp4 hero.webp
  readme_play.png)
# Posters go with their videos, not on their own.
set(posters race/race_leader_poster.png race/race_split_poster.png)
foreach(f ${files} ${posters})
  file(WRITE "${dir}/${f}" "x")
endforeach()
# gallery(): runs the script on the fixture; rc, out and err in the caller's scope.
macro(gallery)
  execute_process(COMMAND bash "${GALLERY}" "${dir}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endmacro()
gallery()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gallery.sh exited ${rc}: ${out}${err}")
endif()
if(NOT out STREQUAL "${dir}/index.html\n")
  message(FATAL_ERROR "gallery.sh should print the page's path, printed: ${out}")
endif()
file(READ "${dir}/index.html" page)
list(LENGTH files n)
string(REGEX MATCHALL "<figure>" figures "${page}")
list(LENGTH figures nf)
if(NOT nf EQUAL n)
  message(FATAL_ERROR "${nf} figures for ${n} files:\n${page}")
endif()
foreach(f ${files})
  string(REGEX REPLACE "([][+.*?()^$|\\])" "\\\\\\1" pattern "${f}")
  # Once as the picture or video, with a caption after its link.
  string(REGEX MATCHALL "src=\"${pattern}\"" hits "${page}")
  list(LENGTH hits nh)
  if(NOT nh EQUAL 1)
    message(FATAL_ERROR "${f} is shown ${nh} times:\n${page}")
  endif()
  if(NOT page MATCHES "<a href=\"${pattern}\">${pattern}</a>: [^<]+</figcaption>")
    message(FATAL_ERROR "${f} has no caption:\n${page}")
  endif()
endforeach()
if(page MATCHES "<script" OR page MATCHES "https?://")
  message(FATAL_ERROR "the gallery must be static and local:\n${page}")
endif()
if(NOT page MATCHES "race/race_split.mp4</a>: four cars at once, split 2x2")
  message(FATAL_ERROR "the split video's caption is wrong:\n${page}")
endif()
# A landing page: the contents first, the races (videos, with their posters)
# before the levels, the runs and the editor, and a sentence for each scenario.
foreach(poster ${posters})
  string(REGEX REPLACE "_poster.png$" ".mp4" video "${poster}")
  if(NOT page MATCHES "src=\"${video}\" poster=\"${poster}\"")
    message(FATAL_ERROR "${video} is shown without its poster ${poster}:\n${page}")
  endif()
endforeach()
if(NOT page MATCHES "src=\"race/race_overview.mp4\" controls")
  message(FATAL_ERROR "a video without a poster is shown without one:\n${page}")
endif()
set(at_last -1)
foreach(mark "<nav>" "<h2 id=\"races\">" "<h2 id=\"frames\">" "<h2 id=\"levels\">" "<h2 id=\"runs\">"
             "<h2 id=\"editor\">")
  string(FIND "${page}" "${mark}" at)
  if(at LESS_EQUAL at_last)
    message(FATAL_ERROR "${mark} is missing or out of order:\n${page}")
  endif()
  set(at_last ${at})
endforeach()
foreach(sentence "A lap of the city by the autopilot" "The city: six walled blocks"
                 "in the game look." "<h3>race/leader_frames</h3><p class=\"what\">The same race as the leader camera"
                 "<h3>race/split_frames</h3><p class=\"what\">The same race split 2x2")
  string(FIND "${page}" "${sentence}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "no \"${sentence}\" on the page:\n${page}")
  endif()
endforeach()
# Every folder the main job writes has its own sentence (none falls back to "The run NAME.").
if(page MATCHES "<p class=\"what\">The run ")
  message(FATAL_ERROR "a folder without its sentence:\n${page}")
endif()
# A kind of file without a caption: an error naming it, and no page left half written.
file(REMOVE "${dir}/index.html")
file(WRITE "${dir}/race/mystery.png" "x")
gallery()
if(rc EQUAL 0 OR NOT err MATCHES "race/mystery.png: no caption")
  message(FATAL_ERROR "an unknown file should fail the gallery, got ${rc}: ${out}${err}")
endif()
if(EXISTS "${dir}/index.html" OR EXISTS "${dir}/index.html.tmp")
  message(FATAL_ERROR "a failed gallery left a page behind")
endif()
message("the gallery lists all ${n} files")

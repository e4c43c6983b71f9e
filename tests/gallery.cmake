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
  race/leader_frames/frame_000600.png
  readme_play.png)
foreach(f ${files})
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
if(NOT page MATCHES "race/race_split.mp4</a>: race: video, four cars split 2x2")
  message(FATAL_ERROR "the split video's caption is wrong:\n${page}")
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

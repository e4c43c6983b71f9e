# traction::render — the SDL2 offscreen renderer, its own library so the core
# stays free of SDL. SDL2 and SDL2_image are private: no public header names
# them (include/traction/render/). Debian 12: libsdl2-dev, libsdl2-image-dev.
find_package(SDL2 REQUIRED)
find_package(SDL2_image REQUIRED)
find_package(PNG REQUIRED)  # libpng-dev: frames written at a chosen compression
find_package(Threads REQUIRED)  # frames encoded while the next is drawn
# Video out: H.264 in MP4 through FFmpeg, in a plugin of its own
# (libtraction_video.so, video_ffmpeg.cpp, below) that VideoEncoder opens
# with dlopen when a video is written: no other process maps FFmpeg's
# libraries (docs/performance.md, "Start-up"). Debian 12: libavcodec-dev,
# libavformat-dev, libswscale-dev (libavutil-dev comes with them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)

add_library(traction_render STATIC
  camera_frames.cpp
  canvas.cpp
  font5x7.cpp
  game_look.cpp
  gamepads.cpp
  hud.cpp
  image.cpp
  labels.cpp
  legend.cpp
  level_art.cpp
  scenery_art.cpp
  level_picture.cpp
  overview.cpp
  palette.cpp
  particles.cpp
  play_overlay.cpp
  play_session.cpp
  play_window.cpp
  png_file.cpp
  polygon_fill.cpp
  race_window.cpp
  plot_frame.cpp
  plots.cpp
  racing_line_picture.cpp
  render_job.cpp
  run_trace.cpp
  scene.cpp
  scene_renderer.cpp
  triangulate.cpp
  video_encoder.cpp
  view.cpp)
add_library(traction::render ALIAS traction_render)
target_compile_definitions(traction_render PRIVATE TRACTION_BUILDING_LIBRARY)  # data_paths.hpp
set_target_properties(traction_render PROPERTIES EXPORT_NAME render OUTPUT_NAME traction_render)
target_include_directories(traction_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(traction_render
  PUBLIC traction::replay
  PRIVATE SDL2::SDL2 SDL2_image::SDL2_image PNG::PNG Threads::Threads ${CMAKE_DL_LIBS}
          $<BUILD_INTERFACE:traction_build_flags>)
# Where VideoEncoder looks for the plugin (video_encoder.cpp): <exe>/../RELDIR,
# and the folder this prefix installs it to.
set_source_files_properties(video_encoder.cpp PROPERTIES COMPILE_DEFINITIONS
  "TRACTION_VIDEO_PLUGIN_RELDIR=\"${TRACTION_VIDEO_PLUGIN_RELDIR}\";TRACTION_VIDEO_PLUGIN_INSTALLED_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/traction\"")

# The video plugin: a module (dlopen only, nothing links it), built into
# ${TRACTION_VIDEO_PLUGIN_BUILD_DIR}, which every target of the build tree
# has on its RUNPATH (CMakeLists.txt), and installed to LIBDIR/traction.
# libwebp-dev (libwebpmux): animated WebP, a looping clip a page shows as an image.
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebpmux libwebp)
add_library(traction_video MODULE video_ffmpeg.cpp video_webp.cpp)
set_target_properties(traction_video PROPERTIES
  OUTPUT_NAME traction_video
  LIBRARY_OUTPUT_DIRECTORY "${TRACTION_VIDEO_PLUGIN_BUILD_DIR}"
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(traction_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(traction_video PRIVATE PkgConfig::LIBAV PkgConfig::WEBP $<BUILD_INTERFACE:traction_build_flags>)
# The render library needs it at run time for video: built with it.
add_dependencies(traction_render traction_video)
install(TARGETS traction_video LIBRARY DESTINATION ${TRACTION_VIDEO_PLUGIN_RELDIR})

install(TARGETS traction_render
        EXPORT traction-renderTargets  # the package's component "render"
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

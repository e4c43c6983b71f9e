# traction::render — the SDL2 offscreen renderer, its own library so the core
# stays free of SDL. SDL2 and SDL2_image are private: no public header names
# them (include/traction/render/). Debian 12: libsdl2-dev, libsdl2-image-dev.
find_package(SDL2 REQUIRED)
find_package(SDL2_image REQUIRED)
find_package(PNG REQUIRED)  # libpng-dev: frames written at a chosen compression
find_package(Threads REQUIRED)  # frames encoded while the next is drawn
# Video out (video_encoder.cpp): H.264 in MP4. Debian 12: libavcodec-dev,
# libavformat-dev, libswscale-dev (libavutil-dev comes with them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)

add_library(traction_render STATIC
  camera_frames.cpp
  canvas.cpp
  font5x7.cpp
  gamepads.cpp
  hud.cpp
  image.cpp
  legend.cpp
  level_art.cpp
  level_picture.cpp
  overview.cpp
  palette.cpp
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
  PRIVATE SDL2::SDL2 SDL2_image::SDL2_image PNG::PNG Threads::Threads PkgConfig::LIBAV $<BUILD_INTERFACE:traction_build_flags>)

install(TARGETS traction_render
        EXPORT traction-renderTargets  # the package's component "render"
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

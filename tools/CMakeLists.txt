# The `traction` command-line tool (tools/traction/, docs/cli.md). Two
# programs from one set of sources (main.cpp says why): `traction`, which
# links neither SDL2 nor FFmpeg and starts as fast as a bare Box2D program
# (docs/performance.md, "Start-up"), and, with the renderer, traction-render
# in libexec: the same commands with the renderer and the editor, to which
# `traction` hands the commands that draw.
set(cli_headless_sources
  traction/demo_command.cpp
  traction/check_command.cpp
  traction/run_command.cpp
  traction/run_state.cpp
  traction/diff_command.cpp
  traction/state_difference.cpp
  traction/autodrive_command.cpp
  traction/generate_command.cpp
  traction/validate_command.cpp
  traction/tiled_commands.cpp
  traction/list_command.cpp
  traction/progress_line.cpp
  traction/cli_args.cpp)
# Compiled once for both programs.
add_library(traction_cli_commands OBJECT ${cli_headless_sources})
target_link_libraries(traction_cli_commands PRIVATE traction::traction traction::tiled
  $<BUILD_INTERFACE:traction_build_flags>)
find_package(Threads REQUIRED)

# The sources that differ: with the renderer or without it.
set(cli_switched_sources traction/main.cpp traction/laptime_command.cpp traction/race_command.cpp)

add_executable(traction_cli ${cli_switched_sources} $<TARGET_OBJECTS:traction_cli_commands>)
set_target_properties(traction_cli PROPERTIES OUTPUT_NAME traction)
target_link_libraries(traction_cli PRIVATE traction::traction traction::tiled Threads::Threads
  $<BUILD_INTERFACE:traction_build_flags>)
target_compile_definitions(traction_cli PRIVATE TRACTION_NO_RENDER TRACTION_NO_EDITOR)
# Online play (docs/netplay.md): a headless command, in both programs; the
# window's --host/--join in the renderer's.
if(TRACTION_BUILD_NETPLAY)
  target_sources(traction_cli PRIVATE traction/netplay_command.cpp traction/netplay_options.cpp)
  target_link_libraries(traction_cli PRIVATE traction::netplay)
else()
  target_compile_definitions(traction_cli PRIVATE TRACTION_NO_NETPLAY)
endif()
install(TARGETS traction_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(TRACTION_BUILD_RENDER)
  # traction-render: <prefix>/libexec (build/libexec in the tree), found by
  # `traction` from where it is itself: bin/../libexec.
  add_executable(traction_render_cli ${cli_switched_sources} $<TARGET_OBJECTS:traction_cli_commands>
    traction/render_command.cpp traction/play_command.cpp traction/video_options.cpp)
  set_target_properties(traction_render_cli PROPERTIES
    OUTPUT_NAME traction-render
    RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBEXECDIR}"
    # The video plugin, installed beside: <prefix>/libexec/../LIBDIR/traction.
    INSTALL_RPATH "$ORIGIN/../${TRACTION_VIDEO_PLUGIN_RELDIR}")
  target_link_libraries(traction_render_cli PRIVATE traction::traction traction::tiled traction::render
    Threads::Threads $<BUILD_INTERFACE:traction_build_flags>)
  if(TRACTION_BUILD_EDITOR)
    target_sources(traction_render_cli PRIVATE traction/edit_command.cpp)
    target_link_libraries(traction_render_cli PRIVATE traction::editor)
  else()
    target_compile_definitions(traction_render_cli PRIVATE TRACTION_NO_EDITOR)
  endif()
  if(TRACTION_BUILD_NETPLAY)
    target_sources(traction_render_cli PRIVATE traction/netplay_command.cpp traction/netplay_options.cpp
      traction/play_netplay.cpp)
    target_link_libraries(traction_render_cli PRIVATE traction::netplay)
  else()
    target_compile_definitions(traction_render_cli PRIVATE TRACTION_NO_NETPLAY)
  endif()
  install(TARGETS traction_render_cli RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR})
  # `traction` hands the commands that draw to it (main.cpp), relative to itself.
  file(RELATIVE_PATH renderer_from_bin "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBEXECDIR}/traction-render")
  target_compile_definitions(traction_cli PRIVATE TRACTION_RENDERER_PROGRAM="${renderer_from_bin}")
  # Built with it, so that a build of `traction` can draw.
  add_dependencies(traction_cli traction_render_cli)
endif()

# The `traction` command-line tool: demo, and (with later issues) check, run,
# render, play.
add_executable(traction_cli
  traction/main.cpp
  traction/demo_command.cpp
  traction/check_command.cpp
  traction/run_command.cpp
  traction/run_state.cpp
  traction/diff_command.cpp
  traction/state_difference.cpp
  traction/autodrive_command.cpp
  traction/laptime_command.cpp
  traction/generate_command.cpp
  traction/race_command.cpp
  traction/validate_command.cpp
  traction/tiled_commands.cpp
  traction/cli_args.cpp)
find_package(Threads REQUIRED)
set_target_properties(traction_cli PROPERTIES OUTPUT_NAME traction)
target_link_libraries(traction_cli PRIVATE traction::traction traction::tiled Threads::Threads $<BUILD_INTERFACE:traction_build_flags>)
if(TRACTION_BUILD_RENDER)
  target_sources(traction_cli PRIVATE traction/render_command.cpp traction/play_command.cpp
    traction/video_options.cpp)
  target_link_libraries(traction_cli PRIVATE traction::render)
else()
  target_compile_definitions(traction_cli PRIVATE TRACTION_NO_RENDER)
endif()
if(TRACTION_BUILD_EDITOR)
  target_sources(traction_cli PRIVATE traction/edit_command.cpp)
  target_link_libraries(traction_cli PRIVATE traction::editor)
else()
  target_compile_definitions(traction_cli PRIVATE TRACTION_NO_EDITOR)
endif()
install(TARGETS traction_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

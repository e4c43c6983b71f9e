# traction::editor — the level editor: a document with undo, the edits, and an
# SDL2 + Dear ImGui window above traction::render. Debian 12: libimgui-dev
# (1.86; it pulls libstb-dev). libimgui.a holds the ImGui core and the SDL
# platform backend but not the SDL_Renderer backend, which Debian ships as
# source: it is compiled from the installed path, never copied in.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(SDL2 REQUIRED)
find_package(Threads REQUIRED)  # the AI's test runs on a worker (test_run.cpp); render's config finds it too
find_file(TRACTION_IMGUI_SDLRENDERER_SOURCE imgui_impl_sdlrenderer.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends
  DOC "Dear ImGui's SDL_Renderer backend source (Debian: libimgui-dev)"
  NO_DEFAULT_PATH)
if(NOT TRACTION_IMGUI_SDLRENDERER_SOURCE)
  message(FATAL_ERROR "imgui_impl_sdlrenderer.cpp not found: install libimgui-dev, or -DTRACTION_BUILD_EDITOR=OFF")
endif()

# The backend as Debian ships it, without the project's warnings (not our code).
add_library(traction_imgui_sdlrenderer OBJECT ${TRACTION_IMGUI_SDLRENDERER_SOURCE})
target_include_directories(traction_imgui_sdlrenderer PRIVATE /usr/include/imgui/backends)
target_link_libraries(traction_imgui_sdlrenderer PRIVATE PkgConfig::IMGUI SDL2::SDL2)

add_library(traction_editor STATIC
  editor_app.cpp
  editor_document.cpp
  editor_note.cpp
  editor_panels.cpp
  editor_script.cpp
  editor_tools.cpp
  editor_view.cpp
  imgui_frame.cpp
  lap_trace.cpp
  level_background.cpp
  level_checks.cpp
  level_clipboard.cpp
  level_edits.cpp
  level_measure.cpp
  level_objects.cpp
  level_raster.cpp
  level_tracks.cpp
  level_transform.cpp
  level_snap.cpp
  test_drive.cpp
  test_run.cpp
  $<TARGET_OBJECTS:traction_imgui_sdlrenderer>)
add_library(traction::editor ALIAS traction_editor)
target_compile_definitions(traction_editor PRIVATE TRACTION_BUILDING_LIBRARY)  # data_paths.hpp
set_target_properties(traction_editor PROPERTIES EXPORT_NAME editor OUTPUT_NAME traction_editor)
target_include_directories(traction_editor PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/src/render        # canvas_impl.hpp: the frame's SDL renderer
  /usr/include/imgui/backends)
# libimgui.a needs libstb (stbtt_*) at link time: the static flags of imgui.pc.
target_link_libraries(traction_editor
  PUBLIC traction::render
  PRIVATE PkgConfig::IMGUI ${IMGUI_STATIC_LIBRARIES} SDL2::SDL2 Threads::Threads $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:traction_build_flags>)

# Installed as the package's component "editor" (find_package(traction
# COMPONENTS editor)): its consumers find Dear ImGui through pkg-config, as here.
install(TARGETS traction_editor
        EXPORT traction-editorTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

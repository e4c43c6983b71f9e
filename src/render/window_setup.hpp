#pragma once
// What the library's windows share (private to the renderer): SDL video and a
// window opened with the same refusals, and a test's scripted keys pushed
// into SDL's queue.
#include <SDL.h>

#include <cstdint>
#include <string>
#include <vector>

#include "traction/render/play_window.hpp"

namespace traction::render {

/// SDL video and one window; closed (and SDL quit) when it goes.
struct SdlWindow {
    SDL_Window* window = nullptr;
    SdlWindow() = default;
    SdlWindow(const SdlWindow&) = delete;
    SdlWindow& operator=(const SdlWindow&) = delete;
    ~SdlWindow();
};

/// Starts SDL video and opens the window; false with `error` ("no display: …")
/// when there is no display, SDL video does not start or the window cannot open.
bool openWindow(SdlWindow& w, const std::string& title, int width, int height, std::string& error);

/// Pushes the script's keys due by `frame` (from `next` on) as SDL key events.
void pushScriptedKeys(const std::vector<ScriptedKey>& script, std::size_t& next, std::uint64_t frame, SDL_Window* window);

}  // namespace traction::render

#pragma once
// The window around a PlaySession: SDL video, keyboard and game controllers,
// real-time fixed ticks with interpolated drawing and the HUD.
//
// Keys: Up/W throttle, Down/S brake, Left/A and Right/D steer, Space
// handbrake, Q reverse (automatic) or shift down, E drive or shift up,
// R restart, +/− (or the wheel) zoom, C follow, look-ahead or chase camera,
// M minimap, F frames per second, Esc quit. Gamepad: right trigger throttle, left trigger brake,
// left stick steer, B handbrake, left/right shoulder reverse/drive (shift),
// Start restart, Back quit.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "traction/render/play_session.hpp"
#include "traction/render/view.hpp"

namespace traction::render {

/// A key event a test injects into SDL's queue (SDL_PushEvent) before a tick.
struct ScriptedKey {
    std::uint64_t tick = 0;  ///< pushed just before this tick runs
    bool down = true;        ///< pressed, or released
    std::string key;         ///< an SDL key name: "Up", "W", "Space", "Escape", …
};

/// "TICK:down:KEY,TICK:up:KEY,…", e.g. "0:down:Up,90:up:Up". Throws
/// std::invalid_argument naming the bad item (an unknown key name too).
std::vector<ScriptedKey> parseKeyScript(const std::string& text);

struct PlayWindowOptions {
    int width = 1280, height = 720;   ///< window, px
    /// World shown top to bottom, m: at 50 m the buggy is about 70 px long in
    /// a 720 px window. +/− and the wheel zoom from there.
    double view_height_m = 50.0;
    CameraMode camera = CameraMode::Follow;  ///< C switches follow, look-ahead and chase
    Look look = Look::Game;                  ///< a game's: textured ground, shadows, fading marks
    bool minimap = true;                     ///< M shows or hides it
    bool fps = false;                        ///< F shows or hides the frame rate
    /// Written as a PNG when the window closes ("" for none): tests look at it.
    std::string screenshot;
    /// Quit after this many ticks. When set, or with a script, every loop runs
    /// exactly one tick (independent of the clock), so a run is repeatable.
    std::optional<std::uint64_t> max_ticks;
    std::vector<ScriptedKey> script;
    std::string title = "traction";
};

/// What a key does while held in a drive (arrows/WASD, Space), by its SDL
/// scancode (its physical position, so WASD works on any layout); false for
/// keys that are not held controls. Shared with the level editor's test drive.
bool controlForScancode(int scancode, Control& control);

/// Whether a display can be expected: $DISPLAY or $WAYLAND_DISPLAY set, or a
/// video driver named in $SDL_VIDEODRIVER (dummy, offscreen, kmsdrm, …).
bool displayAvailable();

/// Opens the window and plays until Esc, the window closing or max_ticks.
/// Returns 0, or 2 with `error` set when there is no display (SDL video or
/// the window cannot start).
int runPlayWindow(PlaySession& session, const PlayWindowOptions& options, std::string& error);

}  // namespace traction::render

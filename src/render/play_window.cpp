#include "traction/render/play_window.hpp"

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "canvas_impl.hpp"
#include "gamepads.hpp"
#include "window_setup.hpp"
#include "traction/render/play_overlay.hpp"
#include "traction/render/scene_renderer.hpp"

namespace traction::render {

namespace {

// The window's loop sleeps this long a frame when not tied to the clock, ms.
constexpr Uint32 kFrameSleepMs = 1;
// Zoom: each +/− or wheel notch shows this much more or less world, and the
// view's height stays within these, m.
constexpr double kZoomStep = 1.25;
constexpr double kMinViewHeight = 15.0, kMaxViewHeight = 400.0;
const char* const kHelp =
    "WASD DRIVE  SPACE HANDBRAKE  Q/E REVERSE/DRIVE  +/- ZOOM  C CAMERA  M MAP  F FPS  R RESTART  ESC QUIT";

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool envSet(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

}  // namespace

SdlWindow::~SdlWindow() {
    if (window) SDL_DestroyWindow(window);
    SDL_Quit();
}

bool openWindow(SdlWindow& w, const std::string& title, int width, int height, std::string& error) {
    if (!displayAvailable()) {
        error = "no display: neither DISPLAY nor WAYLAND_DISPLAY is set (for a run without one, "
                "set SDL_VIDEODRIVER=dummy or offscreen)";
        return false;
    }
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        error = std::string("no display: SDL video does not start: ") + SDL_GetError();
        return false;
    }
    w.window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, 0);
    if (!w.window) {
        error = std::string("no display: cannot open a window: ") + SDL_GetError();
        return false;
    }
    return true;
}

void pushScriptedKeys(const std::vector<ScriptedKey>& script, std::size_t& next, std::uint64_t frame, SDL_Window* window) {
    while (next < script.size() && script[next].tick <= frame) {
        const ScriptedKey& k = script[next++];
        SDL_Event e{};
        e.type = k.down ? SDL_KEYDOWN : SDL_KEYUP;
        e.key.state = k.down ? SDL_PRESSED : SDL_RELEASED;
        e.key.windowID = SDL_GetWindowID(window);
        e.key.keysym.sym = SDL_GetKeyFromName(k.key.c_str());
        e.key.keysym.scancode = SDL_GetScancodeFromKey(e.key.keysym.sym);
        SDL_PushEvent(&e);
    }
}

std::vector<ScriptedKey> parseKeyScript(const std::string& text) {
    std::vector<ScriptedKey> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = trim(text.substr(start, comma - start));
        start = comma + 1;
        if (item.empty()) continue;
        const std::size_t c1 = item.find(':');
        const std::size_t c2 = c1 == std::string::npos ? c1 : item.find(':', c1 + 1);
        if (c2 == std::string::npos)
            throw std::invalid_argument("key script item \"" + item + "\": expected TICK:down|up:KEY");
        ScriptedKey k;
        const std::string tick = item.substr(0, c1), action = item.substr(c1 + 1, c2 - c1 - 1);
        k.key = item.substr(c2 + 1);
        char* end = nullptr;
        const unsigned long long t = std::strtoull(tick.c_str(), &end, 10);
        if (tick.empty() || *end || tick[0] == '-')
            throw std::invalid_argument("key script item \"" + item + "\": \"" + tick + "\" is not a tick");
        k.tick = t;
        if (action == "down") k.down = true;
        else if (action == "up") k.down = false;
        else throw std::invalid_argument("key script item \"" + item + "\": \"" + action + "\" is neither down nor up");
        if (SDL_GetKeyFromName(k.key.c_str()) == SDLK_UNKNOWN)
            throw std::invalid_argument("key script item \"" + item + "\": unknown key \"" + k.key + "\"");
        out.push_back(k);
    }
    std::stable_sort(out.begin(), out.end(), [](const ScriptedKey& a, const ScriptedKey& b) { return a.tick < b.tick; });
    return out;
}

bool controlForScancode(int scancode, Control& c) {
    switch (static_cast<SDL_Scancode>(scancode)) {
        case SDL_SCANCODE_UP: case SDL_SCANCODE_W: c = Control::Throttle; return true;
        case SDL_SCANCODE_DOWN: case SDL_SCANCODE_S: c = Control::Brake; return true;
        case SDL_SCANCODE_LEFT: case SDL_SCANCODE_A: c = Control::SteerLeft; return true;
        case SDL_SCANCODE_RIGHT: case SDL_SCANCODE_D: c = Control::SteerRight; return true;
        case SDL_SCANCODE_SPACE: c = Control::Handbrake; return true;
        default: return false;
    }
}

bool displayAvailable() {
    return envSet("DISPLAY") || envSet("WAYLAND_DISPLAY") || envSet("SDL_VIDEODRIVER");
}

int runPlayWindow(PlaySession& session, const PlayWindowOptions& options, std::string& error) {
    SdlWindow w;
    if (!openWindow(w, options.title, options.width, options.height, error)) return 2;
    Gamepads pads;

    SceneOptions so;
    so.width = options.width;
    so.height = options.height;
    so.follow_view_height_m = options.view_height_m;
    so.look = options.look;
    SceneRenderer renderer(session.level(), so);
    PlayOverlay overlay(session.level(), options.width, options.height);
    PlayOverlayOptions shown;
    shown.help = kHelp;
    shown.minimap = options.minimap;
    shown.fps = options.fps;
    CameraMode camera = options.camera == CameraMode::Overview ? CameraMode::Follow : options.camera;
    auto zoom = [&](double factor) {
        renderer.setFollowViewHeight(std::clamp(renderer.followViewHeight() * factor, kMinViewHeight, kMaxViewHeight));
    };
    double fps = 0.0;  // smoothed
    session.onTick([&](const SceneSnapshot& s) { renderer.addSkidMarks(s); });
    session.onRestart([&] { renderer.clearSkidMarks(); });
    // The renderer goes when this returns; the session must not call it after.
    struct Unhook {
        PlaySession& s;
        ~Unhook() {
            s.onTick(nullptr);
            s.onRestart(nullptr);
        }
    } unhook{session};
    renderer.addSkidMarks(session.currentScene());

    // Scripted or tick-limited: one tick per loop, so the run does not depend
    // on the clock (tests). Otherwise real time drives the ticks.
    const bool fixed = options.max_ticks.has_value() || !options.script.empty();
    std::size_t next_key = 0;
    std::uint64_t steps = 0;  // ticks since the window opened (restarts included)
    const double freq = static_cast<double>(SDL_GetPerformanceFrequency());
    Uint64 last = SDL_GetPerformanceCounter();
    Uint64 last_frame = last;
    bool quit = false;
    while (!quit) {
        if (fixed) pushScriptedKeys(options.script, next_key, steps, w.window);
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
            switch (e.type) {
                case SDL_QUIT: quit = true; break;
                case SDL_WINDOWEVENT:
                    // Keys let go while the window was away would stay held.
                    if (e.window.event == SDL_WINDOWEVENT_FOCUS_LOST)
                        for (Control c : {Control::Throttle, Control::Brake, Control::SteerLeft,
                                          Control::SteerRight, Control::Handbrake})
                            session.setHeld(c, false);
                    break;
                case SDL_KEYDOWN:
                case SDL_KEYUP: {
                    const bool down = e.type == SDL_KEYDOWN;
                    const SDL_Scancode sc = e.key.keysym.scancode;
                    Control c{};
                    if (controlForScancode(sc, c)) {
                        session.setHeld(c, down);
                    } else if (down && !e.key.repeat) {
                        if (sc == SDL_SCANCODE_ESCAPE) quit = true;
                        else if (sc == SDL_SCANCODE_R) session.restart();
                        else if (sc == SDL_SCANCODE_Q) session.selectReverse(true);
                        else if (sc == SDL_SCANCODE_E) session.selectReverse(false);
                        else if (sc == SDL_SCANCODE_C)  // follow, look-ahead, chase (turned), follow …
                            camera = camera == CameraMode::Follow      ? CameraMode::LookAhead
                                     : camera == CameraMode::LookAhead ? CameraMode::Chase
                                                                       : CameraMode::Follow;
                        else if (sc == SDL_SCANCODE_M) shown.minimap = !shown.minimap;
                        else if (sc == SDL_SCANCODE_F) shown.fps = !shown.fps;
                    }
                    if (down && (sc == SDL_SCANCODE_MINUS || sc == SDL_SCANCODE_KP_MINUS)) zoom(kZoomStep);
                    if (down && (sc == SDL_SCANCODE_EQUALS || sc == SDL_SCANCODE_KP_PLUS)) zoom(1.0 / kZoomStep);
                    break;
                }
                case SDL_MOUSEWHEEL:
                    if (e.wheel.y != 0) zoom(std::pow(kZoomStep, -e.wheel.y));
                    break;
                default:
                    switch (pads.handle(e)) {
                        case Gamepads::Action::Restart: session.restart(); break;
                        case Gamepads::Action::Quit: quit = true; break;
                        case Gamepads::Action::Reverse: session.selectReverse(true); break;
                        case Gamepads::Action::Drive: session.selectReverse(false); break;
                        case Gamepads::Action::None: break;
                    }
                    break;
            }
        }
        if (const auto a = pads.analog()) session.setAnalog(*a);
        if (quit) break;

        if (fixed) {
            session.step();
            ++steps;
            if (options.max_ticks && steps >= *options.max_ticks) quit = true;
        } else {
            const Uint64 now = SDL_GetPerformanceCounter();
            steps += static_cast<std::uint64_t>(session.advance(static_cast<double>(now - last) / freq));
            last = now;
        }

        renderer.draw(session.drawScene(), camera, 0);
        Canvas& frame = renderer.frame();
        const Uint64 drawn = SDL_GetPerformanceCounter();
        if (drawn > last_frame) {
            const double now_fps = freq / static_cast<double>(drawn - last_frame);
            fps = fps == 0.0 ? now_fps : 0.9 * fps + 0.1 * now_fps;
        }
        last_frame = drawn;
        shown.fps_value = fps;
        overlay.draw(frame, session, renderer.view(), shown);
        frame.impl().flush();
        if (SDL_Surface* target = SDL_GetWindowSurface(w.window)) {
            SDL_BlitSurface(frame.impl().surface, nullptr, target, nullptr);
            SDL_UpdateWindowSurface(w.window);
        }
        if (!fixed) SDL_Delay(kFrameSleepMs);
    }
    if (!options.screenshot.empty()) renderer.frame().savePng(options.screenshot);
    return 0;
}

}  // namespace traction::render

#include "traction/render/race_window.hpp"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "canvas_impl.hpp"
#include "gamepads.hpp"
#include "window_setup.hpp"
#include "traction/render/palette.hpp"
#include "traction/render/scene.hpp"
#include "traction/render/scene_renderer.hpp"

namespace traction::render {

namespace {

constexpr Rgba kBand{0, 0, 0, 170};
constexpr Rgba kText{255, 255, 255, 255};
// The lines' text scale and the space between them, px.
constexpr int kTextScale = 2, kLineGap = 4;

/// Held keys and a controller's axes as one input (the larger pedal wins,
/// the keys steer when they are held).
struct Controls {
    bool throttle = false, brake = false, left = false, right = false, handbrake = false;
    bool reverse = false;
    AnalogInput pad;
    DriverInput input() const {
        DriverInput in;
        in.throttle = std::max(throttle ? 1.0 : 0.0, pad.throttle);
        in.brake = std::max(brake ? 1.0 : 0.0, pad.brake);
        in.handbrake = std::max(handbrake ? 1.0 : 0.0, pad.handbrake);
        in.steer = (left || right) ? (right ? 1.0 : 0.0) - (left ? 1.0 : 0.0) : pad.steer;
        in.reverse = reverse;
        return in;
    }
    void set(Control c, bool down) {
        switch (c) {
            case Control::Throttle: throttle = down; break;
            case Control::Brake: brake = down; break;
            case Control::SteerLeft: left = down; break;
            case Control::SteerRight: right = down; break;
            case Control::Handbrake: handbrake = down; break;
        }
    }
};

// Along the bottom, where the car's own dials (top left) are not.
void drawLines(Canvas& c, const std::vector<std::string>& lines) {
    if (lines.empty()) return;
    const int h = Canvas::textHeight(kTextScale) + kLineGap;
    const int band = h * static_cast<int>(lines.size()) + 12;
    c.fillRect(RectI{0, c.height() - band, c.width(), band}, kBand);
    for (std::size_t i = 0; i < lines.size(); ++i)
        c.text(8, c.height() - band + 8 + h * static_cast<int>(i), lines[i], kText, kTextScale);
}

}  // namespace

int runRaceWindow(LiveRace& race, const RaceWindowOptions& options, std::string& error) {
    SdlWindow w;
    if (!openWindow(w, options.title, options.width, options.height, error)) return 2;
    Gamepads pads;
    std::unique_ptr<SceneRenderer> renderer;
    Canvas blank(options.width, options.height);
    Controls controls;
    std::size_t next_key = 0;
    std::uint64_t frames = 0;
    bool quit = false, over = false, shot_at_tick = false;
    auto over_since = std::chrono::steady_clock::now();
    while (!quit) {
        pushScriptedKeys(options.script, next_key, frames, w.window);
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
            switch (e.type) {
                case SDL_QUIT: quit = true; break;
                case SDL_WINDOWEVENT:
                    if (e.window.event == SDL_WINDOWEVENT_FOCUS_LOST) controls = Controls{};
                    break;
                case SDL_KEYDOWN:
                case SDL_KEYUP: {
                    const bool down = e.type == SDL_KEYDOWN;
                    const SDL_Scancode sc = e.key.keysym.scancode;
                    Control c{};
                    if (controlForScancode(sc, c)) controls.set(c, down);
                    else if (down && !e.key.repeat) {
                        if (sc == SDL_SCANCODE_ESCAPE) quit = true;
                        else if (sc == SDL_SCANCODE_RETURN || sc == SDL_SCANCODE_KP_ENTER) race.confirm();
                        else if (sc == SDL_SCANCODE_Q) controls.reverse = true;
                        else if (sc == SDL_SCANCODE_E) controls.reverse = false;
                    }
                    break;
                }
                case SDL_CONTROLLERBUTTONDOWN:
                    if (e.cbutton.button == SDL_CONTROLLER_BUTTON_A || e.cbutton.button == SDL_CONTROLLER_BUTTON_START) race.confirm();
                    [[fallthrough]];
                default:
                    switch (pads.handle(e)) {
                        case Gamepads::Action::Quit: quit = true; break;
                        case Gamepads::Action::Reverse: controls.reverse = true; break;
                        case Gamepads::Action::Drive: controls.reverse = false; break;
                        case Gamepads::Action::Restart:  // Start confirms (above): no restart in a shared race
                        case Gamepads::Action::None: break;
                    }
                    break;
            }
        }
        if (const auto a = pads.analog()) controls.pad = *a;
        race.setInput(controls.input());
        if (!over && !race.update()) {
            over = true;
            over_since = std::chrono::steady_clock::now();
        }
        if (over && std::chrono::duration<double>(std::chrono::steady_clock::now() - over_since).count() >= options.linger_s) quit = true;

        Canvas* frame = &blank;
        if (const World* world = race.world()) {
            if (!renderer) {
                SceneOptions so;
                so.width = options.width;
                so.height = options.height;
                so.follow_view_height_m = options.view_height_m;
                renderer = std::make_unique<SceneRenderer>(race.level(), so);
            }
            const SceneSnapshot scene = captureScene(*world);
            const std::vector<VehicleId> cars = world->vehicles();
            std::size_t focus = 0;
            for (std::size_t i = 0; i < cars.size(); ++i)
                if (cars[i] == race.focus()) focus = i;
            renderer->addSkidMarks(scene);
            renderer->draw(scene, CameraMode::Follow, focus);
            frame = &renderer->frame();
        } else {
            blank.clear(Rgb{24, 28, 32});
        }
        drawLines(*frame, race.lines());
        if (!shot_at_tick && options.screenshot_tick > 0 && race.world() && race.world()->tick() >= options.screenshot_tick &&
            !options.screenshot_at_tick.empty()) {
            frame->savePng(options.screenshot_at_tick);
            shot_at_tick = true;
        }
        frame->impl().flush();
        if (SDL_Surface* target = SDL_GetWindowSurface(w.window)) {
            SDL_BlitSurface(frame->impl().surface, nullptr, target, nullptr);
            SDL_UpdateWindowSurface(w.window);
        }
        ++frames;
        // The race keeps its own clock; the window draws at most about 120 frames a second.
        std::this_thread::sleep_for(std::chrono::milliseconds(4));
    }
    if (!options.screenshot.empty()) (renderer ? renderer->frame() : blank).savePng(options.screenshot);
    return 0;
}

}  // namespace traction::render

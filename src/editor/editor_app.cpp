// The editor's frame loop: SDL events to ImGui and the tools, the panels, the
// level view and its overlays drawn into one software canvas, and that canvas
// shown in the window. Headless, the same frames are drawn and not shown.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "canvas_impl.hpp"
#include "editor_impl.hpp"
#include "frame_pace.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/play_window.hpp"

namespace traction::editor {

namespace {

render::LevelArtOptions editorArt() {
    render::LevelArtOptions o;
    o.spawns = true;
    o.driving_line = true;
    o.labels = true;
    o.dynamic_props = true;
    o.slopes = true;
    return o;
}

}  // namespace

Editor::Impl::Impl(EditorDocument d, EditorOptions o) : doc(std::move(d)), opt(std::move(o)) {
    paint_surface = std::max(0, doc.level().findSurface("asphalt"));
    vehicle_choices = {"buggy", "buggy_v8", "boxster_s"};
    if (std::find(vehicle_choices.begin(), vehicle_choices.end(), opt.vehicle) == vehicle_choices.end())
        vehicle_choices.push_back(opt.vehicle);
}

Editor::Impl::~Impl() {
    test_run.reset();  // cancels and joins its worker
    drive.reset();
    gui.reset();
    dropBackground();  // its texture lives in the frame's renderer
    raster.reset();
    frame.reset();
    if (window) SDL_DestroyWindow(window);
    // Only what this editor started: another editor (or the game) may use SDL.
    if (sdl_started) SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

bool Editor::Impl::start(std::string& error) {
    if (opt.headless) {
        SDL_SetHint(SDL_HINT_VIDEODRIVER, "dummy");
        // A script run has no one to ask to save: SIGTERM and SIGINT keep
        // their default and end it (SDL's handlers turned them into a quit
        // event no script loop reads, so a long run ignored them; issue 24).
        // A window keeps SDL's handlers: a quit there asks to save first.
        SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    }
    else if (!render::displayAvailable()) {
        error = "no display: neither DISPLAY nor WAYLAND_DISPLAY is set (to run a script without one, use --script)";
        return false;
    }
    // The frame is drawn in software (a canvas) and only copied to the
    // window: SDL's default on X11 tried a GL-textured window surface, which
    // on a machine without a GPU (Mesa's llvmpipe) cost ~5 ms of CPU a frame
    // more than the copy (7.1 against 2.4 ms a frame under Xvfb; 2.1 ms
    // headless: docs/performance.md, "Editor"). The environment's
    // SDL_FRAMEBUFFER_ACCELERATION still wins.
    if (!opt.headless) SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        error = std::string("no display: SDL video does not start: ") + SDL_GetError();
        return false;
    }
    sdl_started = true;
    const Uint32 flags = opt.headless ? SDL_WINDOW_HIDDEN : 0;
    window = SDL_CreateWindow("traction edit", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, opt.width, opt.height, flags);
    if (!window) {
        error = std::string("no display: cannot open a window: ") + SDL_GetError();
        return false;
    }
    // Typing into fields needs SDL's text events (not on by default with every driver).
    SDL_StartTextInput();
    frame = std::make_unique<render::Canvas>(opt.width, opt.height);
    raster = std::make_unique<LevelRaster>(opt.width, opt.height, editorArt());
    gui = std::make_unique<ImguiFrame>(window, frame->impl().renderer);
    fitLevel();
    runFrame();  // so the panels are laid out before the first event
    return true;
}

const LevelDef& Editor::Impl::displayLevel() {
    if (display_revision != doc.revision()) {
        display = doc.level();
        display.regions.erase(std::remove_if(display.regions.begin(), display.regions.end(),
                                             [](const LevelRegion& r) { return regionHidden(r); }),
                              display.regions.end());
        display_revision = doc.revision();
    }
    return display;
}

void Editor::Impl::say(const std::string& message) {
    status = message;
    messages.push_back(message);
}

void Editor::Impl::updateTitle() {
    if (!window) return;
    const LevelDef& l = doc.level();
    std::string t = "traction edit: " + (l.name.empty() ? std::string("(unnamed)") : l.name) + " - " +
                    (doc.path().empty() ? doc.label() + " (a copy: Save As)" : doc.path());
    if (doc.modified()) t = "* " + t;
    if (SDL_GetWindowTitle(window) != t) SDL_SetWindowTitle(window, t.c_str());
}

void Editor::Impl::handleEvent(const SDL_Event& e) {
    // Esc stops a test run, whatever had the keyboard (issue 35: F7 could
    // not be stopped), and only that: a field being typed in keeps its text.
    if ((test_run || watching) && modal == Modal::None && !drive && e.type == SDL_KEYDOWN &&
        e.key.keysym.sym == SDLK_ESCAPE) {
        if (test_run) cancelRun();
        else toggleWatch();
        return;
    }
    gui->processEvent(e);
    if (e.type == SDL_QUIT) {
        if (drive) stopDrive();
        askUnsaved(AfterUnsaved::Quit);
        return;
    }
    if (e.type == SDL_KEYDOWN || e.type == SDL_KEYUP) mods = e.key.keysym.mod;
    if (drive) {  // the keyboard drives; Esc comes back
        if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE) stopDrive();
        else if (e.type == SDL_KEYDOWN || e.type == SDL_KEYUP)
            drive->key(e.key.keysym.scancode, e.type == SDL_KEYDOWN, e.key.repeat != 0);
        else if (drive->controller(e)) stopDrive();
        return;
    }
    if (modal != Modal::None) return;  // the dialog has it
    // The panels are fixed round the level view, so where the mouse is says
    // whether it is over them, even for a press that arrives in the same
    // frame as the move to it (ImGui's own hover flag is a frame old).
    auto overGui = [&](int x, int y) {
        const render::RectI vp = viewport();
        const bool in_view = x >= vp.x && y >= vp.y && x < vp.x + vp.w && y < vp.y + vp.h;
        return drag.kind == DragKind::None && (!in_view || gui->popupOpen());
    };
    switch (e.type) {
        case SDL_MOUSEMOTION:
            mouse_x = e.motion.x;
            mouse_y = e.motion.y;
            mouseMove(e.motion.x, e.motion.y);
            break;
        case SDL_MOUSEBUTTONDOWN:
            mouse_x = e.button.x;
            mouse_y = e.button.y;
            if (!overGui(e.button.x, e.button.y)) mouseDown(e.button.button, e.button.x, e.button.y, e.button.clicks);
            break;
        case SDL_MOUSEBUTTONUP:
            mouseUp(e.button.button, e.button.x, e.button.y);
            break;
        case SDL_MOUSEWHEEL:
            if (mouse_x >= 0 && !overGui(mouse_x, mouse_y)) wheel(e.wheel.y, mouse_x, mouse_y);
            break;
        case SDL_KEYDOWN:
            if (e.key.keysym.sym == SDLK_SPACE) space_held = true;
            // The function keys (F5 drive, F6 lap, F7 race) whatever panel
            // had focus (issue 35: F7 did nothing after typing in a field);
            // the others go to a field being typed in.
            if (!gui->wantsKeyboard() || (e.key.keysym.sym >= SDLK_F1 && e.key.keysym.sym <= SDLK_F12))
                shortcut(e.key.keysym);
            break;
        case SDL_KEYUP:
            if (e.key.keysym.sym == SDLK_SPACE) space_held = false;
            break;
        case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_LEAVE) mouse_x = mouse_y = -1;
            if (e.window.event == SDL_WINDOWEVENT_FOCUS_LOST && drive)
                for (int sc : {SDL_SCANCODE_UP, SDL_SCANCODE_DOWN, SDL_SCANCODE_LEFT, SDL_SCANCODE_RIGHT, SDL_SCANCODE_SPACE})
                    drive->key(sc, false, false);
            break;
        default: break;
    }
}

void Editor::Impl::runFrame() {
    SDL_Event e;
    while (SDL_PollEvent(&e)) handleEvent(e);

    const Uint64 now = SDL_GetPerformanceCounter();
    const double seconds = last_counter == 0 ? 0.0
                                             : static_cast<double>(now - last_counter) /
                                                   static_cast<double>(SDL_GetPerformanceFrequency());
    last_counter = now;

    pollRun();
    if (watching) {
        // Headless, a frame is a 60th of a second, as a drive's tick: scripts see the same.
        watch_s += (opt.headless ? 1.0 / 60.0 : std::min(seconds, 0.1)) * watch_speed;
        if (watch_s >= race_frames.seconds()) {
            watching = false;
            say("watched to the end of the run");
        }
    }
    gui->beginFrame();
    if (drive) {
        drive->advance(seconds, opt.headless);
        drive->draw(*frame);
        modals();
    } else {
        buildUi();
        drawLevelView();
        drawOverlays();
    }
    gui->endFrame();
    frame->impl().blend = SDL_BLENDMODE_INVALID;  // ImGui's backend set its own
    frame->impl().flush();
    ++frames;
    present();
    updateTitle();
    frame_ms = static_cast<double>(SDL_GetPerformanceCounter() - now) * 1000.0 /
               static_cast<double>(SDL_GetPerformanceFrequency());
}

void Editor::Impl::present() {
    if (opt.headless || !window) return;
    if (SDL_Surface* target = SDL_GetWindowSurface(window)) {
        SDL_BlitSurface(frame->impl().surface, nullptr, target, nullptr);
        SDL_UpdateWindowSurface(window);
    }
}

// ---- the public face -----------------------------------------------------------

Editor::Editor(EditorDocument document, EditorOptions options)
    : impl_(std::make_unique<Impl>(std::move(document), std::move(options))) {}

Editor::~Editor() = default;

bool Editor::start(std::string& error) { return impl_->start(error); }

void Editor::run() {
    Impl& m = *impl_;
    int settle = kSettleFrames;
    while (!m.quit) {
        // Idle: no frame until something happens (frame_pace.hpp). A drive
        // runs on; a test run draws its progress; a drag, held still, idles.
        const FramePace pace = framePace(m.drive != nullptr, m.test_run || m.watching, settle);
        settle = pace.settle;
        if (pace.wait == FramePace::Wait::Run) SDL_WaitEventTimeout(nullptr, pace.wait_ms);
        else if (pace.wait == FramePace::Wait::Idle && SDL_WaitEventTimeout(nullptr, pace.wait_ms)) settle = kSettleFrames;
        m.runFrame();
    }
}

void Editor::frame() { impl_->runFrame(); }

EditorDocument& Editor::document() { return impl_->doc; }
const EditorDocument& Editor::document() const { return impl_->doc; }
const render::Canvas& Editor::picture() const { return *impl_->frame; }
const render::View& Editor::view() const { return impl_->view; }
const std::vector<std::string>& Editor::messages() const { return impl_->messages; }
bool Editor::finished() const { return impl_->quit; }
std::uint64_t Editor::framesDrawn() const { return impl_->frames; }

}  // namespace traction::editor

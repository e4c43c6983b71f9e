#include "test_drive.hpp"

#include <SDL.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "editor_impl.hpp"
#include "traction/limits.hpp"
#include "traction/race.hpp"
#include "traction/race_driver.hpp"
#include "traction/render/play_overlay.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/render/play_window.hpp"
#include "traction/replay.hpp"
#include "traction/vehicle_io.hpp"

namespace fs = std::filesystem;

namespace traction::editor {

namespace {

render::SceneOptions sceneOptions(int width, int height) {
    render::SceneOptions o;
    o.width = width;
    o.height = height;
    o.follow_view_height_m = 50.0;  // as traction play: the car clearly a car
    return o;
}

// The AI lap's time limit, s of game time.
constexpr double kAutopilotSeconds = 600.0;

// A test drive starts at once: a designer tries the level, no race countdown.
render::PlayConfig testDriveConfig() {
    render::PlayConfig c;
    c.countdown_s = 0.0;
    return c;
}

}  // namespace

TestDrive::TestDrive(std::shared_ptr<const LevelDef> level, const std::string& vehicle, int width, int height)
    : level_(level),
      vehicle_(std::make_shared<const VehicleDef>(loadVehicle(vehicle))),
      vehicle_name_(vehicle),
      session_(level, vehicle_, testDriveConfig()),
      renderer_(level, sceneOptions(width, height)),
      overlay_(level, width, height) {
    session_.onTick([this](const render::SceneSnapshot& s) { renderer_.addSkidMarks(s); });
    session_.onRestart([this] { renderer_.clearSkidMarks(); });
    renderer_.addSkidMarks(session_.currentScene());
}

bool TestDrive::key(int scancode, bool down, bool repeat) {
    render::Control c{};
    if (render::controlForScancode(scancode, c)) {
        session_.setHeld(c, down);
        return true;
    }
    if (!down || repeat) return false;
    switch (scancode) {
        case SDL_SCANCODE_R: session_.restart(); return true;
        case SDL_SCANCODE_Q: session_.selectReverse(true); return true;
        case SDL_SCANCODE_E: session_.selectReverse(false); return true;
        default: return false;
    }
}

bool TestDrive::controller(const SDL_Event& e) {
    switch (pads_.handle(e)) {
        case render::Gamepads::Action::Quit: return true;
        case render::Gamepads::Action::Restart: session_.restart(); break;
        case render::Gamepads::Action::Reverse: session_.selectReverse(true); break;
        case render::Gamepads::Action::Drive: session_.selectReverse(false); break;
        case render::Gamepads::Action::None: break;
    }
    return false;
}

void TestDrive::advance(double seconds, bool fixed) {
    if (const auto a = pads_.analog()) session_.setAnalog(*a);
    if (fixed) session_.step();
    else session_.advance(seconds);
}

void TestDrive::draw(render::Canvas& frame) {
    renderer_.draw(session_.drawScene(), render::CameraMode::Follow, 0);
    render::Canvas& f = renderer_.frame();
    render::PlayOverlayOptions shown;
    shown.help = "TEST DRIVE  WASD DRIVE  SPACE HANDBRAKE  Q/E REVERSE/DRIVE  R RESTART  ESC BACK TO EDITING";
    overlay_.draw(f, session_, renderer_.view(), shown);
    frame.blit(f, {0, 0, f.width(), f.height()}, {0, 0, frame.width(), frame.height()});
}

// ---- the editor's side ---------------------------------------------------------

void Editor::Impl::startDrive() {
    if (!doc.problems().empty()) {
        say("cannot drive: the level has " + std::to_string(doc.problems().size()) +
            " problem(s); see the check list");
        return;
    }
    try {
        drive = std::make_unique<TestDrive>(doc.shared(), opt.vehicle, frame->width(), frame->height());
    } catch (const std::exception& e) {
        say(std::string("cannot drive: ") + e.what());
        return;
    }
    cancelDraft();
    drag = Drag{};
    say("test drive with " + opt.vehicle + ": Esc comes back to editing");
}

void Editor::Impl::stopDrive() {
    if (!drive) return;
    render::PlaySession& s = drive->session();
    if (s.ticks() > 0) {
        last_drive = std::make_shared<const ReplayDef>(s.recordedReplay("level.json", drive->vehicleName()));
        last_drive_level = drive->level();
        last_drive_vehicle = drive->vehicleName();
        char buf[160];
        std::snprintf(buf, sizeof buf, "test drive over: %.1f s, %d lap(s); File > Save test drive saves it as a replay",
                      static_cast<double>(s.ticks()) * s.world().dt(), s.world().progress(s.vehicle()).laps);
        say(buf);
    } else {
        say("test drive over");
    }
    drive.reset();
}

void Editor::Impl::showLap(LapTrace trace, const RaceCourse& course, const std::string& what) {
    trace.racing_line = course.line.points;
    trace.what = what;
    lap = std::make_unique<LapTrace>(std::move(trace));
}

std::vector<DesignWarning> Editor::Impl::checks() {
    if (design_revision != doc.revision() && !(doc.inGesture() && design_revision != ~std::uint64_t{0})) {
        design_warnings = designWarnings(doc.level());
        design_revision = doc.revision();
    }
    std::vector<DesignWarning> all = design_warnings;
    if (run_revision == doc.revision()) all.insert(all.end(), run_warnings.begin(), run_warnings.end());
    return all;
}

bool Editor::Impl::startRun(bool lap_only) {
    const std::string what = lap_only ? "AI lap" : "AI race";
    if (test_run) {
        say(what + ": a test run is going (" + test_run_what + "); Esc cancels it");
        return false;
    }
    if (!doc.problems().empty()) {
        say(what + ": the level has " + std::to_string(doc.problems().size()) + " problem(s); see the check list");
        return false;
    }
    TestRunRequest req;
    req.lap = lap_only;
    req.level = doc.shared();
    req.vehicle_ref = opt.vehicle;
    try {
        req.vehicle = std::make_shared<const VehicleDef>(loadVehicle(opt.vehicle));
    } catch (const std::exception& e) {
        say(what + ": " + e.what());
        return false;
    }
    if (lap_only) {
        // One AI driver (docs/ai.md), one lap from spawn 0: as traction race --cars 1 --laps 1.
        req.config.cars = 1;
        req.config.laps = 1;
        req.config.max_seconds = kAutopilotSeconds;
    } else {
        // As traction race LEVEL --cars N --laps L: the spawns, then a grid behind them.
        req.config.cars = std::clamp(opt.race_cars, 1, static_cast<int>(limits::kDefaultMaxCars));
        req.config.laps = std::clamp(opt.race_laps, 1, 100);
    }
    char buf[160];
    if (lap_only) std::snprintf(buf, sizeof buf, "AI lap with %s", opt.vehicle.c_str());
    else std::snprintf(buf, sizeof buf, "AI race of %d %s, %d lap(s)", req.config.cars, opt.vehicle.c_str(), req.config.laps);
    test_run_what = buf;
    race_frames = RaceFrames{};
    watching = false;
    test_run_revision = doc.revision();
    test_run = std::make_unique<TestRun>(std::move(req));
    say(test_run_what + ": running (Esc cancels)");
    return true;
}

bool Editor::Impl::setTargetTimes() {
    const std::string what = "target times";
    if (!doc.problems().empty()) {
        say(what + ": the level has " + std::to_string(doc.problems().size()) + " problem(s); see the check list");
        return false;
    }
    try {
        // The prediction `traction laptime LEVEL --vehicle V` prints: the
        // racing line's speed plan at full skill (~0.1 s: no worker needed).
        const VehicleDef vehicle = loadVehicle(opt.vehicle);
        const std::shared_ptr<const RaceCourse> course = computeCourse(doc.level(), vehicle);
        if (course->line.gate_misses > 0) {
            say(what + ": the racing line for " + opt.vehicle + " misses " + std::to_string(course->line.gate_misses) +
                " checkpoint(s): no lap to predict");
            return false;
        }
        const double predicted = RaceDriver(course, RaceDriverConfig{1.0}).plan().lap_time_s;
        const LevelTargetTimes t = targetTimesFromLap(predicted, opt.vehicle);
        doc.edit("set target times", [&](LevelDef& l) { l.target_times = t; });
        char buf[200];
        std::snprintf(buf, sizeof buf, "target times from the predicted lap %.2f s with %s: gold %s, silver %s, bronze %s",
                      predicted, opt.vehicle.c_str(), render::raceClock(t.gold_s).c_str(), render::raceClock(t.silver_s).c_str(),
                      render::raceClock(t.bronze_s).c_str());
        say(buf);
        return true;
    } catch (const RacingLineError& e) {
        say(what + ": the level gives no racing line: " + e.what());
    } catch (const std::exception& e) {
        say(what + ": " + e.what());
    }
    return false;
}

void Editor::Impl::toggleWatch() {
    if (watching) {
        watching = false;
        say("watching stopped");
        return;
    }
    if (test_run || race_frames.frames() < 2) {
        say(test_run ? "F8 watches the run once it is over" : "nothing to watch yet: F6 or F7 runs the AI first");
        return;
    }
    watching = true;
    watch_s = 0.0;
    char buf[120];
    std::snprintf(buf, sizeof buf, "watching the run at x%d: %.1f s of race (F8 or Esc stops)", watch_speed,
                  race_frames.seconds());
    say(buf);
}

void Editor::Impl::runAutopilot() { startRun(true); }

void Editor::Impl::runAIRace() { startRun(false); }

void Editor::Impl::cancelRun() {
    if (!test_run || test_run->cancelling()) return;
    test_run->cancel();
    say(test_run_what + ": cancelling");
}

void Editor::Impl::pollRun() {
    if (!test_run) return;
    test_run->framesSince(race_frames.frames(), race_frames);
    if (!test_run->done()) return;
    test_run->framesSince(race_frames.frames(), race_frames);  // those of its last ticks
    const TestRunRequest req = test_run->request();  // a copy: the run goes below
    const bool lap_only = req.lap;
    const int cars = req.config.cars, laps = req.config.laps;
    const TestRunProgress p = test_run->progress();
    TestRunOutcome out = test_run->take();
    test_run.reset();
    const std::string what = lap_only ? "AI lap" : "AI race";
    if (!out.error.empty()) {
        say(what + ": " + out.error);
        return;
    }
    if (out.cancelled) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s: cancelled after %.1f s of race (%.0f %% done); nothing kept on the map",
                      test_run_what.c_str(), p.race_s, p.fraction * 100.0);
        say(buf);
        race_frames = RaceFrames{};
        return;
    }
    const RaceResult& r = out.result;
    // What the run shows of the level that the live checks cannot: where its
    // racing line leaves the road, and the grid places a race adds.
    std::vector<DesignWarning> found = racingLineWarnings(*req.level, out.course->line.points);
    if (!lap_only && cars > static_cast<int>(req.level->spawns.size())) try {
            for (DesignWarning& w : gridWarnings(*req.level, gridPoses(*req.level, out.course->line, *req.vehicle, cars)))
                if (w.where == "/spawns") found.push_back(std::move(w));  // the spawns: the live check's
        } catch (const std::exception&) {
            // No room for the grid: the race itself said so.
        }
    if (doc.revision() == test_run_revision) {  // else the level changed meanwhile: they would mislead
        run_warnings = found;
        run_revision = test_run_revision;
    }
    std::string checked;
    if (!found.empty())
        checked = "; " + found.front().detail +
                  (found.size() > 1 ? " (" + std::to_string(found.size() - 1) + " more in the check list)" : "");
    if (lap_only) {
        const RaceCarResult& c = r.cars[0];
        char buf[200];
        if (c.finished)
            std::snprintf(buf, sizeof buf, "AI lap with %s: 1 lap in %.2f s (predicted flying lap %.2f s)",
                          req.vehicle_ref.c_str(), c.lap_times_s[0], r.predicted_lap_s);
        else
            std::snprintf(buf, sizeof buf, "AI lap with %s: %s", req.vehicle_ref.c_str(), c.why_not.c_str());
        say(buf + checked);
        if (!out.traces.empty()) showLap(std::move(out.traces[0]), *out.course, std::string(buf) + "; X clears the lap from the map");
        return;
    }
    say(raceSummary(r, req.vehicle_ref, cars, laps) + checked);
    const int shown = r.order.front();
    if (static_cast<std::size_t>(shown) < out.traces.size()) {
        const RaceCarResult& c = r.cars[static_cast<std::size_t>(shown)];
        showLap(std::move(out.traces[static_cast<std::size_t>(shown)]), *out.course,
                std::string(c.finished ? "the winner's race, car " : "the leader's race, car ") +
                    std::to_string(c.car + 1) + "; X clears it from the map");
    }
}

void Editor::Impl::saveDriveReplay(const std::string& path) {
    if (!last_drive) {
        say("no test drive to save yet (F5 drives)");
        return;
    }
    // The replay must find the level it was driven on: the level file when
    // that is what was driven, else the driven level written beside the replay.
    const fs::path out = fs::absolute(path);
    std::string level_ref;
    std::string error;
    const bool on_disk = !doc.path().empty() && !doc.modified() && *last_drive_level == doc.level();
    if (on_disk) {
        level_ref = fs::relative(fs::absolute(doc.path()), out.parent_path()).generic_string();
    } else {
        const fs::path level_file = out.parent_path() / (out.stem().string() + ".level.json");
        std::string text;
        try {
            text = saveLevelText(*last_drive_level);
        } catch (const std::exception& e) {
            say(std::string("cannot save the replay's level: ") + e.what());
            return;
        }
        if (!writeFileAtomically(level_file.string(), text, error)) {
            say(error);
            return;
        }
        level_ref = level_file.filename().string();
    }
    ReplayDef r = *last_drive;
    r.level = level_ref;
    if (isPathReference(last_drive_vehicle))
        for (ReplayCar& c : r.cars)
            c.vehicle = fs::relative(fs::absolute(last_drive_vehicle), out.parent_path()).generic_string();
    if (!writeFileAtomically(path, saveReplay(r), error)) {
        say(error);
        return;
    }
    say("test drive saved to " + path + " (traction run " + path + " plays it back)" +
        (on_disk ? "" : "; its level is beside it as " + level_ref));
}

}  // namespace traction::editor

#include "test_drive.hpp"

#include <SDL.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "editor_impl.hpp"
#include "traction/limits.hpp"
#include "traction/race.hpp"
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

std::shared_ptr<const RaceCourse> Editor::Impl::aiCourse(const std::string& what,
                                                          std::shared_ptr<const VehicleDef>& vehicle) {
    if (!doc.problems().empty()) {
        say(what + ": the level has " + std::to_string(doc.problems().size()) + " problem(s); see the check list");
        return nullptr;
    }
    vehicle = std::make_shared<const VehicleDef>(loadVehicle(opt.vehicle));  // LoadError: the caller says it
    try {
        return computeCourse(*doc.shared(), *vehicle);
    } catch (const RacingLineError& e) {
        say(what + ": the level gives no racing line: " + e.what());
        return nullptr;
    }
}

std::function<void(World&)> Editor::Impl::traceCars(std::vector<LapTrace>& traces) {
    return [&traces](World& w) {
        const std::vector<VehicleId> ids = w.vehicles();
        if (traces.size() < ids.size()) traces.resize(ids.size());
        for (std::size_t k = 0; k < ids.size(); ++k) addSample(traces[k], lapSample(w.state(ids[k]), w.input(ids[k])));
    };
}

void Editor::Impl::showLap(LapTrace trace, const RaceCourse& course, const std::string& what) {
    trace.racing_line = course.line.points;
    trace.what = what;
    lap = std::make_unique<LapTrace>(std::move(trace));
}

void Editor::Impl::runAutopilot() {
    try {
        std::shared_ptr<const VehicleDef> vehicle;
        const std::shared_ptr<const RaceCourse> course = aiCourse("AI lap", vehicle);
        if (!course) return;
        // One AI driver (docs/ai.md), one lap from spawn 0: as traction race --cars 1 --laps 1.
        RaceConfig cfg;
        cfg.cars = 1;
        cfg.laps = 1;
        cfg.max_seconds = kAutopilotSeconds;
        std::vector<LapTrace> traces;
        cfg.after_tick = traceCars(traces);
        const RaceResult r = runRace("level.json", doc.shared(), opt.vehicle, vehicle, cfg, course);
        const RaceCarResult& c = r.cars[0];
        char buf[200];
        if (c.finished)
            std::snprintf(buf, sizeof buf, "AI lap with %s: 1 lap in %.2f s (predicted flying lap %.2f s)",
                          opt.vehicle.c_str(), c.lap_times_s[0], r.predicted_lap_s);
        else
            std::snprintf(buf, sizeof buf, "AI lap with %s: %s", opt.vehicle.c_str(), c.why_not.c_str());
        say(buf);
        showLap(std::move(traces[0]), *course, std::string(buf) + "; X clears the lap from the map");
    } catch (const std::exception& e) {
        say(std::string("AI lap: ") + e.what());
    }
}

void Editor::Impl::runAIRace() {
    try {
        std::shared_ptr<const VehicleDef> vehicle;
        const std::shared_ptr<const RaceCourse> course = aiCourse("AI race", vehicle);
        if (!course) return;
        // As traction race LEVEL --cars N --laps L: the spawns, then a grid behind them.
        RaceConfig cfg;
        cfg.cars = std::clamp(opt.race_cars, 1, static_cast<int>(limits::kDefaultMaxCars));
        cfg.laps = std::clamp(opt.race_laps, 1, 100);
        std::vector<LapTrace> traces;
        cfg.after_tick = traceCars(traces);
        const RaceResult r = runRace("level.json", doc.shared(), opt.vehicle, vehicle, cfg, course);
        int finished = 0, walls = 0, cars = 0;
        double stuck = 0.0;
        const RaceCarResult* out = nullptr;  // the first car that did not finish
        for (const RaceCarResult& c : r.cars) {
            finished += c.finished;
            walls += c.wall_contacts;
            cars += c.car_contacts;
            stuck = std::max(stuck, c.stuck_s);
            if (!c.finished && !out) out = &c;
        }
        const RaceCarResult& first = r.cars[static_cast<std::size_t>(r.order[0])];
        const RaceCarResult& last = r.cars[static_cast<std::size_t>(r.order.back())];
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "AI race of %d %s, %d lap(s): %d of %d finished; winner car %d in %.2f s, last +%.2f s; "
                      "%d wall and %d car contact(s); most stuck %.1f s",
                      cfg.cars, opt.vehicle.c_str(), cfg.laps, finished, cfg.cars, first.car + 1, first.total_s,
                      last.total_s - first.total_s, walls, cars / 2, stuck);
        std::string msg = buf;
        if (out) msg += "; car " + std::to_string(out->car + 1) + " did not finish: " + out->why_not;
        say(msg);
        showLap(std::move(traces[static_cast<std::size_t>(r.order[0])]), *course,
                "the winner's race, car " + std::to_string(first.car) + "; X clears it from the map");
    } catch (const std::exception& e) {
        say(std::string("AI race: ") + e.what());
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

// `traction play LEVEL.json [--vehicle NAME] [--record OUT.json] [--spawn N]
// [--size WxH] [--ticks N] [--script EVENTS] [--opponents N] [--laps N] …`:
// drive a level by hand in a window (keyboard or gamepad,
// traction/render/play_window.hpp), against autopilot opponents if asked; on
// exit it prints the final state hash and writes the drive (every car) as a replay. Without a
// display it says so and exits 2. --ticks and --script make a repeatable run
// for tests (SDL_VIDEODRIVER=dummy or offscreen): one tick per frame, key
// events injected at the ticks given.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/play_overlay.hpp"
#include "traction/render/play_session.hpp"
#include "traction/render/play_window.hpp"
#include "traction/replay.hpp"
#include "traction/vehicle_io.hpp"

namespace fs = std::filesystem;

namespace traction::cli {

namespace {

}  // namespace

const char* const kPlayUsage =
    "usage: traction play LEVEL [options]   (a level file or a bundled name: traction list)\n"
    "  --vehicle NAME      a bundled vehicle or a vehicle file (default buggy)\n"
    "  --record OUT.json   write the drive (since the last restart) as a replay on exit\n"
    "  --spawn N           the level's spawn to start from (default 0; with opponents the\n"
    "                      grid's first: they start there and after, you behind them)\n"
    "  --size WxH          window size (default 1280x720)\n"
    "  --opponents N       AI drivers on the grid ahead of you (they race the racing line);\n"
    "                      a race starts after a countdown, 3, 2, 1\n"
    "  --opponent-vehicle V  their car (default: yours)\n"
    "  --skill S           the opponents' skill, 0..1 (default 1)\n"
    "  --laps N            laps of the race (default 3; 0: free driving)\n"
    "  --view-height M     world shown top to bottom, m (default 50; +/- and the wheel zoom)\n"
    "  --camera follow|look-ahead|chase  the camera (default follow; chase turns with\n"
    "                      the car; C switches)\n"
    "  --look game|flat    the game look (default: textured ground, shadows, fading marks)\n"
    "                      or flat colours\n"
    "  --fps               show the frame rate (F switches)\n"
    "  --screenshot PNG    save the last frame when the window closes\n"
    "  --ticks N           quit after N ticks, one tick per frame (repeatable runs)\n"
    "  --script EVENTS     inject keys: TICK:down|up:KEY,... e.g. 0:down:Up,120:up:Up\n"
    "a network race (docs/netplay.md): traction play [LEVEL] --host PORT [--players N]\n"
    "  [--bots B] [--laps K] [--ticks T] [--vehicle V] ..., or traction play --join HOST:PORT;\n"
    "  the lobby line shows who is connected, their ping and who is ready: Enter (a\n"
    "  controller's A) is ready, and starts the race on the host; traction netplay --help\n"
    "  has the match's options, --screenshot-at TICK:PNG saves a frame of the race\n"
    "keys: arrows/WASD drive, Space handbrake, Q reverse (or shift down), E drive\n"
    "      (or shift up), +/- zoom, C camera, M minimap, F fps, R restart, Esc quit;\n"
    "      a game controller works too\n";

namespace {

}  // namespace

int playCommand(const Args& args) {
#ifndef TRACTION_NO_NETPLAY
    if (isNetplayPlay(args)) return playNetplay(args);
#endif
    std::string level_arg, vehicle = "buggy", opponent_vehicle, record;
    int spawn = 0, opponents = 0, laps = 3;
    double skill = 1.0;
    render::PlayWindowOptions win;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        auto value = [&] { return arg.value(); };
        if (a == "--vehicle") vehicle = value();
        else if (a == "--record") record = value();
        else if (a == "--opponents") opponents = static_cast<int>(parseInteger(a, value(), 0, 64));
        else if (a == "--opponent-vehicle") opponent_vehicle = value();
        else if (a == "--skill") skill = parseNumber(a, value(), 0.0, 1.0);
        else if (a == "--laps") laps = static_cast<int>(parseInteger(a, value(), 0, 1000));
        else if (a == "--view-height") win.view_height_m = parseNumber(a, value(), 15.0, 400.0);
        else if (a == "--fps") win.fps = true;
        else if (a == "--look") {
            const std::string v = value();
            if (!render::parseLook(v, win.look)) throw UsageError("--look must be flat or game, got \"" + v + "\"");
        }
        else if (a == "--screenshot") win.screenshot = value();
        else if (a == "--camera") {
            const std::string v = value();
            if (!render::parseCameraMode(v, win.camera) || win.camera == render::CameraMode::Overview ||
                win.camera == render::CameraMode::Leader || win.camera == render::CameraMode::Split)
                throw UsageError("--camera must be follow, look-ahead or chase, got \"" + v + "\"");
        }
        else if (a == "--spawn") spawn = static_cast<int>(parseInteger(a, value(), 0, 1000));
        else if (a == "--ticks") win.max_ticks = static_cast<std::uint64_t>(parseInteger(a, value(), 1, 100000000));
        else if (a == "--script") {
            try {
                win.script = render::parseKeyScript(value());
            } catch (const std::invalid_argument& e) {
                throw UsageError(std::string("--script: ") + e.what());
            }
        } else if (a == "--size") {
            parseSize(a, value(), render::kMaxCanvasSide, win.width, win.height);
        } else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (level_arg.empty()) level_arg = a;
        else throw UsageError("play takes one LEVEL");
    }
    if (level_arg.empty()) throw UsageError("play needs a LEVEL");

    std::shared_ptr<const LevelDef> level;
    std::shared_ptr<const VehicleDef> def, opponent_def;
    try {
        level = std::make_shared<const LevelDef>(loadLevel(level_arg));
        def = std::make_shared<const VehicleDef>(loadVehicle(vehicle));
        if (!opponent_vehicle.empty()) opponent_def = std::make_shared<const VehicleDef>(loadVehicle(opponent_vehicle));
    } catch (const LoadError& e) {
        std::fprintf(stderr, "traction play: %s\n", e.what());
        return 2;
    }
    if (spawn >= static_cast<int>(level->spawns.size()))
        throw UsageError("--spawn " + std::to_string(spawn) + ": the level has " +
                         std::to_string(level->spawns.size()) + " spawns");
    if (!record.empty()) {
        const fs::path dir = fs::absolute(record).parent_path();
        if (!fs::is_directory(dir)) {
            std::fprintf(stderr, "traction play: %s: no such folder for the recording\n", dir.string().c_str());
            return 2;
        }
        // Find out now, not after a whole drive, that the file cannot be written.
        const bool existed = fs::exists(record);
        if (fs::is_directory(record) || !std::ofstream(record, std::ios::binary | std::ios::app)) {
            std::fprintf(stderr, "traction play: %s: cannot write the recording there\n", record.c_str());
            return 2;
        }
        if (!existed) fs::remove(record);
    }

    if (spawn + 1 + opponents > static_cast<int>(level->spawns.size()))
        throw UsageError("--opponents " + std::to_string(opponents) + " after spawn " + std::to_string(spawn) +
                         ": the level has " + std::to_string(level->spawns.size()) + " spawns");
    render::PlayConfig cfg;
    cfg.spawn = spawn;
    cfg.opponents = opponents;
    cfg.opponent_vehicle = opponent_def;
    cfg.opponent_skill = skill;
    cfg.laps = laps;
    render::PlaySession session(level, def, cfg);
    win.title = "traction: " + (level->name.empty() ? level_arg : level->name);
    std::string error;
    if (render::runPlayWindow(session, win, error) != 0) {
        std::fprintf(stderr, "traction play: %s\n", error.c_str());
        return 2;
    }
    std::printf("played %llu ticks (%.1f s), state hash %s\n", static_cast<unsigned long long>(session.ticks()),
                static_cast<double>(session.ticks()) / cfg.tick_hz, hashToHex(session.stateHash()).c_str());
    if (level->target_times && !session.standings().empty()) {
        // The level's medals and the one the best lap beat, as the HUD showed them.
        const LevelTargetTimes& t = *level->target_times;
        const double best = session.standings().front().best_lap_s;
        std::printf("best lap %s: %s (gold %s, silver %s, bronze %s)\n", best > 0.0 ? (render::raceClock(best) + " s").c_str() : "-",
                    best > 0.0 ? medalName(medalFor(t, best)) : "no lap", render::raceClock(t.gold_s).c_str(),
                    render::raceClock(t.silver_s).c_str(), render::raceClock(t.bronze_s).c_str());
    }
    if (record.empty()) return 0;
    if (session.ticks() == 0) {
        std::fprintf(stderr, "traction play: %s: nothing to record (no ticks played)\n", record.c_str());
        return 0;
    }
    // Paths in the replay are relative to the replay file.
    const fs::path out_dir = fs::absolute(record).parent_path();
    const std::string dir = out_dir.string();
    const ReplayDef replay = session.recordedReplay(
        replayReference(level_arg, "", dir), replayReference(vehicle, "vehicles", dir),
        opponent_vehicle.empty() ? "" : replayReference(opponent_vehicle, "vehicles", dir));
    if (std::string write_error; !writeFileAtomically(record, saveReplay(replay), write_error)) {
        std::fprintf(stderr, "traction play: %s\n", write_error.c_str());
        return 2;
    }
    std::printf("recorded to %s (traction run %s plays it back)\n", record.c_str(), record.c_str());
    return 0;
}

}  // namespace traction::cli

// `traction autodrive LEVEL --out REPLAY.json [--vehicle V] [--spawn N] [--laps N]
// [--tick-hz H] [--max-seconds S]`: drives a level's driving line with the
// autopilot and writes the drive as a replay, with an expect block of what
// happened (laps, final hash). A designer's check that a level can be lapped;
// how tests/replays/ were made.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/autopilot.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace fs = std::filesystem;

namespace traction::cli {

namespace {

// A level without a driving line: one AI driver (traction/race.hpp) laps the
// racing line the level gives, from the spawn asked for.
int raceDrive(const std::string& level_arg, std::shared_ptr<const LevelDef> level, const std::string& level_ref,
              std::shared_ptr<const VehicleDef> def, const std::string& vehicle_ref, const std::string& out,
              int spawn, int laps, double tick_hz, double max_seconds) {
    RaceConfig cfg;
    cfg.cars = 1;
    cfg.laps = laps;
    cfg.tick_hz = tick_hz;
    cfg.max_seconds = max_seconds;
    const World probe(level);
    if (spawn != 0) cfg.starts.push_back(probe.spawnPose(spawn));
    std::shared_ptr<const RaceCourse> course;
    try {
        course = computeCourse(*level, *def);
    } catch (const RacingLineError& e) {
        std::fprintf(stderr, "traction autodrive: %s: no driving_line, and no racing line: %s\n", level_arg.c_str(),
                     e.what());
        return 2;
    }
    const RaceResult r = runRace(level_ref, level, vehicle_ref, def, cfg, course);
    if (std::string error; !writeFileAtomically(out, saveReplay(r.replay), error)) {
        std::fprintf(stderr, "traction autodrive: %s\n", error.c_str());
        return 2;
    }
    const RaceCarResult& c = r.cars[0];
    // (The replay's length, not a lap time: the lap time is the next line's.)
    std::printf("%s: %d of %d laps; the replay runs %.1f s, %zu input changes, state hash %s (AI driver: no driving_line)\n",
                out.c_str(), c.laps, laps, static_cast<double>(r.ticks) / tick_hz, r.replay.cars[0].inputs.size(),
                hashToHex(r.state_hash).c_str());
    if (c.finished && laps == 1) std::printf("%s: 1 lap in %.2f s\n", out.c_str(), c.lap_times_s[0]);
    else if (c.finished) std::printf("%s: %d laps, best %.2f s (first %.2f s)\n", out.c_str(), laps, c.best_lap_s, c.lap_times_s[0]);
    else std::printf("%s: %s\n", out.c_str(), c.why_not.c_str());
    return c.finished ? 0 : 1;
}

}  // namespace


const char* const kAutodriveUsage =
    "usage: traction autodrive LEVEL --out REPLAY.json [options]\n"
    "  the autopilot laps the level's driving line (a level without one: the AI\n"
    "  driver laps the racing line, as traction race) and the drive is written as a\n"
    "  replay with an expect block of what happened; it says the lap time, or where\n"
    "  it got stuck (exit 1 when it did not finish its laps)\n"
    "  --vehicle V          a bundled vehicle or a vehicle file (default buggy)\n"
    "  --spawn N            the level's spawn to start from (default 0)\n"
    "  --laps N             laps to drive (default 1)\n"
    "  --tick-hz H          ticks a second, 30..2000 (default 60)\n"
    "  --max-seconds S      give up after S simulated seconds (default 600)\n";

int autodriveCommand(const Args& args) {
    std::string level_arg, out, vehicle = "buggy";
    int spawn = 0, laps = 1;
    double tick_hz = 60.0, max_seconds = 600.0;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        auto value = [&] { return arg.value(); };
        if (a == "--out") out = value();
        else if (a == "--vehicle") vehicle = value();
        else if (a == "--spawn") spawn = static_cast<int>(parseInteger(a, value(), 0, 1000));
        else if (a == "--laps") laps = static_cast<int>(parseInteger(a, value(), 1, 100));
        else if (a == "--tick-hz") tick_hz = parseNumber(a, value(), kMinTickHz, kMaxTickHz);
        else if (a == "--max-seconds") max_seconds = parseNumber(a, value(), 1, 86400);
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (level_arg.empty()) level_arg = a;
        else throw UsageError("autodrive takes one LEVEL");
    }
    if (level_arg.empty() || out.empty()) throw UsageError("autodrive needs LEVEL and --out REPLAY.json");
    auto level = std::make_shared<const LevelDef>(loadLevel(level_arg));
    if (spawn >= static_cast<int>(level->spawns.size()))
        throw UsageError("--spawn " + std::to_string(spawn) + ": the level has " +
                         std::to_string(level->spawns.size()) + " spawns");
    // Paths in the replay are relative to the replay file.
    const fs::path out_dir = fs::absolute(out).parent_path();
    const std::string level_ref = replayReference(level_arg, "", out_dir.string());
    const std::string vehicle_ref = replayReference(vehicle, "vehicles", out_dir.string());
    auto def = std::make_shared<const VehicleDef>(loadVehicle(vehicle));
    if (level->driving_line.points.size() < 3) return raceDrive(level_arg, level, level_ref, def, vehicle_ref, out,
                                                                spawn, laps, tick_hz, max_seconds);
    AutodriveReport report;
    const ReplayDef r = autodrive(level_ref, level, vehicle_ref, def, spawn, laps, tick_hz,
                                  static_cast<std::uint64_t>(max_seconds * tick_hz), {}, &report);
    if (std::string error; !writeFileAtomically(out, saveReplay(r), error)) {
        std::fprintf(stderr, "traction autodrive: %s\n", error.c_str());
        return 2;
    }
    const int done = r.expect->cars[0].laps.value_or(0);
    // (The replay's length — the laps and the car coming to rest after them —
    // not a lap time: that is the next line's. Issue 23 saw "1 of 1 laps in
    // 54.7 s" beside "1 lap in 53.00 s".)
    std::printf("%s: %d of %d laps; the replay runs %.1f s, %zu input changes, state hash %s\n", out.c_str(),
                done, laps, static_cast<double>(r.ticks) / tick_hz, r.cars[0].inputs.size(),
                hashToHex(*r.expect->state_hash).c_str());
    std::printf("%s: %s\n", out.c_str(), report.summary(laps).c_str());
    return done >= laps ? 0 : 1;
}

}  // namespace traction::cli

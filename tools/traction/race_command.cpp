// `traction race LEVEL [--cars N] [--laps N] [--vehicle V] [--skill S]
// [--seed S] [--tick-hz H] [--out REPLAY.json] [--summary FILE.json]
// [--video FILE.mp4 [--camera C] ...]`: a headless race of AI drivers; the
// results table, the race as a replay (`traction run` plays it back to the
// same hash), its summary as `traction run --summary` writes it, and the
// race as a video (traction::render::renderReplay, as `traction render` draws it). Exit 0 when every car finished, 1 when
// some did not (each named, with why), 2 for bad input.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli_args.hpp"
#include "progress_line.hpp"
#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/read_file.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"
#ifndef TRACTION_NO_RENDER
#include "video_options.hpp"
#endif

namespace fs = std::filesystem;

namespace traction::cli {

const char* const kRaceUsage =
    "usage: traction race LEVEL [options]\n"
    "  a headless race of AI drivers on the level's racing line: prints the results\n"
    "  (position, car, laps, best lap, total, gap, contacts with walls and cars, time\n"
    "  stuck); exit 1 when a car did not finish (saying which and why)\n"
    "  --cars N            cars, 1..64 (default 4; beyond the spawns a grid behind them)\n"
    "  --laps N            laps, 1..100 (default 3)\n"
    "  --vehicle V         a bundled vehicle or a vehicle file (default buggy)\n"
    "  --skill S           the drivers' skill, 0..1 (default 1)\n"
    "  --skills S1,S2,...  one skill a car, in grid order (so many as --cars)\n"
    "  --vehicles V1,V2,...  one vehicle a car, in grid order (so many as --cars)\n"
    "  --aggression A1,...  one aggression a car, 0..1, in grid order (so many as --cars;\n"
    "                      default 0.5): how hard it defends and how close it attacks\n"
    "  --rain-at S         rain from S seconds on: asphalt, concrete and dirt grip as their\n"
    "                      wet surfaces (set_surface events the replay records)\n"
    "  --line-margin M     clearance the racing line keeps beyond half a car's width\n"
    "                      from walls and obstacles, 0..10 m (default 0.8)\n"
    "  --seed S            seeds the drivers' variation, 0..2^53 (default 1)\n"
    "  --tick-hz H         ticks a second, 30..2000 (default 60)\n"
    "  --max-seconds S     end the race after S simulated seconds (default: 2.5 times\n"
    "                      the predicted race and a minute)\n"
    "  --neutral           the World saves without changing its run (WorldConfig::\n"
    "                      neutral_saves; other hashes); the replay says so, so that\n"
    "                      traction run and --synctest play it alike\n"
    "  --save-state TICK FILE  with --neutral: write the race's state bytes (the World,\n"
    "                      its AI drivers and the race so far) after TICK ticks, and go on\n"
    "  --resume FILE       go on with a race from its state bytes (no LEVEL: the level,\n"
    "                      cars, drivers and laps come from the file)\n"
    "  --out REPLAY.json   the race as a replay with an expect block (hash, laps)\n"
    "  --summary OUT.json  the replay's summary, as traction run --summary writes it\n"
    "  --results OUT.json  the results: per car (from 1) its grid place, vehicle, skill,\n"
    "                      place, laps, lap times, contacts, overtakes, place at each lap;\n"
    "                      the lap chart and every overtake (docs/ai.md, \"Results\")\n"
    "  --video FILE.mp4    the race as a video (H.264 in MP4, HUD and positions drawn in)\n"
    "  --camera C          the video's camera: leader (default: follows whoever leads), follow\n"
    "                      (--car N), look-ahead, chase, overview (the whole level, every car\n"
    "                      and the racing line) or split (cars N..N+3, 2x2)\n"
    "  --car N             the car followed, numbered from 1 as in the results; the split's\n"
    "                      first (default 1)\n"
    "  --look L            the video's look: flat (default) or game (textured ground,\n"
    "                      shadows, shaded cars, tyre marks that fade)\n"
    "  --from S, --to S    the video shows the race from S s to S s (default: all of it,\n"
    "                      then its results card); the race is run whole, as its results\n"
    "                      and replay; FILE.webp: an animated WebP that loops\n"
    "  --size WxH          video size, sides even (default 1280x720)\n"
    "  --fps N             video frames a second, 1..240 (default: the tick rate)\n"
    "  --quality CRF       x264's CRF, 0 (lossless) .. 51 (smallest); default 20\n"
    "  --preset P          x264 preset, ultrafast .. veryslow (default veryfast)\n"
    "  --view-height M     following cameras: metres of world top to bottom (default 90)\n"
    "  --jobs N            video encoder threads (default: one a core)\n";

namespace {

// The video's options but --video itself, as parseFrameOption reads them (video_options.cpp).
constexpr const char* kVideoOptions[] = {"--camera", "--car",  "--size", "--fps",  "--quality", "--preset",
                                         "--view-height", "--jobs", "--look", "--from", "--to"};

}  // namespace

bool raceNeedsRenderer(const Args& args) {
    if (hasOption(args, "--video")) return true;
    for (const char* o : kVideoOptions)
        if (hasOption(args, o)) return true;
    return false;
}


namespace {

/// "a,b,c" as its items (an empty item refused).
std::vector<std::string> commaList(const std::string& flag, const std::string& text) {
    std::vector<std::string> out;
    std::size_t at = 0;
    for (;;) {
        const std::size_t comma = text.find(',', at);
        out.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
        if (out.back().empty()) throw UsageError(flag + ": an empty item in \"" + text + "\"");
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    return out;
}

}  // namespace

int raceCommand(const Args& args) {
    std::string level_arg, out, summary, results, vehicle = "buggy", resume, save_path;
    std::vector<std::string> skills, vehicles, aggressions;
    long long save_tick = -1;
    RaceConfig cfg;
#ifndef TRACTION_NO_RENDER
    render::RenderJobOptions video;
    video.camera = render::CameraMode::Leader;
#endif
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        auto value = [&] { return arg.value(); };
#ifndef TRACTION_NO_RENDER
        if (parseFrameOption(a, arg, video)) continue;
#endif
        if (a == "--cars") cfg.cars = static_cast<int>(parseInteger(a, value(), 1, 64));
        else if (a == "--laps") cfg.laps = static_cast<int>(parseInteger(a, value(), 1, 100));
        else if (a == "--vehicle") vehicle = value();
        else if (a == "--vehicles") vehicles = commaList(a, value());
        else if (a == "--skill") cfg.skill = parseNumber(a, value(), 0.0, 1.0);
        else if (a == "--skills") skills = commaList(a, value());
        else if (a == "--aggression") aggressions = commaList(a, value());
        else if (a == "--rain-at") cfg.rain_at_s = parseNumber(a, value(), 0.0, 86400.0);
        else if (a == "--line-margin") cfg.line_margin_m = parseNumber(a, value(), 0.0, kMaxLineMargin);
        else if (a == "--seed") cfg.seed = static_cast<std::uint64_t>(parseInteger(a, value(), 0, 9007199254740992LL));
        else if (a == "--tick-hz") cfg.tick_hz = parseNumber(a, value(), kMinTickHz, kMaxTickHz);
        else if (a == "--max-seconds") cfg.max_seconds = parseNumber(a, value(), 1, 86400);
        else if (a == "--neutral") cfg.neutral_saves = true;
        else if (a == "--save-state") {
            save_tick = parseInteger(a, value(), 0, 1000000000000LL);
            save_path = value();
        } else if (a == "--resume") resume = value();
        else if (a == "--out") out = value();
        else if (a == "--summary") summary = value();
        else if (a == "--results") results = value();
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (level_arg.empty()) level_arg = a;
        else throw UsageError("race takes one LEVEL");
    }
    if (resume.empty() && level_arg.empty()) throw UsageError("race needs a LEVEL (or --resume FILE)");
    if (!resume.empty() && !level_arg.empty())
        throw UsageError("--resume takes the level from the file: no LEVEL with it");
#ifndef TRACTION_NO_RENDER
    // A video's option with no video would be ignored: said instead.
    if (video.video.empty())
        for (const char* o : kVideoOptions)
            if (hasOption(args, o))
                throw UsageError(std::string(o) + " is an option of the race's video: it needs --video FILE");
#endif
    if (save_tick >= 0 && resume.empty() && !cfg.neutral_saves)
        throw UsageError("--save-state needs --neutral (a World in the default mode cannot save without changing its run; docs/embedding.md)");
    // Paths in the replay are relative to the replay file.
    const fs::path out_dir = fs::absolute(out.empty() ? "." : out).parent_path();
    std::unique_ptr<Race> race;
    std::shared_ptr<const RaceCourse> course;
    std::string level_name;
    if (!resume.empty()) {
        const std::string bytes = readFileBounded(resume);
        try {
            race = Race::resume(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(resume + ": " + e.what());
        }
        cfg = race->config();
        course = race->drivers().driver(0).sharedCourse();
        level_name = race->world().level()->name;
    } else {
        auto level = std::make_shared<const LevelDef>(loadLevel(level_arg));
        auto def = std::make_shared<const VehicleDef>(loadVehicle(vehicle));
        level_name = level->name;
        if (!skills.empty()) {
            if (skills.size() != static_cast<std::size_t>(cfg.cars))
                throw UsageError("--skills gives " + std::to_string(skills.size()) + " skills for " +
                                 std::to_string(cfg.cars) + " cars (--cars): one a car");
            for (const std::string& k : skills) cfg.skills.push_back(parseNumber("--skills", k, 0.0, 1.0));
        }
        if (!aggressions.empty()) {
            if (aggressions.size() != static_cast<std::size_t>(cfg.cars))
                throw UsageError("--aggression gives " + std::to_string(aggressions.size()) + " values for " +
                                 std::to_string(cfg.cars) + " cars (--cars): one a car");
            for (const std::string& g : aggressions) cfg.aggressions.push_back(parseNumber("--aggression", g, 0.0, 1.0));
        }
        if (!vehicles.empty()) {
            if (vehicles.size() != static_cast<std::size_t>(cfg.cars))
                throw UsageError("--vehicles gives " + std::to_string(vehicles.size()) + " vehicles for " +
                                 std::to_string(cfg.cars) + " cars (--cars): one a car");
            for (const std::string& v : vehicles)
                cfg.vehicles.push_back({replayReference(v, "vehicles", out_dir.string()), std::make_shared<const VehicleDef>(loadVehicle(v))});
        }
        // The level again on a resume: a bundled name as it is, a file by its absolute path.
        const std::string level_bundled = bundledNameFor(level_arg, "");
        const std::string level_source =
            level_bundled.empty() ? fs::absolute(level_arg).lexically_normal().string() : level_bundled;
        try {  // (each vehicle's line: the race's, and one for each other car)
            course = computeCourse(*level, *def, raceLineConfig(cfg));
            race = std::make_unique<Race>(replayReference(level_arg, "", out_dir.string()), level, replayReference(vehicle, "vehicles", out_dir.string()), def, cfg,
                                          course, level_source);
        } catch (const RacingLineError& e) {
            std::fprintf(stderr, "traction race: %s: no racing line: %s\n", level_arg.c_str(), e.what());
            return 2;
        }
    }
    while (!race->over()) {
        if (static_cast<long long>(race->tick()) == save_tick) {
            const std::vector<std::uint8_t> b = race->saveStateBytes();
            if (std::string error;
                !writeFileAtomically(save_path, std::string(b.begin(), b.end()), error)) {
                std::fprintf(stderr, "traction race: %s\n", error.c_str());
                return 2;
            }
            std::printf("wrote %s: the race's state after %lld ticks (%zu bytes)\n", save_path.c_str(), save_tick,
                        b.size());
        }
        race->step();
    }
    const RaceResult res = race->result();
    std::string names;
    for (std::size_t i = 0; i < res.replay.cars.size() && i < 4; ++i)
        names += (i ? ", " : "") + res.replay.cars[i].def->name;
    if (res.replay.cars.size() > 4) names += ", ...";
    if (cfg.vehicles.empty() && cfg.skills.empty())
        std::printf("%s: %d %s, %d lap%s, skill %.2f, seed %llu; predicted lap: %.2f s\n", level_name.c_str(), cfg.cars,
                    res.replay.cars[0].def->name.c_str(), cfg.laps, cfg.laps == 1 ? "" : "s", cfg.skill,
                    static_cast<unsigned long long>(cfg.seed), res.predicted_lap_s);
    else
        std::printf("%s: %d cars (%s), %d lap%s, seed %llu; predicted lap of car 1: %.2f s\n", level_name.c_str(),
                    cfg.cars, names.c_str(), cfg.laps, cfg.laps == 1 ? "" : "s",
                    static_cast<unsigned long long>(cfg.seed), res.predicted_lap_s);
    std::fputs(raceTable(res).c_str(), stdout);
    std::printf("%.2f s simulated, state hash %s\n", static_cast<double>(res.ticks) / cfg.tick_hz,
                hashToHex(res.state_hash).c_str());
    if (!out.empty()) {
        if (std::string error; !writeFileAtomically(out, saveReplay(res.replay), error)) {
            std::fprintf(stderr, "traction race: %s\n", error.c_str());
            return 2;
        }
        std::printf("wrote %s\n", out.c_str());
    }
    if (!results.empty()) {
        if (std::string error; !writeFileAtomically(results, raceResultsJson(res), error)) {
            std::fprintf(stderr, "traction race: %s\n", error.c_str());
            return 2;
        }
        std::printf("wrote %s\n", results.c_str());
    }
    if (!summary.empty()) {
        ReplayDef replay = res.replay;
        replay.file = out;
        const RunSummary s = runReplay(replay);
        if (std::string error; !writeFileAtomically(summary, summaryJson(s) + "\n", error)) {
            std::fprintf(stderr, "traction race: %s\n", error.c_str());
            return 2;
        }
        std::printf("wrote %s (played back: %s)\n", summary.c_str(),
                    s.state_hash == res.state_hash ? "the same state hash" : "A DIFFERENT STATE HASH");
        if (s.state_hash != res.state_hash) return 1;
    }
#ifndef TRACTION_NO_RENDER
    if (!video.video.empty()) {
        video.frames = false;
        video.racing_line = course->line.points;  // the line the drivers raced on
        video.race_laps = cfg.laps;
        try {
            ProgressLine progress("video " + video.video);
            video.progress = [&](double done) { progress.fraction(done); };
            const render::RenderJobResult r = render::renderReplay(res.replay, "", video);
            progress.done();
            printVideoWritten(r, video, cfg.tick_hz);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "traction race: %s\n", e.what());
            return 2;
        }
    }
#endif
    if (!res.all_finished()) {
        for (const RaceCarResult& c : res.cars)
            if (!c.finished) std::printf("car %d did not finish: %s\n", c.car + 1, c.why_not.c_str());
        return 1;
    }
    return 0;
}

}  // namespace traction::cli

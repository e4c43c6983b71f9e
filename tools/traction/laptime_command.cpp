// `traction laptime LEVEL [--vehicle V]... [--skill S] [--out DIR]`: the
// racing line a level gives and the lap the speed plan predicts on it, for
// each vehicle asked (a designer's question: what lap does this level give,
// and how do these cars compare on it); with --out the line drawn on the
// level, coloured by speed with its braking zones (racing_line.png).
#include <cstdio>
#include <filesystem>

#include "cli_args.hpp"
#include "progress_line.hpp"
#include "commands.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"
#include "traction/race.hpp"
#include "traction/race_driver.hpp"
#include "traction/vehicle_io.hpp"
#ifndef TRACTION_NO_RENDER
#include "traction/render/racing_line_picture.hpp"
#endif

namespace fs = std::filesystem;

namespace traction::cli {

const char* const kLaptimeUsage =
    "usage: traction laptime LEVEL [options]\n"
    "  the racing line the level gives (from its checkpoints, walls, obstacles and\n"
    "  surfaces; no driving line needed) and the lap the speed plan predicts on it:\n"
    "  prints \"predicted lap: 52.31 s\", the top speed and the slowest corner\n"
    "  --vehicle V    a bundled vehicle or a vehicle file (default buggy); give it\n"
    "                 several times to compare cars\n"
    "  --skill S      the AI driver's skill the plan is for, 0..1 (default 1)\n"
    "  --line-margin M  clearance the line keeps beyond half the car's width from walls\n"
    "                 and obstacles, 0..10 m (default 0.8)\n"
    "  --out DIR      draw racing_line.png there (the line coloured by speed, braking\n"
    "                 zones in white); with several vehicles racing_line_<vehicle>.png too\n";

bool laptimeNeedsRenderer(const Args& args) { return hasOption(args, "--out"); }

int laptimeCommand(const Args& args) {
    std::string level_arg, out;
    std::vector<std::string> vehicles;
    double skill = 1.0;
    RacingLineConfig line_config;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (a == "--vehicle") vehicles.push_back(arg.value());
        else if (a == "--skill") skill = parseNumber(a, arg.value(), 0.0, 1.0);
        else if (a == "--line-margin") line_config.margin_m = parseNumber(a, arg.value(), 0.0, kMaxLineMargin);
        else if (a == "--out") out = arg.value();
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (level_arg.empty()) level_arg = a;
        else throw UsageError("laptime takes one LEVEL");
    }
    if (level_arg.empty()) throw UsageError("laptime needs a LEVEL");
    if (vehicles.empty()) vehicles.push_back("buggy");
    const LevelDef level = loadLevel(level_arg);
    std::vector<VehicleDef> defs;
    for (const std::string& v : vehicles) defs.push_back(loadVehicle(v));
    if (!out.empty()) fs::create_directories(out);
    ProgressLine progress("laptime");
    for (std::size_t k = 0; k < defs.size(); ++k) {
        progress.text("vehicle " + std::to_string(k + 1) + " of " + std::to_string(defs.size()));
        std::shared_ptr<const RaceCourse> course;
        try {
            course = computeCourse(level, defs[k], line_config);
        } catch (const RacingLineError& e) {
            std::fprintf(stderr, "traction laptime: %s: no racing line for %s: %s\n", level_arg.c_str(),
                         vehicles[k].c_str(), e.what());
            return 2;
        }
        progress.done();
        if (course->line.gate_misses > 0) {
            // A line that misses a gate laps nothing the race counts: no
            // prediction (it was printed with a warning, exit 0, before).
            std::string which, where;
            for (std::size_t g = 0; g < course->line.gate_station.size(); ++g)
                if (course->line.gate_station[g] < 0) {
                    which += (which.empty() ? "" : ", ") + std::to_string(g + 1);
                    where += (where.empty() ? "" : ", ") + std::string("/checkpoints/") + std::to_string(g);
                }
            std::fprintf(stderr, "traction laptime: %s: the racing line for %s misses checkpoint%s %s (%s): no lap to predict\n",
                         level_arg.c_str(), vehicles[k].c_str(), course->line.gate_misses == 1 ? "" : "s", which.c_str(),
                         where.c_str());
            return 2;
        }
        const RaceDriver driver(course, RaceDriverConfig{skill});
        const SpeedPlan& plan = driver.plan();
        const RacingLine& line = course->line;
        std::printf("%s, %s (skill %.2f): racing line %.0f m through %zu checkpoints\n", level.name.c_str(),
                    defs[k].name.c_str(), skill, line.length_m, level.checkpoints.size());
        std::printf("predicted lap: %.2f s\n", plan.lap_time_s);
        const Vec2 top = line.points[plan.top_speed_at], low = line.points[plan.slowest_corner_at];
        std::printf("top speed: %.1f km/h at %.0f m (%.0f, %.0f)\n", physics::mpsToKmh(plan.top_speed_mps),
                    line.s_m[plan.top_speed_at], top.x, top.y);
        std::printf("slowest corner: %.1f km/h at %.0f m (%.0f, %.0f)\n", physics::mpsToKmh(plan.slowest_corner_mps),
                    line.s_m[plan.slowest_corner_at], low.x, low.y);
        if (!out.empty()) {
#ifndef TRACTION_NO_RENDER
            render::Canvas canvas(1280, 720);
            render::drawRacingLinePicture(canvas, level, line, plan, defs[k].name);
            std::vector<std::string> files;
            if (k == 0) files.push_back((fs::path(out) / "racing_line.png").string());
            if (defs.size() > 1) files.push_back((fs::path(out) / ("racing_line_" + defs[k].name + ".png")).string());
            for (const std::string& f : files) {
                canvas.savePng(f);
                std::printf("wrote %s\n", f.c_str());
            }
#else
            std::fprintf(stderr, "traction laptime: this build has no renderer: no racing_line.png\n");
            return 2;
#endif
        }
    }
    return 0;
}

}  // namespace traction::cli

// `traction list [levels|vehicles|replays]`: the bundled data by the names
// every command takes (`race snow`, `--vehicle drift`, `run city_lap`),
// each with a line of what it is, from the data folders (data_paths.hpp).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/data_paths.hpp"
#include "traction/level_io.hpp"
#include "traction/replay.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::cli {

const char* const kListUsage =
    "usage: traction list [levels|vehicles|replays]\n"
    "  the bundled levels, vehicles and replays (default: all three), each by the name\n"
    "  the commands take in place of a file (traction race snow, --vehicle drift,\n"
    "  traction run city_lap), with a line of what it is\n";

namespace {

const std::vector<std::string> kKinds = {"levels", "vehicles", "replays"};

std::string describeLevel(const std::string& name) {
    const LevelDef l = loadLevel(name);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %zu spawns, %zu checkpoints, on %s", l.name.c_str(), l.spawns.size(),
                  l.checkpoints.size(), l.surfaces[static_cast<std::size_t>(l.default_surface)].name.c_str());
    return buf;
}

std::string describeVehicle(const std::string& name) {
    const VehicleDef v = loadVehicle(name);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.0f kg, %s drive, %zu gears, engine %s", v.body.mass_kg, toString(v.drive),
                  v.transmission.gears.size(), v.engine.name.c_str());
    return buf;
}

std::string describeReplay(const std::string& name) {
    const ReplayDef r = loadReplay(name);
    char buf[160];
    // The level by its file's name: "../city.json" is city.
    const std::string level = std::filesystem::path(r.level).stem().string();
    std::snprintf(buf, sizeof buf, "%s, %zu car%s, %.1f s", level.c_str(), r.cars.size(),
                  r.cars.size() == 1 ? "" : "s", static_cast<double>(r.ticks) / r.tick_hz);
    return buf;
}

void printKind(const std::string& kind) {
    const std::string folder = kind == "levels" ? "" : kind;
    const auto describe = kind == "levels" ? describeLevel : kind == "vehicles" ? describeVehicle : describeReplay;
    const std::vector<std::string> names = bundledNames(folder);
    std::printf("%s:%s\n", kind.c_str(), names.empty() ? " none" : "");
    std::size_t width = 0;
    for (const std::string& n : names) width = std::max(width, n.size());
    for (const std::string& n : names) {
        std::string what;
        try {
            what = describe(n);
        } catch (const std::exception& e) {
            what = std::string("does not load: ") + e.what();
        }
        std::printf("  %-*s  %s\n", static_cast<int>(width), n.c_str(), what.c_str());
    }
}

}  // namespace

int listCommand(const Args& args) {
    std::vector<std::string> kinds;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        bool known = false;
        for (const std::string& k : kKinds)
            if (a == k || a + "s" == k) {  // "level" as "levels"
                kinds.push_back(k);
                known = true;
            }
        if (!known) {
            const std::string near = nearestName(a, kKinds);
            throw UsageError("list takes levels, vehicles or replays, got \"" + a + "\"" +
                             (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
        }
    }
    if (kinds.empty()) kinds = kKinds;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (i) std::printf("\n");
        printKind(kinds[i]);
    }
    return 0;
}

}  // namespace traction::cli

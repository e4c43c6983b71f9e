// `traction import-tiled MAP.tmj --out LEVEL.json [--metres-per-pixel X]` and
// `traction export-tiled LEVEL.json|NAME --out MAP.tmj [--metres-per-pixel X]
// [--tile-size PX]`: levels to and from the Tiled map editor
// (traction/tiled.hpp, docs/tiled.md). Warnings go to stderr; a bad map or
// level exits 2 with the message naming the file and where in it.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/level_io.hpp"
#include "traction/tiled.hpp"

namespace traction::cli {

const char* const kImportTiledUsage =
    "usage: traction import-tiled MAP.tmj --out LEVEL.json [--metres-per-pixel X]\n"
    "  reads a Tiled JSON map (docs/tiled.md) and writes it as a checked level\n"
    "  --metres-per-pixel X  the scale, instead of the map's metres_per_pixel property\n"
    "  a .tmx map: convert it first, tiled --export-map json MAP.tmx MAP.tmj\n";

const char* const kExportTiledUsage =
    "usage: traction export-tiled LEVEL.json|NAME --out MAP.tmj [--metres-per-pixel X] [--tile-size PX]\n"
    "  writes a level as a Tiled JSON map that import-tiled reads back to the same level\n"
    "  --metres-per-pixel X  the map's scale (default 0.1: 10 pixels a metre)\n"
    "  --tile-size PX        the map's grid (default 50 pixels)\n"
    "  for a .tmx: tiled --export-map tmx MAP.tmj MAP.tmx\n";

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Atomically (issue 24: a plain stream left the old file truncated on a full
// disk, and a kill mid-write truncated it too).
void writeText(const std::string& path, const std::string& text) {
    std::string error;
    if (!writeFileAtomically(path, text, error)) throw std::runtime_error(error);
}

double metresPerPixel(const std::string& flag, const std::string& text) {
    const double m = parseNumber(flag, text, 0.0, 1e6);
    if (!(m > 0.0)) throw UsageError(flag + " must be > 0, got \"" + text + "\"");
    return m;
}

void printWarnings(const std::string& file, const std::vector<LoadError>& warnings) {
    for (const LoadError& w : warnings)
        std::fprintf(stderr, "%s: warning: %s%s%s\n", file.c_str(), w.where().c_str(), w.where().empty() ? "" : ": ",
                     w.detail().c_str());
}

}  // namespace

int importTiledCommand(const Args& args) {
    std::string map_path, out;
    TiledImportOptions options;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (a == "--out") out = arg.value();
        else if (a == "--metres-per-pixel") options.metres_per_pixel = metresPerPixel(a, arg.value());
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (map_path.empty()) map_path = a;
        else throw UsageError("import-tiled takes one MAP");
    }
    if (map_path.empty() || out.empty()) throw UsageError("import-tiled needs a MAP and --out LEVEL.json");
    if (endsWith(map_path, ".tmx")) {
        std::fprintf(stderr,
                     "%s: a .tmx (XML) map is not read; convert it to JSON with Tiled first:\n"
                     "  QT_QPA_PLATFORM=offscreen tiled --export-map json %s MAP.tmj\n",
                     map_path.c_str(), map_path.c_str());
        return 2;
    }
    try {
        std::vector<LoadError> warnings;
        const LevelDef level = importTiledFile(map_path, options, &warnings);
        printWarnings(map_path, warnings);
        const std::string text = saveLevelText(level);
        // What it writes, `check` and every loader must read: the same strict
        // reader goes over it first (issue 24: a note 62 objects deep came out
        // as a level "nested deeper than 64 levels").
        try {
            (void)loadLevelText(text, out);
        } catch (const LoadError& e) {
            std::fprintf(stderr, "%s: the level it makes would not load, not written: %s\n", map_path.c_str(),
                         e.what());
            return 2;
        }
        writeText(out, text);
        std::printf("%s: \"%s\": %zu regions, %zu walls, %zu obstacles, %zu spawns, %zu checkpoints%s -> %s\n",
                    map_path.c_str(), level.name.c_str(), level.regions.size(), level.walls.size(),
                    level.obstacles.size(), level.spawns.size(), level.checkpoints.size(),
                    level.driving_line.points.empty() ? "" : ", a driving line", out.c_str());
    } catch (const LoadError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    return 0;
}

int exportTiledCommand(const Args& args) {
    std::string level_arg, out;
    TiledExportOptions options;
    ArgCursor arg(args);
    while (arg.next()) {
        const std::string& a = arg.current();
        if (a == "--out") out = arg.value();
        else if (a == "--metres-per-pixel") options.metres_per_pixel = metresPerPixel(a, arg.value());
        else if (a == "--tile-size") options.tile_size = static_cast<int>(parseInteger(a, arg.value(), 1, 4096));
        else if (arg.isOption()) throw UsageError("unknown option \"" + a + "\"");
        else if (level_arg.empty()) level_arg = a;
        else throw UsageError("export-tiled takes one LEVEL");
    }
    if (level_arg.empty() || out.empty()) throw UsageError("export-tiled needs a LEVEL and --out MAP.tmj");
    if (endsWith(out, ".tmx"))
        throw UsageError("--out " + out + ": export-tiled writes a JSON map (.tmj); for a .tmx, convert it with " +
                         "Tiled: tiled --export-map tmx MAP.tmj " + out);
    try {
        const LevelDef level = loadLevel(level_arg);
        std::vector<LoadError> warnings;
        const std::string map = exportTiledMap(level, options, &warnings);
        printWarnings(level_arg, warnings);
        writeText(out, map);
        std::printf("%s: \"%s\" -> %s (%g m a pixel, %d px tiles)\n", level_arg.c_str(), level.name.c_str(),
                    out.c_str(), options.metres_per_pixel, options.tile_size);
    } catch (const LoadError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    return 0;
}

}  // namespace traction::cli

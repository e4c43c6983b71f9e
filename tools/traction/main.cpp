// traction: the command-line face of the library. The commands and their
// usage texts are one table (commandTable): `traction help` lists them,
// `traction NAME --help` prints one's usage, a usage error prints it too.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>

#include "commands.hpp"

namespace traction::cli {

namespace {

#ifdef TRACTION_NO_RENDER
int noRenderer(const Args&) {
    std::fprintf(stderr, "traction: this build has no renderer (TRACTION_BUILD_RENDER=OFF)\n");
    return 2;
}
const char* const kNoRenderer = "this build has no renderer (TRACTION_BUILD_RENDER=OFF)\n";
#endif
#ifdef TRACTION_NO_EDITOR
int noEditor(const Args&) {
    std::fprintf(stderr, "traction edit: this build has no editor (TRACTION_BUILD_EDITOR=OFF)\n");
    return 2;
}
#endif

}  // namespace

const std::vector<Command>& commandTable() {
    static const std::vector<Command> table = {
        {"demo", "gear table, top speeds and stopping distances of vehicles", kDemoUsage, demoCommand},
        {"check", "a level's summary and drivability warnings, or its errors", kCheckUsage, checkCommand},
        {"run", "play replays headless, check their expect blocks", kRunUsage, runCommand},
        {"diff", "the first tick where two runs (replays or hash files) part", kDiffUsage, diffCommand},
        {"autodrive", "lap a level's driving line with the autopilot, write the replay", kAutodriveUsage,
         autodriveCommand},
        {"laptime", "a level's racing line and the lap the speed plan predicts on it", kLaptimeUsage,
         laptimeCommand},
        {"generate", "a new raceable level from a seed (circuit, rally or city)", kGenerateUsage, generateCommand},
        {"race", "a headless race of AI cars: results, replay and summary", kRaceUsage, raceCommand},
        {"validate", "driving scenarios against reference values, as docs/validation.md", kValidateUsage,
         validateCommand},
#ifndef TRACTION_NO_RENDER
        {"render", "PNG frames, overview and plots of a replay, or a level's picture", kRenderUsage, renderCommand},
        {"play", "drive a level by hand in a window, against autopilot opponents", kPlayUsage, playCommand},
#else
        {"render", "(not in this build)", kNoRenderer, noRenderer},
        {"play", "(not in this build)", kNoRenderer, noRenderer},
#endif
#ifndef TRACTION_NO_EDITOR
        {"edit", "the level editor (headless with --script)", kEditUsage, editCommand},
#else
        {"edit", "(not in this build)", "this build has no editor (TRACTION_BUILD_EDITOR=OFF)\n", noEditor},
#endif
        {"import-tiled", "a Tiled map as a level", kImportTiledUsage, importTiledCommand},
        {"export-tiled", "a level as a Tiled map that import-tiled reads back the same", kExportTiledUsage,
         exportTiledCommand},
    };
    return table;
}

}  // namespace traction::cli

namespace {

using traction::cli::Command;

void overview(std::FILE* out) {
    std::fputs("usage: traction <command> [args]   (traction <command> --help: its options)\ncommands:\n", out);
    for (const Command& c : traction::cli::commandTable()) std::fprintf(out, "  %-13s %s\n", c.name, c.summary);
    std::fputs("  help          this text\n", out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        overview(stderr);
        return 2;
    }
    const std::string cmd = argv[1];
    const traction::cli::Args args(argv + 2, argv + argc);
    if (cmd == "help" || cmd == "--help" || cmd == "-h") {
        overview(stdout);
        return 0;
    }
    const auto& table = traction::cli::commandTable();
    const auto it = std::find_if(table.begin(), table.end(), [&](const Command& c) { return cmd == c.name; });
    if (it == table.end()) {
        std::fprintf(stderr, "traction: unknown command \"%s\"\n", cmd.c_str());
        overview(stderr);
        return 2;
    }
    if (std::find_if(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; }) !=
        args.end()) {
        std::fputs(it->usage, stdout);
        return 0;
    }
    try {
        return it->run(args);
    } catch (const traction::cli::UsageError& e) {
        std::fprintf(stderr, "traction %s: %s\n", cmd.c_str(), e.what());
        std::fputs(it->usage, stderr);
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "traction %s: %s\n", cmd.c_str(), e.what());
        return 2;
    }
}

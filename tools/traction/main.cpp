// traction: the command-line face of the library. The commands and their
// usage texts are one table (commandTable): `traction help` lists them,
// `traction NAME --help` prints one's usage, a usage error prints it too,
// and an unknown command or option gets the nearest name ("did you mean").
//
// Two programs are built from these sources (tools/CMakeLists.txt):
// `traction`, without the renderer, and traction-render (in libexec), the
// same commands with it. `traction` runs every command that does not draw
// itself and hands one that does (render, play, edit, race --video, laptime
// --out: Command::needs_renderer) to traction-render with execv, so that
// the headless commands start without mapping SDL2's or FFmpeg's libraries
// (docs/performance.md, "Start-up"). A build without the renderer has the
// first alone, and says so for the commands that draw.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/data_paths.hpp"
#include "traction/version.hpp"

namespace traction::cli {

namespace {

#ifdef TRACTION_NO_RENDER
#ifndef TRACTION_RENDERER_PROGRAM
int noRenderer(const Args&) {
    std::fprintf(stderr, "traction: this build has no renderer (TRACTION_BUILD_RENDER=OFF)\n");
    return 2;
}
const char* const kNoRenderer = "this build has no renderer (TRACTION_BUILD_RENDER=OFF)\n";
#endif
#endif
#ifdef TRACTION_NO_NETPLAY
int noNetplay(const Args&) {
    std::fprintf(stderr, "traction netplay: this build has no netplay (TRACTION_BUILD_NETPLAY=OFF)\n");
    return 2;
}
#endif
#ifdef TRACTION_NO_EDITOR
#ifndef TRACTION_RENDERER_PROGRAM
int noEditor(const Args&) {
    std::fprintf(stderr, "traction edit: this build has no editor (TRACTION_BUILD_EDITOR=OFF)\n");
    return 2;
}
#endif
#endif
#ifdef TRACTION_RENDERER_PROGRAM
// Never called: main hands these commands to traction-render first.
int inRenderer(const Args&) { return 2; }
bool always(const Args&) { return true; }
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
         laptimeCommand, laptimeNeedsRenderer},
        {"generate", "a new raceable level from a seed (circuit, rally or city)", kGenerateUsage, generateCommand},
        {"race", "a headless race of AI cars: results, replay and summary", kRaceUsage, raceCommand,
         raceNeedsRenderer},
        {"validate", "driving scenarios against reference values, as docs/validation.md", kValidateUsage,
         validateCommand},
#if defined(TRACTION_RENDERER_PROGRAM)
        {"render", "PNG frames, overview and plots of a replay, or a level's picture", "", inRenderer, always},
        {"play", "drive a level by hand in a window, against autopilot opponents", "", inRenderer, always},
#elif !defined(TRACTION_NO_RENDER)
        {"render", "PNG frames, overview and plots of a replay, or a level's picture", kRenderUsage, renderCommand},
        {"play", "drive a level by hand in a window, against autopilot opponents", kPlayUsage, playCommand},
#else
        {"render", "(not in this build)", kNoRenderer, noRenderer},
        {"play", "(not in this build)", kNoRenderer, noRenderer},
#endif
#if defined(TRACTION_RENDERER_PROGRAM)
        {"edit", "the level editor (headless with --script)", "", inRenderer, always},
#elif !defined(TRACTION_NO_EDITOR)
        {"edit", "the level editor (headless with --script)", kEditUsage, editCommand},
#else
        {"edit", "(not in this build)", "this build has no editor (TRACTION_BUILD_EDITOR=OFF)\n", noEditor},
#endif
#ifndef TRACTION_NO_NETPLAY
        {"netplay", "host or join a race over UDP with rollback (headless)", kNetplayUsage, netplayCommand},
#else
        {"netplay", "(not in this build)", "this build has no netplay (TRACTION_BUILD_NETPLAY=OFF)\n", noNetplay},
#endif
        {"import-tiled", "a Tiled map as a level", kImportTiledUsage, importTiledCommand},
        {"export-tiled", "a level as a Tiled map that import-tiled reads back the same", kExportTiledUsage,
         exportTiledCommand},
        {"list", "the bundled levels, vehicles and replays, by name", kListUsage, listCommand},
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
    std::fputs("  --version     the version\n", out);
}

std::vector<std::string> commandNames() {
    std::vector<std::string> names = {"help"};
    for (const Command& c : traction::cli::commandTable()) names.emplace_back(c.name);
    return names;
}

// A usage error's message, with "did you mean" when it names an unknown
// option close to one of the command's ("--lpas": "--laps"), or a known flag
// given a value ("--quiet=1").
std::string withSuggestion(const std::string& message, const char* usage) {
    const std::string prefix = "unknown option \"";
    if (message.rfind(prefix, 0) != 0) return message;
    std::string option = message.substr(prefix.size(), message.find('"', prefix.size()) - prefix.size());
    const std::vector<std::string> known = traction::cli::usageOptions(usage);
    if (const std::size_t eq = option.find('='); eq != std::string::npos) {
        const std::string name = option.substr(0, eq);
        if (std::find(known.begin(), known.end(), name) != known.end()) return name + " takes no value";
        option = name;
    }
    const std::string near = traction::nearestName(option, known);
    return near.empty() ? message : message + "; did you mean \"" + near + "\"?";
}

#ifdef TRACTION_RENDERER_PROGRAM
// Runs the command line in traction-render (it replaces this process);
// returns only when that cannot start, with the exit code.
int runInRenderer(char** argv) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::string program = (exe.parent_path() / TRACTION_RENDERER_PROGRAM).lexically_normal().string();
    if (!ec) execv(program.c_str(), argv);
    std::fprintf(stderr, "traction %s: cannot start the renderer's program %s: %s\n", argv[1], program.c_str(),
                 ec ? ec.message().c_str() : std::strerror(errno));
    return 2;
}
#endif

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
    if (cmd == "--version" || cmd == "version") {
        std::printf("traction %s\n", traction::version());
        return 0;
    }
    const auto& table = traction::cli::commandTable();
    const auto it = std::find_if(table.begin(), table.end(), [&](const Command& c) { return cmd == c.name; });
    if (it == table.end()) {
        const std::string near = traction::nearestName(cmd, commandNames());
        std::fprintf(stderr, "traction: unknown command \"%s\"%s\n", cmd.c_str(),
                     near.empty() ? "" : ("; did you mean \"" + near + "\"?").c_str());
        overview(stderr);
        return 2;
    }
#ifdef TRACTION_RENDERER_PROGRAM
    if (it->needs_renderer && it->needs_renderer(args)) return runInRenderer(argv);
#endif
    if (std::find_if(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; }) !=
        args.end()) {
        std::fputs(it->usage, stdout);
        return 0;
    }
    try {
        return it->run(args);
    } catch (const traction::cli::UsageError& e) {
        std::fprintf(stderr, "traction %s: %s\n", cmd.c_str(), withSuggestion(e.what(), it->usage).c_str());
        std::fputs(it->usage, stderr);
        return 2;
    } catch (const std::bad_alloc&) {
        // What the command was given, not "std::bad_alloc".
        std::string given;
        for (const std::string& a : args) given += " " + a;
        std::fprintf(stderr, "traction %s:%s: out of memory\n", cmd.c_str(), given.c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "traction %s: %s\n", cmd.c_str(), e.what());
        return 2;
    }
}

#pragma once
// One function per subcommand of the `traction` tool. Each returns the process
// exit code: 0 success, 1 a failed expectation, 2 bad input or usage.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace traction {
struct ReplayDef;
}

namespace traction::cli {

using Args = std::vector<std::string>;

/// A command line the command cannot make sense of (exit 2, with usage).
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A subcommand: its name, the line `traction help` gives it, its usage text
/// (the one place each option is described; `traction NAME --help` prints
/// it, and so does a usage error) and the function that runs it.
struct Command {
    const char* name;
    const char* summary;
    const char* usage;
    int (*run)(const Args&);
    /// Whether these arguments draw (a picture, a window, a video): the
    /// `traction` program then hands the whole command line to
    /// traction-render, the same commands linked with the renderer, so that
    /// the headless commands never load SDL or FFmpeg (main.cpp). Null: never.
    bool (*needs_renderer)(const Args&) = nullptr;
};

/// Every command of this build, in the order `traction help` lists them.
const std::vector<Command>& commandTable();

// Each command's usage text, defined beside its parsing.
extern const char* const kDemoUsage;
extern const char* const kCheckUsage;
extern const char* const kRunUsage;
extern const char* const kDiffUsage;
extern const char* const kAutodriveUsage;
extern const char* const kLaptimeUsage;
extern const char* const kGenerateUsage;
extern const char* const kRaceUsage;
extern const char* const kValidateUsage;
extern const char* const kRenderUsage;
extern const char* const kPlayUsage;
extern const char* const kEditUsage;
extern const char* const kImportTiledUsage;
extern const char* const kExportTiledUsage;
extern const char* const kListUsage;

/// Whether `name` is among the arguments, as "--name" or "--name=value".
bool hasOption(const Args& args, const char* name);

/// race: a video asked for, or one of its options (video_options.hpp).
bool raceNeedsRenderer(const Args& args);
/// laptime: --out (racing_line.png).
bool laptimeNeedsRenderer(const Args& args);
extern const char* const kNetplayUsage;

/// `traction demo [VEHICLE…]`: gear table, top speeds and stopping distances.
int demoCommand(const Args& args);

/// `traction check LEVEL.json…`: a level's summary, or its errors (exit 2).
int checkCommand(const Args& args);

/// `traction run REPLAY.json… [--summary OUT.json] [--telemetry OUT.csv]`:
/// plays replays headless; exit 1 when an expectation fails, 2 on bad input.
int runCommand(const Args& args);

/// `traction diff A B`: the first tick where two runs (replays or hash files) part.
int diffCommand(const Args& args);

/// traction run's options for test writers (run_state.cpp).
struct StateOptions {
    int synctest = 0;                  ///< roll back this many ticks after every tick (0: none)
    std::uint64_t save_state_tick = 0;
    std::string save_state_file;       ///< empty: no --save-state
    std::string resume;                ///< state bytes to start from
    std::string hashes_file;           ///< the hash after every tick
    bool any() const { return synctest > 0 || !save_state_file.empty() || !resume.empty() || !hashes_file.empty(); }
};
/// Plays the replay in WorldConfig::neutral_saves as the options ask;
/// final_hash is where it ended, `played` the ticks it played (from the
/// resumed tick with --resume). 0, or 1 (the sync test diverged, said on
/// stderr), or 2 with `error` naming the file.
int runStateOptions(const std::string& path, const ReplayDef& replay, const StateOptions& options,
                    std::uint64_t& final_hash, std::string& error, std::uint64_t* played = nullptr);

/// `traction autodrive LEVEL --out REPLAY.json …`: the autopilot laps the
/// level's driving line and the drive is written as a replay.
int autodriveCommand(const Args& args);

/// `traction laptime LEVEL [--vehicle V]… [--out DIR]`: the racing line and
/// the speed plan's predicted lap; exit 2 when the level gives no line.
int laptimeCommand(const Args& args);

/// `traction generate --seed S [--style S] [--length M] --out FILE`: a level from a seed.
int generateCommand(const Args& args);

/// `traction race LEVEL [--cars N] [--laps N] …`: a headless race of AI cars,
/// its results table, replay and summary; exit 1 when a car did not finish.
int raceCommand(const Args& args);

/// `traction validate [--out FILE.md]`: fixed driving scenarios against
/// reference values with their sources, as Markdown (docs/validation.md).
int validateCommand(const Args& args);

/// `traction render REPLAY.json|LEVEL.json --out DIR …`: frames, overview and
/// plots of a run, or a level with its legend (SDL2 offscreen, PNG).
int renderCommand(const Args& args);

/// `traction play LEVEL.json [--vehicle NAME] [--record OUT.json]`: drive by
/// hand in a window; exit 2 without a display.
int playCommand(const Args& args);

/// `traction edit LEVEL.json|NAME [--script EDITS --out OUT --screenshot PNG]`,
/// `traction edit --new OUT.json`: the level editor; exit 2 on bad input,
/// a failing script or a failed save.
int editCommand(const Args& args);

/// `traction import-tiled MAP.tmj --out LEVEL.json [--metres-per-pixel X]`:
/// a Tiled map as a checked level (docs/tiled.md); exit 2 on a bad map.
int importTiledCommand(const Args& args);

/// `traction export-tiled LEVEL.json|NAME --out MAP.tmj …`: a level as a
/// Tiled map that import-tiled reads back to the same level.
int exportTiledCommand(const Args& args);

/// `traction list [levels|vehicles|replays]`: the bundled data by name.
int listCommand(const Args& args);
/// `traction netplay host|join ...`: a race over UDP with rollback, headless
/// (docs/netplay.md); exit 1 on a desync or a failed match, 2 on bad input or a refusal.
int netplayCommand(const Args& args);
/// Whether `traction play`'s arguments ask for a network race (--host, --join),
/// and that race in a window (play_netplay.cpp).
bool isNetplayPlay(const Args& args);
int playNetplay(const Args& args);

}  // namespace traction::cli

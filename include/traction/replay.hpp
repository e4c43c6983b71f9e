#pragma once
// Replays: a level, the cars and their inputs per tick (docs/replay-format.md).
// A ReplayDef is plain, validated data: loading it also loads the level and
// every vehicle it names, so a bad reference is reported with the replay's
// file and JSON path before anything runs.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "traction/data_paths.hpp"  // the package's data folder, for bundled names
#include "traction/input_tape.hpp"
#include "traction/level.hpp"
#include "traction/limits.hpp"
#include "traction/load_error.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/world.hpp"

namespace traction {

/// Version 2 adds what a whole match needs (events, the World's settings,
/// exact start headings); a replay that uses none of it is still written as
/// version 1, and version 1 files load and mean what they meant.
constexpr int kReplayFormatVersion = 2;

/// A closed range [lo, hi] a measured figure must fall in.
struct ExpectRange {
    double lo = 0.0, hi = 0.0;
};

/// What a replay expects of one car at the end of the run.
struct ReplayCarExpect {
    std::optional<int> laps;                 ///< exactly this many laps completed
    std::optional<int> min_laps;             ///< at least this many
    std::optional<ExpectRange> lap_time_s;   ///< every completed lap, s
    std::optional<int> min_checkpoints;      ///< checkpoints crossed in order, at least
    std::optional<ExpectRange> max_speed_kmh;
    std::optional<ExpectRange> final_speed_kmh;
    std::optional<ExpectRange> distance_m;   ///< path length driven, m
    /// Largest body side-slip angle |β| while faster than 3 m/s, degrees (a drift).
    std::optional<ExpectRange> max_body_slip_deg;
    std::optional<std::string> final_surface;  ///< surface under the car at the end
    /// The car ends within `radius` m of `center`.
    std::optional<std::pair<Vec2, double>> final_near;
};

struct ReplayExpect {
    std::optional<std::uint64_t> state_hash;  ///< the final World::stateHash()
    std::vector<ReplayCarExpect> cars;        ///< by car index; may be shorter than cars
};

/// A start pose other than a spawn's (a race's grid behind the spawns).
struct ReplayStart {
    Vec2 position;             ///< the car's centre, m
    double heading_deg = 0.0;  ///< degrees, as a spawn's: 0 faces +x
    /// Version 2: the heading exactly as the World had it, rad (a game's
    /// pose in radians does not survive the trip through degrees bit for
    /// bit); when given it is used, and heading_deg is for people.
    std::optional<double> heading_rad;
};

struct ReplayCar {
    std::string vehicle;  ///< as written: a bundled name or a path relative to the replay
    int spawn = 0;        ///< index into the level's spawns
    /// When given, the car starts here instead of at its spawn (the file's
    /// optional `start`, docs/replay-format.md).
    std::optional<ReplayStart> start;
    InputTape inputs;     ///< ticks strictly increasing
    std::shared_ptr<const VehicleDef> def;  ///< loaded
    /// Version 2: the definition is in the file (its "definition"; `vehicle`
    /// is then a label): a car a game built or changed in code.
    bool inline_definition = false;
};

/// A game-side call at a tick (version 2, docs/replay-format.md "Events"):
/// applied before that tick's step, in file order. `car` is an index into
/// the replay's cars (−1 for the world's own kinds); the command holds the
/// rest (its `car` id is the playback's business). A car named by an
/// AddVehicle event joins then, at its `start`, instead of at the start.
struct ReplayEvent {
    int car = -1;
    WorldCommand command;
};

struct ReplayDef {
    std::string level;     ///< as written: relative to the replay file, or a bundled name
    double tick_hz = 60.0;
    std::uint64_t ticks = 0;
    std::vector<ReplayCar> cars;
    /// Version 2: the World's settings the run was made with (the file's
    /// "world"); playback uses them. None: WorldConfig's defaults.
    std::optional<bool> neutral_saves;
    std::optional<int> velocity_iterations, position_iterations;
    std::vector<ReplayEvent> events;  ///< version 2, ticks non-decreasing
    std::optional<ReplayExpect> expect;
    std::shared_ptr<const LevelDef> level_def;  ///< loaded
    std::string file;  ///< the replay's own path (for messages), may be empty
};

/// What a replay may ask for; past these, loading throws LoadError at /cars
/// or /ticks. The defaults (docs/limits.md) suit any real race; a caller
/// with reason to go further (a soak test) raises them (`traction run
/// --max-cars N --max-seconds S`).
struct ReplayLimits {
    std::size_t max_cars = limits::kDefaultMaxCars;
    double max_seconds = limits::kDefaultMaxReplaySeconds;  ///< ticks / tick_hz
};

/// Loads, validates and resolves a replay file (its level and vehicles too).
ReplayDef loadReplayFile(const std::string& path, const ReplayLimits& limits = {});
/// A bundled replay by name ("city_lap": replays/city_lap.json in the data
/// folders, data_paths.hpp) or a replay file, as loadLevel takes a level;
/// throws LoadError listing the bundled replays when the name is none.
ReplayDef loadReplay(const std::string& name_or_path, const ReplayLimits& limits = {});
/// The bundled replays' names: a lap of each bundled level.
std::vector<std::string> bundledReplayNames();
/// The same from text; relative paths resolve against base_dir.
ReplayDef loadReplayText(const std::string& text, const std::string& file_label,
                         const std::string& base_dir, const ReplayLimits& limits = {});

/// The replay as JSON text that loads back to the same run.
std::string saveReplay(const ReplayDef& replay);

/// "0123456789abcdef": a hash as the replay and summary files write it.
std::string hashToHex(std::uint64_t hash);

/// Every car's input at every tick, [tick][car] (a TapePlayer only goes
/// forward; a rollback or a resume plays ticks again).
std::vector<std::vector<DriverInput>> inputsByTick(const ReplayDef& replay);

/// The World pose of a replay car's `start`: heading_rad when given, else
/// heading_deg to radians (as a spawn's).
Pose startPose(const ReplayStart& start);

/// The format version saveReplay writes for it: 2 when it uses events, the
/// world's settings or exact headings, else 1.
int replayFormatVersion(const ReplayDef& replay);

/// The World's settings a replay is played with: `base` (a caller's
/// solver, neutral_saves) with the replay's tick rate and what it recorded.
WorldConfig replayWorldConfig(const ReplayDef& replay, WorldConfig base = {});

/// A recording World's run as a replay: every car it had (those added
/// before recording began start the replay; those added while recording
/// join by an event), each one's tape, and every logged call as an event,
/// so that runReplay plays it to the World's state hash bit for bit. The
/// World must have recorded from its first tick (World::setRecording(true)
/// before the first step; cars may be added before or after). `level` is
/// the World's level, `level_ref` its name in the file; `vehicle_ref` names
/// a car's definition in the file (a bundled name or a path; cars retuned
/// carry their new definitions inline). Throws std::invalid_argument for a
/// World that did not record from tick 0.
ReplayDef recordReplay(const World& world, std::shared_ptr<const LevelDef> level, const std::string& level_ref,
                       const std::function<std::string(VehicleId, const VehicleDef&)>& vehicle_ref);

}  // namespace traction

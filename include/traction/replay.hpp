#pragma once
// Replays: a level, the cars and their inputs per tick (docs/replay-format.md).
// A ReplayDef is plain, validated data: loading it also loads the level and
// every vehicle it names, so a bad reference is reported with the replay's
// file and JSON path before anything runs.
#include <cstdint>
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

namespace traction {

constexpr int kReplayFormatVersion = 1;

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
};

struct ReplayCar {
    std::string vehicle;  ///< as written: a bundled name or a path relative to the replay
    int spawn = 0;        ///< index into the level's spawns
    /// When given, the car starts here instead of at its spawn (the file's
    /// optional `start`, docs/replay-format.md).
    std::optional<ReplayStart> start;
    InputTape inputs;     ///< ticks strictly increasing
    std::shared_ptr<const VehicleDef> def;  ///< loaded
};

struct ReplayDef {
    std::string level;     ///< as written: relative to the replay file, or a bundled name
    double tick_hz = 60.0;
    std::uint64_t ticks = 0;
    std::vector<ReplayCar> cars;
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

}  // namespace traction

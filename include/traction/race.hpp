#pragma once
// A headless race of AI cars (`traction race`, docs/ai.md "Races"): N
// RaceDrivers from the level's spawns (more cars than spawns: a grid behind
// them along the racing line, clear of the walls), recorded as a replay that
// `traction run` plays back to the same state hash, with each car's result:
// laps, lap times, contacts, time stuck, and why a car did not finish.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "traction/driver_set.hpp"
#include "traction/race_driver.hpp"
#include "traction/replay.hpp"
#include "traction/world.hpp"

namespace traction {

/// A car of a race that is not the race's own vehicle (RaceConfig::vehicles).
struct RaceVehicle {
    std::string ref;  ///< as the replay writes it: a bundled name or a path relative to it
    std::shared_ptr<const VehicleDef> def;
};

/// The largest RaceConfig::line_margin_m, m.
inline constexpr double kMaxLineMargin = 10.0;

struct RaceConfig;
/// The racing line's settings every car of a race gets (its margin).
RacingLineConfig raceLineConfig(const RaceConfig& config);

struct RaceConfig {
    int cars = 4;                ///< 1..limits::kDefaultMaxCars
    int laps = 3;                ///< ≥ 1
    double tick_hz = 60.0;
    double skill = 1.0;          ///< every driver's, 0..1, unless `skills` says
    /// One skill a car, in grid order (so many as the cars); empty: `skill` for all.
    std::vector<double> skills;
    /// One vehicle a car, in grid order (so many as the cars); empty: the
    /// race's vehicle for all. Each gets its own course (its width, its plan).
    std::vector<RaceVehicle> vehicles;
    /// One aggression a car (RaceDriverConfig::aggression, 0..1), in grid
    /// order (so many as the cars); empty: RaceDriverConfig's default for all.
    std::vector<double> aggressions;
    /// Rain from this simulated second on (`traction race --rain-at`): every
    /// surface X of the level that has a wet_X (asphalt, concrete, dirt, as
    /// the built-in table or the level defines them) grips as wet_X from the
    /// tick at that second, as World::setSurface events the replay records,
    /// so `traction run` plays the wet race back to its hash. < 0: dry.
    double rain_at_s = -1.0;
    /// Clearance the racing line keeps beyond half a car's width from walls
    /// and obstacles, m (RacingLineConfig::margin_m; `traction race
    /// --line-margin`), 0..10: every car's line is computed with it.
    double line_margin_m = RacingLineConfig{}.margin_m;
    std::uint64_t seed = 1;      ///< car i's driver gets seed·1000 + i
    /// The World's mode (WorldConfig::neutral_saves): a race saved part way
    /// goes on alike however often it saved; the replay says so, so that
    /// `traction run` (and --synctest) plays it in the same mode.
    bool neutral_saves = false;
    /// Give up after this many simulated seconds; 0: 2.5 × the predicted
    /// race (laps × the predicted lap) + 60 s.
    double max_seconds = 0.0;
    bool rubber_banding = false;
    /// Starting poses for the first cars instead of the grid (tests: a car
    /// facing a wall, a car in a mud pit).
    std::vector<Pose> starts;
    /// Called after each tick (tests: rain at a tick, World::setSurface).
    /// A race with it plays back the same only if what it does is in the
    /// replay too (setSurface is not).
    std::function<void(World&)> after_tick;
};

struct RaceCarResult {
    int car = 0;                   ///< its index in the replay, from 0 (tables and files print car + 1)
    int position = 0;              ///< 1 = winner
    int laps = 0;
    std::vector<double> lap_times_s;
    double best_lap_s = 0.0;       ///< 0 when it did no lap
    double total_s = 0.0;          ///< to its finish (or the race's end), s
    bool finished = false;
    int wall_contacts = 0;         ///< impacts with walls and obstacles (closing faster than 1 m/s)
    /// Those impacts: when, what it hit (a wall or an obstacle), how hard.
    struct Impact {
        std::uint64_t tick = 0;
        BodyRef body;
        double approach_mps = 0.0;  ///< closing speed along the normal, m/s
    };
    std::vector<Impact> wall_impacts;
    int car_contacts = 0;          ///< impacts with other cars (the same)
    double stuck_s = 0.0;          ///< time it spent stuck (RaceDriver::stuckSeconds), s
    int replans = 0;               ///< times it found the grip changed
    std::string why_not;           ///< for a car that did not finish
    // What the race was for it (the results file, raceResultsJson):
    double skill = 1.0;            ///< its driver's
    std::string vehicle;           ///< its definition's name
    int mistakes = 0;              ///< corners it got wrong (RaceDriver::mistakes)
    /// Cars it passed on the road (and stayed ahead of for a second), and
    /// times it was passed.
    int overtakes = 0, overtaken = 0;
    /// Its place as it completed each lap (1 = first across the line on that lap).
    std::vector<int> positions_by_lap;
};

/// A pass on the road: `car` went ahead of `passed` at `tick` and stayed
/// ahead for a second (kOvertakeHold), on lap `lap` (from 1) of the passer.
struct RaceOvertake {
    std::uint64_t tick = 0;
    int car = 0, passed = 0;  ///< car indices (from 0)
    int lap = 1;
};

struct RaceResult {
    ReplayDef replay;                   ///< the race as a replay (expect: hash, laps)
    std::vector<RaceCarResult> cars;    ///< by car index
    std::vector<int> order;             ///< car indices, winner first
    double predicted_lap_s = 0.0;       ///< the speed plan's, at the race's skill
    int laps = 0;                       ///< the race's
    std::uint64_t ticks = 0;
    std::uint64_t state_hash = 0;
    /// For each lap, the cars in the order they completed it (car indices).
    std::vector<std::vector<int>> lap_chart;
    std::vector<RaceOvertake> overtakes;  ///< in the order they happened
    bool all_finished() const;
};

/// Where N cars start: the level's spawns in order, then two abreast (one
/// where the road is narrow) in rows behind the rearmost spawn along the
/// racing line, facing along it. Throws std::invalid_argument when the
/// road behind the spawns cannot hold them.
std::vector<Pose> gridPoses(const LevelDef& level, const RacingLine& line, const VehicleDef& vehicle, int cars);

/// A race stepped a tick at a time: what runRace runs through, and what
/// saves part way and resumes, in this process or another (docs/ai.md,
/// "Rollback"): its state bytes are the World's with an extension holding
/// the AI drivers (DriverSet) and the race so far (config, laps, lap times,
/// contacts, the recorded inputs), so a resumed race ends at the same state
/// hash and the same results as the race played through.
class Race {
public:
    /// As runRace's arguments. `level_source` is how to load the level again
    /// on a resume (a bundled name or a path; default: level_ref).
    Race(const std::string& level_ref, std::shared_ptr<const LevelDef> level, const std::string& vehicle_ref,
         std::shared_ptr<const VehicleDef> vehicle, const RaceConfig& config,
         std::shared_ptr<const RaceCourse> course = nullptr, std::string level_source = {});
    ~Race();
    Race(const Race&) = delete;
    Race& operator=(const Race&) = delete;

    /// A race from its state bytes (saveStateBytes), going on from there: its
    /// level loaded from the source it was saved with (loadLevel), its cars,
    /// drivers and laps from the bytes. `config.after_tick` may be given again
    /// (it is code, not state). Throws std::invalid_argument (or LoadError for
    /// the level) naming what is wrong.
    static std::unique_ptr<Race> resume(const std::uint8_t* data, std::size_t size,
                                        std::function<void(World&)> after_tick = {});

    /// Every car finished, or the time ran out.
    bool over() const;
    /// One tick: the drivers drive (a held grid row brakes), the World steps,
    /// the contacts and laps are counted.
    void step();
    std::uint64_t tick() const;
    const World& world() const;
    const DriverSet& drivers() const;
    const RaceConfig& config() const;
    /// The race now as state bytes (docs/state-format.md, the extension in docs/ai.md).
    std::vector<std::uint8_t> saveStateBytes() const;
    /// The results as they stand (every car still out counts as not
    /// finished), and the race as a replay from its first tick.
    RaceResult result() const;

    struct Impl;  ///< (opaque)

private:
    explicit Race(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Runs the race. The course may be given (computeCourse of this level and
/// vehicle) or is computed.
RaceResult runRace(const std::string& level_ref, std::shared_ptr<const LevelDef> level,
                   const std::string& vehicle_ref, std::shared_ptr<const VehicleDef> vehicle,
                   const RaceConfig& config, std::shared_ptr<const RaceCourse> course = nullptr);

/// The results as JSON (`traction race --results`; docs/ai.md, "Results"):
/// per car, numbered from 1 as the table and the video's HUD number them,
/// its grid place, vehicle, skill, place, laps, lap times, contacts, time
/// stuck, overtakes and place at each lap; the race's lap chart and its
/// overtakes.
std::string raceResultsJson(const RaceResult& result);

/// The results table, one line a car, winner first; cars numbered from 1
/// (car index + 1), as the video's HUD and the results file number them.
std::string raceTable(const RaceResult& result);

}  // namespace traction

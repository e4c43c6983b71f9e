#pragma once
// Driving a level by hand, without any window: controls held and released,
// gamepad axes, the fixed-tick World stepped from real time with an
// accumulator, the two last states kept for interpolated drawing, a restart,
// and the drive recorded as a replay. The window (play_window.hpp) feeds it
// SDL's events; tests feed it directly.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "traction/driver_input.hpp"
#include "traction/level.hpp"
#include "traction/render/scene.hpp"
#include "traction/replay.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/world.hpp"

namespace traction::render {

/// What a key or button does while held.
enum class Control { Throttle, Brake, SteerLeft, SteerRight, Handbrake };

/// A gamepad's analogue controls, already in the input ranges.
struct AnalogInput {
    double throttle = 0.0;   ///< 0..1 (right trigger)
    double brake = 0.0;      ///< 0..1 (left trigger)
    double steer = 0.0;      ///< −1 left .. +1 right (left stick)
    double handbrake = 0.0;  ///< 0..1
};

struct PlayConfig {
    /// The level's spawn to start from; with opponents the grid's first:
    /// they take it and the spawns after, and the player starts behind them
    /// (spawn + opponents), so no AI car waits behind a player who has not
    /// moved yet.
    int spawn = 0;
    double tick_hz = 60.0;   ///< fixed ticks per second
    /// Most ticks one advance() runs (a stall does not make the game race to catch up).
    int max_ticks_per_advance = 10;
    /// AI drivers (traction/race_driver.hpp) on the spawns after the player's
    /// (needs a level that gives a racing line and that many more spawns;
    /// PlaySession throws std::invalid_argument otherwise).
    int opponents = 0;
    /// The opponents' car; null: the player's.
    std::shared_ptr<const VehicleDef> opponent_vehicle;
    /// The opponents' skill (RaceDriverConfig::skill), 0..1.
    double opponent_skill = 1.0;
    /// Laps of a race (each car's finish is marked after them); 0: free driving.
    int laps = 3;
    /// A race (laps and checkpoints) starts after a countdown of this many
    /// seconds of real time ("3", "2", "1", then "GO!"), in which advance()
    /// runs no tick: every car waits for it alike. step() (scripted and test
    /// drives, one tick a frame) starts at once. 0: none.
    double countdown_s = 3.0;
};

/// Where one car stands in the race, after the last tick.
struct RaceStanding {
    VehicleId vehicle = 0;
    bool player = false;
    int laps = 0;               ///< laps completed
    int next_checkpoint = 0;    ///< the checkpoint to cross next
    double lap_time_s = 0.0;    ///< the lap under way, s
    double last_lap_s = 0.0;    ///< the last lap completed, s (0: none yet)
    double best_lap_s = 0.0;    ///< the fastest, s (0: none yet)
    int position = 1;           ///< 1 leads: finishers by time, then by laps, checkpoints and distance
    bool finished = false;      ///< the race's laps done
    double finish_time_s = 0.0; ///< when, s from the start
    double gap_to_leader_s = 0.0;  ///< how long ago the leader was here, s (traction::race)
    bool wrong_way = false;     ///< going back along the track for a second
    bool off_track = false;     ///< all four wheels off the road's surfaces
};

/// The automatic gearbox's selector as a player sees it.
enum class Selector {
    Drive,
    Reverse,
    ToDrive,    ///< drive chosen while rolling backwards: braking to a stop first
    ToReverse,  ///< reverse chosen while rolling forwards: braking to a stop first
    Manual,     ///< a manual gearbox (the HUD shows the gear)
};

/// Something to tell the player ("LAP 2 OF 3", "FINISHED 1ST"), with the tick it happened.
struct RaceMessage {
    std::string text;
    std::uint64_t tick = 0;
};

class PlaySession {
public:
    /// Throws std::out_of_range for a spawn the level does not have.
    PlaySession(std::shared_ptr<const LevelDef> level, std::shared_ptr<const VehicleDef> vehicle,
                PlayConfig config = {});
    ~PlaySession();

    /// Keyboard: a control pressed (true) or released (false).
    void setHeld(Control control, bool held);
    /// Gamepad: its analogue controls (combined with the keys: the larger
    /// pedal wins, the keys' steering when they steer).
    void setAnalog(const AnalogInput& analog);
    /// Automatic gearbox: the selector. Reverse or drive engages at once near
    /// standstill; chosen while rolling the other way, the car brakes to a
    /// stop first (the throttle brakes), then engages (selector()).
    /// Manual gearbox: a shift down (reverse = true) or up for the next tick.
    void selectReverse(bool reverse);
    Selector selector() const;

    /// A fresh world at the spawn; the recording starts again with it.
    void restart();

    /// Runs as many fixed ticks as `seconds` of real time hold (with what was
    /// left over last time, at most max_ticks_per_advance); returns how many.
    int advance(double seconds);
    /// Runs exactly one tick (scripted and test drives).
    void step();

    /// Left-over fraction of a tick in the accumulator, [0, 1): how far to
    /// draw between the previous and the current state.
    double alpha() const;
    /// The scene to draw now: the last two ticks interpolated by alpha().
    SceneSnapshot drawScene() const;
    /// The scene after the last tick.
    const SceneSnapshot& currentScene() const;

    const World& world() const;
    const std::shared_ptr<const LevelDef>& level() const;
    /// The player's car (the first added); opponents follow in World::vehicles() order.
    VehicleId vehicle() const;
    /// Every car's race, in World::vehicles() order (the player first).
    const std::vector<RaceStanding>& standings() const;
    int raceLaps() const;
    /// Seconds of the countdown left before the start (0: under way, or none).
    double countdown() const;
    /// The spawn the player's car started on (PlayConfig::spawn alone, or
    /// behind the opponents).
    int playerSpawn() const;
    /// The latest message, if one was given in the last `within_ticks` ticks.
    const RaceMessage* message(std::uint64_t within_ticks) const;
    /// The input the next tick will be stepped with.
    DriverInput input() const;
    std::uint64_t ticks() const;  ///< since the last restart
    std::uint64_t stateHash() const;
    int restarts() const;

    /// Called after every tick (e.g. to lay skid marks), and after a restart.
    void onTick(std::function<void(const SceneSnapshot&)> f);
    void onRestart(std::function<void()> f);

    /// The drive since the last restart as a replay: `level_ref` and
    /// `vehicle_ref` as the file should name them (`opponent_ref` the
    /// opponents' car, "" for the player's), every car's recorded tape, and
    /// an expect block with the final state hash.
    ReplayDef recordedReplay(const std::string& level_ref, const std::string& vehicle_ref,
                             const std::string& opponent_ref = "") const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction::render

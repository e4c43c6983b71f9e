#pragma once
// A scripted driver that follows a level's driving line (pure pursuit for the
// steering, a speed plan from the line's curvature for throttle and brake).
// It makes replays for tests and lets a designer check that a level can be
// driven: `traction autodrive`. Deterministic: same inputs, same outputs.
#include <cstdint>
#include <string>
#include <vector>

#include "traction/driver_input.hpp"
#include "traction/level.hpp"
#include "traction/replay.hpp"
#include "traction/vehicle_def.hpp"
#include "traction/vehicle_state.hpp"

namespace traction {

struct AutopilotConfig {
    /// Fraction of the road's adhesion budget used for cornering (μ_max·μ_road·g).
    double corner_grip = 0.55;
    /// Braking deceleration planned ahead of a corner, as a fraction of that budget.
    double brake_grip = 0.5;
    double max_speed_mps = 60.0;  ///< never faster than this, m/s
    /// The World's ticks a second the autopilot drives at, Hz: its feel for
    /// wheelspin (the throttle it allows halved for every 1/60 s a rear tyre
    /// is past its budget, recovering 1.2 a second) is per second, not per
    /// tick (issue 34: per tick it cut a 480 Hz launch eight times as hard).
    double tick_hz = 60.0;
};

class Autopilot {
public:
    /// The level must have a driving line of at least 3 points. The autopilot
    /// keeps what it needs of both (its path from the level's line, its own
    /// copy of the vehicle), never a reference: either may be a temporary,
    /// e.g. Autopilot(level, loadVehicle("buggy")).
    Autopilot(const LevelDef& level, const VehicleDef& vehicle, AutopilotConfig config = {});

    /// The controls for the coming tick, given the car's state.
    DriverInput drive(const VehicleState& s);

    /// Index of the path point the car is nearest to (for tests).
    std::size_t pathIndex() const { return index_; }

private:
    std::vector<Vec2> path_;        ///< the rounded line, ~1 m apart
    std::vector<double> v_limit_;   ///< corner speed limit at each point on its surface, m/s
    std::vector<double> mu_road_;   ///< the level's μ_road at each point
    VehicleDef vehicle_;            ///< a copy: plain data, a few hundred bytes
    AutopilotConfig config_;
    std::size_t index_ = 0;
    bool located_ = false;
    double throttle_limit_ = 1.0;  ///< lowered by wheelspin, recovers slowly
    double last_throttle_ = 0.0;
    double spin_cut_ = 0.5;        ///< the throttle limit's factor per tick of wheelspin
    double spin_recovery_ = 0.02;  ///< and its rise per tick without
};

/// How an autopilot drive went, and why it stopped short when it did.
struct AutodriveReport {
    int laps = 0;                       ///< laps completed
    std::uint64_t ticks = 0;            ///< ticks driven
    double first_lap_s = 0.0;           ///< the first lap, s (0: none done)
    double best_lap_s = 0.0;            ///< fastest lap, s (0: none done)
    int next_checkpoint = 0;            ///< the checkpoint it was heading for at the end
    int checkpoints_total = 0;          ///< the level's checkpoints
    /// The car stood still (under kStuckSpeed for kStuckSeconds) before its
    /// laps were done: against a wall, in a corner; the drive ended there.
    bool stuck = false;
    Vec2 stuck_at;                      ///< where it stood, m
    double stuck_after_s = 0.0;         ///< when it stopped moving, s from the start

    /// One line a designer reads: "1 lap in 74.2 s" or why not.
    std::string summary(int laps_wanted) const;
};

/// Speed under which a car counts as standing, m/s, and for how long before the
/// autopilot gives up, s.
constexpr double kStuckSpeed = 0.3;
constexpr double kStuckSeconds = 5.0;

/// Drives `laps` laps from spawn `spawn` with the autopilot (stopping after the
/// last lap, when stuck, or at max_ticks) and returns the replay of that drive:
/// the level and vehicle as named, the recorded tapes, and an expect block with
/// the laps done and the final state hash. `report`, when given, says how it went.
ReplayDef autodrive(const std::string& level_ref, std::shared_ptr<const LevelDef> level,
                    const std::string& vehicle_ref, std::shared_ptr<const VehicleDef> vehicle,
                    int spawn, int laps, double tick_hz, std::uint64_t max_ticks,
                    AutopilotConfig config = {}, AutodriveReport* report = nullptr);

}  // namespace traction

#pragma once
// An AI racing driver (docs/ai.md, "The driver"): it follows a RaceCourse's
// line at its speed plan near the limit, reads the grip under and ahead of
// it from the World each tick (so after World::setSurface it brakes for the
// road as it is now), sees the other cars through the World (their states:
// position, velocity) and keeps off them, overtakes on a line beside its own
// when it is faster and there is room, and gets itself out when stuck
// (reverses, turns, rejoins). Deterministic: its inputs are a function of
// the World and of its seed; no clocks, no hidden randomness. drive() does
// not allocate.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "traction/driver_input.hpp"
#include "traction/speed_plan.hpp"
#include "traction/world.hpp"

namespace traction {

struct RaceDriverConfig {
    /// 0..1: the grip fraction the plan uses (0.80 at 0 to 0.92 at 1), how
    /// closely it keeps to its line (an offset wandering up to 1.5 m at 0),
    /// and how often it looks at the other cars (every tick at 1, every 6th at 0).
    double skill = 1.0;
    /// Seeds the line's wander (and nothing else): two drivers of one skill
    /// with different seeds drive slightly different lines.
    std::uint64_t seed = 0;
    /// Rubber banding: setPace's factor is used only when this is on.
    bool rubber_banding = false;
    /// How far ahead other cars are seen, m.
    double sight_m = 40.0;
};

/// What the driver is doing this tick (for tests, the race runner's counts, HUDs).
enum class DriverMode : unsigned char {
    Racing,      ///< on its line at the plan's speed
    Following,   ///< held behind a car ahead with no room to pass
    Overtaking,  ///< on a line beside its own to pass
    Reversing,   ///< backing out of a wall, a pile-up or a mud pit
};

class RaceDriver {
public:
    /// The course is shared (one per level and car, computeCourse); the
    /// driver keeps its own speed plan of it, for its skill.
    RaceDriver(std::shared_ptr<const RaceCourse> course, RaceDriverConfig config = {});

    /// The other cars it should see (copied; call again when cars are added
    /// or removed). Its own id may be among them: it is skipped.
    void setRivals(const std::vector<VehicleId>& rivals);

    /// The controls for the coming tick of car `self` in `world`.
    DriverInput drive(const World& world, VehicleId self);

    /// Rubber banding: a factor on the grip fraction, within [0.85, 1.05]
    /// (a race runner lowers it for a leader far ahead). Ignored unless
    /// RaceDriverConfig::rubber_banding.
    void setPace(double factor);

    DriverMode mode() const { return mode_; }
    /// The station the car is at.
    std::size_t station() const { return station_; }
    /// Seconds it has been stuck in all: the time it spent backing out, and
    /// the watchdog's windows (2.5 s each) in which it meant to go on but got
    /// less than 3 m along the lap.
    double stuckSeconds() const { return stuck_total_s_; }
    /// The plan it drives to now (its skill's, for the grip it last read).
    const SpeedPlan& plan() const { return plan_; }
    /// Times it found the grip changed and planned again.
    int replans() const { return replans_; }
    const RaceCourse& course() const { return *course_; }

private:
    void locate(Vec2 p);
    void replan(const World& world);
    double planSpeedAt(double s) const;

    std::shared_ptr<const RaceCourse> course_;
    RaceDriverConfig config_;
    SpeedPlanConfig plan_config_;
    std::vector<PlanPoint> points_;  ///< the course's, with the grip as last read
    /// The surface last read at each station's point (what a change is
    /// noticed by: adhesion, rolling resistance, sink drag).
    std::vector<std::array<double, 3>> seen_;
    SpeedPlan plan_;
    std::vector<VehicleId> rivals_;
    double pace_ = 1.0;
    double wander_amp_m_ = 0.0, wander_phase_[2] = {0.0, 0.0}, wander_wave_m_[2] = {170.0, 61.0};
    int sense_every_ = 1;

    // State between ticks.
    std::size_t station_ = 0;
    bool located_ = false;
    std::uint64_t ticks_ = 0;
    std::size_t check_at_ = 0;      ///< the station the rolling grip check reads next
    double offset_m_ = 0.0;         ///< beside the line, + left, m
    double offset_goal_m_ = 0.0;
    double follow_speed_mps_ = 1e9; ///< a car ahead holds it to this
    double rival_speed_ = 1e9;      ///< that car's speed along its heading, m/s
    DriverMode mode_ = DriverMode::Racing;
    double stuck_s_ = 0.0, stuck_total_s_ = 0.0;
    double blocked_s_ = 0.0;        ///< held up behind a car that does not move, s
    double progress_t_ = 0.0;       ///< s since the watchdog last looked
    double progress_s_ = 0.0;       ///< where along the lap it was then, m
    double progress_alpha_ = 0.0;   ///< rad its way on was off its heading then
    double reverse_s_ = 0.0;        ///< time left backing out, s
    double reverse_steer_ = 0.0;
    Vec2 reverse_from_;             ///< where backing out began
    bool creep_forward_ = false;    ///< this recovery goes out forwards (blocked behind)
    double reverse_distance_ = 0.0; ///< how far to back out this time, m
    int recoveries_ = 0;
    int legs_ = 0;                  ///< legs of this recovery's many-point turn so far
    double throttle_limit_ = 1.0, last_throttle_ = 0.0;
    bool was_slow_ = false;         ///< below kPullAwaySpeed the tick before
    double last_speed_ = 0.0;       ///< m/s, the tick before
    double speed_half_s_ago_ = 0.0; ///< m/s, at the last half-second mark
    bool gaining_ = false;          ///< faster than half a second before
    int replans_ = 0;
};

}  // namespace traction

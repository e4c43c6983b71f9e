#pragma once
// RaceDriver's insides (private to the driver layer): the course it shares,
// its config and what the config gives, the plan for the grip it last read
// (shared between copies until one replans), the rivals it looks at, and its
// memory between ticks (driver_memory.hpp: the field table its saved bytes
// follow).
#include <memory>
#include <vector>

#include "driver_memory.hpp"
#include "traction/race_driver.hpp"
#include "traction/speed_plan.hpp"

namespace traction {

/// A mistake a driver below skill 1 makes at a corner (RaceDriver::Impl::chooseMistake).
enum class MistakeKind : std::int32_t { None = 0, LateBrake, EarlyBrake, RunWide, SlideLate };

struct RaceDriver::Impl {
    /// The plan for the grip of each of the level's surfaces as last read.
    struct Plan {
        std::vector<PlanGrip> seen;     ///< by level surface index
        std::vector<PlanPoint> points;  ///< the course's, with that grip
        SpeedPlan plan;
    };

    Impl(std::shared_ptr<const RaceCourse> course, RaceDriverConfig config);

    /// What the config gives: the plan's grip fraction, the line's wander,
    /// how often it looks at the others (config.skill clamped first).
    void configure();
    void locate(Vec2 p);
    /// Reads every surface's grip from the World and plans for it.
    void replan(const World& world);
    /// Plans for this grip (no World: what a restore does too).
    void planFor(const std::vector<PlanGrip>& seen);
    /// The plan's speed `ahead_m` along from its station (behind it when negative).
    double planSpeedAt(double ahead_m) const;
    /// The speed it may have now on a path `offset_m` beside the line (+ left).
    double offsetSpeedLimit(double offset_m, double along_m, double v_now) const;
    /// Decides at a braking zone's start whether it gets this corner wrong.
    void chooseMistake();
    /// The mistake it is making here, if any.
    MistakeKind activeMistake() const;
    DriverInput drive(const World& world, VehicleId self);

    std::shared_ptr<const RaceCourse> course;
    RaceDriverConfig config;
    // From the config (configure()).
    SpeedPlanConfig plan_config;
    double wander_amp_m = 0.0, wander_phase[2] = {0.0, 0.0}, wander_wave_m[2] = {170.0, 61.0};
    int sense_every = 1;
    std::uint64_t mistake_seed = 0;

    std::shared_ptr<Plan> plan;
    /// From each station, m along the line to the next place too narrow for
    /// two abreast (room either side less than a car's width and the room
    /// kept between cars), or more than the farthest the driver looks for one
    /// (from the course alone: made once, shared by copies).
    std::shared_ptr<const std::vector<float>> narrow_ahead_m;
    std::vector<VehicleId> rivals;
    std::vector<PlanGrip> read_grip;  ///< replan's scratch: the grip as read from the World
    driver_detail::DriverMemory m;
    DriverTrace trace;
};

}  // namespace traction

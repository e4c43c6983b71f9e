#pragma once
// An AI racing driver (docs/ai.md, "The driver"): it follows a RaceCourse's
// line at its speed plan near the limit, reads the grip under and ahead of
// it from the World each tick (so after World::setSurface it brakes for the
// road as it is now), sees the other cars through the World (their states:
// position, velocity) and keeps off them, overtakes on a line beside its own
// when it is faster and there is room, and gets itself out when stuck
// (reverses, turns, rejoins). Deterministic: its inputs are a function of
// the World and of its state; no clocks, no hidden randomness. drive() does
// not allocate.
//
// Its whole state between ticks is plain data that saveState() writes as
// bytes and restoreState() reads back (docs/ai.md, "Rollback"): a driver
// restored from them drives on exactly as the one that saved. A set of them
// travels with the World's state bytes (traction/driver_set.hpp).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "traction/driver_input.hpp"
#include "traction/speed_plan.hpp"
#include "traction/world.hpp"

namespace traction {

struct RaceDriverConfig {
    /// 0..1: the grip fraction the plan uses (0.76 at 0 to 0.92 at 1), how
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
    /// 0..1: how boldly it races others: the room it leaves beside a car it
    /// passes (less when bolder), how readily it pulls out to pass, how far
    /// it covers the inside when defending (not at all at 0).
    double aggression = 0.5;
};

/// What the driver is doing this tick (for tests, the race runner's counts, HUDs).
enum class DriverMode : unsigned char {
    Racing,      ///< on its line at the plan's speed
    Following,   ///< held behind a car ahead with no room to pass
    Overtaking,  ///< on a line beside its own to pass
    Reversing,   ///< backing out of a wall, a pile-up or a mud pit
    Defending,   ///< covering the inside of the next corner from a faster car behind
    LettingBy,   ///< off its line for a car a lap up, lifting
};

/// What the driver decided in its last tick, for HUDs, tools and tests (not state).
struct DriverTrace {
    double line_lateral_m = 0.0;   ///< the car beside its line, + left, m
    double offset_m = 0.0;         ///< where it drives beside the line, + left, m
    double offset_goal_m = 0.0;    ///< where that is going, m
    double target_speed_mps = 0.0; ///< the speed it drove to, m/s
    double plan_speed_mps = 0.0;   ///< the plan's there, m/s
    double follow_speed_mps = 0.0; ///< a car ahead held it to this (1e9: none), m/s
};

class RaceDriver {
public:
    /// The course is shared (one per level and car, computeCourse); the
    /// driver keeps its own speed plan of it, for its skill.
    RaceDriver(std::shared_ptr<const RaceCourse> course, RaceDriverConfig config = {});
    ~RaceDriver();
    /// Copies drive on alike (they share the course and, until one replans, the plan).
    RaceDriver(const RaceDriver& other);
    RaceDriver& operator=(const RaceDriver& other);
    RaceDriver(RaceDriver&& other) noexcept;
    RaceDriver& operator=(RaceDriver&& other) noexcept;

    /// The other cars it should see (copied; call again when cars are added
    /// or removed). Its own id may be among them: it is skipped.
    void setRivals(const std::vector<VehicleId>& rivals);
    const std::vector<VehicleId>& rivals() const;

    /// The controls for the coming tick of car `self` in `world`.
    DriverInput drive(const World& world, VehicleId self);

    /// Rubber banding: a factor on the grip fraction, within [0.85, 1.05]
    /// (a race runner lowers it for a leader far ahead). Ignored unless
    /// RaceDriverConfig::rubber_banding.
    void setPace(double factor);

    DriverMode mode() const;
    /// The station the car is at.
    std::size_t station() const;
    /// Seconds it has been stuck in all: the time it spent backing out, and
    /// the watchdog's windows (2.5 s each) in which it meant to go on but got
    /// less than 3 m along the lap.
    double stuckSeconds() const;
    /// The plan it drives to now (its skill's, for the grip it last read).
    const SpeedPlan& plan() const;
    /// Times it found the grip changed and planned again.
    int replans() const;
    /// Mistakes it made so far (below skill 1: a corner braked late or
    /// early, run wide, a slide caught late).
    int mistakes() const;
    /// What it decided in its last drive().
    const DriverTrace& trace() const;
    const RaceCourse& course() const;
    const std::shared_ptr<const RaceCourse>& sharedCourse() const;
    const RaceDriverConfig& config() const;

    // ---- its state (docs/ai.md, "Rollback") ----
    /// Everything it carries between ticks, as bytes: its config, mode,
    /// timers, random stream, offsets, recovery, the rivals it sees and the
    /// grip it last planned for, with the course's fingerprint. About 0.5 KB.
    std::vector<std::uint8_t> saveState() const;
    /// The same, appended to `out` (no allocation once `out` has held them).
    void saveState(std::vector<std::uint8_t>& out) const;
    /// Back to saved bytes: from then on it drives as the driver that saved
    /// them (its config too comes from the bytes). Its plan is made again
    /// from the grip the bytes say it had seen, unless it already has that
    /// plan. Bytes of another course, truncated or damaged ones and values a
    /// driver could not hold throw std::invalid_argument naming what is
    /// wrong ("RaceDriver::restoreState: ..."), the driver unchanged.
    void restoreState(const std::uint8_t* data, std::size_t size);
    /// How many bytes restoreState read of `data` (the saved state's length
    /// at its start), for reading several one after another; checks as restoreState.
    static std::size_t stateSize(const std::uint8_t* data, std::size_t size);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace traction

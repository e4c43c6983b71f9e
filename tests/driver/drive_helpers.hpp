#pragma once
// One AI car in a World, for the driver tests: its laps, contacts and time stuck.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/race_driver.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction::test {

inline std::string levelPath(const std::string& name) {
    if (name == "city" || name == "offroad" || name == "snow") return name;
    return std::string(TRACTION_DRIVER_LEVELS_DIR) + "/" + name + ".json";
}

struct SoloRun {
    std::vector<double> laps_s;  ///< each completed lap, s (the first from the start)
    int wall_contacts = 0;       ///< impacts closing faster than 1 m/s
    double stuck_s = 0.0;
    double predicted_s = 0.0;    ///< the driver's plan at the start
    int replans = 0;
    /// The fastest lap after the first (a flying lap), 0 without one.
    double bestFlyingLap() const {
        double best = 0.0;
        for (std::size_t i = 1; i < laps_s.size(); ++i)
            if (best == 0.0 || laps_s[i] < best) best = laps_s[i];
        return best;
    }
};

/// Drives `laps` laps (or until max_s) with one RaceDriver from `start`
/// (spawn 0 when not given). `each_tick(world, tick)` runs after each step.
inline SoloRun driveSolo(const std::string& level_name, int laps, double tick_hz = 60.0, double max_s = 400.0,
                         const Pose* start = nullptr, RaceDriverConfig cfg = {},
                         const std::function<void(World&, std::uint64_t)>& each_tick = {},
                         const std::string& vehicle = "buggy") {
    auto level = std::make_shared<const LevelDef>(loadLevel(levelPath(level_name)));
    auto def = std::make_shared<const VehicleDef>(loadVehicle(vehicle));
    World world(level, WorldConfig{tick_hz});
    const VehicleId id = world.addVehicle(def, start ? *start : world.spawnPose(0));
    RaceDriver driver(computeCourse(*level, *def), cfg);
    SoloRun run;
    run.predicted_s = driver.plan().lap_time_s;
    std::uint64_t lap_start = 0;
    const auto max_ticks = static_cast<std::uint64_t>(max_s * tick_hz);
    for (std::uint64_t t = 1; t <= max_ticks && static_cast<int>(run.laps_s.size()) < laps; ++t) {
        world.setInput(id, driver.drive(world, id));
        world.step();
        for (const ContactEvent& c : world.contacts())
            if (c.a.kind == BodyKind::Vehicle && (c.b.kind == BodyKind::Wall || c.b.kind == BodyKind::Obstacle) &&
                c.approach_speed_mps >= 1.0)
                ++run.wall_contacts;
        if (world.progress(id).laps > static_cast<int>(run.laps_s.size())) {
            run.laps_s.push_back(static_cast<double>(t - lap_start) / tick_hz);
            lap_start = t;
        }
        if (each_tick) each_tick(world, t);
    }
    run.stuck_s = driver.stuckSeconds();
    run.replans = driver.replans();
    return run;
}

}  // namespace traction::test

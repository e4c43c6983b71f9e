#pragma once
// What a run did, tick by tick, for the overview picture and the telemetry
// plots: each car's path, speed, engine, controls and tyre forces, and the
// checkpoints it crossed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "traction/vec2.hpp"
#include "traction/world.hpp"

namespace traction::render {

struct TyreSample {
    double long_ratio = 0.0;  ///< longitudinal force / traction budget (+ driving), —
    double lat_ratio = 0.0;   ///< lateral force / traction budget (+ left), —
    double slip_angle_rad = 0.0;
    bool saturated = false;   ///< past its budget
};

struct CarSample {
    std::uint64_t tick = 0;
    Vec2 position;            ///< m
    double speed_mps = 0.0;
    double rpm = 0.0;
    int gear = 1;
    double throttle = 0.0, brake = 0.0, handbrake = 0.0;  ///< the inputs of this tick
    bool skidding = false;    ///< some tyre saturated, spinning or locked
    double yaw_rate = 0.0;    ///< rad/s, + counter-clockwise
    Vec2 local_velocity;      ///< vehicle frame (x forward, y left), m/s
    Vec2 local_accel;         ///< vehicle frame, m/s² (the World's filtered value)
    std::uint8_t surface = 0; ///< the surface under most of the tyres: an index into RunTrace::surfaces()
    std::array<TyreSample, 4> tyres{};

    /// Body side-slip β = atan2(vy, vx), rad; 0 below 1 m/s, where the
    /// velocity's direction means nothing.
    double bodySlip() const;
};

struct CarTrace {
    std::string vehicle;          ///< the definition's name
    double peak_mu = 1.2;         ///< tyre curve μ_max
    double peak_slip_rad = 0.087; ///< tyre curve α_max, rad
    double redline_rpm = 6500.0;
    std::vector<CarSample> samples;  ///< one per recorded tick
};

struct TraceCrossing {
    std::uint64_t tick = 0;
    std::size_t car = 0;      ///< index into RunTrace::cars()
    int checkpoint = -1;
    bool lap = false;         ///< it completed a lap (the finish)
    Vec2 position;            ///< where the car's path met the checkpoint line, m
};

class RunTrace {
public:
    /// Records the world's cars after a tick (call after World::step; once
    /// before the first step too, for the start). Cars are matched by their
    /// ids, traced in the order they first appear: a car that joins later
    /// gets the next trace, one that leaves keeps its trace to where it left
    /// (a replay's add_car and remove_car events).
    void record(const World& world);

    double tickHz() const { return tick_hz_; }
    /// The surfaces the cars drove on, in the order first met (name and colour).
    struct SurfaceSeen {
        std::string name;
        Rgb color;
    };
    const std::vector<SurfaceSeen>& surfaces() const { return surfaces_; }
    const std::vector<CarTrace>& cars() const { return cars_; }
    const std::vector<TraceCrossing>& crossings() const { return crossings_; }
    /// Fastest any car went, m/s.
    double maxSpeed() const { return max_speed_; }

private:
    Vec2 crossingPoint(const World& world, std::size_t car, int checkpoint) const;

    std::uint8_t surfaceIndex(const SurfaceDef* s);

    double tick_hz_ = 60.0;
    std::vector<SurfaceSeen> surfaces_;
    std::vector<const SurfaceDef*> surface_defs_;  // parallel to surfaces_, for lookup while recording
    std::vector<CarTrace> cars_;
    std::vector<VehicleId> ids_;  // parallel to cars_: whose trace it is
    std::vector<TraceCrossing> crossings_;
    double max_speed_ = 0.0;
};

}  // namespace traction::render

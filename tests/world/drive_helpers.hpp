#pragma once
// Small helpers for tests that drive a vehicle for scripted seconds.
#include <cmath>
#include <functional>
#include <memory>

#include "traction/physics/constants.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction::test {

inline std::shared_ptr<const VehicleDef> bundled(const char* name) {
    return std::make_shared<const VehicleDef>(loadVehicle(name));
}

/// The buggy with a manual gearbox, for a car that coasts in neutral
/// (`coast()` asks for it at the first tick): since issue 34 the engine's
/// flywheel, through a closed clutch, drives the wheels on when a car stops
/// short against a wall or a car and pushes it back into it, a second touch;
/// in neutral the wheels have only their own spin.
inline std::shared_ptr<const VehicleDef> manualBuggy() {
    auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    def->transmission.automatic = false;
    return def;
}
/// First gear to neutral (a manual's shift request, acted on once).
inline DriverInput coast() {
    DriverInput in;
    in.shift = -1;
    return in;
}

inline std::shared_ptr<const Ground> uniform(const char* surface, double grade_deg = 0.0,
                                             Vec2 downhill = {0.0, -1.0}) {
    return std::make_shared<UniformGround>(builtinSurface(surface),
                                           physics::degToRad(grade_deg), downhill);
}

/// A world with one vehicle at the origin facing +x.
struct Drive {
    explicit Drive(std::shared_ptr<const Ground> ground, const char* vehicle = "buggy",
                   double tick_hz = 60.0)
        : world(std::move(ground), WorldConfig{tick_hz}) {
        id = world.addVehicle(bundled(vehicle), Pose{{0.0, 0.0}, 0.0});
    }
    Drive(std::shared_ptr<const Ground> ground, std::shared_ptr<const VehicleDef> def,
          double tick_hz = 60.0)
        : world(std::move(ground), WorldConfig{tick_hz}) {
        id = world.addVehicle(std::move(def), Pose{{0.0, 0.0}, 0.0});
    }

    const VehicleState& s() const { return world.state(id); }
    double time() const { return static_cast<double>(world.tick()) * world.dt(); }
    double kmh() const { return physics::mpsToKmh(s().speed_mps); }

    void input(const DriverInput& in) { world.setInput(id, in); }

    /// Steps with `in` for `seconds`.
    void hold(const DriverInput& in, double seconds) {
        input(in);
        const auto n = static_cast<long>(std::lround(seconds / world.dt()));
        for (long i = 0; i < n; ++i) world.step();
    }
    /// Steps with `in` until `done` or `max_seconds`; returns whether done.
    bool until(const DriverInput& in, const std::function<bool()>& done, double max_seconds) {
        input(in);
        const double end = time() + max_seconds;
        while (time() < end) {
            if (done()) return true;
            world.step();
        }
        return done();
    }

    /// Accelerates at full throttle to `kmh` (fails the caller if it cannot).
    bool reach(double target_kmh, double max_seconds = 60.0) {
        DriverInput in;
        in.throttle = 1.0;
        return until(in, [&] { return kmh() >= target_kmh; }, max_seconds);
    }

    /// Puts the car at the origin moving forward at `kmh` (its wheels rolling).
    void launchAt(double target_kmh) {
        world.resetVehicle(id, Pose{{0.0, 0.0}, 0.0}, Vec2{physics::kmhToMps(target_kmh), 0.0});
    }

    /// Brakes fully from the current speed to rest; returns the distance, m.
    double stoppingDistance(double max_seconds = 120.0, double brake = 1.0) {
        const Vec2 start = s().position;
        DriverInput in;
        in.brake = brake;
        until(in, [&] { return s().speed_mps < 0.05; }, max_seconds);
        return (s().position - start).length();
    }

    World world;
    VehicleId id = 0;
};

}  // namespace traction::test

#include "traction/render/run_trace.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/constants.hpp"

namespace traction::render {

Vec2 RunTrace::crossingPoint(const World& world, std::size_t car, int checkpoint) const {
    // Where this tick's move met the checkpoint's line (the car is a little
    // past it by now); the car's position when that cannot be worked out.
    const auto& samples = cars_[car].samples;
    const Vec2 p1 = samples.back().position;
    const LevelDef* level = world.level();
    if (samples.size() < 2 || !level || checkpoint < 0 ||
        checkpoint >= static_cast<int>(level->checkpoints.size()))
        return p1;
    const Vec2 p0 = samples[samples.size() - 2].position;
    const LevelCheckpoint& cp = level->checkpoints[static_cast<std::size_t>(checkpoint)];
    const double den = cross(p1 - p0, cp.b - cp.a);
    if (den == 0.0) return p1;
    const double t = std::clamp(cross(cp.a - p0, cp.b - cp.a) / den, 0.0, 1.0);
    return p0 + (p1 - p0) * t;
}

double CarSample::bodySlip() const {
    return speed_mps < 1.0 ? 0.0 : std::atan2(local_velocity.y, local_velocity.x);
}

std::uint8_t RunTrace::surfaceIndex(const SurfaceDef* s) {
    for (std::size_t i = 0; i < surface_defs_.size(); ++i)
        if (surface_defs_[i] == s) return static_cast<std::uint8_t>(i);
    if (surface_defs_.size() >= 255) return 254;  // more surfaces than a level has: the last one stands for them
    surface_defs_.push_back(s);
    surfaces_.push_back({s ? s->name : std::string("?"), s ? s->color : Rgb{}});
    return static_cast<std::uint8_t>(surface_defs_.size() - 1);
}

void RunTrace::record(const World& world) {
    tick_hz_ = world.config().tick_hz;
    const std::vector<VehicleId> present = world.vehicles();
    auto traceOf = [&](VehicleId id) {
        const auto it = std::find(ids_.begin(), ids_.end(), id);
        if (it != ids_.end()) return static_cast<std::size_t>(it - ids_.begin());
        const VehicleDef& def = world.definition(id);
        CarTrace t;
        t.vehicle = def.name;
        t.peak_mu = def.tyres.peak_mu;
        t.peak_slip_rad = physics::degToRad(def.tyres.peak_slip_deg);
        t.redline_rpm = def.engine.redline_rpm;
        cars_.push_back(std::move(t));
        ids_.push_back(id);
        return cars_.size() - 1;
    };
    for (const VehicleId id : present) {
        const std::size_t i = traceOf(id);
        const VehicleState& s = world.state(id);
        const DriverInput& in = world.input(id);
        CarSample c;
        c.tick = world.tick();
        c.position = s.position;
        c.speed_mps = s.speed_mps;
        c.rpm = s.engine_rpm;
        c.gear = s.gear;
        c.throttle = in.throttle;
        c.brake = in.brake;
        c.handbrake = in.handbrake;
        c.yaw_rate = s.yaw_rate;
        c.local_velocity = s.local_velocity;
        c.local_accel = s.local_accel;
        // The surface most of the tyres are on (the front left's on a tie of two).
        const SurfaceDef* most = s.tyres[0].surface;
        int most_n = 0;
        for (std::size_t a = 0; a < 4; ++a) {
            int n = 0;
            for (std::size_t b = 0; b < 4; ++b) n += s.tyres[b].surface == s.tyres[a].surface ? 1 : 0;
            if (n > most_n) {
                most_n = n;
                most = s.tyres[a].surface;
            }
        }
        c.surface = surfaceIndex(most);
        for (std::size_t k = 0; k < 4; ++k) {
            const TyreState& t = s.tyres[k];
            TyreSample& ts = c.tyres[k];
            // A tyre in the air (or unloaded) has no budget: no ratio either.
            if (t.budget_n > 0.0) {
                ts.long_ratio = t.force_n.x / t.budget_n;
                ts.lat_ratio = t.force_n.y / t.budget_n;
            }
            ts.slip_angle_rad = t.slip_angle_rad;
            ts.saturated = t.saturated;
            c.skidding = c.skidding || t.saturated || t.sliding;
        }
        max_speed_ = std::max(max_speed_, s.speed_mps);
        cars_[i].samples.push_back(c);
    }
    for (const WorldEvent& e : world.events()) {
        const auto it = std::find(ids_.begin(), ids_.end(), e.vehicle);
        if (it == ids_.end()) continue;
        const std::size_t car = static_cast<std::size_t>(it - ids_.begin());
        crossings_.push_back({e.tick, car, e.checkpoint, e.kind == WorldEvent::Kind::Lap,
                              crossingPoint(world, car, e.checkpoint)});
    }
}

}  // namespace traction::render

#include "traction/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "traction/level_driving_line.hpp"
#include "traction/level_ground.hpp"
#include "traction/physics/constants.hpp"
#include "traction/surface.hpp"
#include "traction/world.hpp"

namespace traction {

namespace {

// Radius of the circle through three points, m (infinite when collinear).
double circumradius(Vec2 a, Vec2 b, Vec2 c) {
    const double ab = (b - a).length(), bc = (c - b).length(), ca = (a - c).length();
    const double area2 = std::fabs(cross(b - a, c - a));
    return area2 < 1e-9 ? 1e9 : ab * bc * ca / (2.0 * area2);
}

}  // namespace

Autopilot::Autopilot(const LevelDef& level, const VehicleDef& vehicle, AutopilotConfig config)
    : path_(drivingLinePath(level.driving_line, 1.0)), vehicle_(vehicle), config_(config) {
    if (path_.size() < 3) throw std::invalid_argument("Autopilot: the level has no driving line");
    if (config_.tick_hz > 0.0 && config_.tick_hz != 60.0) {
        spin_cut_ = std::pow(0.5, 60.0 / config_.tick_hz);
        spin_recovery_ = 0.02 * 60.0 / config_.tick_hz;
    }
    const std::size_t n = path_.size();
    v_limit_.resize(n);
    mu_road_.resize(n);
    const LevelGround ground(level);
    const double g = vehicle.tyres.peak_mu * physics::kGravity * config_.corner_grip;
    for (std::size_t i = 0; i < n; ++i) {
        mu_road_[i] = ground.sample(path_[i]).surface->adhesion;
        // Curvature over ±4 m smooths the 1 m sampling.
        const double r = circumradius(path_[(i + n - 4) % n], path_[i], path_[(i + 4) % n]);
        v_limit_[i] = std::sqrt(g * mu_road_[i] * r);
    }
}

DriverInput Autopilot::drive(const VehicleState& s) {
    const std::size_t n = path_.size();
    // Track the nearest path point: a global search once, then a window ahead.
    auto dist2 = [&](std::size_t i) {
        const Vec2 d = path_[i] - s.position;
        return dot(d, d);
    };
    if (!located_) {
        for (std::size_t i = 0; i < n; ++i)
            if (dist2(i) < dist2(index_)) index_ = i;
        located_ = true;
    } else {
        std::size_t best = index_;
        for (std::size_t k = 1; k < 40; ++k)
            if (dist2((index_ + k) % n) < dist2(best)) best = (index_ + k) % n;
        index_ = best;
    }
    const double v = s.speed_mps;
    const double mu_road = mu_road_[index_];

    // Steering: pure pursuit on a point a speed-dependent distance ahead.
    const double lookahead = std::clamp(6.0 + 0.6 * v, 6.0, 40.0);
    const Vec2 target = path_[(index_ + static_cast<std::size_t>(lookahead)) % n];
    const Vec2 d = target - s.position;
    const double c = std::cos(s.heading_rad), sn = std::sin(s.heading_rad);
    const Vec2 local{c * d.x + sn * d.y, -sn * d.x + c * d.y};
    const double alpha = std::atan2(local.y, local.x);
    const double wheelbase = vehicle_.body.wheelbase();
    const double delta = std::atan(2.0 * wheelbase * std::sin(alpha) / std::max(local.length(), 1.0));
    const double max_steer = physics::degToRad(vehicle_.steering.max_angle_deg);
    DriverInput in;
    in.steer = std::clamp(-delta / max_steer, -1.0, 1.0);

    // Speed: the slowest of the corner limits ahead, reachable by braking on
    // the slipperiest ground between here and there.
    double target_v = config_.max_speed_mps;
    double mu_min = mu_road;
    for (std::size_t k = 0; k < 300; ++k) {
        const std::size_t i = (index_ + k) % n;
        mu_min = std::min(mu_min, mu_road_[i]);
        const double brake_a = vehicle_.tyres.peak_mu * mu_min * physics::kGravity * config_.brake_grip;
        target_v = std::min(target_v, std::sqrt(v_limit_[i] * v_limit_[i] +
                                                2.0 * brake_a * static_cast<double>(k)));
    }
    const double err = target_v - v;
    // Gentle on slippery ground, as a driver without ABS or traction control
    // would be: throttle and brake pedal scaled to what the road can take.
    const double max_throttle = std::min(1.0, 0.15 + mu_road);
    const double max_brake = std::min(1.0, vehicle_.tyres.peak_mu * mu_road * physics::kGravity *
                                               0.8 / vehicle_.brakes.deceleration());
    // Feel for wheelspin, as a driver without traction control does: a rear
    // tyre past its budget halves the throttle allowed, which comes back
    // slowly once the tyres grip again.
    const bool spinning = s.tyres[kRearLeft].saturated || s.tyres[kRearRight].saturated ||
                          s.tyres[kRearLeft].sliding || s.tyres[kRearRight].sliding;
    throttle_limit_ = spinning && last_throttle_ > 0.0 ? spin_cut_ * throttle_limit_
                                                       : std::min(1.0, throttle_limit_ + spin_recovery_);
    in.throttle = std::clamp(0.4 * err, 0.0, std::min(max_throttle, throttle_limit_));
    in.brake = std::clamp(-0.25 * err, 0.0, max_brake);
    if (in.brake > 0.0) in.throttle = 0.0;
    // Small quantisation keeps recorded tapes short (changes only when it matters).
    in.steer = std::round(in.steer * 100.0) / 100.0;
    in.throttle = std::round(in.throttle * 20.0) / 20.0;
    in.brake = std::round(in.brake * 20.0) / 20.0;
    last_throttle_ = in.throttle;
    return in;
}

ReplayDef autodrive(const std::string& level_ref, std::shared_ptr<const LevelDef> level,
                    const std::string& vehicle_ref, std::shared_ptr<const VehicleDef> vehicle,
                    int spawn, int laps, double tick_hz, std::uint64_t max_ticks,
                    AutopilotConfig config, AutodriveReport* report) {
    World world(level, WorldConfig{tick_hz});
    const VehicleId id = world.addVehicle(vehicle, world.spawnPose(spawn));
    world.setRecording(true);
    config.tick_hz = tick_hz;
    Autopilot pilot(*level, *vehicle, config);
    AutodriveReport rep;
    rep.checkpoints_total = static_cast<int>(level->checkpoints.size());
    const auto stuck_ticks = static_cast<std::uint64_t>(kStuckSeconds * tick_hz);
    std::uint64_t ticks = 0, still_since = 0, lap_start = 0;
    int done = 0;
    std::uint64_t stop_tick = 0;
    while (ticks < max_ticks) {
        DriverInput in = pilot.drive(world.state(id));
        if (done >= laps) {  // laps done: brake to a stop, then end
            in = DriverInput{};
            in.brake = 1.0;
            if (world.state(id).speed_mps < 0.05 && stop_tick == 0) stop_tick = ticks;
            if (stop_tick && ticks >= stop_tick + 30) break;
        }
        world.setInput(id, in);
        world.step();
        ++ticks;
        const RaceProgress& pr = world.progress(id);
        if (pr.laps > done) {
            // This tick completed a lap, which ran from the last one's end (or the start).
            const std::uint64_t lap_ticks = ticks - lap_start;
            const double lap_s = static_cast<double>(lap_ticks) / tick_hz;
            if (rep.first_lap_s == 0.0) rep.first_lap_s = lap_s;
            if (rep.best_lap_s == 0.0 || lap_s < rep.best_lap_s) rep.best_lap_s = lap_s;
            lap_start = ticks;
        }
        done = pr.laps;
        // Standing still before the laps are done: say where, and stop.
        if (done < laps) {
            if (world.state(id).speed_mps >= kStuckSpeed) still_since = ticks;
            else if (ticks - still_since >= stuck_ticks) {
                rep.stuck = true;
                rep.stuck_at = world.state(id).position;
                rep.stuck_after_s = static_cast<double>(still_since) / tick_hz;
                break;
            }
        }
    }
    rep.laps = done;
    rep.ticks = ticks;
    rep.next_checkpoint = world.progress(id).next_checkpoint;
    if (report) *report = rep;
    ReplayDef r;
    r.level = level_ref;
    r.level_def = std::move(level);
    r.tick_hz = tick_hz;
    r.ticks = ticks;
    ReplayCar car;
    car.vehicle = vehicle_ref;
    car.spawn = spawn;
    car.inputs = world.recordedInputs(id);
    car.def = std::move(vehicle);
    r.cars.push_back(std::move(car));
    ReplayExpect e;
    e.state_hash = world.stateHash();
    ReplayCarExpect ce;
    ce.laps = world.progress(id).laps;
    e.cars.push_back(ce);
    r.expect = e;
    return r;
}

std::string AutodriveReport::summary(int laps_wanted) const {
    char buf[256];
    if (laps >= laps_wanted && laps > 0) {
        if (laps == 1) std::snprintf(buf, sizeof buf, "1 lap in %.2f s", first_lap_s);
        else std::snprintf(buf, sizeof buf, "%d laps, best %.2f s (first %.2f s)", laps, best_lap_s, first_lap_s);
        return buf;
    }
    std::string why;
    if (stuck) {
        std::snprintf(buf, sizeof buf, "stuck at (%.1f, %.1f) from %.1f s for %.0f s", stuck_at.x, stuck_at.y,
                      stuck_after_s, kStuckSeconds);
        why = buf;
    } else {
        why = "ran out of time";
    }
    std::snprintf(buf, sizeof buf, "%d of %d laps: %s, never reached checkpoint %d of %d", laps, laps_wanted,
                  why.c_str(), next_checkpoint, checkpoints_total);
    return buf;
}

}  // namespace traction

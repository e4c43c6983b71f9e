#include "traction/speed_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "traction/ground.hpp"
#include "traction/level_ground.hpp"
#include "traction/physics/braking.hpp"
#include "traction/physics/drivetrain.hpp"
#include "traction/physics/gearbox.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/resistance.hpp"
#include "traction/physics/torque_curve.hpp"

namespace traction {

namespace {

using physics::kGravity;

// Resistance to motion at speed v on a point's ground, as a deceleration,
// m/s² (positive slows): drag, rolling resistance, soft ground, slope.
double resistance(const PlanCar& car, const PlanPoint& p, double v, double mass_eff) {
    const double f = car.drag_nspm2 * v * v + car.mass_kg * kGravity * (p.rolling_resistance + p.sink_drag_per_mps * v);
    return f / mass_eff + kGravity * p.slope_sin;
}

// The grip budget left for driving or braking at a point once the turn has
// taken its share (the friction circle), m/s².
double longitudinalBudget(const PlanCar& car, const PlanPoint& p, double v, const SpeedPlanConfig& cfg) {
    const double a = usableGrip(car, p.mu_road, cfg);
    const double lat = v * v * std::fabs(p.curvature);
    return std::sqrt(std::max(0.0, a * a - lat * lat));
}

}  // namespace

double usableGrip(const PlanCar& car, double mu_road, const SpeedPlanConfig& cfg) {
    const double caution = 1.0 - cfg.low_grip_caution * std::clamp(1.0 - mu_road / 0.85, 0.0, 1.0);
    return car.peak_mu * mu_road * kGravity * cfg.grip_fraction * caution;
}

PlanCar planCar(const VehicleDef& d) {
    PlanCar c;
    c.def = &d;
    c.mass_kg = d.body.mass_kg;
    c.wheel_rotating_mass_kg = 4.0 * d.tyres.inertia_kgm2 / (d.tyres.radius_m * d.tyres.radius_m);
    c.drag_nspm2 = -physics::dragConstant(d.body.frontal_area_m2, d.body.drag_coefficient_front,
                                          d.body.air_density_kg_m3);
    c.peak_mu = d.tyres.peak_mu;
    // As the World calibrates its brakes (vehicle_runtime.cpp): the whole car
    // stops within the definition's distance, drag and wheels included; the
    // pedal's force is brake_decel·m, spread over the mass and the wheels.
    const double v0 = d.brakes.stopping_speed_mps;
    const double x = physics::stoppingDistance(v0, d.brakes.deceleration());
    const double b = physics::calibratedBrakeDeceleration(v0, x, c.mass_kg, c.drag_nspm2, d.tyres.rolling_resistance,
                                                          c.wheel_rotating_mass_kg);
    c.brake_decel_mps2 = b * c.mass_kg / (c.mass_kg + c.wheel_rotating_mass_kg);
    const double L = d.body.wheelbase();
    const double h_over_gl = d.body.cg_height_m / (kGravity * L);
    switch (d.drive) {
        case DriveLayout::Rear:
            c.driven_share = d.body.cg_to_front_axle_m / L;
            c.driven_share_gain = h_over_gl;
            break;
        case DriveLayout::Front:
            c.driven_share = d.body.cg_to_rear_axle_m / L;
            c.driven_share_gain = -h_over_gl;
            break;
        case DriveLayout::All:
            c.driven_share = 1.0;
            c.driven_share_gain = 0.0;
            break;
    }
    c.shift_time_s = d.transmission.shift_time_s;
    return c;
}

double gearForce(const PlanCar& car, double v, int gear, double* mass_out) {
    const VehicleDef& d = *car.def;
    const auto& gears = d.transmission.gears;
    const double r = d.tyres.radius_m;
    if (gear < 1 || gear > static_cast<int>(gears.size())) return 0.0;
    const double ratio = gears[static_cast<std::size_t>(gear - 1)] * d.transmission.final_drive;
    const double m = car.mass_kg + car.wheel_rotating_mass_kg + d.engine.inertia_kgm2 * ratio * ratio / (r * r);
    if (mass_out) *mass_out = m;
    double rpm = v / r * ratio * 60.0 / (2.0 * physics::kPi);
    const double limiter = physics::limiterFactor(rpm, d.engine.redline_rpm);  // the soft rev limiter
    if (limiter <= 0.0) return 0.0;
    // Below the launch speed the clutch slips, the engine held at launch rpm.
    rpm = std::max(rpm, std::min(d.transmission.launch_rpm, d.engine.redline_rpm));
    return physics::torqueAt(d.engine.torque_curve, rpm) * limiter * ratio / r * d.transmission.efficiency;
}

double driveForce(const PlanCar& car, double v, int* gear_out, double* mass_out) {
    const int gears = static_cast<int>(car.def->transmission.gears.size());
    double best_a = -1.0, best_f = 0.0, best_m = car.mass_kg + car.wheel_rotating_mass_kg;
    int best_gear = 1;
    for (int g = 1; g <= gears; ++g) {
        double m = 0.0;
        const double f = gearForce(car, v, g, &m);
        if (f <= 0.0) continue;
        if (f / m > best_a) {
            best_a = f / m;
            best_f = f;
            best_m = m;
            best_gear = g;
        }
    }
    if (gear_out) *gear_out = best_gear;
    if (mass_out) *mass_out = best_m;
    return best_a < 0.0 ? 0.0 : best_f;
}

double cornerSpeedLimit(double curvature, double lateral_accel_mps2, double max_speed_mps) {
    const double k = std::fabs(curvature);
    if (k < 1e-9) return max_speed_mps;
    return std::min(max_speed_mps, std::sqrt(std::max(0.0, lateral_accel_mps2) / k));
}

SpeedPlan planSpeeds(const std::vector<PlanPoint>& points, const PlanCar& car, const SpeedPlanConfig& cfg) {
    SpeedPlan p;
    planSpeedsInto(points, car, cfg, p);
    return p;
}

void planSpeedsInto(const std::vector<PlanPoint>& pts, const PlanCar& car, const SpeedPlanConfig& cfg,
                    SpeedPlan& out) {
    const std::size_t n = pts.size();
    out.v_mps.resize(n);
    out.corner_limit_mps.resize(n);
    out.phase.resize(n);
    out.t_s.resize(n);
    if (n < 3) return;
    std::size_t slowest = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double a_lat = usableGrip(car, pts[i].mu_road, cfg);
        out.corner_limit_mps[i] = cornerSpeedLimit(pts[i].curvature, a_lat, cfg.max_speed_mps);
        if (out.corner_limit_mps[i] < out.corner_limit_mps[slowest]) slowest = i;
    }
    // Forward: full throttle from the slowest point, twice round so the loop closes.
    std::vector<double>& v = out.v_mps;
    for (std::size_t i = 0; i < n; ++i) {
        v[i] = out.corner_limit_mps[i];
        out.phase[i] = PlanPhase::Corner;
    }
    double vi = out.corner_limit_mps[slowest];
    int gear = 0;
    double shifting = 0.0;  // s of the current shift left (no drive)
    double lockout = 0.0;   // s until the next shift may come
    const physics::DrivetrainParams dp = drivetrainParams(*car.def);
    const double r = car.def->tyres.radius_m;
    for (std::size_t step = 0; step < 2 * n; ++step) {
        const std::size_t i = (slowest + step) % n, j = (i + 1) % n;
        const PlanPoint& p = pts[i];
        // The gear as the World's automatic picks it (the drivetrain's own
        // rule: up past shift_up_rpm when the next gear pulls at least as
        // hard, down below shift_down_rpm, never into an over-rev), the drive
        // cut while a gear changes. From the first point, the gear that pulls best.
        if (gear == 0) {
            driveForce(car, vi, &gear);
        } else if (lockout <= 0.0) {
            const int top = static_cast<int>(car.def->transmission.gears.size());
            const double rpm = vi / r * physics::overallRatio(dp, gear) * 60.0 / (2.0 * physics::kPi);
            int d = physics::autoShiftDecision(rpm, gear, top, dp.shift_up_rpm, dp.shift_down_rpm);
            if (d > 0 && physics::gearPull(dp, gear + 1, vi) < physics::gearPull(dp, gear, vi)) d = 0;
            if (d < 0 && rpm * physics::overallRatio(dp, gear - 1) / physics::overallRatio(dp, gear) > dp.redline_rpm)
                d = 0;
            if (d != 0) {
                gear += d;
                shifting = car.shift_time_s;
                lockout = std::max(dp.shift_lockout_s, car.shift_time_s);
            }
        }
        double m_eff = 0.0;
        const double f = gearForce(car, vi, gear, &m_eff);
        const double budget = longitudinalBudget(car, p, vi, cfg);
        const double share = std::clamp(car.driven_share + car.driven_share_gain * budget, 0.0, 1.0);
        const double drive = shifting > 0.0 ? 0.0 : std::min(f, share * budget * car.mass_kg);
        const double a = drive / m_eff - resistance(car, p, vi, m_eff);
        const double v2 = vi * vi + 2.0 * a * p.ds_m;
        double vj = std::sqrt(std::max(0.0, v2));
        const double dt = p.ds_m / std::max(cfg.min_speed_mps, 0.5 * (vi + vj));
        shifting = std::max(0.0, shifting - dt);
        lockout = std::max(0.0, lockout - dt);
        if (vj < out.corner_limit_mps[j]) {
            v[j] = vj;
            out.phase[j] = PlanPhase::Accelerate;
        } else {
            v[j] = out.corner_limit_mps[j];
            out.phase[j] = PlanPhase::Corner;
        }
        vi = v[j];
    }
    // Backward: braking from each point into the ones before it.
    const std::size_t last = slowest;
    vi = v[last];
    for (std::size_t step = 0; step < 2 * n; ++step) {
        const std::size_t j = (last + n - step % n) % n, i = (j + n - 1) % n;
        const PlanPoint& p = pts[i];
        const double m_eff = car.mass_kg + car.wheel_rotating_mass_kg;
        const double budget = longitudinalBudget(car, p, vi, cfg);
        const double brake = std::min(car.brake_decel_mps2 * cfg.brake_fraction, budget);
        const double a = brake + resistance(car, p, vi, m_eff);
        const double vb = std::sqrt(std::max(0.0, vi * vi + 2.0 * std::max(0.0, a) * p.ds_m));
        if (vb < v[i]) {
            v[i] = vb;
            out.phase[i] = PlanPhase::Brake;
        }
        vi = v[i];
    }
    // Time: each step at its mean speed.
    double t = 0.0, top = 0.0, low = 1e300;
    std::size_t top_at = 0, low_at = 0;
    for (std::size_t i = 0; i < n; ++i) {
        out.t_s[i] = t;
        const double vm = std::max(cfg.min_speed_mps, 0.5 * (v[i] + v[(i + 1) % n]));
        t += pts[i].ds_m / vm;
        if (v[i] > top) {
            top = v[i];
            top_at = i;
        }
        if (v[i] < low) {
            low = v[i];
            low_at = i;
        }
    }
    out.lap_time_s = t;
    out.top_speed_mps = top;
    out.top_speed_at = top_at;
    out.slowest_corner_mps = low;
    out.slowest_corner_at = low_at;
}

std::vector<PlanPoint> planPoints(const RacingLine& line, const Ground& ground, double half_width_m) {
    const std::size_t n = line.size();
    std::vector<PlanPoint> pts(n);
    for (std::size_t i = 0; i < n; ++i) {
        pts[i].ds_m = std::max(1e-3, (line.points[(i + 1) % n] - line.points[i]).length());
        pts[i].curvature = line.curvature[i];
    }
    samplePlanGround(line, half_width_m, [&](Vec2 p) { return ground.sample(p); }, pts);
    return pts;
}

PlanGrip planGrip(const SurfaceDef& s) { return {s.adhesion, s.rolling_resistance, s.sink_drag_per_mps}; }

std::vector<PlanSample> planSamples(const RacingLine& line, const LevelGround& ground, double half_width_m) {
    const std::size_t n = line.size();
    std::vector<PlanSample> out(n);
    const SurfaceDef* first = ground.surfaces().data();
    for (std::size_t i = 0; i < n; ++i)
        for (int k = -1; k <= 1; ++k) {
            // (As samplePlanGround: the same points, the slope at the middle one.)
            const GroundSample g = ground.sample(line.points[i] + line.normals[i] * (k * half_width_m));
            out[i].surface[static_cast<std::size_t>(k + 1)] = static_cast<std::uint32_t>(g.surface - first);
            if (k == 0 && g.grade_rad > 0.0) out[i].slope_sin = -std::sin(g.grade_rad) * dot(g.downhill, line.tangents[i]);
        }
    return out;
}

void planGroundFrom(const std::vector<PlanSample>& samples, const std::vector<PlanGrip>& grip,
                    std::vector<PlanPoint>& pts) {
    const std::size_t n = samples.size();
    for (std::size_t i = 0; i < n; ++i) {
        PlanPoint& p = pts[i];
        p.mu_road = 1e9;
        p.rolling_resistance = 0.0;
        p.sink_drag_per_mps = 0.0;
        for (std::uint32_t k : samples[i].surface) {
            const PlanGrip& g = grip.at(k);
            p.mu_road = std::min(p.mu_road, g.adhesion);
            p.rolling_resistance = std::max(p.rolling_resistance, g.rolling_resistance);
            p.sink_drag_per_mps = std::max(p.sink_drag_per_mps, g.sink_drag_per_mps);
        }
        p.slope_sin = samples[i].slope_sin;
    }
    if (n < 3) return;
    double first = pts[0].mu_road, prev = pts[n - 1].mu_road;
    for (std::size_t i = 0; i < n; ++i) {
        const double here = pts[i].mu_road;
        const double next = i + 1 < n ? pts[i + 1].mu_road : first;
        pts[i].mu_road = std::min(here, std::min(prev, next));
        prev = here;
    }
}

void findCorners(const RacingLine& line, std::vector<std::int8_t>& side, std::vector<float>& distance_m,
                 std::vector<std::uint16_t>& stations) {
    const std::size_t n = line.size();
    side.assign(n, 0);
    distance_m.assign(n, 0.0f);
    stations.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        double d = 0.0;
        for (std::size_t k = 0, j = i; k < n && d <= kCornerLookahead; ++k, j = (j + 1) % n) {
            if (std::fabs(line.curvature[j]) > kCornerCurvature) {
                side[i] = line.curvature[j] > 0.0 ? 1 : -1;
                distance_m[i] = static_cast<float>(d);
                stations[i] = static_cast<std::uint16_t>(std::min<std::size_t>(k, 65535));
                break;
            }
            d += (line.points[(j + 1) % n] - line.points[j]).length();
        }
    }
}

namespace {

std::uint64_t fingerprintOf(const RaceCourse& c) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    auto mix = [&](double v) {
        std::uint64_t b;
        std::memcpy(&b, &v, 8);
        for (int i = 0; i < 8; ++i) h = (h ^ ((b >> (8 * i)) & 0xff)) * 0x100000001b3ull;
    };
    mix(static_cast<double>(c.line.size()));
    for (const Vec2& p : c.line.points) mix(p.x), mix(p.y);
    for (double v : {c.car.mass_kg, c.car.drag_nspm2, c.car.peak_mu, c.car.brake_decel_mps2, c.car.driven_share,
                     c.car.shift_time_s, c.vehicle.body.width_m, c.vehicle.body.length_m})
        mix(v);
    return h;
}

}  // namespace

double turningCurvature(const VehicleDef& vehicle) {
    const double lock = physics::degToRad(vehicle.steering.max_angle_deg);
    return std::tan(lock) / std::max(0.1, vehicle.body.wheelbase()) / kTurnMargin;
}

std::shared_ptr<const RaceCourse> computeCourse(const LevelDef& level, const VehicleDef& vehicle,
                                                const RacingLineConfig& config) {
    auto c = std::make_shared<RaceCourse>();
    c->vehicle = vehicle;
    c->car = planCar(c->vehicle);
    const LevelGround ground(level);
    // Each candidate line scored by the lap a skill-1 driver's plan predicts
    // on it, and a line the car cannot steer round kept only when no other
    // can be: a bend tighter than its turning circle at full lock (plus a
    // margin for tracking it) costs 1,000 s a metre of curvature beyond it.
    const double kappa_turn = turningCurvature(vehicle);
    const auto scorer = [&](const RacingLine& line) {
        double beyond = 0.0;
        for (std::size_t i = 0; i < line.size(); ++i)
            beyond += std::max(0.0, std::fabs(line.curvature[i]) - kappa_turn) *
                      (line.points[(i + 1) % line.size()] - line.points[i]).length();
        return planSpeeds(planPoints(line, ground, 0.5 * vehicle.body.width_m), c->car, SpeedPlanConfig{}).lap_time_s +
               kTightBendCost * beyond;
    };
    RacingLineConfig line_config = config;
    if (line_config.min_turn_radius_m <= 0.0) line_config.min_turn_radius_m = 1.0 / kappa_turn;
    c->line = computeRacingLine(level, vehicle.body.width_m, line_config, scorer);
    c->points = planPoints(c->line, ground, 0.5 * vehicle.body.width_m);
    c->samples = planSamples(c->line, ground, 0.5 * vehicle.body.width_m);
    for (const SurfaceDef& s : ground.surfaces()) c->level_grip.push_back(planGrip(s));
    findCorners(c->line, c->next_corner_side, c->next_corner_m, c->next_corner_stations);
    c->fingerprint = fingerprintOf(*c);
    return c;
}

}  // namespace traction

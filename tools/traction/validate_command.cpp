// `traction validate`: a fixed set of driving scenarios run in the World and
// judged against reference values, written as the Markdown page
// docs/validation.md. Two kinds of row, kept apart:
//  - verification: the model against its own closed forms and parameters
//    (top speed per gear from the ratios, coast-down, the brake calibration
//    input, μ·g stops with the model's own μ, the friction limit, tick-rate
//    consistency, the contracts a game relies on: no pass-through, loads on
//    a slope, never trapped, rpm at the redline);
//  - validation: the model against independent data (a maker's published
//    figures, Wong's and Noon's friction tables as published, handbooks).
// Every row carries its tolerance band and a verdict: pass, fail (a
// verification row outside its band: the model does not do what it says) or
// out of band (a validation row outside its band: the model disagrees with
// the world by more than the band allows). The command exits 1 when a
// verification row fails, after writing the whole report.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "progress_line.hpp"
#include "commands.hpp"
#include "traction/atomic_file.hpp"
#include "traction/autopilot.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/magic_formula.hpp"
#include "traction/physics/tyre_model.hpp"
#include "traction/physics/braking.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/resistance.hpp"
#include "traction/physics/torque_curve.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction::cli {

namespace {

using physics::kmhToMps;
using physics::mpsToKmh;
using physics::degToRad;
using physics::radToDeg;

constexpr double g = physics::kGravity;

// ---- sources (short form in the table; the full list closes the report) ----
// The thesis the model restates (its author and title as on its cover).
const char* const kThesis = "A. Cerny, *Physical driving behavior of vehicles on different ground surfaces* (thesis, 2012)";
const char* const kThesisFull = "A. Cerny, *Physical driving behavior of vehicles on different ground surfaces and the "
                                "implementation in Unity3D*, bachelor thesis, FH Salzburg, 2012";
const char* const kPalmer = "G. Palmer, *Physics for Game Programmers* (2005)";
const char* const kPalmerFull = "G. Palmer, *Physics for Game Programmers*, Apress, Berkeley, 2005";
const char* const kWong = "J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., tab. 1.3";
const char* const kWongFull = "J. Y. Wong, *Theory of Ground Vehicles*, 3rd ed., Wiley, New York, 2001";
const char* const kNoon = "R. K. Noon, *Engineering Analysis of Vehicular Accidents* (1994), locked-wheel friction table";
const char* const kNoonFull = "R. K. Noon, *Engineering Analysis of Vehicular Accidents*, CRC Press, Boca Raton, 1994";
const char* const kGillespie = "T. D. Gillespie, *Fundamentals of Vehicle Dynamics*";
const char* const kGillespieFull = "T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE, Warrendale, 1992";
const char* const kBosch = "R. Bosch GmbH, *Automotive Handbook*";

std::shared_ptr<const VehicleDef> vehicle(const char* name, int abs = -1) {
    auto def = std::make_shared<VehicleDef>(loadVehicle(name));
    if (abs >= 0) def->assists.abs = abs != 0;
    return def;
}

// One car on a ground (uniform asphalt unless given), at the origin facing +x.
struct Run {
    Run(const char* surface, std::shared_ptr<const VehicleDef> def, double hz = 60.0)
        : Run(std::make_shared<UniformGround>(builtinSurface(surface)), std::move(def), hz) {}
    Run(std::shared_ptr<const Ground> ground, std::shared_ptr<const VehicleDef> def, double hz = 60.0,
        double heading_rad = 0.0)
        : world(std::move(ground), WorldConfig{hz}) {
        id = world.addVehicle(std::move(def), Pose{{0.0, 0.0}, heading_rad});
    }
    const VehicleState& s() const { return world.state(id); }
    double time() const { return static_cast<double>(world.tick()) * world.dt(); }
    // Steps with `in` until `done` or `max_s`; whether done.
    bool until(const DriverInput& in, const std::function<bool()>& done, double max_s) {
        world.setInput(id, in);
        const double end = time() + max_s;
        while (time() < end) {
            if (done()) return true;
            world.step();
        }
        return done();
    }
    void launch(double kmh, double heading_rad = 0.0) {
        world.resetVehicle(id, Pose{{0.0, 0.0}, heading_rad},
                           Vec2{std::cos(heading_rad), std::sin(heading_rad)} * kmhToMps(kmh));
    }
    double stop() {
        const Vec2 start = s().position;
        DriverInput in;
        in.brake = 1.0;
        until(in, [&] { return s().speed_mps < 0.05; }, 300.0);
        return (s().position - start).length();
    }
    World world;
    VehicleId id = 0;
};

// Body slip β = atan2(v_y, v_x) in the vehicle frame, ° (0 while nearly at rest).
double bodySlipDeg(const VehicleState& s) {
    if (s.speed_mps < 1.0) return 0.0;
    return radToDeg(std::atan2(s.local_velocity.y, s.local_velocity.x));
}

// The drag constant c = ½ρAC_d of the front, N·s²/m² (positive).
double dragOf(const VehicleDef& d) {
    return std::fabs(physics::dragConstant(d.body.frontal_area_m2, d.body.drag_coefficient_front,
                                           d.body.air_density_kg_m3));
}

// The tyre's peak μ along it (what drives and brakes the car) and the
// larger of its two peaks (the friction limit a combined manoeuvre may
// reach): the thesis's tyre has one μ; the Magic Formula's its own μ_x, μ_y
// (magicFormulaAxles resolves their defaults).
double longitudinalPeakMu(const VehicleDef& d) {
    return d.tyres.model == TyreModel::MagicFormula ? magicFormulaAxles(d)[0].mu_x : d.tyres.peak_mu;
}
double largestPeakMu(const VehicleDef& d) {
    if (d.tyres.model != TyreModel::MagicFormula) return d.tyres.peak_mu;
    const physics::MagicFormulaAxle a = magicFormulaAxles(d)[0];
    return std::max(a.mu_x, a.mu_y);
}

// Distance to stop from v0 with drag c·v² on top of a constant force F0 on a
// mass m_e: m_e·v' = −(F0 + c·v²) gives x = m_e·ln(1 + c·v0²/F0)/(2c), m.
double stopDistance(double v0, double f0, double c, double me) {
    return me * std::log(1.0 + c * v0 * v0 / f0) / (2.0 * c);
}

// ---- scenarios ----
double zeroTo(const char* name, double kmh, double hz = 60.0, const char* surface = "asphalt") {
    Run r(surface, vehicle(name), hz);
    DriverInput in;
    in.throttle = 1.0;
    if (!r.until(in, [&] { return mpsToKmh(r.s().speed_mps) >= kmh; }, 60.0)) return -1.0;
    return r.time();
}

double stopFrom(const char* name, const char* surface, double kmh, int abs = -1, double hz = 60.0) {
    Run r(surface, vehicle(name, abs), hz);
    r.launch(kmh);
    return r.stop();
}

// Full throttle for `seconds` from rest: the top speed reached, km/h. The
// road-test driver holds the heading (gently: the gain falls with speed):
// hands off, an open differential on soft ground lets one rear wheel spin
// up past its curve's peak (the one-wheel peel), and the car yaws away.
double topSpeed(const char* name, const char* surface = "asphalt", double seconds = 120.0) {
    Run r(surface, vehicle(name));
    DriverInput in;
    in.throttle = 1.0;
    double top = 0.0;
    r.until(in, [&] {
        const VehicleState& s = r.s();
        top = std::max(top, s.speed_mps);
        const double gain = 1.0 / (1.0 + s.speed_mps / 5.0);  // per rad of heading, falling with m/s
        in.steer = std::clamp(gain * (2.0 * s.heading_rad + 0.5 * s.yaw_rate), -1.0, 1.0);  // + steers right
        r.world.setInput(r.id, in);
        return false;
    }, seconds);
    return mpsToKmh(top);
}

// The steady top speed the data predict, m/s: the highest v where the best
// gear's wheel force T(rpm)·g_k·G·η/r still meets drag c·v², rolling
// resistance μ_rr·m·g (a torque on each wheel: physics v4; a driven wheel's
// costs drive before the grip caps it, so it costs a grip-limited car
// nothing) and soft ground's sinking drag s·m·g·v; the
// driven patches can push no more than the axle's static grip
// μ_max·μ_road·W_driven, and to push F they slip: on the model's rising
// curve F/F_max = 2q/(1 + q²), q = κ/κ_max, so the wheels turn at v·(1 + κ)
// and the rpm is the wheels', not the road's. At a steady speed there is no
// longitudinal load transfer, so the static axle loads hold. 0 when the grip
// cannot even beat the resistance.
double closedFormTopSpeed(const VehicleDef& d, const SurfaceDef& s) {
    const double m = d.body.mass_kg, L = d.body.wheelbase();
    const double share = d.drive == DriveLayout::All     ? 1.0
                         : d.drive == DriveLayout::Rear ? d.body.cg_to_front_axle_m / L
                                                         : d.body.cg_to_rear_axle_m / L;
    // Traction control keeps the drive within 0.95 of the circle (the
    // model's own margin, physics.md); load sensitivity is left out (no
    // load transfer at a steady speed).
    double tc = d.assists.traction_control ? 0.95 : 1.0;
    double mu = longitudinalPeakMu(d);
    if (d.tyres.model == TyreModel::MagicFormula) {
        // The Magic Formula's peak at the driven wheels' static load, and
        // traction control's hold at 0.72 of the peak slip (the model's
        // assist slip) on its own curve: 0.98-0.99 of the peak, not the
        // thesis curve's 0.95.
        const MagicFormulaDef& f = d.tyres.magic_formula;
        const physics::MagicFormulaAxle axle = magicFormulaAxles(d)[d.drive == DriveLayout::Front ? 0 : 1];
        mu = physics::magicFormulaAtLoad(axle, 0.5 * share * m * g).mu_x;
        if (d.assists.traction_control)
            tc = physics::normalisedMagicFormula(0.72, f.shape_x, f.curvature_x,
                                                 physics::magicFormulaPeakInput(f.shape_x, f.curvature_x));
    }
    const double grip = mu * s.adhesion * d.tyres.grip_scale * share * m * g;
    const double c = dragOf(d), r = d.tyres.radius_m;
    const double rr = s.rolling_resistance;
    double best = 0.0;
    for (double v = 0.1; v < 150.0; v += 0.01) {
        // What the driven patches must push: everything but their own
        // wheels' rolling torque, which the engine pays before the patch.
        const double push = c * v * v + rr * (1.0 - share) * m * g +
                            s.sink_drag_per_mps * m * g * v;
        const double f = push / grip;
        if (!(f < tc)) continue;
        // (The Magic Formula's slip at a small share of its peak: F = K_x·κ,
        // K_x its slip stiffness per newton of load times the ground's μ.)
        const double kappa = d.tyres.model == TyreModel::MagicFormula
                                 ? push / (d.tyres.magic_formula.long_stiffness * s.adhesion * share * m * g)
                                 : d.tyres.peak_slip_ratio * (1.0 - std::sqrt(1.0 - f * f)) / f;
        const double wheel_v = v * (1.0 + kappa);
        double drive = 0.0;
        for (const double ratio : d.transmission.gears) {
            const double total = ratio * d.transmission.final_drive;
            const double rpm = wheel_v / r * 60.0 / (2.0 * physics::kPi) * total;
            if (rpm > d.engine.redline_rpm) continue;
            drive = std::max(drive, physics::torqueAt(d.engine.torque_curve, std::max(rpm, d.engine.idle_rpm)) *
                                        total * d.transmission.efficiency / r);
        }
        if (drive - rr * share * m * g >= push) best = v;
    }
    return best;
}

// The speed a manual Boxster S reaches held in `gear` at full throttle: the
// soft limiter at the redline (the thesis's table 2 is v at 7200 rpm).
double speedInGear(int gear) {
    auto def = std::make_shared<VehicleDef>(loadVehicle("boxster_s"));
    def->transmission.automatic = false;
    Run r("asphalt", def);
    DriverInput in;
    in.throttle = 1.0;
    double top = 0.0;
    r.until(in, [&] {
        // Up a gear at a time near the redline until in `gear`.
        const VehicleState& s = r.s();
        in.shift = s.gear < gear && s.engine_rpm > 6800.0 ? 1 : 0;
        r.world.setInput(r.id, in);
        if (s.gear == gear) top = std::max(top, s.speed_mps);
        return false;
    }, 60.0);
    return mpsToKmh(top);
}

// Coasting in neutral from about 100 km/h (from where neutral is in) to 50 (a
// manual in neutral: nothing but drag, rolling resistance and the wheels'
// rotating mass). The reference is the closed form of m_e·dv/dt = −(k·v² + c):
// t = atan(v·√(k/c)) / √(k·c)·m_e between the two speeds, with k the drag
// constant, c = μ_rr·m·g and m_e = m + 4·I_wheel/r².
std::pair<double, double> coastDown() {
    auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    def->transmission.automatic = false;
    Run r("asphalt", def);
    r.launch(100.0);  // in first
    DriverInput in;
    in.shift = -1;    // to neutral
    r.until(in, [&] { return r.s().gear == 0; }, 2.0);
    in.shift = 0;
    const double start = r.time(), v0 = r.s().speed_mps;
    r.until(in, [&] { return mpsToKmh(r.s().speed_mps) <= 50.0; }, 300.0);
    const VehicleDef& d = *def;
    const double k = dragOf(d);
    const double c = builtinSurface("asphalt").rolling_resistance * d.body.mass_kg * g;
    const double me = d.body.mass_kg + 4.0 * d.tyres.inertia_kgm2 / (d.tyres.radius_m * d.tyres.radius_m);
    const double q = std::sqrt(k / c), w = std::sqrt(k * c);
    const double t = me / w * (std::atan(v0 * q) - std::atan(kmhToMps(50.0) * q));
    return {r.time() - start, t};
}

double quarterMile(const char* name) {
    Run r("asphalt", vehicle(name));
    DriverInput in;
    in.throttle = 1.0;
    r.until(in, [&] { return r.s().position.x >= 402.336; }, 60.0);
    return r.time();
}

// Full lock, the speed raised slowly (1 m/s + 0.25 m/s each second, the
// throttle scaled to the grip): the best half-second mean of the lateral
// acceleration (tests/world/turning_test.cpp's skid pad).
double skidPad(const char* surface) {
    Run r(surface, vehicle("buggy"));
    const double grip = builtinSurface(surface).adhesion / 0.85;
    DriverInput in;
    in.steer = -1.0;
    double best = 0.0, window = 0.0;
    int n = 0;
    for (int i = 0; i < 60 * 80; ++i) {
        const double target = 1.0 + 0.25 * r.time();
        in.throttle = std::clamp((0.15 + 0.3 * (target - r.s().speed_mps)) * grip, 0.0, 1.0);
        r.world.setInput(r.id, in);
        r.world.step();
        window += std::fabs(r.s().local_accel.y);
        if (++n == 30) {
            best = std::max(best, window / n);
            window = 0.0;
            n = 0;
        }
    }
    return best;
}

// Constant steer (SAE J266), 6-14 m/s: the slope of δ − L/R against a_y/g, °/g.
double understeer(const char* name) {
    const auto def = vehicle(name);
    const double L = def->body.wheelbase();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (const double target : {6.0, 8.0, 10.0, 12.0, 14.0}) {
        Run r("asphalt", def);
        r.launch(mpsToKmh(target));
        DriverInput in;
        in.steer = -3.75 / def->steering.max_angle_deg;  // left, 3.75° at the wheels whatever the car's lock
        double delta = 0, w = 0, v = 0;
        int k = 0;
        for (int i = 0; i < 25 * 60; ++i) {
            in.throttle = std::clamp(0.3 + 0.5 * (target - r.s().local_velocity.x), 0.0, 1.0);
            r.world.setInput(r.id, in);
            r.world.step();
            if (r.time() > 15.0) {
                delta += 0.5 * (r.s().tyres[kFrontLeft].steer_rad + r.s().tyres[kFrontRight].steer_rad);
                w += r.s().yaw_rate, v += r.s().speed_mps, ++k;
            }
        }
        delta /= k, w /= k, v /= k;
        const double x = v * w / g, y = radToDeg(delta - L * w / v);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// From 60 km/h: full lock and the handbrake for 1 s; the body slip's peak, °.
double handbrakeTurn() {
    Run r("asphalt", vehicle("buggy"));
    r.launch(60.0);
    DriverInput in;
    in.steer = -1.0;
    in.handbrake = 1.0;
    double peak = 0.0;
    const auto slip = [&] { peak = std::max(peak, std::fabs(bodySlipDeg(r.s()))); return false; };
    r.until(in, slip, 1.0);
    in.handbrake = 0.0;
    r.until(in, slip, 3.0);
    return peak;
}

// Braking from 80 km/h with the left wheels on ice and the right on asphalt
// (a split at y = 0), the wheel held straight: the heading at rest, ° (+: to
// the left), and the peak yaw rate, °/s.
struct SplitMu {
    double heading_deg = 0.0, peak_yaw_deg_s = 0.0, worst_heading_deg = 0.0;
};
// `steer_gain` > 0: a driver who counter-steers against the heading
// (steer = gain·ψ, rad), as the split-μ test of UN ECE R13 lets a driver
// correct; 0: the wheel held straight.
SplitMu splitMu(int abs, double steer_gain = 0.0) {
    Run r(std::make_shared<HalfPlaneGround>(Vec2{0.0, 0.0}, Vec2{0.0, 1.0}, builtinSurface("ice"),
                                            builtinSurface("asphalt")),
          vehicle("buggy", abs));
    r.launch(80.0);
    DriverInput in;
    in.brake = 1.0;
    SplitMu out;
    r.until(in, [&] {
        out.peak_yaw_deg_s = std::max(out.peak_yaw_deg_s, std::fabs(radToDeg(r.s().yaw_rate)));
        out.worst_heading_deg = std::max(out.worst_heading_deg, std::fabs(radToDeg(r.s().heading_rad)));
        if (steer_gain > 0.0) {
            in.steer = std::clamp(steer_gain * r.s().heading_rad, -1.0, 1.0);
            r.world.setInput(r.id, in);
        }
        return r.s().speed_mps < 0.05;
    }, 20.0);
    out.heading_deg = radToDeg(r.s().heading_rad);
    return out;
}

double lap(const char* level_name, double hz) {
    auto level = std::make_shared<const LevelDef>(loadLevel(level_name));
    AutodriveReport report;
    autodrive(level_name, level, "buggy", vehicle("buggy"), 0, 1, hz, static_cast<std::uint64_t>(300.0 * hz), {},
              &report);
    return report.first_lap_s;
}

// Two cars head-on, each at `kmh`, offset sideways by `offset_m` (less than
// a car's width, so their boxes overlap across), from eight starts a
// fraction of a tick apart: in how many a vehicle–vehicle contact began, and
// in how many they ended up past each other (swapped places along the road). Box2D sweeps dynamic-vs-dynamic
// contacts only for bullet bodies, so at 60 Hz cars closing faster than
// their overlap per tick can be pushed apart sideways instead.
struct HeadOn {
    int phases = 0, contacts = 0, passed = 0;  // of the phases tried
    double closing_per_tick_m = 0.0, speed_after_kmh = 0.0;  // the fastest car left after any phase
};
HeadOn headOn(const char* name, double kmh, double offset_m, double hz) {
    const double v = kmhToMps(kmh);
    HeadOn out;
    out.closing_per_tick_m = 2.0 * v / hz;
    // Where the cars are at the tick they first overlap decides what the
    // solver sees: eight starts a eighth of a tick's closing apart sample it.
    for (int phase = 0; phase < 8; ++phase) {
        World w(std::make_shared<UniformGround>(builtinSurface("asphalt")), WorldConfig{hz});
        const double gap = 30.0 + phase * out.closing_per_tick_m / 8.0;  // m between the centres along x
        const VehicleId a = w.addVehicle(vehicle(name), Pose{{-gap / 2, 0.0}, 0.0});
        const VehicleId b = w.addVehicle(vehicle(name), Pose{{gap / 2, offset_m}, physics::kPi});
        w.resetVehicle(a, Pose{{-gap / 2, 0.0}, 0.0}, Vec2{v, 0.0});
        w.resetVehicle(b, Pose{{gap / 2, offset_m}, physics::kPi}, Vec2{-v, 0.0});
        DriverInput in;
        in.throttle = 1.0;
        w.setInput(a, in);
        w.setInput(b, in);
        bool contact = false;
        // Long enough to meet twice over: 2·gap at the closing speed.
        const int ticks = static_cast<int>(std::ceil(2.0 * gap / (2.0 * v) * hz)) + 1;
        for (int i = 0; i < ticks; ++i) {
            w.step();
            for (const ContactEvent& e : w.contacts())
                if (e.a.kind == BodyKind::Vehicle && e.b.kind == BodyKind::Vehicle) contact = true;
        }
        // Past each other: a's centre beyond b's along the road. A contact the
        // solver resolves sideways still lets them swap places and drive on.
        ++out.phases;
        out.contacts += contact ? 1 : 0;
        out.passed += w.state(a).position.x > w.state(b).position.x ? 1 : 0;
        out.speed_after_kmh =
            std::max(out.speed_after_kmh, mpsToKmh(std::max(w.state(a).speed_mps, w.state(b).speed_mps)));
    }
    return out;
}

// A car held by the brake (or the handbrake) on a uniform 15° asphalt slope,
// facing up or down it: the front and rear axle loads after 3 s, N.
struct AxleLoads {
    double front = 0.0, rear = 0.0, moved_m = 0.0;
};
AxleLoads onSlope(const char* name, double grade_deg, bool facing_up, bool handbrake, double seconds = 3.0) {
    // Downhill along −x: a car facing +x faces uphill.
    const auto ground = std::make_shared<UniformGround>(builtinSurface("asphalt"), degToRad(grade_deg), Vec2{-1.0, 0.0});
    Run r(ground, vehicle(name), 60.0, facing_up ? 0.0 : physics::kPi);
    DriverInput in;
    (handbrake ? in.handbrake : in.brake) = 1.0;
    r.until(in, [] { return false; }, seconds);
    const auto& t = r.s().tyres;
    return {t[kFrontLeft].load_n + t[kFrontRight].load_n, t[kRearLeft].load_n + t[kRearRight].load_n,
            r.s().position.length()};
}

// From 100 km/h down a 10° asphalt slope, full brake: the distance, m.
double stopDownhill(const char* name, double grade_deg) {
    const auto ground = std::make_shared<UniformGround>(builtinSurface("asphalt"), degToRad(grade_deg), Vec2{1.0, 0.0});
    Run r(ground, vehicle(name));
    r.launch(100.0);
    return r.stop();
}

// From rest on soft ground at full throttle: the distance after 10 s, m, and
// the time to 50 km/h, s (−1: not reached in 30 s).
struct Launch {
    double distance_10s = 0.0, to50_s = -1.0;
};
Launch launchOn(const char* name, const char* surface) {
    Run r(surface, vehicle(name));
    DriverInput in;
    in.throttle = 1.0;
    Launch out;
    r.until(in, [&] {
        if (out.to50_s < 0.0 && mpsToKmh(r.s().speed_mps) >= 50.0) out.to50_s = r.time();
        return r.time() >= 10.0 - 1e-9;
    }, 10.0);
    out.distance_10s = r.s().position.length();
    // On, if 50 km/h took longer than 10 s (the first time it got there).
    r.until(in, [&] {
        if (out.to50_s < 0.0 && mpsToKmh(r.s().speed_mps) >= 50.0) out.to50_s = r.time();
        return out.to50_s >= 0.0;
    }, 20.0);
    return out;
}

// The automatic in reverse at full throttle for 40 s: the top speed, km/h.
double reverseTop(const char* name) {
    Run r("asphalt", vehicle(name));
    DriverInput in;
    in.reverse = true;
    in.throttle = 1.0;
    double top = 0.0;
    r.until(in, [&] { top = std::max(top, -r.s().local_velocity.x); return false; }, 40.0);
    return mpsToKmh(top);
}

// Full throttle from rest for 40 s, the automatic going through the gears:
// the highest engine speed seen, rev/min.
double peakRpm(const char* name, double hz) {
    Run r("asphalt", vehicle(name), hz);
    DriverInput in;
    in.throttle = 1.0;
    double peak = 0.0;
    r.until(in, [&] { peak = std::max(peak, r.s().engine_rpm); return false; }, 40.0);
    return peak;
}

// Trail braking: from `kmh`, the brake at `brake` and the wheel at half lock
// to the right together until the car stops. The peak body slip, °, the
// heading change, ° (−: to the right), and the peak combined acceleration
// √(a_x² + a_y²) as a fraction of the friction limit μ_max·μ_road·g.
struct TrailBrake {
    double peak_slip_deg = 0.0, heading_deg = 0.0, peak_of_limit = 0.0;
};
TrailBrake trailBrake(const char* name, double kmh, double brake) {
    const auto def = vehicle(name);
    Run r("asphalt", def);
    r.launch(kmh);
    DriverInput in;
    in.brake = brake;
    // Half the thesis's 15° lock at the road wheels, whatever the car's
    // lock (the Boxster S's half lock is 15.3°: at 100 km/h 245° at the
    // rim, no trail-braking input).
    in.steer = 7.5 / def->steering.max_angle_deg;
    const double limit = largestPeakMu(*def) * builtinSurface("asphalt").adhesion * g;
    TrailBrake out;
    r.until(in, [&] {
        out.peak_slip_deg = std::max(out.peak_slip_deg, std::fabs(bodySlipDeg(r.s())));
        out.peak_of_limit = std::max(out.peak_of_limit, r.s().local_accel.length() / limit);
        return r.s().speed_mps < 0.5;
    }, 30.0);
    out.heading_deg = radToDeg(r.s().heading_rad);
    return out;
}

// A sustained drift on asphalt under throttle: from 60 km/h, a flick (full
// lock left and the handbrake for 0.4 s), then a closed-loop driver that
// counter-steers against the body slip beyond 30° and opens the throttle
// when it falls below. The longest run of ticks with |β| in 20–40° at more
// than 5 m/s, s; −1 when the vehicle is not bundled (the row is skipped).
double sustainedDrift(const char* name) {
    std::shared_ptr<const VehicleDef> def;
    try {
        def = vehicle(name);
    } catch (const std::exception&) {
        return -1.0;
    }
    Run r("asphalt", def);
    r.launch(60.0);
    DriverInput in;
    in.steer = -1.0;
    in.handbrake = 1.0;
    r.until(in, [] { return false; }, 0.4);
    in.handbrake = 0.0;
    double run = 0.0, best = 0.0;
    r.until(in, [&] {
        const double beta = -bodySlipDeg(r.s());  // + while sliding out to the right in a left-hand drift
        // Counter-steer (toward +1, right) grows with the slip past 30°;
        // throttle rises as the slip falls below it.
        in.steer = std::clamp(-0.6 + 0.06 * (beta - 20.0), -1.0, 1.0);
        in.throttle = std::clamp(0.6 + 0.04 * (30.0 - beta), 0.2, 1.0);
        r.world.setInput(r.id, in);
        const bool drifting = std::fabs(beta) >= 20.0 && std::fabs(beta) <= 40.0 && r.s().speed_mps > 5.0;
        run = drifting ? run + r.world.dt() : 0.0;
        best = std::max(best, run);
        return false;
    }, 12.0);
    return best;
}

// ---- the report ----
enum class Section { Verification, Validation };
enum class Verdict { Pass, Fail, OutOfBand, Skipped };

const char* verdictText(Verdict v) {
    switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "**fail**";
    case Verdict::OutOfBand: return "**out of band**";
    case Verdict::Skipped: return "skipped: vehicle not bundled";
    }
    return "";
}

struct Row {
    Section section = Section::Verification;
    std::string scenario, reference, band, source, measured, deviation;
    Verdict verdict = Verdict::Pass;
};

std::string fmt(const char* f, double v) {
    char b[96];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string pct(double measured, double reference) {
    return fmt("%+.1f %%", 100.0 * (measured / reference - 1.0));
}

struct Report {
    std::vector<Row> rows;
    std::function<void(std::size_t)> on_row;  // rows so far (a progress line)
    void push(Row r) {
        rows.push_back(std::move(r));
        if (on_row) on_row(rows.size());
    }

    Verdict judge(Section s, bool ok) const {
        return ok ? Verdict::Pass : s == Section::Verification ? Verdict::Fail : Verdict::OutOfBand;
    }
    // A row whose band is a relative one around the reference, lo_pct..hi_pct
    // (e.g. −2 … +2); value_fmt formats both values with their unit.
    void rel(Section s, std::string scenario, double measured, double ref, const char* value_fmt, double lo_pct,
             double hi_pct, std::string source) {
        const double dev = 100.0 * (measured / ref - 1.0);
        const std::string band = lo_pct == -hi_pct ? fmt("±%g %%", hi_pct)
                                                    : fmt("%+g", lo_pct) + " … " + fmt("%+g %%", hi_pct);
        push({s, std::move(scenario), fmt(value_fmt, ref), band, std::move(source), fmt(value_fmt, measured),
                        pct(measured, ref), judge(s, dev >= lo_pct - 1e-9 && dev <= hi_pct + 1e-9)});
    }
    // A row with a band of its own words and a verdict from `ok`.
    void check(Section s, std::string scenario, std::string reference, std::string band, std::string source,
               std::string measured, std::string deviation, bool ok) {
        push({s, std::move(scenario), std::move(reference), std::move(band), std::move(source),
                        std::move(measured), std::move(deviation), judge(s, ok)});
    }
    void skip(Section s, std::string scenario, std::string reference, std::string band, std::string source) {
        push({s, std::move(scenario), std::move(reference), std::move(band), std::move(source), "—", "—",
                        Verdict::Skipped});
    }
    int count(Section s, Verdict v) const {
        return static_cast<int>(std::count_if(rows.begin(), rows.end(),
                                              [&](const Row& r) { return r.section == s && r.verdict == v; }));
    }
    int count(Section s) const {
        return static_cast<int>(std::count_if(rows.begin(), rows.end(), [&](const Row& r) { return r.section == s; }));
    }
};

constexpr Section kVer = Section::Verification;
constexpr Section kVal = Section::Validation;

void verificationRows(Report& rep) {
    // -- Straight line: the gearbox, the resistances, the top speed. --
    static const double kTable2[] = {65.8, 114.3, 165.4, 206.0};  // gears 5 and 6: drag holds the car below
    for (int gear = 1; gear <= 4; ++gear) {
        // The soft limiter overruns the redline by up to 1 %, and the driven
        // wheels slip: to push F of their grip F_max they turn κ =
        // κ_max·(1 − √(1 − f²))/f faster than the road (f = F/F_max; in
        // gear 4 at 206 km/h the drag's 1.5 kN is f = 0.17, κ = 0.9 %):
        // −1 … +2 %.
        rep.rel(kVer, fmt("Boxster S held in gear %.0f at the redline (manual)", gear), speedInGear(gear),
                kTable2[gear - 1], "%.1f km/h", -1.0, 2.0,
                std::string(kThesis) + ", tab. 2 (after " + kPalmer +
                    ", p. 219): v = r·2π·7200/(60·g_k·G), no slip (the model's wheels slip up to 0.9 %)");
    }
    {
        const auto [coast, ref] = coastDown();
        rep.rel(kVer, "buggy coast-down 100 to 50 km/h in neutral", coast, ref, "%.2f s", -1.0, 1.0,
                std::string("closed form of m_e·v' = −(c·v² + μ_rr·m·g) with the drag of ") + kThesis +
                    ", §4.2, and its μ_rr = 0.015, §2.1.4");
    }
    for (const char* name : {"buggy", "boxster_s"}) {
        for (const char* surface : {"asphalt", "gravel", "grass", "mud"}) {
            const VehicleDef d = loadVehicle(name);
            const double ref = mpsToKmh(closedFormTopSpeed(d, builtinSurface(surface)));
            const double top = topSpeed(name, surface);
            const std::string scenario = std::string(name == std::string("buggy") ? "buggy" : "Boxster S") +
                                         " top speed on " + surface + " (120 s full throttle)";
            const std::string source =
                "force balance of the data: best gear's T(rpm)·g_k·G·η/r, capped by the driven axle's static grip "
                "μ_max·μ_road·W, against c·v² + μ_rr·m·g (+ sinking drag); torque curve and ratios from " +
                std::string(kThesis) + ", §4.5 and tab. 1/4";
            if (ref < 1.0) {
                rep.check(kVer, scenario, "0 km/h (the grip cannot beat the rolling resistance)", "≤ 1 km/h", source,
                          fmt("%.1f km/h", top), "—", top <= 1.0);
            } else {
                rep.rel(kVer, scenario, top, ref, "%.1f km/h", -3.0, 3.0, source);
            }
        }
    }
    for (const char* name : {"buggy", "boxster_s"}) {
        const VehicleDef d = loadVehicle(name);
        // Reverse at its rev limit (reverse_limit_share of the redline):
        // v = r·2π·n/(60·g_r·G); the soft limiter overruns by up to 0.5 %,
        // drag holds a car a little below.
        const double limit = d.engine.redline_rpm * d.transmission.reverse_limit_share;
        const double ref = mpsToKmh(d.tyres.radius_m * 2.0 * physics::kPi * limit /
                                    (60.0 * d.transmission.reverse_ratio * d.transmission.final_drive));
        rep.rel(kVer, std::string(name == std::string("buggy") ? "buggy" : "Boxster S") + " reverse top speed (automatic, 40 s)",
                reverseTop(name), ref, "%.1f km/h", -3.0, 2.0,
                "the reverse ratio at reverse's rev limit, r·2π·n_max/(60·g_r·G) with n_max = reverse_limit_share × "
                "redline, from the vehicle file and " +
                    std::string(kThesis) + ", §2.1.3");
    }
    // -- rpm at the limiter, every tick rate. --
    for (const char* name : {"buggy", "buggy_v8", "boxster_s"}) {
        const double redline = loadVehicle(name).engine.redline_rpm;
        for (const double hz : {60.0, 120.0, 240.0, 480.0}) {
            const double peak = peakRpm(name, hz);
            const double over = 100.0 * (peak / redline - 1.0);
            rep.check(kVer, std::string(name) + ": peak rpm, full throttle through the gears, at " + fmt("%.0f Hz", hz),
                      fmt("%.0f rpm (redline)", redline), "≤ +1 %",
                      std::string("the engine file's redline (") +
                          (std::string(name) == "boxster_s" ? "7200 rpm: " + std::string(kPalmer) + ", p. 216"
                           : std::string(name) == "buggy"
                               ? "the XC90 3.2's torque curve ends at 6500 rpm: " + std::string(kThesis) + ", §4.5"
                               : std::string("the XC90 V8 upgrade engine, levels/vehicles/engines/xc90_b8444s.json")) +
                          "); a soft limiter must hold it within 1 %",
                      fmt("%.0f rpm", peak), fmt("%+.2f %%", over), over <= 1.0 + 1e-9);
        }
    }
    // -- Braking: the calibration inputs and the model's own μ·g. --
    rep.rel(kVer, "buggy stop from 27.72 m/s, dry asphalt (calibration input)", stopFrom("buggy", "asphalt", mpsToKmh(27.72)),
            42.06, "%.2f m", -2.0, 2.0,
            std::string(kThesis) + ", §4.6 (the XC90's 42.06 m from 27.72 m/s, TheAutoChannel, \"2008 Volvo XC90 Overview\")");
    rep.rel(kVer, "Boxster S stop from 26.8 m/s, dry asphalt, ABS (calibration input)",
            stopFrom("boxster_s", "asphalt", mpsToKmh(26.8)), 34.0, "%.2f m", -2.0, 2.0,
            std::string(kPalmer) + ", p. 226, as " + kThesis + ", §2.1.5, uses it (34 m from 26.8 m/s)");
    const VehicleDef buggy = loadVehicle("buggy");
    const double v0 = kmhToMps(100.0);
    const double c = dragOf(buggy), m = buggy.body.mass_kg;
    const double me = m + 4.0 * buggy.tyres.inertia_kgm2 / (buggy.tyres.radius_m * buggy.tyres.radius_m);
    const double brake_decel = physics::calibratedBrakeDeceleration(
        buggy.brakes.stopping_speed_mps, buggy.brakes.stopping_distance_m, m, c, buggy.tyres.rolling_resistance,
        me - m);
    for (const int abs : {0, 1}) {
        const double x = stopFrom("buggy", "asphalt", 100.0, abs);
        const double ref = stopDistance(v0, brake_decel * m + buggy.tyres.rolling_resistance * m * g, c, me);
        rep.rel(kVer, std::string("buggy stop from 100 km/h, dry asphalt, ") + (abs ? "ABS" : "no ABS"), x, ref,
                "%.1f m", -2.0, 2.0,
                std::string("the brakes calibrated on 42.06 m from 27.72 m/s (") + kThesis +
                    ", §4.6) plus drag and rolling resistance, brake-limited");
    }
    for (const char* surface : {"wet_asphalt", "snow", "ice"}) {
        const SurfaceDef s = builtinSurface(surface);
        const double mu = buggy.tyres.peak_mu;
        const double locked = stopFrom("buggy", surface, 100.0, 0), abs = stopFrom("buggy", surface, 100.0, 1);
        // A locked wheel slides (its rotating mass is stopped: m alone
        // decelerates) at the model's curve for a locked wheel's steady slip
        // κ = −1, p = 1/κ_max: μ_tyre·μ_road·(r + (1 − r)·(2p/(1 + p²))²),
        // r = μ_sliding/μ_road, a shade above μ_tyre·μ_sliding. ABS holds
        // 0.95 of the peak circle. Rolling resistance is a torque on the
        // wheel (physics v4), so it brakes nothing the brake does not
        // already: a locked wheel does not roll, and ABS sets the whole torque.
        const double p_locked = 1.0 / buggy.tyres.peak_slip_ratio;
        const double slide = physics::thesisSlidingFactor(p_locked * p_locked, s.slideFraction());
        const double ref_locked = stopDistance(v0, mu * s.adhesion * slide * m * g, c, m);
        const double ref_abs = stopDistance(v0, 0.95 * mu * s.adhesion * m * g, c, me);
        rep.rel(kVer, std::string("buggy stop from 100 km/h, ") + surface + ", no ABS (model's μ)", locked, ref_locked,
                "%.1f m", -3.0, 3.0,
                fmt("μ_tyre·μ_sliding·g = %.2f·", mu) + fmt("%.2f·g", s.sliding_adhesion) + " (at a locked wheel's slip on the model's curve) plus drag: the model's own sliding grip (" +
                    kWong + "'s sliding value times the buggy's tyre μ)");
        rep.rel(kVer, std::string("buggy stop from 100 km/h, ") + surface + ", ABS (model's μ)", abs, ref_abs, "%.1f m",
                -5.0, 5.0,
                fmt("0.95·μ_tyre·μ_road·g = 0.95·%.2f·", mu) + fmt("%.2f·g", s.adhesion) + " plus drag: the model's ABS target (0.95 of the friction circle)");
    }
    {
        const double x = stopDownhill("buggy", 10.0), th = degToRad(10.0);
        // The brakes give brake_decel·m_wheel per wheel, m_wheel = load/g, so
        // b·m·cosθ in all; rolling resistance μ_rr·m·g·cosθ; gravity m·g·sinθ downhill.
        const double f0 = brake_decel * m * std::cos(th) + buggy.tyres.rolling_resistance * m * g * std::cos(th) -
                          m * g * std::sin(th);
        rep.rel(kVer, "buggy stop from 100 km/h down a 10° asphalt slope", x, stopDistance(v0, f0, c, me), "%.1f m", -3.0,
                3.0,
                std::string("closed form: brakes b·m·cosθ + μ_rr·m·g·cosθ − m·g·sinθ plus drag (") + kThesis +
                    ", §2.1.1 gravity along the slope, §2.1.5 brakes by wheel load)");
    }
    // -- Slopes at rest: static axle loads with the slope's load transfer. --
    for (const char* name : {"buggy", "boxster_s"}) {
        const VehicleDef d = loadVehicle(name);
        const double th = degToRad(15.0), L = d.body.wheelbase(), h = d.body.cg_height_m;
        const double mg = d.body.mass_kg * g;
        for (const bool up : {true, false}) {
            const AxleLoads l = onSlope(name, 15.0, up, false);
            // Facing up the slope the weight's component along it, m·g·sinθ,
            // acts at height h: it unloads the front by m·g·h·sinθ/L.
            const double s = up ? -1.0 : 1.0;
            const double front = mg * (d.body.cg_to_rear_axle_m * std::cos(th) + s * h * std::sin(th)) / L;
            const double rear = mg * (d.body.cg_to_front_axle_m * std::cos(th) - s * h * std::sin(th)) / L;
            const std::string who = std::string(name) + ", brake held, facing " + (up ? "up" : "down") + " a 15° slope";
            const std::string src = std::string("m·g·(b·cosθ ∓ h·sinθ)/L, the static weight transfer of ") + kThesis +
                                    ", §2.1.6, with the slope's m·g·sinθ at the centre of mass (" + kGillespie + ", ch. 2)";
            rep.rel(kVer, who + ": front axle load", l.front, front, "%.0f N", -3.0, 3.0, src);
            rep.rel(kVer, who + ": rear axle load", l.rear, rear, "%.0f N", -3.0, 3.0, src);
        }
    }
    // -- The friction limit. --
    {
        const double mu = buggy.tyres.peak_mu;
        for (const char* surface : {"asphalt", "ice"}) {
            const double budget = mu * builtinSurface(surface).adhesion * g, peak = skidPad(surface);
            // A skid pad reaches less than the whole circle: the rear axle
            // carries drive as well, the load transfers across; 0.80–1.05.
            rep.check(kVer, std::string("buggy skid pad, full lock, ") + surface, fmt("%.2f m/s²", budget),
                      "0.80 … 1.05 of it", std::string("μ_max·μ_road·g, the traction budget of ") + kThesis + ", §2.1.7",
                      fmt("%.2f m/s²", peak), fmt("%.2f of it", peak / budget),
                      peak / budget >= 0.80 && peak / budget <= 1.05);
        }
        const TrailBrake tb = trailBrake("boxster_s", 100.0, 1.0);
        const TrailBrake tbb = trailBrake("buggy", 80.0, 0.5);
        for (const auto& [who, t] : {std::pair<const char*, TrailBrake>{"Boxster S, full brake with ABS, from 100 km/h", tb},
                                      {"buggy, half brake, no ABS, from 80 km/h", tbb}}) {
            rep.check(kVer, std::string("trail braking (brake and 7.5° right at the road wheels together to rest): ") + who,
                      "inside the friction circle, turns right, no spin",
                      "combined accel. ≤ 1.05 of μ_max·μ_road·g; heading change < 0; body slip ≤ 15°",
                      std::string("the friction circle (traction budget) of ") + kThesis + ", §2.1.7",
                      fmt("%.2f of the limit, ", t.peak_of_limit) + fmt("heading %+.0f°, ", t.heading_deg) +
                          fmt("slip ≤ %.1f°", t.peak_slip_deg),
                      "—", t.peak_of_limit <= 1.05 && t.heading_deg < 0.0 && t.peak_slip_deg <= 15.0);
        }
    }
    {
        const double k = understeer("buggy");
        rep.check(kVer, "buggy understeer gradient (SAE J266 constant steer, ≤ 0.45 g)", "0 °/g", "±0.5 °/g",
                  "K = (α_f,max − α_r,max)/(2·μ_max·μ_road) of Ming's tyre curve (" + std::string(kThesis) +
                      ", §2.2.2; the buggy has one α_max for both axles)",
                  fmt("%+.2f °/g", k), fmt("%+.2f °/g", k), std::fabs(k) <= 0.5);
        const VehicleDef bx = loadVehicle("boxster_s");
        const double mu_asphalt = builtinSurface("asphalt").adhesion;
        const bool mf = bx.tyres.model == TyreModel::MagicFormula;
        const double pred = mf ? magicFormulaUndersteerDegPerG(bx, mu_asphalt)
                               : (bx.tyres.front_peak_slip_deg - bx.tyres.rear_peak_slip_deg) /
                                     (2.0 * bx.tyres.peak_mu * mu_asphalt);
        const double kb = understeer("boxster_s");
        rep.check(kVer, "Boxster S understeer gradient (SAE J266 constant steer, ≤ 0.45 g)", fmt("%+.2f °/g", pred),
                  "±0.5 °/g",
                  mf ? "K = 1/c_f − 1/c_r, the bicycle model of the vehicle file's Magic Formula tyres (C_α/F_z " +
                           fmt("%.2f", bx.tyres.magic_formula.front_cornering_stiffness_per_deg) +
                           fmt("/%.2f per degree at μ_road 1, at the axles' static loads on asphalt)",
                               bx.tyres.magic_formula.rear_cornering_stiffness_per_deg)
                     : "K = (α_f,max − α_r,max)/(2·μ_max·μ_road) from the vehicle file's 6.6°/3.4° (Ming's curve, " +
                           std::string(kThesis) + ", §2.2.2)",
                  fmt("%+.2f °/g", kb), fmt("%+.2f °/g", kb - pred), std::fabs(kb - pred) <= 0.5);
    }
    // -- Contracts a race relies on. --
    for (const auto& [kmh, offset] : {std::pair<double, double>{200.0, 1.0}, {150.0, 1.4}, {300.0, 0.5}}) {
        const double width = loadVehicle("boxster_s").body.width_m;
        for (const double hz : {60.0, 240.0}) {
            const HeadOn h = headOn("boxster_s", kmh, offset, hz);
            rep.check(kVer,
                      fmt("two Boxster S head-on at %.0f km/h each, ", kmh) + fmt("%.1f m offset sideways, ", offset) +
                          fmt("at %.0f Hz", hz),
                      "they collide and do not pass",
                      fmt("a contact, and neither ends up past the other (their outlines overlap %.2f m across)",
                          width - offset),
                      "rigid bodies whose outlines overlap cannot pass through each other: the cars' widths (1.78 m, "
                      "the 986 Boxster S's published width, in the vehicle file)",
                      fmt("of %.0f start phases: ", h.phases) + fmt("%.0f with contact, ", h.contacts) +
                          fmt("%.0f passed through; ", h.passed) + fmt("fastest car after %.0f km/h", h.speed_after_kmh),
                      fmt("closing %.2f m/tick", h.closing_per_tick_m), h.contacts == h.phases && h.passed == 0);
        }
    }
    for (const char* surface : {"gravel", "grass", "mud"}) {
        for (const char* name : {"buggy", "boxster_s"}) {
            const Launch l = launchOn(name, surface);
            rep.check(kVer, std::string(name) + " launch from rest on " + surface + ": distance in 10 s",
                      "moves off", "≥ 14 m (1.4 m/s, walking pace, on average)",
                      std::string("ground that slows a car must not trap it; the surface's rolling resistance (") +
                          kBosch + ", table of rolling-resistance coefficients) against its adhesion (" + kThesis +
                          ", tab. 3)",
                      fmt("%.1f m", l.distance_10s) +
                          (l.to50_s >= 0.0 ? fmt(", 0-50 km/h %.1f s", l.to50_s) : std::string(", 50 km/h not reached")),
                      "—", l.distance_10s >= 14.0);
        }
    }
    {
        const double t = sustainedDrift("drift");
        const char* scenario = "drift vehicle, sustained drift on asphalt under throttle (closed-loop driver)";
        const char* src = "the `drift` vehicle's purpose (levels/vehicles/drift.json): an arcade drift car";
        if (t < 0.0)
            rep.skip(kVer, scenario, "20–40° of body slip held", "≥ 5 s", src);
        else
            rep.check(kVer, scenario, "20–40° of body slip held", "≥ 5 s", src, fmt("%.1f s", t), "—", t >= 5.0);
    }
    // -- Tick rates: the same scenario at 60 Hz is the reference. --
    {
        const double s60 = stopFrom("buggy", "asphalt", 100.0), t60 = zeroTo("buggy", 100.0), l60 = lap("city", 60.0);
        for (const double hz : {120.0, 240.0, 480.0}) {
            const std::string src = "the model at 60 Hz: a fixed-tick World must not depend on its tick length";
            rep.rel(kVer, fmt("buggy stop from 100 km/h, dry, at %.0f Hz", hz), stopFrom("buggy", "asphalt", 100.0, -1, hz),
                    s60, "%.2f m", -1.0, 1.0, src);
            rep.rel(kVer, fmt("buggy 0-100 km/h at %.0f Hz", hz), zeroTo("buggy", 100.0, hz), t60, "%.2f s", -1.0, 1.0, src);
            rep.rel(kVer, fmt("autopilot lap of city at %.0f Hz", hz), lap("city", hz), l60, "%.2f s", -2.0, 2.0, src);
        }
    }
}

void validationRows(Report& rep, double& quarter_mile) {
    // -- Published figures of the cars. --
    rep.rel(kVal, "Boxster S 0-100 km/h, dry", zeroTo("boxster_s", 100.0), 5.9, "%.2f s", -10.0, 10.0,
            "Porsche's figure for the 2000–02 Boxster S (986, 3.2 l, 184 kW at 6250 rpm as the engine file), 6-speed "
            "manual, 0-62 mph 5.9 s: P. Robinson, \"Porsche Boxster S\", *Car and Driver* first drive, 1999");
    rep.rel(kVal, "Boxster S top speed", topSpeed("boxster_s"), 260.0, "%.1f km/h", -3.0, 3.0,
            "Porsche's figure for the 2000 Boxster S 6-speed manual, 260 km/h (161 mph): *The Washington Times* "
            "road test \"Porsche Boxster S\", 3 Nov 2000");
    rep.rel(kVal, "buggy 0-100 km/h, dry, against its reference car", zeroTo("buggy", 100.0), 9.5, "%.2f s", -15.0, 15.0,
            std::string("the Volvo XC90 3.2 AWD, the buggy's reference car (") + kThesis +
                ", §4; its engine curve is Rototest's measurement at the wheel hubs): about 9.5 s; the band allows "
                "for the buggy's bigger wheels and rear drive");
    quarter_mile = quarterMile("boxster_s");
    // -- Stops against the friction tables as published (no tyre factor). --
    const VehicleDef buggy = loadVehicle("buggy");
    const double v0 = kmhToMps(100.0), c = dragOf(buggy), m = buggy.body.mass_kg;
    const double me = m + 4.0 * buggy.tyres.inertia_kgm2 / (buggy.tyres.radius_m * buggy.tyres.radius_m);
    struct Table {
        const char* surface;
        double wong_slide_lo, wong_slide_hi, wong_peak_lo, wong_peak_hi, noon_lo, noon_hi;
    };
    // Wong tab. 1.3 (peak and sliding coefficients of road adhesion); Noon's
    // locked-wheel coefficients: wet asphaltic concrete 0.50, snow 0.20–0.25, ice 0.10–0.15.
    static const Table kTables[] = {{"wet_asphalt", 0.45, 0.60, 0.50, 0.70, 0.50, 0.50},
                                    {"snow", 0.15, 0.15, 0.20, 0.20, 0.20, 0.25},
                                    {"ice", 0.07, 0.07, 0.10, 0.10, 0.10, 0.15}};
    for (const Table& t : kTables) {
        const SurfaceDef s = builtinSurface(t.surface);
        const double locked = stopFrom("buggy", t.surface, 100.0, 0), abs = stopFrom("buggy", t.surface, 100.0, 1);
        // A locked wheel: the measured μ is all the car has (plus drag). The
        // band is the table's range of μ, ±10 % on the distance.
        const auto lockedRow = [&](const char* who, const char* src, double lo, double hi) {
            const double far = stopDistance(v0, lo * m * g, c, m) * 1.10, near = stopDistance(v0, hi * m * g, c, m) * 0.90;
            const std::string ref = lo == hi ? fmt("%.1f m", stopDistance(v0, lo * m * g, c, m))
                                             : fmt("%.1f", stopDistance(v0, hi * m * g, c, m)) + " … " +
                                                   fmt("%.1f m", stopDistance(v0, lo * m * g, c, m));
            rep.check(kVal, std::string("buggy stop from 100 km/h, ") + t.surface + ", no ABS, against " + who, ref,
                      fmt("%.1f", near) + " … " + fmt("%.1f m (±10 %%)", far), src,
                      fmt("%.1f m", locked), pct(locked, stopDistance(v0, 0.5 * (lo + hi) * m * g, c, m)),
                      locked >= near && locked <= far);
        };
        lockedRow("Wong's sliding μ", (std::string(kWong) + fmt(", sliding value %.2f", t.wong_slide_lo) +
                                       (t.wong_slide_hi > t.wong_slide_lo ? fmt("–%.2f", t.wong_slide_hi) : std::string()) +
                                       ", plus drag")
                                          .c_str(),
                  t.wong_slide_lo, t.wong_slide_hi);
        lockedRow("Noon's locked-wheel μ", (std::string(kNoon) + fmt(", %.2f", t.noon_lo) +
                                            (t.noon_hi > t.noon_lo ? fmt("–%.2f", t.noon_hi) : std::string()) + ", plus drag")
                                               .c_str(),
                  t.noon_lo, t.noon_hi);
        // ABS keeps the wheels near the peak: Wong's peak range, the car's
        // rolling resistance on top, ±10 %.
        const double lo = t.wong_peak_lo, hi = t.wong_peak_hi;
        const double far = stopDistance(v0, (lo + s.rolling_resistance) * m * g, c, me) * 1.10;
        const double near = stopDistance(v0, (hi + s.rolling_resistance) * m * g, c, me) * 0.90;
        const double mid = stopDistance(v0, (0.5 * (lo + hi) + s.rolling_resistance) * m * g, c, me);
        rep.check(kVal, std::string("buggy stop from 100 km/h, ") + t.surface + ", ABS, against Wong's peak μ",
                  lo == hi ? fmt("%.1f m", mid)
                           : fmt("%.1f", stopDistance(v0, (hi + s.rolling_resistance) * m * g, c, me)) + " … " +
                                 fmt("%.1f m", stopDistance(v0, (lo + s.rolling_resistance) * m * g, c, me)),
                  fmt("%.1f", near) + " … " + fmt("%.1f m (±10 %%)", far),
                  std::string(kWong) + fmt(", peak value %.2f", lo) + (hi > lo ? fmt("–%.2f", hi) : std::string()) +
                      " (an ABS works near the peak), plus drag and rolling resistance",
                  fmt("%.1f m", abs), pct(abs, mid), abs >= near && abs <= far);
    }
    // -- Handling against what road cars do. --
    {
        const double kb = understeer("boxster_s");
        rep.check(kVal, "Boxster S understeer gradient (SAE J266 constant steer, ≤ 0.45 g)", "a road car understeers",
                  "+1 … +4 °/g", std::string(kGillespie) + ", ch. 6 (steady-state cornering: the understeer gradient of "
                                                           "passenger cars)",
                  fmt("%+.2f °/g", kb), "—", kb >= 1.0 && kb <= 4.0);
        const double h = handbrakeTurn();
        rep.check(kVal, "buggy handbrake turn from 60 km/h, full lock (rear wheels locked for 1 s)",
                  "the car yaws past 30° of body slip", "> 30°",
                  std::string(kGillespie) + ", ch. 3 (braking: locked rear wheels lose their lateral grip and the car "
                                            "turns round, directionally unstable)",
                  fmt("%.0f°", h), "—", h > 30.0);
        const SplitMu no = splitMu(0), with = splitMu(1);
        rep.check(kVal, "buggy braking from 80 km/h on split μ (left ice, right asphalt), no ABS, wheel straight",
                  "yaws right, toward the grip", "heading change < 0",
                  std::string(kBosch) + ", antilock braking: on split μ the brake forces differ side to side and make "
                                        "a yaw moment toward the high-μ side",
                  fmt("heading %+.0f° at rest, ", no.heading_deg) + fmt("peak yaw rate %.0f °/s", no.peak_yaw_deg_s), "—",
                  no.heading_deg < 0.0);
        // ABS keeps the car steerable: a driver correcting the heading holds
        // it (select-low on the rear axle); without ABS the same driver
        // cannot (the locked front wheels do not steer).
        const SplitMu held = splitMu(1, 3.0), held_no = splitMu(0, 3.0);
        rep.check(kVal, "buggy braking from 80 km/h on split μ, ABS, the driver correcting the heading",
                  "the car stays steerable and stops straight; without ABS it does not",
                  "|ψ| ≤ 10° throughout with ABS, more without",
                  std::string(kBosch) + ", antilock braking: ABS keeps a car on split μ steerable and stable; "
                                        "UN ECE Regulation 13-H, annex 6 (split-μ braking with the driver's correction)",
                  fmt("at most %.1f° with ABS, ", held.worst_heading_deg) +
                      fmt("%.0f° without", held_no.worst_heading_deg),
                  "—", held.worst_heading_deg <= 10.0 && held_no.worst_heading_deg > held.worst_heading_deg);
        rep.check(kVal, "buggy braking from 80 km/h on split μ, ABS, wheel straight",
                  "yaws right (a measured figure, no published one)", "heading change < 0",
                  std::string(kBosch) + ", antilock braking (the yaw moment toward the high-μ side)",
                  fmt("heading %+.0f° at rest, ", with.heading_deg) + fmt("peak yaw rate %.0f °/s", with.peak_yaw_deg_s),
                  "—", with.heading_deg < 0.0);
    }
    // -- The parking brake on a gradient. --
    for (const char* name : {"buggy", "boxster_s"}) {
        const double grade = radToDeg(std::atan(0.20));  // a 20 % gradient, 11.3°
        for (const bool up : {true, false}) {
            const AxleLoads l = onSlope(name, grade, up, true, 10.0);
            rep.check(kVal, std::string(name) + ", handbrake only, facing " + (up ? "up" : "down") + " a 20 % gradient, 10 s",
                      "holds", "moves < 0.1 m",
                      "UN ECE Regulation No. 13-H (braking of passenger cars), parking braking: the parking brake "
                      "holds the laden car on a 20 % up or down gradient",
                      fmt("moved %.3f m", l.moved_m), "—", l.moved_m < 0.1);
        }
    }
}

std::string table(const Report& rep, Section s) {
    std::string md =
        "| scenario | reference | band | source | measured | deviation | verdict |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const Row& r : rep.rows)
        if (r.section == s)
            md += "| " + r.scenario + " | " + r.reference + " | " + r.band + " | " + r.source + " | " + r.measured +
                  " | " + r.deviation + " | " + verdictText(r.verdict) + " |\n";
    return md;
}

std::string listOf(const Report& rep, Section s, Verdict v) {
    std::string out;
    for (const Row& r : rep.rows)
        if (r.section == s && r.verdict == v)
            out += "  - " + r.scenario + ": " + r.measured + (r.deviation == "—" ? "" : " (" + r.deviation + ")") + "\n";
    return out;
}

}  // namespace

const char* const kValidateUsage =
    "usage: traction validate [--out FILE.md]\n"
    "  runs a fixed set of driving scenarios in the World and judges each\n"
    "  against a reference and a tolerance band: verification rows (the model\n"
    "  against its own closed forms: top speed per gear and on soft ground,\n"
    "  coast-down, reverse, rpm at the redline per tick rate, the brake\n"
    "  calibration, mu*g stops, slopes, the friction limit, trail braking,\n"
    "  car-to-car contact, launch on soft ground, tick rates) and validation\n"
    "  rows (published road-test figures, Wong's and Noon's friction tables,\n"
    "  understeer, handbrake turn, split-mu, the parking brake); writes the\n"
    "  report as Markdown (docs/validation.md is this output) and prints a\n"
    "  summary line; exit 1 when a verification row fails\n"
    "  --out FILE.md        where to write it (default: standard output)\n";

int validateCommand(const Args& args) {
    std::string out_path;
    ArgCursor a(args);
    while (a.next()) {
        if (a.current() == "--out") out_path = a.value();
        else throw UsageError("unknown argument " + a.current());
    }
    Report rep;
    ProgressLine progress("validate");
    rep.on_row = [&](std::size_t n) { progress.text(std::to_string(n) + " rows"); };
    verificationRows(rep);
    double quarter_mile = 0.0;
    validationRows(rep, quarter_mile);
    progress.done();

    const int ver = rep.count(kVer), ver_pass = rep.count(kVer, Verdict::Pass), ver_fail = rep.count(kVer, Verdict::Fail),
              ver_skip = rep.count(kVer, Verdict::Skipped);
    const int val = rep.count(kVal), val_pass = rep.count(kVal, Verdict::Pass),
              val_out = rep.count(kVal, Verdict::OutOfBand);
    char summary[256];
    std::snprintf(summary, sizeof summary,
                  "verification %d rows: %d pass, %d fail, %d skipped; validation %d rows: %d pass, %d out of band", ver,
                  ver_pass, ver_fail, ver_skip, val, val_pass, val_out);

    std::string md =
        "# Validation report: the simulation against its own closed forms and against independent data\n\n"
        "Generated by `traction validate --out docs/validation.md` (the main job runs it; do not edit by hand).\n"
        "Each scenario is driven in the World through its public API at 60 Hz unless it says otherwise, with\n"
        "the bundled vehicles and the built-in surfaces. How the model gets there is in docs/physics.md.\n\n"
        "Two kinds of row, in two tables:\n\n"
        "- **Verification**: the model against its own closed forms, parameters and contracts (the thesis's\n"
        "  formulas with the vehicle files' values, the calibration inputs, tick-rate consistency). A row\n"
        "  outside its band is a **fail**: the model does not do what its own data say. `traction validate`\n"
        "  exits 1 when one fails (after writing the report); the main job reports it and goes on.\n"
        "- **Validation**: the model against independent data (a maker's published figures, friction tables as\n"
        "  published, handbooks). A row outside its band is **out of band**: the model and the world disagree\n"
        "  by more than the band allows; the exit status does not change.\n\n"
        "Every row states its band; the deviation is measured against the reference (for a range, against its\n"
        "middle). A row whose vehicle is not bundled is skipped and says so.\n\n"
        "## Summary\n\n" +
        std::string(summary) + ".\n\n";
    const std::string fails = listOf(rep, kVer, Verdict::Fail), outs = listOf(rep, kVal, Verdict::OutOfBand),
                      skips = listOf(rep, kVer, Verdict::Skipped);
    if (!fails.empty()) md += "- Verification rows that fail:\n" + fails;
    if (!outs.empty()) md += "- Validation rows out of band:\n" + outs;
    if (!skips.empty()) md += "- Skipped:\n" + skips;
    md += "\n## Verification: the model against its own closed forms and parameters\n\n" + table(rep, kVer) +
          "\n## Validation: the model against independent data\n\n" + table(rep, kVal) +
          "\n## Measured without a reference\n\n" + fmt("- Boxster S standing quarter mile: %.2f s. ", quarter_mile) +
          "No road test of the 2000–02 Boxster S with a quarter-mile time was at hand to cite.\n"
          "\n## What could not be sourced\n\n"
          "- A published stopping distance of the 2000–02 Boxster S other than Palmer's 34 m from 26.8 m/s (which is\n"
          "  the model's calibration input, a verification row).\n"
          "- Volvo's own data sheet for the XC90 3.2 AWD's 0-100 km/h (about 9.5 s as given with the thesis's\n"
          "  reference car); the buggy is not that car, so its band is wide.\n"
          "- Any published body slip for a sustained drift, yaw rate on split μ, or trail-braking path: those rows\n"
          "  check the model's own friction circle or a qualitative behaviour the cited handbooks describe.\n"
          "- Page-level checks of three handbook statements the rows lean on: the +1 … +4 °/g range of road cars'\n"
          "  understeer gradient (Gillespie, ch. 6, defines the gradient; the range is this report's reading),\n"
          "  the yaw toward the high-μ side on split μ (Bosch's ABS chapter) and the 20 % gradient of the parking\n"
          "  brake (UN ECE R13-H); the editions at hand were not checked page by page.\n"
          "- Mud's and grass's adhesion and rolling resistance (no table gives them for a car tyre; see docs/physics.md,\n"
          "  \"Surfaces\"): their launch and top-speed rows are verification only.\n"
          "\n## Sources\n\n"
          "- " + std::string(kThesisFull) + " (the model; its tables 1–4 and §2.1–§4.9).\n"
          "- " + kPalmerFull + " (the Boxster S's torque curve, gears, tab. 2's speeds, the 34 m stop).\n"
          "- " + kWongFull + ", tab. 1.3 (coefficients of road adhesion, peak and sliding).\n"
          "- " + kNoonFull + " (coefficients of friction with locked wheels).\n"
          "- " + kGillespieFull + ", ch. 2 (axle loads), ch. 3 (braking), ch. 6 (steady-state cornering).\n"
          "- " + kBosch + " (rolling-resistance coefficients; antilock braking on split μ).\n"
          "- UN ECE Regulation No. 13-H, uniform provisions concerning the approval of passenger cars with regard to braking.\n"
          "- SAE J266, steady-state directional control test procedures for passenger cars and light trucks (the\n"
          "  constant-steer method of the understeer rows).\n"
          "- P. Robinson, \"Porsche Boxster S\", *Car and Driver*, 1999 (first drive; Porsche's 0-62 mph figure).\n"
          "- \"Porsche Boxster S\", *The Washington Times*, 3 November 2000 (road test; Porsche's top speed).\n";

    std::printf("traction validate: %s\n", summary);
    if (out_path.empty()) {
        std::fputs(md.c_str(), stdout);
    } else {
        if (std::string error; !writeFileAtomically(out_path, md, error)) {
            std::fprintf(stderr, "traction validate: %s\n", error.c_str());
            return 2;
        }
        std::printf("traction validate: %zu rows written to %s\n", rep.rows.size(), out_path.c_str());
    }
    if (ver_fail > 0) {
        std::fprintf(stderr, "traction validate: %d verification row%s fail%s (listed in the report's summary)\n", ver_fail,
                     ver_fail == 1 ? "" : "s", ver_fail == 1 ? "s" : "");
        return 1;
    }
    return 0;
}

}  // namespace traction::cli

// `traction validate`: a fixed set of driving scenarios run in the World and
// set against reference values with their sources (the thesis, road tests,
// the friction limit), written as the Markdown page docs/validation.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "commands.hpp"
#include "traction/autopilot.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/braking.hpp"
#include "traction/physics/constants.hpp"
#include "traction/physics/resistance.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction::cli {

namespace {

using physics::kmhToMps;
using physics::mpsToKmh;

std::shared_ptr<const VehicleDef> vehicle(const char* name, int abs = -1) {
    auto def = std::make_shared<VehicleDef>(loadVehicle(name));
    if (abs >= 0) def->assists.abs = abs != 0;
    return def;
}

// One car on a uniform ground, at the origin facing +x.
struct Run {
    Run(const char* surface, std::shared_ptr<const VehicleDef> def, double hz = 60.0)
        : world(std::make_shared<UniformGround>(builtinSurface(surface)), WorldConfig{hz}) {
        id = world.addVehicle(std::move(def), Pose{{0.0, 0.0}, 0.0});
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
    void launch(double kmh) { world.resetVehicle(id, Pose{{0.0, 0.0}, 0.0}, Vec2{kmhToMps(kmh), 0.0}); }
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

double zeroTo100(const char* name, double hz = 60.0) {
    Run r("asphalt", vehicle(name), hz);
    DriverInput in;
    in.throttle = 1.0;
    r.until(in, [&] { return mpsToKmh(r.s().speed_mps) >= 100.0; }, 60.0);
    return r.time();
}

double stopFrom(const char* name, const char* surface, double kmh, int abs = -1, double hz = 60.0) {
    Run r(surface, vehicle(name, abs), hz);
    r.launch(kmh);
    return r.stop();
}

double topSpeed(const char* name) {
    Run r("asphalt", vehicle(name));
    DriverInput in;
    in.throttle = 1.0;
    double top = 0.0;
    r.until(in, [&] { top = std::max(top, r.s().speed_mps); return false; }, 120.0);
    return mpsToKmh(top);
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

// Coasting in neutral from about 100 km/h (from where neutral is in) to 50 (a manual in neutral: nothing but
// drag, rolling resistance and the wheels' rotating mass). The reference is
// the closed form of m_e·dv/dt = −(k·v² + c): t = atan(v·√(k/c)) / √(k·c)·m_e
// between the two speeds, with k the drag constant, c = μ_rr·m·g and
// m_e = m + 4·I_wheel/r².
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
    const double k = std::fabs(physics::dragConstant(d.body.frontal_area_m2, d.body.drag_coefficient_front, d.body.air_density_kg_m3));
    const double c = builtinSurface("asphalt").rolling_resistance * d.body.mass_kg * physics::kGravity;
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
        in.steer = -0.25;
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
        const double x = v * w / physics::kGravity, y = physics::radToDeg(delta - L * w / v);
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
    const auto slip = [&] {
        const Vec2 v = r.s().local_velocity;
        if (r.s().speed_mps > 1.0) peak = std::max(peak, std::fabs(physics::radToDeg(std::atan2(v.y, v.x))));
        return false;
    };
    r.until(in, slip, 1.0);
    in.handbrake = 0.0;
    r.until(in, slip, 3.0);
    return peak;
}

// Braking from 80 km/h with the left wheels on ice and the right on asphalt
// (a split at y = 0): the heading after the stop, ° (+: to the left).
double splitMu() {
    struct Split : Ground {
        SurfaceDef ice = builtinSurface("ice"), dry = builtinSurface("asphalt");
        GroundSample sample(Vec2 p) const override {
            GroundSample g;
            g.surface = p.y > 0.0 ? &ice : &dry;
            return g;
        }
    };
    World w(std::make_shared<Split>());
    const VehicleId id = w.addVehicle(vehicle("buggy", 0), Pose{{0.0, 0.0}, 0.0});
    w.resetVehicle(id, Pose{{0.0, 0.0}, 0.0}, Vec2{kmhToMps(80.0), 0.0});
    DriverInput in;
    in.brake = 1.0;
    w.setInput(id, in);
    for (int i = 0; i < 60 * 20 && w.state(id).speed_mps > 0.05; ++i) w.step();
    return physics::radToDeg(w.state(id).heading_rad);
}

double lap(const char* level_name, double hz) {
    auto level = std::make_shared<const LevelDef>(loadLevel(level_name));
    AutodriveReport report;
    autodrive(level_name, level, "buggy", vehicle("buggy"), 0, 1, hz, static_cast<std::uint64_t>(300.0 * hz), {},
              &report);
    return report.first_lap_s;
}

struct Row {
    std::string scenario, reference, source, measured;
    std::string difference;
};

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

std::string pct(double measured, double reference) {
    return fmt("%+.1f %%", 100.0 * (measured / reference - 1.0));
}

}  // namespace

const char* const kValidateUsage =
    "usage: traction validate [--out FILE.md]\n"
    "  runs a fixed set of driving scenarios in the World (0-100 km/h, quarter\n"
    "  mile, top speed, stopping on each surface with and without ABS, skid pad,\n"
    "  understeer gradient, handbrake turn, split-mu, tick-rate sweep) and writes\n"
    "  the table of scenario, reference and its source, measured value and\n"
    "  difference as Markdown (docs/validation.md is this output)\n"
    "  --out FILE.md        where to write it (default: standard output)\n";

int validateCommand(const Args& args) {
    std::string out_path;
    ArgCursor a(args);
    while (a.next()) {
        if (a.current() == "--out") out_path = a.value();
        else throw UsageError("unknown argument " + a.current());
    }
    std::vector<Row> rows;
    const double g = physics::kGravity;

    // Straight line.
    {
        const double t = zeroTo100("boxster_s");
        rows.push_back({"Boxster S 0-100 km/h, dry", "5.7 s", "road tests of the 986 Boxster S (issue 10)", fmt("%.2f s", t), pct(t, 5.7)});
        const double b = zeroTo100("buggy");
        rows.push_back({"buggy 0-100 km/h, dry", "about 9.5 s", "Volvo XC90 3.2 (a stronger engine than the thesis's curve)", fmt("%.2f s", b), pct(b, 9.5)});
        const double q = quarterMile("boxster_s");
        rows.push_back({"Boxster S quarter mile, standing", "—", "no road-test figure at hand", fmt("%.2f s", q), "—"});
        const double top = topSpeed("boxster_s");
        rows.push_back({"Boxster S top speed", "264 km/h", "Porsche's figure for the 986 S (physics.md)", fmt("%.1f km/h", top), pct(top, 264.0)});
        static const double kTable2[] = {65.8, 114.3, 165.4, 206.0};  // gears 5 and 6: drag holds the car below
        for (int gear = 1; gear <= 4; ++gear) {
            const double v = speedInGear(gear);
            rows.push_back({fmt("Boxster S in gear %.0f at the redline (manual)", gear), fmt("%.1f km/h", kTable2[gear - 1]),
                            "thesis tab. 2: r·2π·7200/(60·g_k·G), no slip", fmt("%.1f km/h", v), pct(v, kTable2[gear - 1])});
        }
        const auto [coast, coast_ref] = coastDown();
        rows.push_back({"buggy coast-down 100 to 50 km/h in neutral", fmt("%.2f s", coast_ref),
                        "closed form of m_e·v' = −(k·v² + μ_rr·m·g), thesis drag and rolling resistance", fmt("%.2f s", coast),
                        pct(coast, coast_ref)});
        const double topb = topSpeed("buggy");
        rows.push_back({"buggy top speed", "192.6 km/h", "`traction demo`: drag and rolling resistance against the best gear, no driveline losses", fmt("%.1f km/h", topb), pct(topb, 192.6)});
    }
    // Braking.
    {
        const double x = stopFrom("buggy", "asphalt", mpsToKmh(27.72));
        rows.push_back({"buggy stop from 27.72 m/s, dry asphalt", "42.06 m", "the thesis's brake data (§2.1.5)", fmt("%.2f m", x), pct(x, 42.06)});
        const double v0 = kmhToMps(100.0);
        const double xb = stopFrom("boxster_s", "asphalt", 100.0);
        const double ref = physics::stoppingDistance(v0, 10.56);
        rows.push_back({"Boxster S stop from 100 km/h, dry, ABS", fmt("%.1f m", ref), "the thesis's 10.56 m/s² (Palmer 2005)", fmt("%.1f m", xb), pct(xb, ref)});
        const VehicleDef buggy = loadVehicle("buggy");
        const double mu_tyre = buggy.tyres.peak_mu;
        // Drag k·v² and rolling resistance μ_rr·g on top of a constant
        // deceleration a: x = ln(1 + k·v0²/(a + μ_rr·g)) / (2k).
        const double k = std::fabs(physics::dragConstant(buggy.body.frontal_area_m2, buggy.body.drag_coefficient_front,
                                                         buggy.body.air_density_kg_m3)) / buggy.body.mass_kg;
        for (const char* surface : {"asphalt", "wet_asphalt", "snow", "ice"}) {
            const SurfaceDef s = builtinSurface(surface);
            const double peak = s.adhesion * mu_tyre, slide = s.slideFraction() * s.adhesion * mu_tyre;
            const double locked = stopFrom("buggy", surface, 100.0, 0), abs = stopFrom("buggy", surface, 100.0, 1);
            const auto distance = [&](double decel) {
                const double a0 = decel + s.rolling_resistance * g;
                return std::log(1.0 + k * v0 * v0 / a0) / (2.0 * k);
            };
            // Dry asphalt is brake-limited: the brakes are calibrated on the whole car (its own data).
            const bool dry = std::string(surface) == "asphalt";
            const double ref_locked = dry ? 42.2 : distance(slide * g);
            const double ref_abs = dry ? 42.2 : distance(0.95 * peak * g);
            const char* src_locked = dry ? "the brake data (v²/2a with the thesis's 9.13 m/s², the whole car)"
                                         : "μ_sliding·g (Wong tab. 1.3) plus drag and rolling resistance";
            const char* src_abs = dry ? "the brake data (as above)"
                                      : "0.95·μ_peak·g (ABS holds 0.95 of the circle) plus drag and rolling resistance";
            rows.push_back({std::string("buggy stop from 100 km/h, ") + surface + ", no ABS", fmt("%.1f m", ref_locked),
                            src_locked, fmt("%.1f m", locked), pct(locked, ref_locked)});
            rows.push_back({std::string("buggy stop from 100 km/h, ") + surface + ", ABS", fmt("%.1f m", ref_abs),
                            src_abs, fmt("%.1f m", abs), pct(abs, ref_abs)});
        }
    }
    // Handling.
    {
        const double mu = loadVehicle("buggy").tyres.peak_mu;
        for (const char* surface : {"asphalt", "ice"}) {
            const double budget = mu * builtinSurface(surface).adhesion * g, peak = skidPad(surface);
            rows.push_back({std::string("buggy skid pad, full lock, ") + surface, fmt("%.2f m/s²", budget),
                            "μ_max·μ_road·g, the friction limit (thesis §2.1.7)", fmt("%.2f m/s²", peak), pct(peak, budget)});
        }
        const double k = understeer("buggy");
        rows.push_back({"buggy understeer gradient (SAE J266 constant steer, ≤ 0.45 g)", "≈ 0 °/g",
                        "the thesis's buggy: one tyre curve for both axles (physics.md, defect 8)", fmt("%+.2f °/g", k),
                        std::fabs(k) < 0.5 ? "met (neutral)" : "not met"});
        const double kb = understeer("boxster_s");
        rows.push_back({"Boxster S understeer gradient (SAE J266 constant steer, ≤ 0.45 g)", "+1 … +4 °/g",
                        "road cars (Gillespie, Fundamentals of Vehicle Dynamics)", fmt("%+.2f °/g", kb),
                        kb >= 1.0 && kb <= 4.0 ? "met" : "outside"});
        const double h = handbrakeTurn();
        rows.push_back({"buggy handbrake turn from 60 km/h, full lock", "> 30°", "issue 10: a handbrake turn rotates the car well past 30° of body slip", fmt("%.0f°", h), h > 30.0 ? "met" : "not met"});
        const double y = splitMu();
        rows.push_back({"buggy braking from 80 km/h on split μ (left ice, right asphalt), no ABS", "yaws right (toward the grip)",
                        "the grip side brakes harder", fmt("heading %+.0f° at rest", y), y < 0.0 ? "met (right)" : "not met"});
    }
    // Tick rates.
    {
        const double s60 = stopFrom("buggy", "asphalt", 100.0), t60 = zeroTo100("buggy"), l60 = lap("city", 60.0);
        for (const double hz : {120.0, 240.0, 480.0}) {
            const double s = stopFrom("buggy", "asphalt", 100.0, -1, hz);
            rows.push_back({fmt("buggy stop from 100 km/h, dry, at %.0f Hz", hz), fmt("%.2f m", s60), "the same at 60 Hz (issue 10: within 1 %)", fmt("%.2f m", s), pct(s, s60)});
            const double t = zeroTo100("buggy", hz);
            rows.push_back({fmt("buggy 0-100 km/h at %.0f Hz", hz), fmt("%.2f s", t60), "the same at 60 Hz (within 1 %)", fmt("%.2f s", t), pct(t, t60)});
            const double l = lap("city", hz);
            rows.push_back({fmt("autopilot lap of city at %.0f Hz", hz), fmt("%.2f s", l60), "the same at 60 Hz (within 2 %)", fmt("%.2f s", l), pct(l, l60)});
        }
    }

    std::string md =
        "# Validation: the simulation against reference values\n\n"
        "Generated by `traction validate --out docs/validation.md` (the main job runs it; do not edit by hand).\n"
        "Each scenario is driven in the World at 60 Hz unless it says otherwise, with the bundled\n"
        "vehicles and the built-in surfaces. How the model gets there, and every choice, is in\n"
        "docs/physics.md.\n\n"
        "| scenario | reference | source | measured | difference |\n| --- | --- | --- | --- | --- |\n";
    for (const Row& r : rows)
        md += "| " + r.scenario + " | " + r.reference + " | " + r.source + " | " + r.measured + " | " + r.difference + " |\n";
    md += "\nNot yet included: split-μ's yaw rate figure (only its direction).\n";
    if (out_path.empty()) {
        std::fputs(md.c_str(), stdout);
        return 0;
    }
    std::FILE* f = std::fopen(out_path.c_str(), "wb");
    if (!f) {
        std::fprintf(stderr, "traction validate: cannot write %s\n", out_path.c_str());
        return 2;
    }
    std::fputs(md.c_str(), f);
    std::fclose(f);
    std::printf("traction validate: %zu scenarios written to %s\n", rows.size(), out_path.c_str());
    return 0;
}

}  // namespace traction::cli

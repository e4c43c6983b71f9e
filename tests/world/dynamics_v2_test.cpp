// Issue 10: tyres that lose grip when they slide, brakes that do not drop out
// when a wheel grips again, rolling resistance outside the friction circle, a
// handbrake that turns the car, and results that do not depend on the tick.
// Each test prints what it measured (the figures in docs/physics.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "drive_helpers.hpp"

using namespace traction;
using namespace traction::test;

namespace {

std::shared_ptr<const VehicleDef> withAbs(const char* name, bool abs) {
    auto def = std::make_shared<VehicleDef>(loadVehicle(name));
    def->assists.abs = abs;
    return def;
}

double stop(const char* surface, std::shared_ptr<const VehicleDef> def, double hz = 60.0,
            double kmh = 100.0) {
    Drive d(uniform(surface), std::move(def), hz);
    d.launchAt(kmh);
    return d.stoppingDistance();
}

double kineticEnergy(const VehicleState& s, double mass) {
    return 0.5 * mass * s.speed_mps * s.speed_mps;
}

}  // namespace

TEST(DynamicsV2, AbsStopsShorterThanLockedWheelsOnWetAsphaltAndSnow) {
    for (const char* s : {"wet_asphalt", "snow", "ice"}) {
        const double locked = stop(s, withAbs("buggy", false));
        const double abs = stop(s, withAbs("buggy", true));
        std::printf("buggy from 100 km/h on %s: locked %.1f m, ABS %.1f m\n", s, locked, abs);
        EXPECT_LT(abs, 0.95 * locked) << s;
    }
}

TEST(DynamicsV2, TheBuggyReproducesItsBrakeData) {
    // Thesis §4.6: 42.06 m from 27.72 m/s, the whole car.
    const double x = stop("asphalt", bundled("buggy"), 60.0, physics::mpsToKmh(27.72));
    std::printf("buggy from 27.72 m/s on asphalt: %.2f m (data 42.06)\n", x);
    EXPECT_NEAR(x, 42.06, 0.01 * 42.06);
}

TEST(DynamicsV2, BrakesDoNotDropOutWhenAWheelRegrips) {
    // The Boxster S without ABS brakes close to its budget: wheels lock and
    // grip again, and the rear brake force must not fall to zero meanwhile.
    auto def = withAbs("boxster_s", false);
    Drive d(uniform("asphalt"), def);
    d.launchAt(100.0);
    DriverInput in;
    in.brake = 1.0;
    d.input(in);
    int dropouts = 0, ticks = 0;
    while (d.s().speed_mps > 1.0 && ticks < 2000) {
        d.world.step();
        ++ticks;
        for (int w : {kRearLeft, kRearRight})
            if (std::fabs(d.s().tyres[w].force_n.x) < 100.0) ++dropouts;
    }
    std::printf("boxster_s without ABS: %d of %d rear wheel-ticks without brake force\n", dropouts, 2 * ticks);
    EXPECT_EQ(dropouts, 0);
}

TEST(DynamicsV2, StoppingDistancesDoNotDependOnTheTickRate) {
    for (const char* v : {"buggy", "buggy_v8", "boxster_s"})
        for (bool abs : {false, true})
            for (const char* s : {"asphalt", "wet_asphalt", "ice"}) {
                const double at60 = stop(s, withAbs(v, abs), 60.0);
                double worst = 0.0;
                for (double hz : {120.0, 240.0, 480.0})
                    worst = std::max(worst, std::fabs(stop(s, withAbs(v, abs), hz) / at60 - 1.0));
                std::printf("%s %s on %s: %.1f m at 60 Hz, at most %.2f %% off at 120-480 Hz\n", v,
                            abs ? "ABS" : "no ABS", s, at60, 100.0 * worst);
                // The Boxster S without ABS on dry asphalt was the one just
                // over 1 % (1.04 %) until its tyres reached its brake data
                // (issue 20): now 0.56 %.
                EXPECT_LT(worst, 0.01) << v << " " << abs << " " << s;
            }
}

TEST(DynamicsV2, ZeroToHundredDoesNotDependOnTheTickRate) {
    for (const char* v : {"buggy", "boxster_s"}) {
        double at60 = 0.0;
        for (double hz : {60.0, 120.0, 240.0, 480.0}) {
            Drive d(uniform("asphalt"), v, hz);
            ASSERT_TRUE(d.reach(100.0, 30.0));
            if (hz == 60.0) at60 = d.time();
            std::printf("%s 0-100 km/h at %.0f Hz: %.3f s\n", v, hz, d.time());
            EXPECT_NEAR(d.time(), at60, 0.01 * at60) << v << " " << hz;
        }
    }
}

TEST(DynamicsV2, TheHandbrakeLocksTheRearWheelsEvenWithAbs) {
    for (const char* v : {"buggy", "boxster_s"}) {
        Drive d(uniform("asphalt"), v);
        d.launchAt(60.0);
        DriverInput in;
        in.handbrake = 1.0;
        d.hold(in, 0.3);
        EXPECT_TRUE(d.s().tyres[kRearLeft].sliding) << v;
        EXPECT_NEAR(d.s().tyres[kRearLeft].spin_rad_s, 0.0, 1e-9) << v;
        EXPECT_FALSE(d.s().tyres[kFrontLeft].sliding) << v;
    }
}

TEST(DynamicsV2, AHandbrakeTurnRotatesTheCar) {
    Drive d(uniform("asphalt"));
    d.launchAt(60.0);
    DriverInput in;
    in.steer = -1.0;
    d.hold(in, 0.3);
    in.handbrake = 1.0;
    double peak = 0.0;
    for (int i = 0; i < 90; ++i) {
        d.input(in);
        d.world.step();
        const Vec2 v = d.s().local_velocity;
        if (d.s().speed_mps > 2.0) peak = std::max(peak, std::fabs(std::atan2(v.y, v.x)));
    }
    std::printf("handbrake turn from 60 km/h: body slip peaks at %.0f deg\n", physics::radToDeg(peak));
    EXPECT_GT(physics::radToDeg(peak), 30.0);
}

TEST(DynamicsV2, MudsResistanceIsNotCappedByTheFrictionCircle) {
    // A deep mud of a level's own (the built-in mud's 0.10 + 0.005·v is
    // under μ·g since issue 20): rolling resistance 0.2 and sinking drag
    // 0.01 per m/s act outside the friction circle.
    SurfaceDef deep = builtinSurface("mud");
    deep.rolling_resistance = 0.2;
    deep.sink_drag_per_mps = 0.01;
    auto ground = std::make_shared<UniformGround>(deep);
    Drive d(ground);
    d.launchAt(100.0);
    const double v0 = d.s().speed_mps;
    d.hold(DriverInput{}, 0.25);
    const double decel = (v0 - d.s().speed_mps) / 0.25;
    std::printf("coasting in deep mud at 100 km/h: %.2f m/s^2\n", decel);
    EXPECT_GT(decel, 4.3);  // (0.2 + 0.01·27.8)·g = 4.7, drag on top; μ·g would be 3.5
    // Full throttle cannot hold the buggy at speed in it.
    Drive spin(ground);
    spin.launchAt(44.0);
    DriverInput full;
    full.throttle = 1.0;
    spin.hold(full, 10.0);
    EXPECT_LT(spin.kmh(), 40.0);
}

TEST(DynamicsV2, KineticEnergyNeverRisesInAFreeSlide) {
    Drive d(uniform("asphalt"));
    d.world.resetVehicle(d.id, Pose{{0.0, 0.0}, 0.0}, Vec2{15.0, 10.0}, 1.0);
    const double m = loadVehicle("buggy").body.mass_kg;
    double last = kineticEnergy(d.s(), m);
    for (int i = 0; i < 300; ++i) {
        d.world.step();
        const double e = kineticEnergy(d.s(), m);
        EXPECT_LE(e, last * (1.0 + 1e-6) + 1e-6) << "tick " << i;
        last = e;
    }
}

// Defect 10: the fixture-less tyres ran on past a chassis stopped by a wall
// and their joints pushed it (+4 % kinetic energy in the tick after a 45°
// hit). The car's energy, moving, turning and its wheels spinning, must fall
// through the hit and after it, but for what its tyres' deflection springs
// give back as they unwind (issue 34: each tyre's patch deflects up to its
// peak force; a car pressed against a wall by its tyres is pushed back a
// little as they relax): never more than each tyre's budget times how far
// its deflection shrank in the tick. In neutral: with the clutch closed the
// engine's flywheel drives the wheels on after the car stops short
// (through the clutch, up to its capacity), which turns the engine's energy
// into the car's, as in a real car.
TEST(DynamicsV2, KineticEnergyNeverRisesInAWallHit) {
    for (const double kmh : {30.0, 60.0, 90.0}) {
        auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
        def->transmission.automatic = false;
        Drive d(uniform("asphalt"), def);
        d.world.addWall({{20.0, -100.0}, {20.0, 100.0}}, false);
        const double v = physics::kmhToMps(kmh);
        const double a = 0.25 * physics::kPi;  // 45° at the wall (north-east, the wall runs north)
        d.world.resetVehicle(d.id, Pose{{0.0, 0.0}, a}, Vec2{v * std::cos(a), v * std::sin(a)});
        DriverInput neutral;
        neutral.shift = -1;  // first to neutral
        d.input(neutral);
        d.world.step();
        ASSERT_EQ(d.s().gear, 0);
        const auto& b = def->body;
        const double m = b.mass_kg, inertia = m * (b.length_m * b.length_m + b.width_m * b.width_m) / 12.0;
        auto energy = [&] {
            const VehicleState& s = d.s();
            double e = 0.5 * m * s.speed_mps * s.speed_mps + 0.5 * inertia * s.yaw_rate * s.yaw_rate;
            for (const TyreState& t : s.tyres) e += 0.5 * def->tyres.inertia_kgm2 * t.spin_rad_s * t.spin_rad_s;
            return e;
        };
        // What the tyres' springs can give back between two ticks, J.
        auto springs = [&] {
            std::array<Vec2, 4> u{};
            for (std::size_t k = 0; k < 4; ++k) u[k] = d.s().tyres[k].deflection_m;
            return u;
        };
        double last = energy(), peak_rise = 0.0, e0 = last;
        auto u_last = springs();
        bool hit = false;
        for (int i = 0; i < 240; ++i) {
            d.world.step();
            for (const ContactEvent& e : d.world.contacts()) hit = hit || e.b.kind == BodyKind::Wall || e.a.kind == BodyKind::Wall;
            const double e = energy();
            const auto u = springs();
            double given_back = 0.0;
            for (std::size_t k = 0; k < 4; ++k)
                given_back += d.s().tyres[k].budget_n * (std::max(0.0, std::fabs(u_last[k].x) - std::fabs(u[k].x)) +
                                                         std::max(0.0, std::fabs(u_last[k].y) - std::fabs(u[k].y)));
            peak_rise = std::max(peak_rise, e - last);
            EXPECT_LE(e, last * (1.0 + 1e-6) + 1e-6 + given_back) << kmh << " km/h, tick " << i;
            last = e, u_last = u;
        }
        EXPECT_TRUE(hit) << kmh << " km/h: the car reaches the wall";
        std::printf("wall hit at 45 deg, %.0f km/h (%.0f J): largest tick-to-tick energy rise %.2f J\n", kmh, e0, peak_rise);
    }
}

// Defect 7: the limiter was bang-bang (1st overshot to 7,269 rpm) and the
// crawl rule dropped to 1st past the over-rev guard after a crash (17,520
// rpm). Full throttle through the gears, then into a wall and on against it,
// at 60 and 240 Hz: never more than 2 % over the redline.
namespace {
void expectRpmWithinTwoPercent(const char* name) {
    {
        for (const double hz : {60.0, 120.0, 240.0, 480.0}) {
            Drive d(uniform("asphalt"), name, hz);
            d.world.addWall({{400.0, -100.0}, {400.0, 100.0}}, false);
            const double redline = d.world.definition(d.id).engine.redline_rpm;
            DriverInput in;
            in.throttle = 1.0;
            double peak = 0.0;
            d.input(in);
            for (long i = 0; i < static_cast<long>(40.0 * hz); ++i) {  // reaches the wall, then pushes
                d.world.step();
                peak = std::max(peak, d.s().engine_rpm);
            }
            // Backing off and on again against the wall, and a handbrake stab.
            for (int k = 0; k < 3; ++k) {
                in.throttle = 0.0;
                in.handbrake = k == 1 ? 1.0 : 0.0;
                d.hold(in, 0.5);
                peak = std::max(peak, d.s().engine_rpm);
                in.throttle = 1.0;
                in.handbrake = 0.0;
                d.input(in);
                for (long i = 0; i < static_cast<long>(2.0 * hz); ++i) {
                    d.world.step();
                    peak = std::max(peak, d.s().engine_rpm);
                }
            }
            EXPECT_LE(peak, 1.01 * redline) << name << " at " << hz << " Hz";  // issue 20: 1 %
            std::printf("%s at %.0f Hz: peak %.0f rpm, redline %.0f\n", name, hz, peak, redline);
        }
    }
}
}  // namespace

TEST(DynamicsV2, RpmNeverPassesTheLimiterByMoreThanTwoPercent) {
    expectRpmWithinTwoPercent("buggy");
    expectRpmWithinTwoPercent("boxster_s");
}

// The buggy_v8 pushing against the wall in 1st used to hold 6,400-6,475 rpm
// at 60 Hz (2.8 % over 6,300): a spinning rear wheel on a car bouncing back
// off the wall at 10^-5 m/s had its forward force capped at the stop force
// every other tick, so it ran on past the limiter (solveTyre: only a wheel
// locked or turning with the ground is capped now).
TEST(DynamicsV2, RpmOfTheV8AgainstAWallWithinTwoPercent) { expectRpmWithinTwoPercent("buggy_v8"); }

// Parked on a slope with the brake or the handbrake, along the car and
// across it, every bundled car: nothing moves.
TEST(DynamicsV2, BrakeOrHandbrakeHoldsEveryCarOnASlope) {
    for (const char* name : {"buggy", "buggy_v8", "boxster_s"}) {
        for (const double grade : {6.0, 15.0}) {
            for (const Vec2 downhill : {Vec2{1.0, 0.0}, Vec2{-1.0, 0.0}, Vec2{0.0, 1.0}}) {
                for (const bool hand : {false, true}) {
                    Drive d(uniform("asphalt", grade, downhill), name);
                    DriverInput in;
                    (hand ? in.handbrake : in.brake) = 1.0;
                    d.hold(in, 10.0);
                    EXPECT_LT(d.s().position.length(), 0.01)
                        << name << ", " << grade << " deg toward (" << downhill.x << ", " << downhill.y << "), "
                        << (hand ? "handbrake" : "brake");
                }
            }
        }
    }
}

namespace {
// The understeer gradient by the constant-steer method (SAE J266): a fixed
// steering angle, the speed held at 6, 8, 10, 12 and 14 m/s on dry asphalt
// (up to about 0.45 g, the linear range), the path's radius R = v/r from the
// yaw rate; K is the slope of δ − L/R against a_y/g, degrees per g.
double understeerGradientDegPerG(std::shared_ptr<const VehicleDef> def) {
    const double L = def->body.wheelbase();
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (const double target : {6.0, 8.0, 10.0, 12.0, 14.0}) {
        Drive d(uniform("asphalt"), def);
        d.launchAt(physics::mpsToKmh(target));
        DriverInput in;
        in.steer = -3.75 / def->steering.max_angle_deg;  // left, 3.75° at the wheels whatever the car's lock
        double delta = 0, r = 0, v = 0;
        int k = 0;
        for (int i = 0; i < 25 * 60; ++i) {
            const double e = target - d.s().local_velocity.x;
            in.throttle = std::clamp(0.3 + 0.5 * e, 0.0, 1.0);
            d.input(in);
            d.world.step();
            if (d.time() > 15.0) {  // steady state
                delta += 0.5 * (d.s().tyres[kFrontLeft].steer_rad + d.s().tyres[kFrontRight].steer_rad);
                r += d.s().yaw_rate;
                v += d.s().speed_mps;
                ++k;
            }
        }
        delta /= k, r /= k, v /= k;
        const double x = v * r / physics::kGravity, y = physics::radToDeg(delta - L * r / v);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}
}  // namespace

// Defect 8: the gradient is measured, and the front/rear balance is a
// parameter. Ming's curve has a cornering stiffness of 2·μ·μ_road/α_max per
// unit load, so per-axle peak slip angles give K ≈ (α_f − α_r)/(2·μ·μ_road).
// The buggy keeps one α_max for both axles (near neutral, as the thesis's
// buggy was: its replays and figures stand); the Boxster S, a road car on
// the Magic Formula tyre, has a stiffer rear (C_α/F_z 0.33 against 0.20 /deg
// at μ_road 1) and understeers mildly, as road cars do (+1 to +4 °/g), near
// the bicycle model of those stiffnesses at its static loads (+1.97 °/g on
// asphalt; measured a little more: the load transfer); a buggy tuned 7°
// front, 3° rear understeers as predicted.
TEST(DynamicsV2, UndersteerGradientIsMeasuredAndFollowsTheAxleBalance) {
    const double buggy = understeerGradientDegPerG(bundled("buggy"));
    const auto box = bundled("boxster_s");
    const double boxster = understeerGradientDegPerG(box);
    EXPECT_NEAR(buggy, 0.0, 0.5);
    ASSERT_EQ(box->tyres.model, TyreModel::MagicFormula);
    const double box_predicted = magicFormulaUndersteerDegPerG(*box, builtinSurface("asphalt").adhesion);
    EXPECT_NEAR(box_predicted, 1.97, 0.01);
    EXPECT_NEAR(boxster, box_predicted, 0.5);
    EXPECT_GT(boxster, 1.0);
    auto tuned = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    tuned->tyres.front_peak_slip_deg = 7.0;
    tuned->tyres.rear_peak_slip_deg = 3.0;
    const double k = understeerGradientDegPerG(tuned);
    const double predicted = (7.0 - 3.0) / (2.0 * 1.2 * 0.85);
    EXPECT_NEAR(k - buggy, predicted, 0.2 * predicted);
    std::printf("understeer gradient: buggy %+.2f, boxster_s %+.2f, buggy with 7/3 deg peak slip %+.2f deg/g "
                "(predicted %+.2f more)\n", buggy, boxster, k, predicted);
}

TEST(DynamicsV2, FrontWheelsSteerWithAckermann) {
    Drive d(uniform("asphalt"));
    DriverInput in;
    in.steer = -1.0;  // full left
    d.hold(in, 1.0);
    const double inner = d.s().tyres[kFrontLeft].steer_rad, outer = d.s().tyres[kFrontRight].steer_rad;
    EXPECT_GT(inner, outer);
    EXPECT_GT(outer, 0.0);
    const double L = 2.857, t = 1.63;
    EXPECT_NEAR(1.0 / std::tan(outer) - 1.0 / std::tan(inner), t / L, 1e-3);
}

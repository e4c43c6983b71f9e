// The buggy in a straight line on uniform ground: acceleration, top speed,
// gears, and stopping distances against what its data and the budget give.
#include <gtest/gtest.h>

#include "drive_helpers.hpp"
#include "traction/physics/braking.hpp"
#include "traction/physics/straight_line.hpp"

using namespace traction;
using namespace traction::test;

namespace {

// Starts at 100 km/h on `surface` (a burnout on ice would take minutes and
// spin the car), brakes fully, returns the distance, m.
double stopFrom100(const char* surface, double tick_hz = 60.0) {
    Drive d(uniform(surface), "buggy", tick_hz);
    d.launchAt(100.0);
    return d.stoppingDistance();
}

// What the data and the traction budget predict from 100 km/h, m: the
// brakes' deceleration where the budget holds it, else (the buggy has no
// ABS) locked wheels at the ground's sliding adhesion.
double predictedStop(const char* surface) {
    const VehicleDef v = loadVehicle("buggy");
    const SurfaceDef s = builtinSurface(surface);
    double a = v.brakes.deceleration();
    if (a > v.tyres.peak_mu * s.adhesion * physics::kGravity) {
        // Locked: the sliding adhesion, plus drag (its mean over a stop is
        // c·v₀²/2m). No rolling resistance: it acts on a rolling wheel's
        // spin, and a locked tyre slides (issue 34).
        const double v0 = physics::kmhToMps(100.0);
        a = v.tyres.peak_mu * s.adhesion * s.slideFraction() * physics::kGravity +
            0.829 * v0 * v0 / (2.0 * v.body.mass_kg);
    }
    return physics::stoppingDistance(physics::kmhToMps(100.0), a);
}

}  // namespace

TEST(StraightLine, ZeroToHundredAndTopSpeedArePlausible) {
    Drive d(uniform("asphalt"));
    ASSERT_TRUE(d.reach(100.0, 30.0));
    const double t100 = d.time();
    // The XC90 3.2 does 0–100 in about 9.5 s; the buggy, with its rotating
    // inertia (a mass factor of 1.2 in 1st), 10 % driveline losses and
    // 0.25 s shifts, about 11.6 s.
    EXPECT_GT(t100, 9.0);
    EXPECT_LT(t100, 13.0);
    DriverInput full;
    full.throttle = 1.0;
    d.hold(full, 100.0);
    // The automatic keeps the gear that pulls hardest: 4th, against drag
    // and rolling resistance (192.6 km/h without driveline losses).
    EXPECT_GT(d.kmh(), 175.0);
    EXPECT_LT(d.kmh(), 193.0);
    EXPECT_EQ(d.s().gear, 4);
}

TEST(StraightLine, ShiftsUpThroughTheGearsKeepingSpeed) {
    Drive d(uniform("asphalt"));
    DriverInput full;
    full.throttle = 1.0;
    d.input(full);
    int gear = d.s().gear, highest = gear;
    for (int i = 0; i < 60 * 40; ++i) {
        const double before = d.s().speed_mps;
        d.world.step();
        if (d.s().gear != gear) {
            EXPECT_EQ(d.s().gear, gear + 1) << "skipped a gear at " << d.time() << " s";
            EXPECT_NEAR(d.s().speed_mps, before, 0.3);  // a shift keeps the speed
            EXPECT_LT(d.s().engine_rpm, 6000.0);        // and drops the rpm
            gear = d.s().gear;
        }
        highest = std::max(highest, gear);
        // It shifts where the soft limiter's cut makes the next gear pull
        // harder: inside the band, never past its middle (issue 20).
        EXPECT_LE(d.s().engine_rpm, 6500.0 * 1.005 + 1e-9);
    }
    EXPECT_GE(highest, 4);  // 4th by 40 s; 5th comes at 182 km/h
}

TEST(StraightLine, StopsFrom100InAboutItsBrakeDistance) {
    // Brake data: 42.06 m from 27.72 m/s, so 42.2 m from 100 km/h; drag,
    // rolling resistance and engine braking shorten it a little.
    const double d = stopFrom100("asphalt");
    EXPECT_NEAR(d, predictedStop("asphalt"), 0.08 * predictedStop("asphalt"));
}

TEST(StraightLine, StoppingDistancesGrowAsAdhesionFalls) {
    const double dry = stopFrom100("asphalt");
    double previous = dry;
    for (const char* s : {"wet_asphalt", "snow", "ice"}) {
        const double d = stopFrom100(s);
        EXPECT_GT(d, previous) << s;
        // The ratio to dry asphalt matches the budget's within 8 %.
        const double ratio = d / dry, predicted = predictedStop(s) / predictedStop("asphalt");
        EXPECT_NEAR(ratio, predicted, 0.08 * predicted) << s;
        previous = d;
    }
}

TEST(StraightLine, StoppingDistanceHardlyDependsOnTheTick) {
    const double at60 = stopFrom100("asphalt", 60.0);
    const double at240 = stopFrom100("asphalt", 240.0);
    EXPECT_NEAR(at240, at60, 0.03 * at60);
    const double ice60 = stopFrom100("ice", 60.0);
    const double ice240 = stopFrom100("ice", 240.0);
    EXPECT_NEAR(ice240, ice60, 0.03 * ice60);
}

TEST(StraightLine, EngineUpgradeAcceleratesHarder) {
    Drive stock(uniform("asphalt"), "buggy");
    Drive v8(uniform("asphalt"), "buggy_v8");
    ASSERT_TRUE(stock.reach(100.0, 30.0));
    ASSERT_TRUE(v8.reach(100.0, 30.0));
    EXPECT_LT(v8.time(), stock.time() - 0.5);
}

TEST(StraightLine, ReverseWithTheSelector) {
    Drive d(uniform("asphalt"));
    DriverInput in;
    in.reverse = true;
    in.throttle = 0.5;
    d.hold(in, 3.0);
    EXPECT_EQ(d.s().gear, -1);
    EXPECT_LT(d.s().local_velocity.x, -1.0);
    // Back to drive only once (nearly) stopped.
    in.reverse = false;
    in.throttle = 0.0;
    in.brake = 1.0;
    d.hold(in, 3.0);
    EXPECT_EQ(d.s().gear, 1);
}

TEST(StraightLine, ManualGearboxShiftsOnRequest) {
    auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    def->transmission.automatic = false;
    Drive d(uniform("asphalt"), def);
    DriverInput in;
    in.throttle = 1.0;
    d.hold(in, 5.0);
    EXPECT_EQ(d.s().gear, 1);  // no automatic upshift: on the limiter
    EXPECT_GT(d.s().engine_rpm, 6000.0);
    in.shift = +1;
    d.hold(in, 1.0 / 60.0);
    in.shift = 0;
    d.hold(in, 0.5);
    EXPECT_EQ(d.s().gear, 2);
}

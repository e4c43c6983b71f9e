// Launches, burnouts, and the assists beyond the thesis (ABS, traction control).
#include <gtest/gtest.h>

#include "drive_helpers.hpp"

using namespace traction;
using namespace traction::test;

namespace {
std::shared_ptr<const VehicleDef> buggyWith(bool abs, bool tc) {
    auto def = std::make_shared<VehicleDef>(loadVehicle("buggy"));
    def->assists.abs = abs;
    def->assists.traction_control = tc;
    return def;
}
}  // namespace

TEST(Assists, BuggyHasNone) {
    const VehicleDef v = loadVehicle("buggy");
    EXPECT_FALSE(v.assists.abs);
    EXPECT_FALSE(v.assists.traction_control);
}

TEST(Assists, FullThrottleOnIceIsABurnoutWithoutTractionControl) {
    Drive d(uniform("ice"), buggyWith(false, false));
    DriverInput in;
    in.throttle = 1.0;
    d.hold(in, 2.0);
    const TyreState& rl = d.s().tyres[kRearLeft];
    EXPECT_TRUE(rl.sliding);
    EXPECT_GT(rl.spin_rad_s * 0.38, d.s().speed_mps + 5.0);  // wheels far faster than the car
    EXPECT_GT(rl.slip_ratio, 1.0);
    EXPECT_GT(d.s().engine_rpm, 5000.0);
    // The automatic does not shift up into a gear the road speed would lug
    // (issue 20: it shifts on the engine's speed, but not through the box
    // on spinning wheels).
    EXPECT_EQ(d.s().gear, 1);
    // The undriven front wheels just roll.
    EXPECT_FALSE(d.s().tyres[kFrontLeft].sliding);
}

TEST(Assists, TractionControlKeepsTheWheelsFromSpinningOnIce) {
    Drive d(uniform("ice"), buggyWith(false, true));
    DriverInput in;
    in.throttle = 1.0;
    double worst = 0.0;
    for (int i = 0; i < 120; ++i) {
        d.input(in);
        d.world.step();
        worst = std::max(worst, d.s().tyres[kRearLeft].spin_rad_s * 0.38 - d.s().speed_mps);
    }
    EXPECT_LT(worst, 0.5);
    EXPECT_FALSE(d.s().tyres[kRearLeft].sliding);
    EXPECT_GT(d.s().speed_mps, 0.5);  // and it still pulls away
}

TEST(Assists, AbsKeepsSteeringWhenBrakingOnIce) {
    double turned[2];
    for (int abs = 0; abs < 2; ++abs) {
        Drive d(uniform("ice"), buggyWith(abs == 1, false));
        d.launchAt(50.0);
        const double h0 = d.s().heading_rad;
        DriverInput in;
        in.brake = 1.0;
        in.steer = -1.0;
        d.hold(in, 3.0);
        turned[abs] = physics::radToDeg(d.s().heading_rad - h0);
        if (abs == 0) {
            EXPECT_TRUE(d.s().tyres[kFrontLeft].sliding);  // locked
        }
    }
    EXPECT_LT(std::fabs(turned[0]), 2.0);  // locked wheels: no steering
    EXPECT_GT(turned[1], 4.0);             // ABS: the car turns left
}

TEST(Assists, LaunchFromStandstillOnAsphaltGrips) {
    Drive d(uniform("asphalt"));
    DriverInput in;
    in.throttle = 1.0;
    d.hold(in, 1.0);
    EXPECT_GT(d.s().speed_mps, 3.0);
    EXPECT_LT(d.s().tyres[kRearLeft].spin_rad_s * 0.38 - d.s().speed_mps, 1.0);
}

TEST(Assists, TractionControlWithThrottleAndBrakeHoldsTheCar) {
    // Throttle and brake together from rest: the brakes must hold against
    // the drive the traction control lets through, not push the car back.
    for (const char* surface : {"ice", "asphalt"}) {
        Drive d(uniform(surface), buggyWith(true, true));
        DriverInput in;
        in.throttle = 1.0;
        in.brake = 1.0;
        d.hold(in, 9.0);
        EXPECT_LT(d.s().position.length(), 0.05) << surface;
    }
}

class TickRate : public ::testing::TestWithParam<double> {};

TEST_P(TickRate, WheelsSpinAndLockAtAnyTickRate) {
    const double hz = GetParam();
    {
        Drive d(uniform("ice"), buggyWith(false, false), hz);
        DriverInput in;
        in.throttle = 1.0;
        d.hold(in, 1.5);
        EXPECT_TRUE(d.s().tyres[kRearLeft].sliding) << hz;  // burnout
    }
    {
        Drive d(uniform("ice"), buggyWith(false, false), hz);
        d.world.resetVehicle(d.id, Pose{{0.0, 0.0}, 0.0});
        ASSERT_TRUE(d.reach(30.0, 100.0));
        DriverInput in;
        in.brake = 1.0;
        in.steer = -1.0;
        d.hold(in, 1.0);
        const TyreState& fl = d.s().tyres[kFrontLeft];
        EXPECT_TRUE(fl.sliding) << hz;        // locked …
        EXPECT_GE(fl.spin_rad_s, 0.0) << hz;  // … but never turning backwards
        EXPECT_LT(std::fabs(d.s().yaw_rate), 0.02) << hz;  // so the steering does nothing
    }
}

INSTANTIATE_TEST_SUITE_P(Hz, TickRate, ::testing::Values(60.0, 240.0, 2000.0));

#include "traction/physics/drivetrain.hpp"

#include <gtest/gtest.h>

#include "traction/physics/gearbox.hpp"

using namespace traction::physics;

namespace {
const std::vector<TorquePoint> kCurve = {{1650, 220}, {3200, 268}, {6500, 215}};
const std::vector<double> kGears = {4.15, 2.37, 1.56, 1.16, 0.86, 0.67};

DrivetrainParams buggy() {
    DrivetrainParams p;
    p.torque_curve = &kCurve;
    p.gears = &kGears;
    return p;
}

// Wheel spin at which the engine turns at `rpm` in `gear`.
double spinAt(const DrivetrainParams& p, int gear, double rpm) {
    return wheelSpeedFromRpm(rpm, overallRatio(p, gear), 1.0);
}
}  // namespace

TEST(Drivetrain, LaunchSlipsTheClutchAndPassesTorque) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    DrivetrainInput in;
    in.throttle = 1.0;
    const DrivetrainOutput o = stepDrivetrain(p, s, in);
    EXPECT_TRUE(s.clutch_slipping);
    EXPECT_DOUBLE_EQ(s.rpm, 2000.0);  // the launch speed
    EXPECT_NEAR(o.wheel_torque_nm, torqueAt(kCurve, 2000.0) * 4.15 * 4.06, 1e-9);
    EXPECT_EQ(o.reflected_inertia_kgm2, 0.0);
    // Throttle closed at standstill: clutch open, no creep.
    in.throttle = 0.0;
    EXPECT_EQ(stepDrivetrain(p, s, in).wheel_torque_nm, 0.0);
}

TEST(Drivetrain, ClosedClutchTiesRpmToTheWheels) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    DrivetrainInput in;
    in.throttle = 0.5;
    in.driven_spin_rad_s = spinAt(p, 1, 3200.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    const DrivetrainOutput o = stepDrivetrain(p, s, in);
    EXPECT_FALSE(s.clutch_slipping);
    EXPECT_NEAR(s.rpm, 3200.0, 1e-9);
    EXPECT_NEAR(o.wheel_torque_nm, 134.0 * 4.15 * 4.06, 1e-9);
    EXPECT_NEAR(o.reflected_inertia_kgm2, 0.2 * (4.15 * 4.06) * (4.15 * 4.06), 1e-9);
    // Off throttle the engine brakes.
    in.throttle = 0.0;
    EXPECT_LT(stepDrivetrain(p, s, in).wheel_torque_nm, 0.0);
}

TEST(Drivetrain, ShiftsUpAboveTheThresholdKeepingSpeed) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.driven_spin_rad_s = spinAt(p, 1, 6100.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 2);
    EXPECT_NEAR(s.rpm, rpmAfterShift(6100.0, 4.15, 2.37), 1e-6);  // same wheels, new ratio
    // Locked out for a moment: no second shift straight away.
    in.driven_spin_rad_s = spinAt(p, 2, 6100.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 2);
}

TEST(Drivetrain, ShiftsOnRoadSpeedNotOnWheelSpin) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.driven_spin_rad_s = spinAt(p, 1, 6400.0);  // spinning on ice
    in.forward_speed_mps = 1.0;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 1);
    EXPECT_NEAR(s.rpm, 6400.0, 1e-6);
    // At the redline the limiter cuts the torque.
    in.driven_spin_rad_s = spinAt(p, 1, 6600.0);
    EXPECT_EQ(stepDrivetrain(p, s, in).wheel_torque_nm, 0.0);
}

TEST(Drivetrain, ShiftsDownBelowTheThresholdButNeverIntoOverRev) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    s.gear = 4;
    DrivetrainInput in;
    in.driven_spin_rad_s = spinAt(p, 4, 1600.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 3);
}

TEST(Drivetrain, SelectorEngagesReverseOnlyNearStandstill) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    DrivetrainInput in;
    in.reverse = true;
    in.forward_speed_mps = 5.0;
    in.driven_spin_rad_s = 5.0 / p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 1);
    in.forward_speed_mps = 0.2;
    in.driven_spin_rad_s = 0.2 / p.wheel_radius_m;
    in.throttle = 1.0;
    const DrivetrainOutput o = stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, -1);
    EXPECT_LT(o.wheel_torque_nm, 0.0);  // drives backwards
}

TEST(Drivetrain, ManualShiftsOnlyOnRequest) {
    DrivetrainParams p = buggy();
    p.automatic = false;
    DrivetrainState s;
    DrivetrainInput in;
    in.driven_spin_rad_s = spinAt(p, 1, 6400.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 1);
    in.shift_request = +1;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 2);
    EXPECT_EQ(s.shifts, 1);
    // A request during the lockout waits for it to end instead of vanishing.
    stepDrivetrain(p, s, in);  // +1 again, 1/60 s after the last shift
    EXPECT_EQ(s.gear, 2);
    in.shift_request = 0;
    for (int i = 0; i < 30; ++i) stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 3);
    EXPECT_EQ(s.shifts, 2);
}

#include "traction/physics/drivetrain.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
    // Past shift_up_rpm, first still pulls harder than second would: it stays.
    in.driven_spin_rad_s = spinAt(p, 1, 6100.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 1);
    // Into the limiter's band it shifts: there the cut makes 2nd pull harder.
    in.driven_spin_rad_s = spinAt(p, 1, 6530.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 2);
    EXPECT_NEAR(s.rpm, rpmAfterShift(6530.0, 4.15, 2.37), 1e-6);  // same wheels, new ratio
    // Locked out for a moment: no second shift straight away.
    in.driven_spin_rad_s = spinAt(p, 2, 6100.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 2);
}

TEST(Drivetrain, ShiftsOnEngineSpeedAndNeverStaysOnTheLimiter) {
    // Issue 20: the automatic shifts on the engine's speed (the driven
    // wheels', or the road's when faster). Spinning in 1st at 6400 rpm it
    // stays (2nd pulls less at that speed); past the redline it shifts up,
    // and 2nd drives.
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.driven_spin_rad_s = spinAt(p, 1, 6400.0);  // spinning on ice
    in.forward_speed_mps = 1.0;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 1);
    EXPECT_NEAR(s.rpm, 6400.0, 1e-6);
    // Past the redline at 1 m/s it stays too: 2nd would lug at that road
    // speed (no burnout up through the box).
    in.driven_spin_rad_s = spinAt(p, 1, 6600.0);
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 1);
    // In a corner in 2nd: the road says 5500 rpm, the spinning inner wheel
    // takes the engine to its limit; it shifts up, and 3rd drives.
    DrivetrainState corner;
    corner.gear = 2;
    in.forward_speed_mps = spinAt(p, 2, 5500.0) * p.wheel_radius_m;
    in.driven_spin_rad_s = spinAt(p, 2, 6560.0);
    const DrivetrainOutput o = stepDrivetrain(p, corner, in);
    EXPECT_EQ(corner.gear, 3);
    EXPECT_GT(o.wheel_torque_nm, 0.0);
    EXPECT_FALSE(corner.limited);
    // Locked wheels at speed (braking) do not shift it down through the box.
    DrivetrainState locked;
    locked.gear = 4;
    DrivetrainInput brake;
    brake.brake = 1.0;
    brake.forward_speed_mps = 25.0;
    brake.driven_spin_rad_s = 0.0;
    stepDrivetrain(p, locked, brake);
    EXPECT_EQ(locked.gear, 4);
}

TEST(Drivetrain, SaysTheSpinWhereTheLimiterEnds) {
    // The drive may not spin the wheels past the end of the limiter's band
    // within a tick (issue 20): the spin where 1st turns the engine at
    // 1.005 × 6500 rpm (halfway into the band), and none while the clutch slips.
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    s.gear = 1;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.driven_spin_rad_s = spinAt(p, 1, 5000.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    EXPECT_NEAR(stepDrivetrain(p, s, in).limit_spin_rad_s, spinAt(p, 1, 6500.0 * 1.005), 1e-9);
    DrivetrainState launch;
    in.driven_spin_rad_s = 0.0;
    in.forward_speed_mps = 0.0;
    EXPECT_TRUE(std::isinf(stepDrivetrain(p, launch, in).limit_spin_rad_s));
}

TEST(Drivetrain, PartThrottleShiftsUpEarlierWithoutHunting) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    s.gear = 2;
    DrivetrainInput in;
    in.throttle = 0.3;
    in.driven_spin_rad_s = spinAt(p, 2, 3500.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 3);  // up at 1650 + 0.3·(6000 − 1650) = 2955 rpm
    // 3rd turns it at 3500·1.56/2.37 = 2304 rpm: above 1650, no shift back.
    s.lockout_s = 0.0;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 3);
}

TEST(Drivetrain, ReverseHasItsOwnRevLimit) {
    DrivetrainParams p = buggy();
    p.reverse_limit_share = 0.5;
    EXPECT_DOUBLE_EQ(revLimit(p, -1), 3250.0);
    EXPECT_DOUBLE_EQ(revLimit(p, 1), 6500.0);
    DrivetrainState s;
    s.gear = -1;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.reverse = true;
    in.driven_spin_rad_s = spinAt(p, -1, 3300.0);  // negative: backwards
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    EXPECT_GE(stepDrivetrain(p, s, in).wheel_torque_nm, 0.0);  // past it no drive backwards, only engine braking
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

// ---- issue 10 ----------------------------------------------------------------

TEST(DrivetrainV2, TheLimiterIsSoft) {
    EXPECT_EQ(limiterFactor(6400.0, 6500.0), 1.0);
    EXPECT_EQ(limiterFactor(6500.0, 6500.0), 1.0);
    EXPECT_NEAR(limiterFactor(6500.0 * (1.0 + 0.5 * kLimiterBand), 6500.0), 0.5, 1e-12);
    EXPECT_EQ(limiterFactor(6500.0 * (1.0 + kLimiterBand), 6500.0), 0.0);
}

TEST(DrivetrainV2, TheAutomaticKeepsTheGearThatPullsHarder) {
    const DrivetrainParams p = buggy();
    // 192 km/h: 4th (6,320 rpm) pulls harder than 5th (4,690 rpm).
    const double v = 192.0 / 3.6;
    EXPECT_GT(gearPull(p, 4, v), gearPull(p, 5, v));
    DrivetrainState s;
    s.gear = 4;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.forward_speed_mps = v;
    in.driven_spin_rad_s = v / p.wheel_radius_m;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 4);  // the thesis's 6000 rpm rule would have shifted
}

TEST(DrivetrainV2, CrawlingWithSpinningWheelsDoesNotDropIntoOverRev) {
    // After a crash: the car nearly stopped, the driven wheels still spinning
    // as fast as 4th at 5000 rpm. First would turn the engine at 17,900 rpm.
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    s.gear = 4;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.forward_speed_mps = 0.5;
    in.driven_spin_rad_s = spinAt(p, 4, 5000.0);
    for (int i = 0; i < 60; ++i) {
        stepDrivetrain(p, s, in);
        EXPECT_LE(s.rpm, p.redline_rpm * 1.02);
    }
    EXPECT_GE(s.gear, 3);
}

TEST(DrivetrainV2, ManualHasNeutralBetweenReverseAndFirst) {
    DrivetrainParams p = buggy();
    p.automatic = false;
    p.shift_lockout_s = 0.0;
    DrivetrainState s;
    DrivetrainInput in;
    in.shift_request = -1;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, 0);
    in.throttle = 1.0;
    in.shift_request = 0;
    const DrivetrainOutput o = stepDrivetrain(p, s, in);
    EXPECT_EQ(o.wheel_torque_nm, 0.0);
    EXPECT_GT(s.rpm, p.idle_rpm);  // revs freely…
    for (int i = 0; i < 600; ++i) stepDrivetrain(p, s, in);
    EXPECT_LE(s.rpm, p.redline_rpm);  // …up to the limiter
    in.shift_request = -1;
    stepDrivetrain(p, s, in);
    EXPECT_EQ(s.gear, -1);
}

TEST(DrivetrainV2, ASlippingClutchSaysWhereItCloses) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    DrivetrainInput in;
    in.throttle = 1.0;
    const DrivetrainOutput o = stepDrivetrain(p, s, in);
    EXPECT_NEAR(o.clutch_spin_rad_s, spinAt(p, 1, 2000.0), 1e-9);
    EXPECT_NEAR(o.coupled_inertia_kgm2, 0.2 * std::pow(4.15 * 4.06, 2), 1e-9);
}

TEST(DrivetrainV2, EfficiencyAndShiftTime) {
    DrivetrainParams p = buggy();
    p.efficiency = 0.9;
    p.shift_time_s = 0.25;
    DrivetrainState s;
    DrivetrainInput in;
    in.throttle = 1.0;
    in.driven_spin_rad_s = spinAt(p, 2, 3200.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    s.gear = 2;
    EXPECT_NEAR(stepDrivetrain(p, s, in).wheel_torque_nm, 268.0 * 0.9 * 2.37 * 4.06, 1e-9);
    // A manual's shift interrupts the drive for shift_time_s; an
    // automatic's converter carries it through (issue 20).
    in.driven_spin_rad_s = spinAt(p, 2, 6530.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    int without = 0;
    for (int i = 0; i < 60; ++i) without += stepDrivetrain(p, s, in).wheel_torque_nm == 0.0 ? 1 : 0;
    EXPECT_EQ(s.gear, 3);
    EXPECT_EQ(without, 0);
    p.automatic = false;
    DrivetrainState m;
    m.gear = 2;
    in.shift_request = 1;
    without = 0;
    for (int i = 0; i < 60; ++i) {
        without += stepDrivetrain(p, m, in).wheel_torque_nm == 0.0 ? 1 : 0;
        in.shift_request = 0;
    }
    EXPECT_EQ(m.gear, 3);
    EXPECT_NEAR(without, 15, 1);
}

TEST(DrivetrainV2, BrakingDeclutches) {
    const DrivetrainParams p = buggy();
    DrivetrainState s;
    s.gear = 3;
    DrivetrainInput in;
    in.brake = 1.0;
    in.driven_spin_rad_s = spinAt(p, 3, 3000.0);
    in.forward_speed_mps = in.driven_spin_rad_s * p.wheel_radius_m;
    const DrivetrainOutput o = stepDrivetrain(p, s, in);
    EXPECT_EQ(o.wheel_torque_nm, 0.0);  // no engine braking on top of the brakes
    EXPECT_EQ(o.reflected_inertia_kgm2, 0.0);
}

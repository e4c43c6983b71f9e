#include "traction/physics/tyre_force.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/tyre_curve.hpp"

using namespace traction::physics;

namespace {
// A buggy rear tyre on dry asphalt carrying 5000 N, at 60 Hz.
TyreInput rolling(double v_long, double v_lat) {
    TyreInput t;
    t.v_long_mps = v_long;
    t.v_lat_mps = v_lat;
    t.load_n = 5000.0;
    t.mass_share_kg = 5000.0 / kGravity;
    t.stick_n = {-t.mass_share_kg * v_long / t.dt_s, -t.mass_share_kg * v_lat / t.dt_s};
    t.spin_rad_s = v_long / t.radius_m;
    return t;
}
}  // namespace

TEST(TyreForce, CorneringFollowsTheCurveAtSpeed) {
    const double a = degToRad(3.0);
    const TyreInput t = rolling(20.0, 20.0 * std::tan(a));
    const TyreOutput o = solveTyre(t);
    EXPECT_NEAR(o.slip_angle_rad, a, 1e-9);
    EXPECT_NEAR(o.force_n.y, corneringForce(a, 1.2, t.peak_slip_rad, 0.85, 5000.0), 1e-6);
    EXPECT_LT(o.force_n.y, 0.0);  // against the leftward slide
    EXPECT_FALSE(o.saturated);
    EXPECT_NEAR(o.budget_n, 1.2 * 0.85 * 5000.0, 1e-9);  // decision 2: the peak, not μ(α)
}

TEST(TyreForce, StraightRollingHasBudgetAndNoLateralForce) {
    TyreInput t = rolling(20.0, 0.0);
    t.drive_force_n = 2000.0;
    const TyreOutput o = solveTyre(t);
    EXPECT_EQ(o.force_n.y, 0.0);
    EXPECT_NEAR(o.force_n.x, 2000.0, 1e-9);  // within budget: untouched
    EXPECT_GT(o.budget_n, 5000.0);           // μ(0) = 0 does not zero the budget
}

TEST(TyreForce, NeverOvershootsAtLowSpeed) {
    // 2 cm/s sideways: the curve at 90° slip would push far harder than the
    // force that stops the patch this tick; the tyre applies only the latter.
    const TyreInput t = rolling(0.0, 0.02);
    const TyreOutput o = solveTyre(t);
    EXPECT_NEAR(o.force_n.y, t.stick_n.y, 1e-9);
    EXPECT_LT(std::fabs(o.force_n.y * t.dt_s / t.mass_share_kg), 0.02 + 1e-12);
    // At rest nothing at all.
    const TyreOutput rest = solveTyre(rolling(0.0, 0.0));
    EXPECT_EQ(rest.force_n.x, 0.0);
    EXPECT_EQ(rest.force_n.y, 0.0);
}

TEST(TyreForce, DriveBeyondTheBudgetSpinsTheWheel) {
    TyreInput t = rolling(2.0, 0.0);
    t.mu_road = 0.1;  // ice: budget 600 N
    t.drive_force_n = 3000.0;
    const TyreOutput o = solveTyre(t);
    EXPECT_TRUE(o.saturated);
    EXPECT_NEAR(o.force_n.x, 600.0, 1e-9);
    EXPECT_GT(o.spin_rad_s, 2.0 / t.radius_m);  // spun up by the excess
    EXPECT_GT(o.slip_ratio, 0.0);
}

TEST(TyreForce, TractionControlStaysInsideTheBudget) {
    TyreInput t = rolling(2.0, 0.0);
    t.mu_road = 0.1;
    t.drive_force_n = 3000.0;
    t.traction_control = true;
    const TyreOutput o = solveTyre(t);
    EXPECT_FALSE(o.saturated);
    EXPECT_FALSE(o.sliding);
    EXPECT_LT(o.force_n.x, 600.0);
    EXPECT_NEAR(o.drive_used_n, o.force_n.x, 1e-9);
}

TEST(TyreForce, LockedWheelSlidesAgainstItsVelocity) {
    TyreInput t = rolling(15.0, 1.0);
    t.spin_rad_s = 0.0;  // locked
    t.sliding = true;
    t.brake_capacity_n = 9000.0;
    const TyreOutput o = solveTyre(t);
    EXPECT_TRUE(o.sliding);
    EXPECT_EQ(o.spin_rad_s, 0.0);  // the brake holds it
    EXPECT_NEAR(o.force_n.length(), o.budget_n, 1e-6);
    // The force points against the patch's velocity (15, 1): no steering.
    EXPECT_NEAR(o.force_n.y / o.force_n.x, 1.0 / 15.0, 1e-9);
}

TEST(TyreForce, AbsReleasesTheBrakeInsideTheCircle) {
    TyreInput t = rolling(15.0, 15.0 * std::tan(degToRad(2.0)));
    t.mu_road = 0.1;
    t.resistive_n = -9000.0;  // far past the 600 N budget
    t.brake_capacity_n = 9000.0;
    const TyreOutput plain = solveTyre(t);
    EXPECT_TRUE(plain.saturated);
    EXPECT_TRUE(plain.sliding);  // about to lock
    t.abs = true;
    const TyreOutput abs = solveTyre(t);
    EXPECT_FALSE(abs.sliding);
    EXPECT_LE(abs.force_n.length(), abs.budget_n + 1e-9);
    EXPECT_LT(abs.force_n.y, 0.0);  // keeps its cornering force
}

TEST(TyreForce, ShareResistanceHoldsWithTheBrakedWheels) {
    // A parked car on a slope, handbrake on the rear: the front wheels'
    // share of the hold moves to the rear wheels.
    const double hold[4] = {-500.0, -500.0, -480.0, -480.0};
    const double capacity[4] = {15.0, 15.0, 4000.0, 4000.0};
    double out[4];
    shareResistance(hold, capacity, out, 4);
    EXPECT_NEAR(out[0] + out[1] + out[2] + out[3], -1960.0, 1e-9);
    EXPECT_NEAR(out[0], -15.0, 1e-9);
    EXPECT_LT(out[2], -480.0);
    // More than the capacity: everything at its limit.
    const double big[4] = {-9000.0, -9000.0, -9000.0, -9000.0};
    shareResistance(big, capacity, out, 4);
    EXPECT_NEAR(out[2], -4000.0, 1e-9);
    EXPECT_NEAR(out[0], -15.0, 1e-9);
}

TEST(TyreForce, ResistiveCapacityAddsBrakesRollingAndSinking) {
    EXPECT_NEAR(resistiveCapacity(100.0, 0.015, 0.0, 5000.0, 10.0), 175.0, 1e-9);
    EXPECT_NEAR(resistiveCapacity(0.0, 0.2, 0.01, 5000.0, 10.0), 1000.0 + 500.0, 1e-9);
}

TEST(TyreForce, ASpinningWheelPushesEvenWithThePatchAtRest) {
    TyreInput t = rolling(0.0, 0.0);
    t.spin_rad_s = 30.0;
    t.sliding = true;
    const TyreOutput o = solveTyre(t);
    EXPECT_NEAR(o.force_n.x, o.budget_n, 1e-9);  // full traction forward, not capped to 0
}

TEST(TyreForce, BrakesNeverTurnAWheelBackwards) {
    TyreInput t = rolling(3.0, 0.0);
    t.mu_road = 0.1;
    t.resistive_n = -9000.0;
    t.brake_capacity_n = 9000.0;
    const TyreOutput o = solveTyre(t);
    EXPECT_TRUE(o.sliding);
    EXPECT_EQ(o.spin_rad_s, 0.0);  // locked, not reversed
}

TEST(TyreForce, SlipBuildsUpOverSaturatedTicks) {
    // Slightly past the budget at 2 kHz: one tick is not enough to lock, a
    // run of them is — the same time as at 60 Hz.
    TyreInput t = rolling(10.0, 0.0);
    t.mu_road = 0.1;
    t.dt_s = 1.0 / 2000.0;
    t.stick_n = {-t.mass_share_kg * 10.0 / t.dt_s, 0.0};
    t.resistive_n = -1200.0;  // budget 600 N
    t.brake_capacity_n = 1200.0;
    int ticks = 0;
    TyreOutput o;
    do {
        o = solveTyre(t);
        t.rolling_slip_mps = o.rolling_slip_mps;
        t.sliding = o.sliding;
        t.spin_rad_s = o.spin_rad_s;
        ++ticks;
    } while (!o.sliding && ticks < 1000);
    EXPECT_TRUE(o.sliding);
    EXPECT_GT(ticks, 1);
    EXPECT_LT(ticks, 200);
}

// ---- issue 10: slip curves that fall past the peak, regrip, rolling resistance

TEST(SlipCurveV2, RisesToThePeakThenFallsToTheSlidingValue) {
    const double r = 0.75 / 0.85;
    for (double s : {0.0, 0.3, 0.7, 1.0}) EXPECT_NEAR(slipCurveShape(s, r), 2 * s / (1 + s * s), 1e-15);
    EXPECT_DOUBLE_EQ(slipCurveShape(1.0, r), 1.0);
    EXPECT_LT(slipCurveShape(2.0, r), 1.0);
    EXPECT_GT(slipCurveShape(2.0, r), slipCurveShape(5.0, r));
    EXPECT_NEAR(slipCurveShape(10.0, r), r, 0.04 * (1 - r));  // a locked wheel, κ_max 0.1
    EXPECT_NEAR(slipCurveShape(1e6, r), r, 1e-9);
    EXPECT_DOUBLE_EQ(slipCurveShape(-3.0, r), -slipCurveShape(3.0, r));
    // Up to α_max the lateral curve is the thesis's.
    const double amax = degToRad(5.0);
    EXPECT_NEAR(lateralCurve(degToRad(3.0), 1.2, amax, r), tyreCurve(degToRad(3.0), 1.2, amax), 1e-12);
    // Past it, it does not fall to Ming's 0 but to the sliding value.
    EXPECT_GT(lateralCurve(degToRad(60.0), 1.2, amax, r), 0.85 * 1.2 * r);
    EXPECT_NEAR(longitudinalCurve(-1.0, 1.2, 0.1, r), -1.2 * r, 0.04 * 1.2);
}

TEST(SlipCurveV2, LoadSensitivity) {
    EXPECT_DOUBLE_EQ(loadSensitiveMu(1.2, 5000, 5000, 0.1), 1.2);
    EXPECT_NEAR(loadSensitiveMu(1.2, 10000, 5000, 0.1), 1.2 * 0.9, 1e-12);
    EXPECT_NEAR(loadSensitiveMu(1.2, 2500, 5000, 0.1), 1.2 * 1.05, 1e-12);
    EXPECT_DOUBLE_EQ(loadSensitiveMu(1.2, 10000, 5000, 0.0), 1.2);
    // Force still rises with load, only less than in proportion.
    EXPECT_GT(loadSensitiveMu(1.2, 10000, 5000, 0.1) * 10000, loadSensitiveMu(1.2, 5000, 5000, 0.1) * 5000);
}

TEST(TyreForceV2, ALockedWheelGetsTheSlidingValueNotThePeak) {
    TyreInput t = rolling(20.0, 0.0);
    t.slide_fraction = 0.75 / 0.85;
    t.sliding = true;
    t.spin_rad_s = 0.0;  // locked
    t.brake_capacity_n = 1e5;
    const TyreOutput o = solveTyre(t);
    const double peak = 1.2 * 0.85 * 5000.0;
    EXPECT_LT(-o.force_n.x, 0.92 * peak);  // was the whole peak before
    EXPECT_GT(-o.force_n.x, 0.85 * peak);
    EXPECT_TRUE(o.sliding);
    EXPECT_EQ(o.spin_rad_s, 0.0);
}

TEST(TyreForceV2, AWheelSpinningAgainstTheMotionDrivesUncapped) {
    // A car against a wall bounces back at 10^-5 m/s while a driven wheel
    // spins forward at 40 rad/s: its forward force is traction, not a force
    // resisting the patch's motion, and must not be capped at the (tiny) stop force.
    TyreInput t = rolling(-1e-5, 0.0);
    t.stick_n = {1e-3, 0.0};
    t.sliding = true;
    t.spin_rad_s = 40.0;
    const TyreOutput o = solveTyre(t);
    EXPECT_GT(o.force_n.x, 0.5 * 1.2 * 0.85 * 5000.0);
    // A locked wheel on the same car is still capped: it must not push it.
    t.spin_rad_s = 0.0;
    t.v_long_mps = 0.5;
    t.stick_n = {-10.0, 0.0};
    EXPECT_GE(solveTyre(t).force_n.x, -10.0 - 1e-9);
}

TEST(TyreForceV2, AWheelThatRegripsCarriesTheSlipItHas) {
    // Slid last tick, now 0.15 m/s slower than the road (under kRegripSlip:
    // it rolls this tick), braked past its budget: the slip it has goes on
    // building and it locks again at once, as it would from a standing start
    // of that slip; it used to start from none and flicker every tick.
    TyreInput t = rolling(20.0, 0.0);
    t.sliding = true;
    t.spin_rad_s = (20.0 - 0.15) / t.radius_m;
    t.resistive_n = -1.2 * 0.85 * 5000.0 * 1.01;  // just past the budget
    ASSERT_FALSE(slidesThisTick(t));
    const TyreOutput o = solveTyre(t);
    EXPECT_TRUE(o.saturated);
    EXPECT_LT(o.spin_rad_s * t.radius_m - t.v_long_mps, -0.15);
}

TEST(TyreForceV2, AWheelThatRegripsKeepsItsBrakes) {
    // Slid last tick, but its patch now slips by less than slideSlip: at
    // 20 m/s the longitudinal curve's peak, 0.1·20 = 2 m/s (issue 20; it was
    // kRegripSlip, 0.25 m/s, at any speed).
    TyreInput t = rolling(20.0, 0.0);
    EXPECT_DOUBLE_EQ(slideSlip(t), 2.0);
    t.sliding = true;
    t.spin_rad_s = (20.0 - 0.1) / t.radius_m;
    EXPECT_FALSE(slidesThisTick(t));
    t.spin_rad_s = (20.0 - 1.9) / t.radius_m;
    EXPECT_FALSE(slidesThisTick(t));
    t.spin_rad_s = (20.0 - 2.1) / t.radius_m;
    EXPECT_TRUE(slidesThisTick(t));
    // Near rest kRegripSlip holds.
    EXPECT_DOUBLE_EQ(slideSlip(rolling(1.0, 0.0)), kRegripSlip);
    t.sliding = false;
    EXPECT_FALSE(slidesThisTick(t));
}

TEST(TyreForceV2, RollingResistanceIsOutsideTheFrictionCircle) {
    // Mud at 100 km/h: rolling resistance and sinking drag exceed μ·load.
    TyreInput t = rolling(27.8, 0.0);
    t.mu_road = 0.3;
    t.rolling_n = (0.2 + 0.01 * 27.8) * 5000.0;
    t.resistive_n = -t.rolling_n;
    const TyreOutput o = solveTyre(t);
    EXPECT_NEAR(o.force_n.x, -t.rolling_n, 1e-9);  // all of it, though > 0.36·5000
    EXPECT_FALSE(o.saturated);
    // A spinning wheel gets it too.
    t.sliding = true;
    t.spin_rad_s = 40.0 / t.radius_m;
    t.drive_force_n = 5000.0;
    const TyreOutput spinning = solveTyre(t);
    EXPECT_TRUE(spinning.sliding);
    EXPECT_LT(spinning.force_n.x, 0.3 * 1.2 * 5000.0 - 0.9 * t.rolling_n);
}

TEST(TyreForceV2, SpinUpThroughAClosingClutchDoesNotDependOnTheTick) {
    // 5000 N of excess drive on a 1.8 kg·m² wheel; the clutch closes at
    // 10 rad/s, beyond which the wheel carries 56 kg·m² more.
    const double r = 0.38, lock = 10.0, I = 1.8, Ic = 57.8;
    const double one = integrateSpin(0.0, 5000.0, r, 1.0 / 60.0, I, lock, Ic);
    double many = 0.0;
    // (past the lock the next tick sees a closed clutch: the coupled inertia)
    for (int i = 0; i < 8; ++i) many = integrateSpin(many, 5000.0, r, 1.0 / 480.0, many >= lock ? Ic : I, lock, Ic);
    EXPECT_NEAR(one, many, 1e-9);
    EXPECT_GT(one, lock);
    EXPECT_LT(one, lock + 0.3);  // not the 7.6 rad/s past it the free wheel would reach
}

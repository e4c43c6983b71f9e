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

// The speed plan as pure functions: cornering limits, the forward and
// backward passes, the predicted lap, against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/resistance.hpp"
#include "traction/physics/straight_line.hpp"
#include "traction/speed_plan.hpp"
#include "traction/vehicle_def.hpp"

namespace traction {
namespace {

using physics::kGravity;
using physics::kPi;

std::vector<PlanPoint> circle(double radius, double mu, int n = 360) {
    std::vector<PlanPoint> pts(static_cast<std::size_t>(n));
    for (PlanPoint& p : pts) {
        p.ds_m = 2.0 * kPi * radius / n;
        p.curvature = 1.0 / radius;
        p.mu_road = mu;
    }
    return pts;
}

// A loop of two straights joined by two half circles (a stadium), ds = 1 m.
std::vector<PlanPoint> stadium(double straight, double radius) {
    std::vector<PlanPoint> pts;
    for (int lap = 0; lap < 2; ++lap) {
        for (int i = 0; i < static_cast<int>(straight); ++i) pts.push_back(PlanPoint{1.0, 0.0});
        const int arc = static_cast<int>(std::round(kPi * radius));
        for (int i = 0; i < arc; ++i) pts.push_back(PlanPoint{kPi * radius / arc, 1.0 / radius});
    }
    return pts;
}

TEST(SpeedPlan, CornerSpeedIsTheSquareRootOfGripOverCurvature) {
    EXPECT_DOUBLE_EQ(cornerSpeedLimit(1.0 / 50.0, 8.0, 100.0), 20.0);
    EXPECT_DOUBLE_EQ(cornerSpeedLimit(-1.0 / 50.0, 8.0, 100.0), 20.0);
    EXPECT_DOUBLE_EQ(cornerSpeedLimit(0.0, 8.0, 60.0), 60.0);
    EXPECT_DOUBLE_EQ(cornerSpeedLimit(1.0 / 1e6, 8.0, 60.0), 60.0);
}

TEST(SpeedPlan, UsableGripIsTheBudgetTimesTheFractionLessOnSlipperyGround) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    SpeedPlanConfig cfg;
    EXPECT_NEAR(usableGrip(car, 0.85, cfg), 1.2 * 0.85 * kGravity * cfg.grip_fraction, 1e-12);
    // At μ_road 0.2 the caution takes 0.3·(1 − 0.2/0.85) of it away.
    EXPECT_NEAR(usableGrip(car, 0.2, cfg),
                1.2 * 0.2 * kGravity * cfg.grip_fraction * (1.0 - 0.3 * (1.0 - 0.2 / 0.85)), 1e-12);
    cfg.low_grip_caution = 0.0;
    EXPECT_NEAR(usableGrip(car, 0.2, cfg), 1.2 * 0.2 * kGravity * cfg.grip_fraction, 1e-12);
}

TEST(SpeedPlan, ACircleIsDrivenJustBelowItsCorneringLimitAllRound) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    SpeedPlanConfig cfg;
    cfg.low_grip_caution = 0.0;
    const double r = 40.0;
    const SpeedPlan p = planSpeeds(circle(r, 0.85), car, cfg);
    const double v = std::sqrt(1.2 * 0.85 * kGravity * cfg.grip_fraction * r);
    // Just below: holding the speed against drag and rolling resistance
    // takes a little of the friction circle from the turn.
    for (double vi : p.v_mps) {
        EXPECT_LE(vi, v + 1e-9);
        EXPECT_GT(vi, 0.98 * v);
    }
    EXPECT_NEAR(p.lap_time_s, 2.0 * kPi * r / v, 0.02 * 2.0 * kPi * r / v);
}

TEST(SpeedPlan, DriveForceIsTheBestGearsPullTimesTheDrivelineEfficiency) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    const physics::PowertrainData pd{&def.engine.torque_curve, def.engine.redline_rpm, &def.transmission.gears,
                                     def.transmission.final_drive, def.tyres.radius_m};
    // Above the launch speed of first gear the clutch is closed: the same
    // gear search as the thesis's straight-line figures (the best pull; the
    // plan weighs each gear's pull by the engine inertia it carries, which
    // picks the same gear away from the crossovers).
    for (double v : {8.0, 15.0, 25.0, 35.0}) {
        int gear = 0;
        const double f = driveForce(car, v, &gear);
        EXPECT_NEAR(f, physics::bestGearTraction(pd, v) * def.transmission.efficiency,
                    0.02 * f)
            << v << " m/s in gear " << gear;
    }
    // Beyond the top gear's redline there is no drive.
    EXPECT_EQ(driveForce(car, 200.0), 0.0);
}

TEST(SpeedPlan, TheStraightNeverExceedsTheDragLimitedTopSpeed) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    const physics::PowertrainData pd{&def.engine.torque_curve, def.engine.redline_rpm, &def.transmission.gears,
                                     def.transmission.final_drive, def.tyres.radius_m};
    const double drag = physics::dragConstant(def.body.frontal_area_m2, def.body.drag_coefficient_front,
                                              def.body.air_density_kg_m3);
    const double top = physics::resistanceLimitedTopSpeed(pd, drag, 0.015, def.body.mass_kg);
    const SpeedPlan p = planSpeeds(stadium(3000.0, 30.0), car);
    EXPECT_LE(p.top_speed_mps, top + 0.01);
    EXPECT_GT(p.top_speed_mps, 0.9 * top);  // 3 km of straight: nearly there
}

TEST(SpeedPlan, BrakesBeforeACornerAndAcceleratesOutOfIt) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    const std::vector<PlanPoint> pts = stadium(300.0, 25.0);
    const SpeedPlan p = planSpeeds(pts, car);
    // The straight's end (just before the bend) brakes, its start accelerates.
    EXPECT_EQ(p.phase[290], PlanPhase::Brake);
    EXPECT_EQ(p.phase[10], PlanPhase::Accelerate);
    // Braking is at most the brakes' deceleration, within the friction
    // circle: between two braking points v² falls by at most 2·a·ds, a the
    // brakes' (plus drag and rolling resistance).
    const double a_max = car.brake_decel_mps2 + 0.5;
    for (std::size_t i = 200; i < 299; ++i) {
        if (p.phase[i] == PlanPhase::Brake && p.phase[i + 1] == PlanPhase::Brake) {
            EXPECT_LE(p.v_mps[i] * p.v_mps[i] - p.v_mps[i + 1] * p.v_mps[i + 1], 2.0 * a_max * 1.0 + 1e-9);
        }
    }
    // The bend itself at its limit (just below: drag takes a little of the grip).
    const double v_bend = cornerSpeedLimit(1.0 / 25.0, usableGrip(car, 0.85, SpeedPlanConfig{}), 1e9);
    EXPECT_NEAR(p.v_mps[340], v_bend, 0.005 * v_bend);
    EXPECT_NEAR(p.slowest_corner_mps, v_bend, 0.005 * v_bend);
    // The time is the sum of each step at its mean speed.
    double t = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i)
        t += pts[i].ds_m / (0.5 * (p.v_mps[i] + p.v_mps[(i + 1) % pts.size()]));
    EXPECT_NEAR(p.lap_time_s, t, 1e-9);
}

TEST(SpeedPlan, LessGripMeansSlowerCornersEarlierBrakingAndALongerLap) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    std::vector<PlanPoint> dry = stadium(200.0, 25.0), wet = dry;
    for (PlanPoint& p : wet) p.mu_road = 0.55;
    const SpeedPlan a = planSpeeds(dry, car), b = planSpeeds(wet, car);
    EXPECT_GT(b.lap_time_s, a.lap_time_s);
    EXPECT_LT(b.slowest_corner_mps, a.slowest_corner_mps);
    // The first braking point comes earlier on the straight.
    std::size_t first_a = 0, first_b = 0;
    while (a.phase[first_a] != PlanPhase::Brake) ++first_a;
    while (b.phase[first_b] != PlanPhase::Brake) ++first_b;
    EXPECT_LT(first_b, first_a);
}

TEST(SpeedPlan, SoftGroundAndUphillSlowTheStraight) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    std::vector<PlanPoint> hard = stadium(300.0, 25.0), mud = hard, hill = hard;
    for (int i = 0; i < 300; ++i) {
        mud[static_cast<std::size_t>(i)].rolling_resistance = 0.2;
        mud[static_cast<std::size_t>(i)].sink_drag_per_mps = 0.01;
        hill[static_cast<std::size_t>(i)].slope_sin = std::sin(physics::degToRad(6.0));
    }
    const double t = planSpeeds(hard, car).lap_time_s;
    EXPECT_GT(planSpeeds(mud, car).lap_time_s, t + 1.0);
    EXPECT_GT(planSpeeds(hill, car).lap_time_s, t + 0.2);
}

TEST(SpeedPlan, IntoReusesItsStorage) {
    const VehicleDef def;
    const PlanCar car = planCar(def);
    const std::vector<PlanPoint> pts = stadium(100.0, 20.0);
    SpeedPlan p = planSpeeds(pts, car);
    const double* data = p.v_mps.data();
    planSpeedsInto(pts, car, SpeedPlanConfig{}, p);
    EXPECT_EQ(p.v_mps.data(), data);
    EXPECT_NEAR(p.lap_time_s, planSpeeds(pts, car).lap_time_s, 1e-12);
}

}  // namespace
}  // namespace traction

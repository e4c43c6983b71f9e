#include "traction/physics/straight_line.hpp"

#include <gtest/gtest.h>

#include "traction/physics/constants.hpp"
#include "traction/physics/resistance.hpp"

using namespace traction::physics;

TEST(StraightLine, StoppingIsLimitedByBrakesOrByTheRoad) {
    // Buggy on dry asphalt: brakes (9.13) below the budget 1.2·0.85·9.81 = 10.0.
    EXPECT_NEAR(stoppingDeceleration(9.13, 1.2, 0.85), 9.13, 1e-12);
    // On ice the budget rules: 1.2·0.1·9.81.
    EXPECT_NEAR(stoppingDeceleration(9.13, 1.2, 0.1), 1.1772, 1e-9);
}

TEST(StraightLine, BuggyTopSpeedIsPlausible) {
    const std::vector<TorquePoint> curve = {{1650, 220}, {3200, 268}, {6500, 215}};
    const std::vector<double> gears = {4.15, 2.37, 1.56, 1.16, 0.86, 0.67};
    const PowertrainData p{&curve, 6500.0, &gears, 4.06, 0.38};
    const double v = resistanceLimitedTopSpeed(p, dragConstant(3.57, 0.36, kAirDensity), 0.015, 2200);
    // The XC90 3.2 is limited to about 210 km/h; the model gives 190–200.
    EXPECT_GT(mpsToKmh(v), 180.0);
    EXPECT_LT(mpsToKmh(v), 215.0);
    // At that speed, traction and resistance balance.
    EXPECT_NEAR(bestGearTraction(p, v),
                straightLineResistance(v, dragConstant(3.57, 0.36, kAirDensity), 0.015, 2200), 20.0);
}

TEST(StraightLine, TheTransmissionsEfficiencyScalesTractionAndTheTopSpeed) {
    const std::vector<TorquePoint> curve = {{1650, 220}, {3200, 268}, {6500, 215}};
    const std::vector<double> gears = {4.15, 2.37, 1.56, 1.16, 0.86, 0.67};
    const PowertrainData whole{&curve, 6500.0, &gears, 4.06, 0.38};
    const PowertrainData half{&curve, 6500.0, &gears, 4.06, 0.38, 0.5};
    // Half the torque reaches the wheels at 0.5, in every gear.
    EXPECT_NEAR(bestGearTraction(half, 20.0), 0.5 * bestGearTraction(whole, 20.0), 1e-9);
    const double drag = dragConstant(3.57, 0.36, kAirDensity);
    EXPECT_LT(resistanceLimitedTopSpeed(half, drag, 0.015, 2200), resistanceLimitedTopSpeed(whole, drag, 0.015, 2200) - 10.0);
    // At 1e-9 (the least a vehicle file takes) nothing moves the car.
    const PowertrainData none{&curve, 6500.0, &gears, 4.06, 0.38, 1e-9};
    EXPECT_EQ(resistanceLimitedTopSpeed(none, drag, 0.015, 2200), 0.0);
}

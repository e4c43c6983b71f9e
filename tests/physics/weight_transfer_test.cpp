#include "traction/physics/weight_transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace traction::physics;

// The buggy: 2200 kg, b_front 1.371 m, b_rear 1.486 m, h 0.72 m, track 1.63 m.
constexpr double m = 2200, bf = 1.371, br = 1.486, h = 0.72, track = 1.63, L = bf + br;

TEST(WeightTransfer, StaticSplitFollowsCentreOfMass) {
    const AxleLoads a = axleLoads(m, bf, br, h, 0.0);
    EXPECT_NEAR(a.front_n, br / L * m * 9.81, 1e-9);
    EXPECT_NEAR(a.rear_n, bf / L * m * 9.81, 1e-9);
}

TEST(WeightTransfer, AcceleratingLoadsTheRearBrakingTheFront) {
    const AxleLoads accel = axleLoads(m, bf, br, h, 3.0);
    const AxleLoads brake = axleLoads(m, bf, br, h, -9.13);
    const AxleLoads rest = axleLoads(m, bf, br, h, 0.0);
    EXPECT_NEAR(accel.rear_n - rest.rear_n, h / L * m * 3.0, 1e-9);
    EXPECT_NEAR(brake.front_n - rest.front_n, h / L * m * 9.13, 1e-9);
    for (const AxleLoads& a : {accel, brake, rest})
        EXPECT_NEAR(a.front_n + a.rear_n, m * 9.81, 1e-9);  // sums to m·g
}

TEST(WeightTransfer, NeverNegativeAndStillSumsPastLiftOff) {
    const AxleLoads wheelie = axleLoads(m, bf, br, h, 40.0);
    EXPECT_EQ(wheelie.front_n, 0.0);
    EXPECT_NEAR(wheelie.rear_n, m * 9.81, 1e-9);
}

TEST(WeightTransfer, SlopeReducesTheTotal) {
    const AxleLoads a = axleLoads(m, bf, br, h, 0.0, 0.1);
    EXPECT_NEAR(a.front_n + a.rear_n, m * 9.81 * std::cos(0.1), 1e-9);
}

TEST(WeightTransfer, LateralMovesLoadToTheOutsideAndSums) {
    const WheelLoads straight = wheelLoads(m, bf, br, h, track, 0.0, 0.0);
    EXPECT_NEAR(straight.front_left_n, straight.front_right_n, 1e-9);
    EXPECT_NEAR(straight.total(), m * 9.81, 1e-9);
    // Left turn at 5 m/s²: the right side gains m·a·h/track in total.
    const WheelLoads left = wheelLoads(m, bf, br, h, track, 0.0, 5.0);
    const double gained = (left.front_right_n + left.rear_right_n) -
                          (straight.front_right_n + straight.rear_right_n);
    EXPECT_NEAR(gained, m * 5.0 * h / track, 1e-6);
    EXPECT_GT(left.front_right_n, left.front_left_n);
    EXPECT_NEAR(left.total(), m * 9.81, 1e-9);
    // Braking and turning right together: loads stay ≥ 0 and sum to m·g.
    const WheelLoads hard = wheelLoads(m, bf, br, h, track, -9.0, -12.0);
    for (double w : {hard.front_left_n, hard.front_right_n, hard.rear_left_n, hard.rear_right_n})
        EXPECT_GE(w, 0.0);
    EXPECT_NEAR(hard.total(), m * 9.81, 1e-9);
    EXPECT_GT(hard.front_left_n, hard.rear_right_n);
}

#include "traction/physics/braking.hpp"

#include <gtest/gtest.h>

using namespace traction::physics;

TEST(Braking, BuggyDecelerationFromXc90StoppingDistance) {
    // Thesis §4.6: 42.06 m from 27.72 m/s.
    EXPECT_NEAR(brakingDeceleration(27.72, 42.06), -9.13, 0.005);
}

TEST(Braking, BoxsterDecelerationFromPalmer) {
    // Thesis §2.1.5: 34 m from 26.8 m/s → −10.56 (the thesis rounds to 10.5).
    EXPECT_NEAR(brakingDeceleration(26.8, 34.0), -10.56, 0.005);
}

TEST(Braking, StoppingDistanceInvertsDeceleration) {
    const double a = brakingDeceleration(27.72, 42.06);
    EXPECT_NEAR(stoppingDistance(27.72, a), 42.06, 1e-9);
    EXPECT_NEAR(stoppingDistance(27.72, -a), 42.06, 1e-9);
}

TEST(Braking, WheelForceIsDecelerationTimesWheelMass) {
    // 5000 N of load is 509.7 kg of mass share; at −9.13 m/s² that is −4653 N.
    EXPECT_NEAR(wheelBrakingForce(-9.13, 5000.0), -9.13 * 5000.0 / 9.81, 1e-9);
    EXPECT_LT(wheelBrakingForce(-9.13, 5000.0), 0.0);
}

#include "traction/physics/rpm_model.hpp"

#include <gtest/gtest.h>

using namespace traction::physics;

TEST(RpmModel, IncrementCoefficientPiecewise) {
    // ratio = 2·rpm/rpm_max: 10 − 9·ratio up to ratio 1, then 1.9 − 0.9·ratio.
    EXPECT_DOUBLE_EQ(rpmIncrementCoefficient(0.0, 6500.0), 10.0);
    EXPECT_DOUBLE_EQ(rpmIncrementCoefficient(3250.0, 6500.0), 1.0);  // ratio 1, first branch
    EXPECT_NEAR(rpmIncrementCoefficient(1625.0, 6500.0), 5.5, 1e-12);  // ratio 0.5
    EXPECT_NEAR(rpmIncrementCoefficient(4875.0, 6500.0), 1.9 - 0.9 * 1.5, 1e-12);
    EXPECT_NEAR(rpmIncrementCoefficient(6500.0, 6500.0), 0.1, 1e-12);  // ratio 2
    // Continuous at ratio 1: both branches give 1.
    EXPECT_NEAR(rpmIncrementCoefficient(3250.0001, 6500.0), 1.0, 1e-6);
}

TEST(RpmModel, RisesWithThrottleFallsWithout) {
    // At 1625 rpm of 6500, k = 5.5: +200·5.5 = 1100 rpm per second.
    EXPECT_NEAR(thesisRpmStep(1625.0, 1.0, 1.0, 800.0, 6500.0), 2725.0, 1e-9);
    // Off throttle: −300 rpm per second.
    EXPECT_NEAR(thesisRpmStep(3000.0, 0.0, 0.5, 800.0, 6500.0), 2850.0, 1e-9);
    // Kept within [min, max].
    EXPECT_DOUBLE_EQ(thesisRpmStep(900.0, 0.0, 1.0, 800.0, 6500.0), 800.0);
    EXPECT_DOUBLE_EQ(thesisRpmStep(6499.0, 1.0, 100.0, 800.0, 6500.0), 6500.0);
}

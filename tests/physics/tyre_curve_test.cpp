#include "traction/physics/tyre_curve.hpp"

#include <gtest/gtest.h>

#include "traction/physics/constants.hpp"

using namespace traction::physics;

static const double kAlphaMax = degToRad(5.0);

TEST(TyreCurve, ThesisTestVectors) {
    // Buggy: μ_max = 1.2 at α_max = 5°.
    EXPECT_NEAR(tyreCurve(degToRad(5.0), 1.2, kAlphaMax), 1.2, 1e-12);
    EXPECT_EQ(tyreCurve(0.0, 1.2, kAlphaMax), 0.0);
    EXPECT_NEAR(tyreCurve(degToRad(10.0), 1.2, kAlphaMax), 0.96, 1e-12);
    EXPECT_NEAR(tyreCurve(degToRad(-5.0), 1.2, kAlphaMax), -1.2, 1e-12);
}

TEST(TyreCurve, OddAndPeakedAtAlphaMax) {
    for (double deg : {0.5, 2.0, 5.0, 9.0, 30.0}) {
        const double a = degToRad(deg);
        EXPECT_DOUBLE_EQ(tyreCurve(-a, 1.2, kAlphaMax), -tyreCurve(a, 1.2, kAlphaMax));
        EXPECT_LE(tyreCurve(a, 1.2, kAlphaMax), 1.2 + 1e-12);
    }
    EXPECT_LT(tyreCurve(degToRad(4.0), 1.2, kAlphaMax), 1.2);
    EXPECT_LT(tyreCurve(degToRad(6.0), 1.2, kAlphaMax), 1.2);
}

TEST(TyreCurve, CorneringForceOpposesSlipAndScalesWithRoad) {
    const double a = degToRad(5.0);
    EXPECT_NEAR(corneringForce(a, 1.2, kAlphaMax, 0.85, 5000.0), -1.2 * 0.85 * 5000.0, 1e-9);
    EXPECT_GT(corneringForce(-a, 1.2, kAlphaMax, 0.85, 5000.0), 0.0);
    EXPECT_NEAR(corneringForce(a, 1.2, kAlphaMax, 0.1, 5000.0),
                corneringForce(a, 1.2, kAlphaMax, 0.85, 5000.0) * 0.1 / 0.85, 1e-9);
}

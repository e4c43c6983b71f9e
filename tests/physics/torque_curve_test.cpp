#include "traction/physics/torque_curve.hpp"

#include <gtest/gtest.h>

using namespace traction::physics;

static const std::vector<TorquePoint> kBuggy = {{1650, 220}, {3200, 268}, {6500, 215}};

TEST(TorqueCurve, ExactAtItsPoints) {
    EXPECT_DOUBLE_EQ(torqueAt(kBuggy, 1650), 220.0);
    EXPECT_DOUBLE_EQ(torqueAt(kBuggy, 3200), 268.0);
    EXPECT_DOUBLE_EQ(torqueAt(kBuggy, 6500), 215.0);  // the point, not the thesis's 218.5 line
}

TEST(TorqueCurve, LinearBetweenPoints) {
    // Halfway up the rising line: (220 + 268) / 2.
    EXPECT_NEAR(torqueAt(kBuggy, 2425), 244.0, 1e-9);
    // The thesis's fitted line 0.031·rpm + 168.85 agrees within 1 N·m below the peak.
    for (double rpm : {1800.0, 2400.0, 3000.0})
        EXPECT_NEAR(torqueAt(kBuggy, rpm), 0.031 * rpm + 168.85, 1.0) << rpm;
    // Falling side: 268 − 53·(4850 − 3200)/3300.
    EXPECT_NEAR(torqueAt(kBuggy, 4850), 268.0 - 53.0 * 0.5, 1e-9);
}

TEST(TorqueCurve, HeldFlatOutsideItsPoints) {
    EXPECT_DOUBLE_EQ(torqueAt(kBuggy, 800), 220.0);
    EXPECT_DOUBLE_EQ(torqueAt(kBuggy, 7000), 215.0);
    EXPECT_DOUBLE_EQ(torqueAt({}, 3000), 0.0);
}

TEST(TorqueCurve, BoxsterPointsFromPalmer) {
    const std::vector<TorquePoint> boxster = {{1000, 220}, {4600, 309}, {7200, 245}};
    EXPECT_DOUBLE_EQ(torqueAt(boxster, 1000), 220.0);
    EXPECT_DOUBLE_EQ(torqueAt(boxster, 4600), 309.0);
}

TEST(TorqueCurve, ThrottleScalesAndIsClamped) {
    EXPECT_DOUBLE_EQ(engineTorque(kBuggy, 3200, 1.0), 268.0);
    EXPECT_DOUBLE_EQ(engineTorque(kBuggy, 3200, 0.5), 134.0);
    EXPECT_DOUBLE_EQ(engineTorque(kBuggy, 3200, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(engineTorque(kBuggy, 3200, 1.7), 268.0);
    EXPECT_DOUBLE_EQ(engineTorque(kBuggy, 3200, -1.0), 0.0);
}

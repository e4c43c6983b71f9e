#include "traction/physics/assists.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace traction::physics;

TEST(Assists, ReferenceYawRateIsKinematicUpToTheGrip) {
    // 10 m/s, 5° left, L = 2.857 m: v·tan δ / L = 0.306 rad/s.
    EXPECT_NEAR(referenceYawRate(10.0, 0.0872665, 2.857, 10.0), 10.0 * std::tan(0.0872665) / 2.857, 1e-12);
    // At 30 m/s the grip (8 m/s²) allows 0.267 rad/s, less than the 0.92 the wheels ask.
    EXPECT_NEAR(referenceYawRate(30.0, 0.0872665, 2.857, 8.0), 8.0 / 30.0, 1e-12);
    EXPECT_NEAR(referenceYawRate(30.0, -0.0872665, 2.857, 8.0), -8.0 / 30.0, 1e-12);
}

TEST(Assists, StabilityControlBrakesTheOuterFrontInOversteerAndTheInnerRearInUndersteer) {
    // Turning left (+) faster than the reference: oversteer, the right front.
    const StabilityAction over = stabilityControl(20.0, 0.8, 0.4, 10000.0, 5000.0);
    EXPECT_GT(over.brake_n[1], 0.0);
    EXPECT_EQ(over.brake_n[0] + over.brake_n[2] + over.brake_n[3], 0.0);
    EXPECT_LT(over.throttle_scale, 1.0);
    // Slower than the reference: understeer, the left rear.
    const StabilityAction under = stabilityControl(20.0, 0.1, 0.5, 10000.0, 5000.0);
    EXPECT_GT(under.brake_n[2], 0.0);
    EXPECT_EQ(under.brake_n[0] + under.brake_n[1] + under.brake_n[3], 0.0);
    // Mirrored (a right turn, −): the left front.
    const StabilityAction right = stabilityControl(20.0, -0.8, -0.4, 10000.0, 5000.0);
    EXPECT_GT(right.brake_n[0], 0.0);
    // Within the dead band, or slow: nothing.
    const StabilityAction calm = stabilityControl(20.0, 0.42, 0.4, 10000.0, 5000.0);
    EXPECT_EQ(calm.brake_n[0] + calm.brake_n[1] + calm.brake_n[2] + calm.brake_n[3], 0.0);
    EXPECT_EQ(calm.throttle_scale, 1.0);
    EXPECT_EQ(stabilityControl(3.0, 2.0, 0.0, 10000.0, 5000.0).brake_n[1], 0.0);
    // Never more than the cap.
    EXPECT_LE(stabilityControl(20.0, 5.0, 0.0, 1e6, 5000.0).brake_n[1], 5000.0);
}

TEST(Assists, DriftTorquePushesTheSlipTowardWhatTheSteerAsks) {
    // A left-hand drift (steer −1: β* = −35°) at −45°: over-rotated, so a
    // clockwise (−) torque; at −25°, a counter-clockwise one.
    EXPECT_LT(driftAssistTorque(1.0, 2000.0, -0.785, 0.0, -1.0, 1.0, 15.0, 1e5), 0.0);
    EXPECT_GT(driftAssistTorque(1.0, 2000.0, -0.436, 0.0, -1.0, 1.0, 15.0, 1e5), 0.0);
    // Spring and damper: I·(k·(β − β*) + c·β̇), scaled by strength.
    EXPECT_NEAR(driftAssistTorque(0.5, 2000.0, -0.5, 0.1, -1.0, 1.0, 15.0, 1e9),
                0.5 * 2000.0 * (kDriftSpring * (-0.5 + kDriftMaxSlipRad) + kDriftDamper * 0.1), 1e-9);
    // Nothing when not sliding, slow, off the throttle or off; never past the cap.
    EXPECT_EQ(driftAssistTorque(1.0, 2000.0, 0.05, 0.0, -1.0, 1.0, 15.0, 1e5), 0.0);
    EXPECT_EQ(driftAssistTorque(1.0, 2000.0, -0.5, 0.0, -1.0, 1.0, 3.0, 1e5), 0.0);
    EXPECT_EQ(driftAssistTorque(1.0, 2000.0, -0.5, 0.0, -1.0, 0.0, 15.0, 1e5), 0.0);
    EXPECT_EQ(driftAssistTorque(0.0, 2000.0, -0.5, 0.0, -1.0, 1.0, 15.0, 1e5), 0.0);
    EXPECT_EQ(driftAssistTorque(1.0, 2000.0, -1.2, 0.0, -1.0, 1.0, 15.0, 100.0), -100.0);
}

#include "traction/physics/turning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "traction/physics/constants.hpp"

using namespace traction::physics;

TEST(Turning, LowSpeedRadiusIsWheelbaseOverSinDelta) {
    // Thesis test vector: L = 2.857 m (XC90), δ = 15° → r ≈ 11.04 m.
    EXPECT_NEAR(turnRadius(2.857, degToRad(15.0)), 11.04, 0.005);
    EXPECT_NEAR(turnRadius(2.857, degToRad(-15.0)), 11.04, 0.005);
    EXPECT_TRUE(std::isinf(turnRadius(2.857, 0.0)));
}

TEST(Turning, YawRateIsSpeedOverRadius) {
    const double d = degToRad(15.0);
    EXPECT_NEAR(lowSpeedYawRate(5.0, 2.857, d), 5.0 / turnRadius(2.857, d), 1e-12);
    EXPECT_LT(lowSpeedYawRate(5.0, 2.857, -d), 0.0);  // right turn: clockwise
}

TEST(Turning, BodySideSlip) {
    EXPECT_NEAR(bodySideSlip(10.0, 1.0), std::atan(0.1), 1e-12);
    EXPECT_NEAR(bodySideSlip(10.0, -10.0), -kPi / 4.0, 1e-12);
    EXPECT_EQ(bodySideSlip(0.0, 0.0), 0.0);
    EXPECT_NEAR(bodySideSlip(0.0, 2.0), kPi / 2.0, 1e-12);
    // Past 90°: a car sliding backwards (a spin) reads as such, not folded
    // onto forwards as atan(v_y/v_x) would (issue 20).
    EXPECT_NEAR(bodySideSlip(-10.0, 1.0), kPi - std::atan(0.1), 1e-12);
    EXPECT_NEAR(bodySideSlip(-10.0, -1.0), -kPi + std::atan(0.1), 1e-12);
    EXPECT_NEAR(std::fabs(bodySideSlip(-10.0, 0.0)), kPi, 1e-12);
}

TEST(Turning, ThesisSlipAnglesFrontAndRear) {
    // §2.2.2.1 with b_front going with the front wheels (decision 5).
    const double vx = 20.0, vy = 0.5, w = 0.3, bf = 1.371, br = 1.486, d = degToRad(5.0);
    EXPECT_NEAR(thesisSlipAngleFront(vx, vy, w, bf, d), (vy + w * bf) / vx - d, 1e-12);
    EXPECT_NEAR(thesisSlipAngleRear(vx, vy, w, br), (vy - w * br) / vx, 1e-12);
    // Reversing flips the steering term.
    EXPECT_NEAR(thesisSlipAngleFront(-vx, vy, w, bf, d), (vy + w * bf) / vx + d, 1e-12);
    // Straight and true: no slip.
    EXPECT_EQ(thesisSlipAngleRear(15.0, 0.0, 0.0, br), 0.0);
}

TEST(Turning, TyreSlipAngleIsAtan2OfThePatchVelocity) {
    for (double vl : {-30.0, -2.0, -0.1, 0.0, 0.05, 1.0, 7.0, 40.0})
        for (double vt : {-25.0, -3.0, -0.2, -1e-6, 1e-6, 0.3, 4.0, 30.0})
            EXPECT_NEAR(tyreSlipAngle(vl, vt), std::atan2(vt, std::fabs(vl)), 5e-8) << vl << " " << vt;
    EXPECT_EQ(tyreSlipAngle(5.0, 0.0), 0.0);
}

TEST(Turning, ExactTyreSlipAngleAgreesForSmallAnglesAndIsDefinedEverywhere) {
    EXPECT_NEAR(tyreSlipAngle(20.0, 0.5), 0.5 / 20.0, 1e-4);
    EXPECT_EQ(tyreSlipAngle(0.0, 0.0), 0.0);
    EXPECT_NEAR(tyreSlipAngle(0.0, 1.0), kPi / 2.0, 1e-12);
    EXPECT_NEAR(tyreSlipAngle(-20.0, 0.5), 0.5 / 20.0, 1e-4);  // same magnitude reversing
    EXPECT_LT(tyreSlipAngle(5.0, -1.0), 0.0);
}

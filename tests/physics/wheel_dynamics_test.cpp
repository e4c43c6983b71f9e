#include "traction/physics/wheel_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace traction::physics;

namespace {
constexpr double kH = 1.0 / 480.0;
}  // namespace

// A wheel with no tyre force turns with its torque: ω' = ω + h·T/I.
TEST(WheelResponse, AFreeWheelTurnsWithItsTorque) {
    const WheelResponse r = wheelResponse(10.0, 0.0, 3.8, 0.0, 0.0, kH / 0.15, 0.38, kH / 1.8, kH);
    EXPECT_DOUBLE_EQ(r.spin(0.0), 10.0);
    EXPECT_NEAR(r.spin(180.0), 10.0 + kH * 180.0 / 1.8, 1e-12);
    // Its deflection relaxes toward σ·(ω·r − v)/|v| = 0.15·(10·0.38 − 3.8)/3.8 = 0.
    EXPECT_NEAR(r.deflection(0.0), 0.0, 1e-15);
}

// The affine response solves both backward-Euler equations for any torque.
TEST(WheelResponse, SolvesTheWheelAndTheDeflectionTogether) {
    const double spin = 52.0, u = 0.004, v = 20.0, k = 2.0e5, c = 3000.0, sigma = 0.15, r = 0.38, inertia = 1.8;
    const WheelResponse w = wheelResponse(spin, u, v, k + c / kH, -c * u / kH, kH / sigma, r, kH / inertia, kH);
    for (double t : {-1500.0, 0.0, 400.0}) {
        const double s1 = w.spin(t), u1 = w.deflection(t);
        const double f = k * u1 + c * (u1 - u) / kH;
        EXPECT_NEAR(w.ke * u1 + w.f0, f, 1e-6);
        EXPECT_NEAR(inertia * (s1 - spin), kH * (t - r * f), 1e-9) << t;
        EXPECT_NEAR(u1 * (1.0 + kH * v / sigma), u + kH * (r * s1 - v), 1e-12) << t;
    }
    EXPECT_GT(w.w1, 0.0);
    EXPECT_LT(w.w1, kH / inertia);  // the tyre stiffens the wheel
}

// A brake that can stop the wheel within the sub-step holds it at 0 (no
// spin backwards, no chatter); a weaker one slows it by h·B·w1.
TEST(WheelResponse, CoulombBrakesHoldAWheelOrSlowIt) {
    const WheelResponse w = wheelResponse(0.5, 0.0, 0.19, 0.0, 0.0, kH / 0.15, 0.38, kH / 1.8, kH);
    const double locked = coulombNetTorque(w, 0.0, 5000.0);
    EXPECT_DOUBLE_EQ(w.spin(locked), 0.0);
    EXPECT_NEAR(locked, -0.5 / w.w1, 1e-9);
    const double weak = coulombNetTorque(w, 0.0, 100.0);
    EXPECT_DOUBLE_EQ(weak, -100.0);
    EXPECT_NEAR(w.spin(weak), 0.5 - w.w1 * 100.0, 1e-12);
    // At rest with a drive the brake cannot hold: it turns by the difference.
    const WheelResponse rest = wheelResponse(0.0, 0.0, 0.0, 0.0, 0.0, kH / 0.15, 0.38, kH / 1.8, kH);
    EXPECT_DOUBLE_EQ(rest.spin(coulombNetTorque(rest, 300.0, 500.0)), 0.0);
    EXPECT_NEAR(rest.spin(coulombNetTorque(rest, 800.0, 500.0)), rest.w1 * 300.0, 1e-12);
}

// ABS lets through of the pedal what keeps the wheel at its target spin.
TEST(WheelResponse, AbsKeepsTheWheelAtItsTarget) {
    const WheelResponse w = wheelResponse(52.6, 0.0, 20.0, 2.0e5, 0.0, kH / 0.15, 0.38, kH / 1.8, kH);
    const double target = 20.0 * 0.93 / 0.38;
    const double b = absPedalTorque(w, 0.0, 30.0, 1.0e5, target);
    EXPECT_GT(b, 0.0);
    EXPECT_LT(b, 1.0e5);
    EXPECT_NEAR(w.spin(coulombNetTorque(w, 0.0, b + 30.0)), target, 1e-9);
    // A pedal too weak to reach the target is let through whole.
    EXPECT_DOUBLE_EQ(absPedalTorque(w, 0.0, 30.0, 10.0, target), 10.0);
    // Backwards, the same with the signs turned.
    const WheelResponse back = wheelResponse(-52.6, 0.0, -20.0, 2.0e5, 0.0, kH / 0.15, 0.38, kH / 1.8, kH);
    const double bb = absPedalTorque(back, 0.0, 30.0, 1.0e5, -target);
    EXPECT_NEAR(back.spin(coulombNetTorque(back, 0.0, bb + 30.0)), -target, 1e-9);
}

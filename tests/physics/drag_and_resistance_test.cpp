#include <gtest/gtest.h>

#include <cmath>

#include "traction/physics/constants.hpp"
#include "traction/physics/resistance.hpp"

using namespace traction::physics;
using traction::Vec2;

TEST(Drag, BuggyDragConstantsMatchThesis) {
    // Thesis §4.2: −½·1.29·A·C for A = (3.57, 8.16) m², C = (0.36, 0.8).
    EXPECT_NEAR(dragConstant(3.57, 0.36, kAirDensity), -0.829, 0.0005);
    EXPECT_NEAR(dragConstant(8.16, 0.8, kAirDensity), -4.211, 0.0005);
}

TEST(Drag, ActsPerAxisAgainstVelocityTimesSpeed) {
    const Vec2 c{dragConstant(3.57, 0.36, kAirDensity), dragConstant(8.16, 0.8, kAirDensity)};
    // Straight ahead at 30 m/s: only the forward axis, −0.829·900 = −746 N.
    const Vec2 f = dragForce({30.0, 0.0}, c);
    EXPECT_NEAR(f.x, c.x * 900.0, 1e-9);
    EXPECT_EQ(f.y, 0.0);
    // Sliding sideways to the left at 3 m/s while driving 4 m/s: |v| = 5.
    const Vec2 g = dragForce({4.0, 3.0}, c);
    EXPECT_NEAR(g.x, c.x * 4.0 * 5.0, 1e-9);
    EXPECT_NEAR(g.y, c.y * 3.0 * 5.0, 1e-9);
    EXPECT_LT(g.y, 0.0);  // against the leftward slide
    // Reversing: drag points forward.
    EXPECT_GT(dragForce({-10.0, 0.0}, c).x, 0.0);
}

TEST(Drag, ZeroAtRest) {
    const Vec2 f = dragForce({0.0, 0.0}, {-0.829, -4.211});
    EXPECT_EQ(f.x, 0.0);
    EXPECT_EQ(f.y, 0.0);
}

TEST(Slope, GravitySplitsIntoNormalAndDownhill) {
    const double theta = degToRad(6.0);
    EXPECT_NEAR(normalForce(2200.0, 0.0), 2200.0 * 9.81, 1e-9);
    EXPECT_NEAR(normalForce(2200.0, theta), 2200.0 * 9.81 * std::cos(theta), 1e-9);
    EXPECT_NEAR(slopeGravityForce(2200.0, theta), 2200.0 * 9.81 * std::sin(theta), 1e-9);
    EXPECT_EQ(slopeGravityForce(2200.0, 0.0), 0.0);
    const double n = normalForce(2200.0, theta), s = slopeGravityForce(2200.0, theta);
    EXPECT_NEAR(std::hypot(n, s), 2200.0 * 9.81, 1e-6);
}

TEST(RollingResistance, IsCoefficientTimesNormalForce) {
    // Thesis §4.4: μ_rr = 0.015 for a car tyre; the buggy on level ground: 323.7 N.
    EXPECT_NEAR(rollingResistanceForce(0.015, normalForce(2200.0, 0.0)), 323.73, 0.01);
    EXPECT_EQ(rollingResistanceForce(0.0, 1000.0), 0.0);
}

// The slipstream (docs/physics.md, "Slipstream"): the reduction right
// behind, linear to nothing at the wake's length and at its edge.
TEST(Slipstream, FallsLinearlyBehindAndToTheSide) {
    EXPECT_DOUBLE_EQ(slipstreamReduction(1e-9, 0.0, 30.0, 2.1, 0.35), 0.35 * (1.0 - 1e-9 / 30.0));
    EXPECT_DOUBLE_EQ(slipstreamReduction(15.0, 0.0, 30.0, 2.1, 0.35), 0.175);
    EXPECT_DOUBLE_EQ(slipstreamReduction(15.0, 1.05, 30.0, 2.1, 0.35), 0.0875);
    EXPECT_DOUBLE_EQ(slipstreamReduction(15.0, -1.05, 30.0, 2.1, 0.35), 0.0875);
    EXPECT_EQ(slipstreamReduction(30.0, 0.0, 30.0, 2.1, 0.35), 0.0);   // at the wake's end
    EXPECT_EQ(slipstreamReduction(10.0, 2.1, 30.0, 2.1, 0.35), 0.0);   // at its edge
    EXPECT_EQ(slipstreamReduction(0.0, 0.0, 30.0, 2.1, 0.35), 0.0);    // overlapping: beside, no wake
    EXPECT_EQ(slipstreamReduction(-3.0, 0.0, 30.0, 2.1, 0.35), 0.0);
    EXPECT_EQ(slipstreamReduction(5.0, 0.0, 0.0, 2.1, 0.35), 0.0);     // no wake at all
    EXPECT_EQ(slipstreamReduction(std::nan(""), 0.0, 30.0, 2.1, 0.35), 0.0);
}

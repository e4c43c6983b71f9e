// The self-aligning moment's brush-model trail (physics/aligning_moment.hpp).
#include "traction/physics/aligning_moment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace traction::physics {
namespace {

TEST(AligningMoment, TheTrailStartsAtItsSmallSlipValueAndVanishesWhereThePatchSlides) {
    EXPECT_DOUBLE_EQ(pneumaticTrail(0.0, 0.03), 0.03);
    EXPECT_DOUBLE_EQ(pneumaticTrail(1.0, 0.03), 0.0);
    EXPECT_DOUBLE_EQ(pneumaticTrail(1.7, 0.03), 0.0);  // past the peak: sliding
    // Halfway: t0·0.5³/(1 − 0.5 + 0.25/3) = t0·0.125/0.58333 = 0.21429·t0.
    EXPECT_NEAR(pneumaticTrail(0.5, 0.03), 0.03 * 0.125 / (0.5 + 0.25 / 3.0), 1e-15);
    EXPECT_NEAR(pneumaticTrail(0.5, 0.03) / 0.03, 0.2142857, 1e-6);
    // It falls all the way.
    double last = pneumaticTrail(0.0);
    for (double th = 0.05; th <= 1.0; th += 0.05) {
        const double t = pneumaticTrail(th);
        EXPECT_LT(t, last) << th;
        last = t;
    }
}

TEST(AligningMoment, ItTurnsTheWheelBackTowardItsMotionAndPeaksBeforeTheForce) {
    // A force to the left (+y) a trail behind the patch's centre turns the
    // tyre clockwise (−): back toward its motion.
    EXPECT_NEAR(aligningMoment(2000.0, 0.0, 0.03), -60.0, 1e-12);
    EXPECT_NEAR(aligningMoment(-2000.0, 0.0, 0.03), 60.0, 1e-12);
    // On the thesis's rising curve F = 2θ/(1 + θ²) of the peak: the moment
    // F·t peaks well before the force does (θ = 1), as a real tyre's does
    // (the driver feels the steering go light before the front lets go).
    double best = 0.0, at = 0.0;
    for (double th = 0.0; th <= 1.0; th += 0.001) {
        const double m = -aligningMoment(2.0 * th / (1.0 + th * th), th, 1.0);
        if (m > best) best = m, at = th;
    }
    EXPECT_GT(at, 0.15);
    EXPECT_LT(at, 0.45);
    EXPECT_DOUBLE_EQ(aligningMoment(3000.0, 1.0), 0.0);
    EXPECT_DOUBLE_EQ(pneumaticTrail(std::nan("")), kPneumaticTrailAtZeroM);
}

}  // namespace
}  // namespace traction::physics

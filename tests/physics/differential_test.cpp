#include "traction/physics/differential.hpp"

#include <gtest/gtest.h>

using namespace traction::physics;

namespace {
AxleSide side(double spin, double stiffness = 1e5, bool sliding = true, double inertia = 1.8) {
    AxleSide s;
    s.sliding = sliding;
    s.spin_rad_s = spin;
    s.stiffness_n = stiffness;
    s.inertia_kgm2 = inertia;
    return s;
}
constexpr double kDt = 1.0 / 60.0;
}  // namespace

TEST(Differential, OpenSplitsEvenlyWhateverTheWheelsSpin) {
    DifferentialParams open;
    const AxleTorques t = splitAxleTorque(open, 1000.0, side(100.0), side(10.0), 10.0, 0.38, kDt);
    EXPECT_DOUBLE_EQ(t.left_nm, 500.0);
    EXPECT_DOUBLE_EQ(t.right_nm, 500.0);
}

TEST(Differential, LimitedSlipMovesUpToItsBiasToTheSlowerWheel) {
    DifferentialParams lsd{DifferentialType::LimitedSlip, 0.3, 50.0};
    // The left wheel spins (an unloaded inner wheel): the bias is
    // 50 + 0.3·1000 = 350 N·m, all of it moved to the right.
    const AxleTorques t = splitAxleTorque(lsd, 1000.0, side(100.0), side(20.0), 7.0, 0.38, kDt);
    EXPECT_NEAR(t.left_nm, 500.0 - 175.0, 1e-9);
    EXPECT_NEAR(t.right_nm, 500.0 + 175.0, 1e-9);
    EXPECT_NEAR(t.left_nm + t.right_nm, 1000.0, 1e-9);
    // Mirrored.
    const AxleTorques m = splitAxleTorque(lsd, 1000.0, side(20.0), side(100.0), 7.0, 0.38, kDt);
    EXPECT_NEAR(m.left_nm, 675.0, 1e-9);
    // Coasting (no torque through it) only the preload moves.
    const AxleTorques c = splitAxleTorque(lsd, 0.0, side(100.0), side(20.0), 7.0, 0.38, kDt);
    EXPECT_NEAR(c.right_nm - c.left_nm, 50.0, 1e-9);
}

TEST(Differential, NeverMovesMoreThanBringsTheSpinsTogetherInATick) {
    DifferentialParams locked{DifferentialType::Locked, 0.0, 0.0};
    // 1 rad/s apart, 1.8 kg·m² each: 2·0.9·1/dt = 108 N·m at 60 Hz.
    const AxleTorques t = splitAxleTorque(locked, 0.0, side(51.0, 1e9), side(50.0, 1e9), 20.0, 0.38, kDt);
    EXPECT_NEAR(t.right_nm - t.left_nm, 108.0, 1e-9);
}

TEST(Differential, ALockedAxleInATurnFightsItWithTheTyresStiffness) {
    // Both wheels grip; the outer turns 2 rad/s faster at 20 m/s: a slip
    // difference of 2·0.38/20 = 0.038; two tyres of 1e5 N in series,
    // 5e4 N: 2·0.038·5e4·0.38 = 1444 N·m moved, the same at any tick rate.
    DifferentialParams locked{DifferentialType::Locked, 0.0, 0.0};
    for (double hz : {60.0, 240.0, 1000.0}) {
        const AxleTorques t =
            splitAxleTorque(locked, 0.0, side(54.6, 1e5, false), side(52.6, 1e5, false), 20.0, 0.38, 1.0 / hz);
        EXPECT_NEAR(t.right_nm - t.left_nm, 1444.0, 1e-6) << hz;
    }
    // Once one slides, its inertia caps it: 2·0.9·2·60 = 216 N·m at 60 Hz.
    const AxleTorques s = splitAxleTorque(locked, 0.0, side(54.6), side(52.6, 1e5, false), 20.0, 0.38, kDt);
    EXPECT_NEAR(s.right_nm - s.left_nm, 216.0, 1e-9);
}

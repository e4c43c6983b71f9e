#include "traction/physics/differential.hpp"

#include <gtest/gtest.h>

using namespace traction::physics;

namespace {
constexpr double kH = 1.0 / 480.0;
// Two wheels of an axle: the left on ice-like grip (a soft secant
// stiffness), the right on asphalt, both at 10 m/s.
AxleWheels splitAxle(double left_spin = 27.0, double right_spin = 26.4) {
    AxleWheels a;
    a.left = wheelResponse(left_spin, 0.0, 10.0, 2.0e3, 0.0, kH / 0.15, 0.38, kH / 1.8, kH);
    a.right = wheelResponse(right_spin, 0.0, 10.0, 2.0e5, 0.0, kH / 0.15, 0.38, kH / 1.8, kH);
    return a;
}
}  // namespace

TEST(Differential, OpenBalancesTheTorque) {
    DifferentialParams open;
    const AxleWheels a = splitAxle();
    const AxleSpins s = axleSpins(open, a, 400.0);
    EXPECT_DOUBLE_EQ(s.moved, 0.0);
    EXPECT_DOUBLE_EQ(s.left, a.left.spin(400.0));
    EXPECT_DOUBLE_EQ(s.right, a.right.spin(400.0));
    EXPECT_GT(s.left - a.left.w0, s.right - a.right.w0);  // the free wheel spins up more
}

TEST(Differential, LockedKeepsTheWheelsTogether) {
    DifferentialParams locked{DifferentialType::Locked};
    const AxleWheels a = splitAxle();
    const AxleSpins s = axleSpins(locked, a, 400.0);
    EXPECT_NEAR(s.left, s.right, 1e-9);
    EXPECT_LT(s.moved, 0.0);  // from the faster (left) wheel to the slower
}

TEST(Differential, LimitedSlipLocksUpToItsLockingTorqueAndSlipsPastIt) {
    const AxleWheels a = splitAxle();
    const double need = -axleSpins(DifferentialParams{DifferentialType::Locked}, a, 400.0).moved;
    // Preload 50 N·m + 0.3 of the 800 N·m through it = 290 N·m.
    DifferentialParams lsd{DifferentialType::LimitedSlip, 0.3, 50.0};
    const AxleSpins s = axleSpins(lsd, a, 400.0);
    if (need > 290.0) {
        EXPECT_NEAR(s.moved, -290.0, 1e-9);
        EXPECT_GT(s.left, s.right);  // still slipping, less than open
        EXPECT_LT(s.left - s.right, axleSpins(DifferentialParams{}, a, 400.0).left - axleSpins(DifferentialParams{}, a, 400.0).right);
    } else {
        EXPECT_NEAR(s.left, s.right, 1e-9);
    }
    // A big enough bias locks it.
    DifferentialParams strong{DifferentialType::LimitedSlip, 1.0, 1.0e5};
    const AxleSpins l = axleSpins(strong, a, 400.0);
    EXPECT_NEAR(l.left, l.right, 1e-9);
}

TEST(Differential, ViscousMovesTorqueInProportionToTheSpinDifference) {
    DifferentialParams visc{DifferentialType::Viscous, 0.0, 0.0, 50.0};
    const AxleWheels a = splitAxle();
    const AxleSpins s = axleSpins(visc, a, 400.0);
    EXPECT_NEAR(s.moved, -50.0 * (s.left - s.right), 1e-9);
    const AxleSpins o = axleSpins(DifferentialParams{}, a, 400.0);
    EXPECT_LT(s.left - s.right, o.left - o.right);
    EXPECT_GT(s.left - s.right, 0.0);
}

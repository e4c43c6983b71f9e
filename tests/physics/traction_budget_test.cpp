#include "traction/physics/traction_budget.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace traction::physics;

TEST(TractionBudget, AdhesionIsTyreTimesRoad) {
    EXPECT_NEAR(adhesion(1.2, 0.85), 1.02, 1e-12);
    EXPECT_NEAR(adhesion(1.2, 0.1), 0.12, 1e-12);
    EXPECT_NEAR(maxTyreForce(1.02, 5000.0), 5100.0, 1e-9);
    EXPECT_NEAR(maxTyreAcceleration(1.02), 1.02 * 9.81, 1e-12);
    EXPECT_NEAR(maxTyreAcceleration(1.02, 0.1), 1.02 * 9.81 * std::cos(0.1), 1e-12);
}

TEST(FrictionCircle, LeavesDemandsWithinBudgetAlone) {
    const BudgetResult r = applyFrictionCircle({3000.0, 4000.0}, 5000.0);  // |d| = 5000
    EXPECT_FALSE(r.saturated);
    EXPECT_EQ(r.force.x, 3000.0);
    EXPECT_EQ(r.force.y, 4000.0);
    const BudgetResult small = applyFrictionCircle({-100.0, 20.0}, 5000.0);
    EXPECT_FALSE(small.saturated);
    EXPECT_EQ(small.force.x, -100.0);
}

TEST(FrictionCircle, ScalesOutOfBudgetDemandsOntoTheCircle) {
    const BudgetResult r = applyFrictionCircle({6000.0, 8000.0}, 5000.0);  // |d| = 10000
    EXPECT_TRUE(r.saturated);
    EXPECT_NEAR(r.force.length(), 5000.0, 1e-9);
    EXPECT_NEAR(r.force.x, 3000.0, 1e-9);  // ratio 0.5 on both axes: direction kept
    EXPECT_NEAR(r.force.y, 4000.0, 1e-9);
    // Braking plus a left turn.
    const BudgetResult b = applyFrictionCircle({-9000.0, 1000.0}, 1200.0);
    EXPECT_TRUE(b.saturated);
    EXPECT_NEAR(b.force.length(), 1200.0, 1e-9);
    EXPECT_NEAR(b.force.y / b.force.x, 1000.0 / -9000.0, 1e-12);
}

TEST(FrictionCircle, ZeroBudgetGivesZeroForce) {
    const BudgetResult r = applyFrictionCircle({100.0, 0.0}, 0.0);
    EXPECT_TRUE(r.saturated);
    EXPECT_EQ(r.force.x, 0.0);
}

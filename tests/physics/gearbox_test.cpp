#include "traction/physics/gearbox.hpp"

#include <gtest/gtest.h>

#include "traction/physics/constants.hpp"

using namespace traction::physics;

static const std::vector<double> kBoxsterGears = {3.82, 2.20, 1.52, 1.22, 1.02, 0.84};

TEST(Gearbox, BoxsterTopSpeedPerGearMatchesThesisTable2) {
    // Thesis tab. 2 at 7200 rpm with r = 0.3186 m and G = 3.44 (rounded there to 0.1 km/h).
    const double expected_kmh[] = {65.8, 114.3, 165.4, 206.0, 246.4, 299.3};
    const auto speeds = topSpeedPerGear(kBoxsterGears, 3.44, 0.3186, 7200.0);
    ASSERT_EQ(speeds.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_NEAR(mpsToKmh(speeds[i]), expected_kmh[i], 0.15) << "gear " << i + 1;
}

TEST(Gearbox, WheelTorqueAndTraction) {
    // 268 N·m in the buggy's first gear: 268·4.15·4.06 = 4515.5 N·m at the axle.
    EXPECT_NEAR(wheelTorque(268.0, 4.15, 4.06), 4515.532, 1e-3);
    EXPECT_NEAR(tractionForce(4515.532, 0.38), 11882.98, 0.01);
}

TEST(Gearbox, RpmAndWheelSpeedAreInverse) {
    const double w = wheelSpeedFromRpm(3200.0, 2.37, 4.06);
    EXPECT_NEAR(w, 2.0 * kPi * 3200.0 / (60.0 * 2.37 * 4.06), 1e-12);
    EXPECT_NEAR(rpmFromWheelSpeed(w, 2.37, 4.06), 3200.0, 1e-9);
    EXPECT_NEAR(roadSpeedFromRpm(3200.0, 2.37, 4.06, 0.38), w * 0.38, 1e-12);
}

TEST(Gearbox, ShiftKeepsRoadSpeed) {
    // Thesis §2.1.2.3: rpm_new = rpm_old·g_new/g_old. Buggy 1→2 at 6000 rpm.
    const double after = rpmAfterShift(6000.0, 4.15, 2.37);
    EXPECT_NEAR(after, 6000.0 * 2.37 / 4.15, 1e-9);
    EXPECT_NEAR(after, 3426.5, 0.1);
    EXPECT_NEAR(roadSpeedFromRpm(6000.0, 4.15, 4.06, 0.38),
                roadSpeedFromRpm(after, 2.37, 4.06, 0.38), 1e-9);
    // Down-shifting raises rpm.
    EXPECT_GT(rpmAfterShift(2000.0, 1.56, 2.37), 2000.0);
}

TEST(Gearbox, AutomaticShiftThresholds) {
    // Buggy: up above 6000, down below 1650 (thesis §4.5).
    EXPECT_EQ(autoShiftDecision(6001.0, 1, 6, 6000.0, 1650.0), +1);
    EXPECT_EQ(autoShiftDecision(6000.0, 1, 6, 6000.0, 1650.0), 0);
    EXPECT_EQ(autoShiftDecision(1649.0, 3, 6, 6000.0, 1650.0), -1);
    EXPECT_EQ(autoShiftDecision(3000.0, 3, 6, 6000.0, 1650.0), 0);
    // No gear above the top or below the first.
    EXPECT_EQ(autoShiftDecision(6500.0, 6, 6, 6000.0, 1650.0), 0);
    EXPECT_EQ(autoShiftDecision(900.0, 1, 6, 6000.0, 1650.0), 0);
}

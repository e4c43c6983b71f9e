// Getting out: a car started facing a wall, or in a mud pit, backs out,
// turns and finishes its lap.
#include <gtest/gtest.h>

#include "drive_helpers.hpp"
#include "traction/physics/constants.hpp"

namespace traction {
namespace {

TEST(Recovery, ACarStartedFacingAWallGetsOutAndLaps) {
    // City's south street, nose 1.5 m from the south wall.
    const Pose start{{80.0, 3.9}, physics::degToRad(-90.0)};
    const test::SoloRun run = test::driveSolo("city", 1, 60.0, 150.0, &start);
    EXPECT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LT(run.stuck_s, 5.0);
}

TEST(Recovery, ACarStartedFacingTheWrongWayTurnsRound) {
    const Pose start{{80.0, 12.0}, physics::degToRad(180.0)};
    const test::SoloRun run = test::driveSolo("city", 1, 60.0, 150.0, &start);
    EXPECT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LT(run.stuck_s, 5.0);
}

TEST(Recovery, ACarStartedInAMudPitGetsOutAndLaps) {
    // The mud band level's pit on the north straight, across the road.
    const Pose start{{150.0, 144.0}, physics::degToRad(-90.0)};
    const test::SoloRun run = test::driveSolo("mud_band", 1, 60.0, 150.0, &start);
    EXPECT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LT(run.stuck_s, 5.0);
}

}  // namespace
}  // namespace traction

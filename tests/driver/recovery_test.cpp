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
    EXPECT_LE(run.stuck_s, 5.0);
}

TEST(Recovery, ACarStartedFacingTheWrongWayTurnsRound) {
    // (Turning round in a 24 m street is a three-point turn: its backing
    // out counts as time stuck, about 5 s of it.)
    const Pose start{{80.0, 12.0}, physics::degToRad(180.0)};
    const test::SoloRun run = test::driveSolo("city", 1, 60.0, 150.0, &start);
    EXPECT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LE(run.stuck_s, 8.0);
}

TEST(Recovery, ACarStartedInAMudPitGetsOutAndLaps) {
    // The mud band level's pit on the north straight (5 m round), the car
    // across the road with its driven (rear) wheels in the mud. (Wholly in
    // the built-in mud, rolling resistance 0.2 against a driven axle's
    // 0.3·1.2·0.52 of grip, a buggy cannot move at all in today's physics:
    // 0.03 m/s at full throttle either way, so no way out exists there.)
    const Pose start{{150.0, 148.2}, physics::degToRad(90.0)};
    const test::SoloRun run = test::driveSolo("mud_band", 1, 60.0, 150.0, &start);
    EXPECT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LE(run.stuck_s, 5.0);
}

TEST(Recovery, ACarStartedWhollyInAMudPitDrivesOutAndLaps) {
    // Offroad's mud pit on the line (7 m round), the car at its centre, all
    // four wheels in the mud and facing across the lap: since issue 20 mud
    // (rolling resistance 0.10, sliding at its peak) lets a car creep out,
    // and the driver feels for the grip with the throttle.
    const Pose start{{250.0, 235.0}, physics::degToRad(90.0)};
    const test::SoloRun run = test::driveSolo("offroad", 1, 60.0, 150.0, &start);
    EXPECT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LE(run.stuck_s, 5.0);
}

TEST(Recovery, ACarStartedAcrossTheNarrowRoadTurnsInLegsAndLaps) {
    // The narrow level's start straight is 12 m wide and the buggy 3.9 m
    // long: across it, facing the wall, one reverse does not turn it round.
    const Pose start{{100.0, 30.0}, physics::degToRad(90.0)};
    const test::SoloRun run = test::driveSolo("narrow_obstacles", 1, 60.0, 150.0, &start);
    EXPECT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LE(run.stuck_s, 5.0);  // 3.0 s measured
}

TEST(Recovery, ACarStartedFacingTheEndOfADeadEndStreetGetsOutAndLaps) {
    // tests/driver/levels' dead_end: the side street is 8 m wide, the
    // buggy's full-lock circle 10.7 m: no turning in it. The car starts 4 m
    // from its end facing it; the racing line is 25 m away round the corner.
    const Pose start{{104.0, 16.0}, physics::degToRad(-90.0)};
    const test::SoloRun run = test::driveSolo("dead_end", 1, 60.0, 150.0, &start);
    ASSERT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LE(run.stuck_s, 20.0);  // 16.2 s measured (backing 26 m out of the street counts)
    EXPECT_LE(run.wall_contacts, 2);
}

TEST(Recovery, ACarFacingBackwardsOnIceTurnsRoundWithinTwentySeconds) {
    // ice_hairpin's hairpin (ice, 16 m wide), the car on its centre facing
    // back the way the lap comes: it turns round (a many-point turn) and laps.
    const Pose start{{282.0, 62.0}, physics::degToRad(-90.0)};
    const test::SoloRun run = test::driveSolo("ice_hairpin", 1, 60.0, 150.0, &start);
    ASSERT_EQ(run.laps_s.size(), 1u) << "stuck " << run.stuck_s << " s";
    EXPECT_LT(run.stuck_s, 20.0);  // 1.7 s measured: it slides round on the throttle (it took 113-388 s)
}

}  // namespace
}  // namespace traction

// One AI car laps each bundled level and each test level (none of those has
// a driving line) near the limit: its best flying lap within 5 % of the
// speed plan's prediction (computed, never a lap time of today's physics
// written down); on city at least 10 % faster than the autopilot; the same
// lap at 60 and 120 Hz; rain makes it plan again at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drive_helpers.hpp"
#include "traction/physics/constants.hpp"
#include "traction/speed_plan.hpp"

namespace traction {
namespace {

using test::driveSolo;

class BestLap : public ::testing::TestWithParam<const char*> {};

TEST_P(BestLap, IsWithinFivePercentOfThePrediction) {
    const test::SoloRun run = driveSolo(GetParam(), 3);
    ASSERT_EQ(run.laps_s.size(), 3u) << GetParam() << ": stuck " << run.stuck_s << " s";
    const double best = run.bestFlyingLap();
    EXPECT_NEAR(best, run.predicted_s, 0.05 * run.predicted_s)
        << GetParam() << ": best lap " << best << " s, predicted " << run.predicted_s << " s";
    EXPECT_LE(run.stuck_s, 5.0);
}

INSTANTIATE_TEST_SUITE_P(Levels, BestLap,
                         ::testing::Values("city", "offroad", "snow", "twisty", "mud_band", "ice_hairpin",
                                           "narrow_obstacles", "tight_hairpin"));

// A hairpin tighter than the car's turning circle on the inside (10 m on
// the centre, the inner wall at 5 m; the buggy turns no tighter than 10.7 m
// at full lock): the line takes the outside, never bending tighter than the
// car can steer (before: 8.1 m at the apex, a lap 4.7 % over a prediction
// the car could not drive), and the car laps it without touching a wall.
TEST(TightHairpin, TheLineFitsTheCarsTurningCircleAndNoLapTouchesAWall) {
    auto level = std::make_shared<const LevelDef>(loadLevel(test::levelPath("tight_hairpin")));
    auto def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    const auto course = computeCourse(*level, *def);
    const double kinematic_radius = def->body.wheelbase() / std::tan(physics::degToRad(def->steering.max_angle_deg));
    double tightest = 1e9;
    for (double k : course->line.curvature) tightest = std::min(tightest, 1.0 / std::max(1e-9, std::fabs(k)));
    EXPECT_GE(tightest, 0.98 * kinematic_radius) << "the line's tightest bend, m";
    const test::SoloRun run = driveSolo("tight_hairpin", 3);
    ASSERT_EQ(run.laps_s.size(), 3u) << "stuck " << run.stuck_s << " s";
    EXPECT_EQ(run.wall_contacts, 0);
    EXPECT_NEAR(run.bestFlyingLap(), run.predicted_s, 0.05 * run.predicted_s);
}

TEST(BestLap, OnCityItBeatsTheAutopilotByTenPercent) {
    // The autopilot's lap of city with the buggy (issue 19: 70.67 s).
    const double autopilot_s = 70.67;
    const test::SoloRun run = driveSolo("city", 2);
    ASSERT_EQ(run.laps_s.size(), 2u);
    EXPECT_LT(run.bestFlyingLap(), 0.9 * autopilot_s);
    EXPECT_EQ(run.wall_contacts, 0);
}

TEST(BestLap, IsTheSameAt60And120Hz) {
    const double at60 = driveSolo("city", 2, 60.0).bestFlyingLap();
    const double at120 = driveSolo("city", 2, 120.0).bestFlyingLap();
    ASSERT_GT(at60, 0.0);
    ASSERT_GT(at120, 0.0);
    EXPECT_NEAR(at120, at60, 0.02 * at60);
}

TEST(Rain, TheDriverPlansForTheWetRoadAtOnceAndHitsNoWall) {
    SurfaceDef wet = builtinSurface("wet_asphalt");
    wet.name = "asphalt";
    std::uint64_t rained_at = 0;
    const test::SoloRun dry = driveSolo("city", 3);
    const test::SoloRun rain = driveSolo("city", 3, 60.0, 400.0, nullptr, {}, [&](World& w, std::uint64_t t) {
        // Rain once the first lap is done.
        if (rained_at == 0 && w.progress(w.vehicles()[0]).laps >= 1) {
            w.setSurface("asphalt", wet);
            rained_at = t;
        }
    });
    ASSERT_GT(rained_at, 0u);
    ASSERT_EQ(rain.laps_s.size(), 3u);
    EXPECT_GE(rain.replans, 1);
    EXPECT_EQ(dry.wall_contacts, 0);
    EXPECT_EQ(rain.wall_contacts, 0);
    // Slower in the wet, as planned for.
    EXPECT_GT(rain.laps_s[2], dry.laps_s[2] + 1.0);
}

TEST(Rain, SetSurfaceChangesThePlanWithinATick) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    World world(level);
    const VehicleId id = world.addVehicle(def, world.spawnPose(0));
    RaceDriver driver(computeCourse(*level, *def));
    for (int t = 0; t < 120; ++t) {
        world.setInput(id, driver.drive(world, id));
        world.step();
    }
    const double dry = driver.plan().lap_time_s;
    EXPECT_EQ(driver.replans(), 0);
    SurfaceDef wet = builtinSurface("wet_asphalt");
    wet.name = "asphalt";
    world.setSurface("asphalt", wet);
    world.setInput(id, driver.drive(world, id));
    EXPECT_EQ(driver.replans(), 1);
    EXPECT_GT(driver.plan().lap_time_s, dry * 1.05);
}

}  // namespace
}  // namespace traction

// Standings from a World: the position rule (finishers by their finish,
// then checkpoints passed, then the distance to the next one) on a straight
// level whose three checkpoints are one lap.
#include <gtest/gtest.h>

#include <memory>

#include "traction/level_io.hpp"
#include "traction/race/standings.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

// A straight road east; checkpoints across it at x = 20, 40 and 60, so
// crossing the third completes a lap.
std::shared_ptr<const LevelDef> straightLevel() {
    return std::make_shared<const LevelDef>(loadLevelText(R"({
      "format": "traction-level", "version": 1, "name": "straight",
      "regions": [{"surface": "asphalt", "rect": {"center": [100, 0], "size": [300, 40]}}],
      "spawns": [{"position": [0, 4], "heading_deg": 0}, {"position": [-8, -4], "heading_deg": 0}],
      "checkpoints": [{"a": [20, -20], "b": [20, 20]}, {"a": [40, -20], "b": [40, 20]},
                      {"a": [60, -20], "b": [60, 20]}]
    })", "straight.json"));
}

struct Race {
    std::shared_ptr<const LevelDef> level = straightLevel();
    World world{level};
    std::shared_ptr<const VehicleDef> buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    VehicleId a = world.addVehicle(buggy, world.spawnPose(0));
    VehicleId b = world.addVehicle(buggy, world.spawnPose(1));
    void drive(double throttle_a, double throttle_b, int ticks, race::Standings& s) {
        DriverInput in;
        for (int t = 0; t < ticks; ++t) {
            in.throttle = throttle_a;
            world.setInput(a, in);
            in.throttle = throttle_b;
            world.setInput(b, in);
            world.step();
            s.update(world);
        }
    }
};

TEST(Standings, TheCarAheadLeadsAndPositionsCountFromOne) {
    Race r;
    race::Standings s(r.level, {1});
    s.update(r.world);
    ASSERT_EQ(s.cars().size(), 2u);
    EXPECT_EQ(s.cars()[0].position, 1);  // 20 m from checkpoint 0's middle, against 28.3 m
    EXPECT_EQ(s.cars()[1].position, 2);
    // b alone drives: it passes checkpoint 0 and leads on checkpoints passed.
    r.drive(0.0, 1.0, 240, s);
    ASSERT_GE(r.world.progress(r.b).next_checkpoint, 1);
    EXPECT_EQ(s.order().front(), 1u);
    EXPECT_EQ(s.cars()[1].position, 1);
    EXPECT_EQ(s.cars()[0].position, 2);
}

TEST(Standings, AFinisherKeepsItsPlaceByItsFinish) {
    Race r;
    race::Standings s(r.level, {1});
    r.drive(0.0, 1.0, 600, s);  // b crosses all three: the race's one lap
    ASSERT_GE(r.world.progress(r.b).laps, 1);
    const race::CarStanding& b = s.cars()[1];
    EXPECT_TRUE(b.finished);
    EXPECT_EQ(b.laps, 1);
    EXPECT_EQ(b.finish_tick, r.world.progress(r.b).lap_start_tick);
    EXPECT_GT(b.finish_tick, 0u);
    EXPECT_EQ(b.position, 1);
    EXPECT_FALSE(s.cars()[0].finished);
}

TEST(Standings, CarsAddedAndRemovedAreTakenInAndDropped) {
    Race r;
    race::Standings s(r.level);
    s.update(r.world);
    r.world.removeVehicle(r.a);
    s.update(r.world);
    ASSERT_EQ(s.cars().size(), 1u);
    EXPECT_EQ(s.cars()[0].vehicle, r.b);
    EXPECT_EQ(s.cars()[0].position, 1);
}

TEST(Standings, RefusesNoLevelAndNegativeLaps) {
    EXPECT_THROW(race::Standings(nullptr), std::invalid_argument);
    EXPECT_THROW(race::Standings(straightLevel(), {-1}), std::invalid_argument);
}

}  // namespace
}  // namespace traction

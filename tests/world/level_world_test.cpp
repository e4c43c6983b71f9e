// A World built from a level: painted surfaces under the wheels, walls,
// props, and checkpoint and lap events with their ticks.
#include <gtest/gtest.h>

#include "drive_helpers.hpp"
#include "traction/level_io.hpp"

using namespace traction;
using namespace traction::test;

namespace {

// A 200 m strip: asphalt, ice on its left half from x = 100; two checkpoints
// across it and a dynamic barrel in the way.
const char* kStrip = R"({
  "format": "traction-level", "version": 1, "name": "strip",
  "default_surface": "asphalt",
  "regions": [
    { "surface": "ice", "rect": { "center": [150, 10], "size": [100, 20], "angle_deg": 0 } }
  ],
  "walls": [ { "points": [[-20, -20], [260, -20], [260, 40], [-20, 40]], "loop": true } ],
  "obstacles": [ { "circle": { "center": [60, -8], "radius": 0.4 }, "mass": 30 } ],
  "spawns": [ { "position": [0, 0], "heading_deg": 0 }, { "position": [0, -8], "heading_deg": 0 } ],
  "checkpoints": [ { "a": [50, -20], "b": [50, 40] }, { "a": [120, -20], "b": [120, 40] } ]
})";

std::shared_ptr<const LevelDef> strip() {
    return std::make_shared<const LevelDef>(loadLevelText(kStrip, "strip.json"));
}

}  // namespace

TEST(LevelWorld, SpawnsAndPaintedSurfacesUnderEachWheel) {
    World w(strip());
    ASSERT_NE(w.level(), nullptr);
    const Pose p = w.spawnPose(1);
    EXPECT_NEAR(p.position.y, -8.0, 1e-12);
    EXPECT_THROW(w.spawnPose(2), std::out_of_range);
    // Straddling the ice's edge (y = 0): left wheels on ice, right on asphalt.
    const VehicleId id = w.addVehicle(bundled("buggy"), Pose{{150.0, 0.0}, 0.0});
    w.step();
    const auto& t = w.state(id).tyres;
    EXPECT_EQ(t[kFrontLeft].surface->name, "ice");
    EXPECT_EQ(t[kRearLeft].surface->name, "ice");
    EXPECT_EQ(t[kFrontRight].surface->name, "asphalt");
    EXPECT_EQ(t[kRearRight].surface->name, "asphalt");
}

TEST(LevelWorld, CheckpointAndLapEventsCarryTheirTick) {
    World w(strip());
    const VehicleId id = w.addVehicle(bundled("buggy"), w.spawnPose(0));
    DriverInput in;
    in.throttle = 1.0;
    w.setInput(id, in);
    std::vector<WorldEvent> seen;
    for (int i = 0; i < 60 * 15 && seen.size() < 2; ++i) {
        w.step();
        for (const WorldEvent& e : w.events()) {
            seen.push_back(e);
            EXPECT_EQ(e.tick, w.tick());
        }
    }
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0].kind, WorldEvent::Kind::Checkpoint);
    EXPECT_EQ(seen[0].checkpoint, 0);
    EXPECT_EQ(seen[1].kind, WorldEvent::Kind::Lap);  // the last checkpoint completes a lap
    EXPECT_EQ(seen[1].laps, 1);
    EXPECT_EQ(w.progress(id).laps, 1);
    EXPECT_EQ(w.progress(id).next_checkpoint, 0);
    EXPECT_GT(seen[1].tick, seen[0].tick);
    // The crossing tick is when the centre of mass passed x = 50.
    w.step();
    EXPECT_TRUE(w.events().empty());
}

TEST(LevelWorld, APropIsPushedAndSlidesToRest) {
    World w(strip());
    ASSERT_EQ(w.props().size(), 1u);
    const VehicleId id = w.addVehicle(bundled("buggy"), w.spawnPose(1));  // lined up with the barrel
    DriverInput in;
    in.throttle = 0.6;
    w.setInput(id, in);
    for (int i = 0; i < 60 * 8; ++i) w.step();
    in.throttle = 0.0;
    in.brake = 1.0;
    w.setInput(id, in);
    for (int i = 0; i < 60 * 10; ++i) w.step();
    const World::PropState barrel = w.props()[0];
    EXPECT_GT(barrel.position.x, 62.0);  // knocked along
    EXPECT_LT(Vec2{barrel.velocity}.length(), 0.05);  // and friction stopped it
}

TEST(LevelWorld, OuterWallKeepsTheCarIn) {
    World w(strip());
    const VehicleId id = w.addVehicle(bundled("buggy"), Pose{{200.0, 0.0}, 0.0});
    DriverInput in;
    in.throttle = 1.0;
    w.setInput(id, in);
    for (int i = 0; i < 60 * 10; ++i) w.step();
    // However it ends up against the wall, all of it stays inside.
    EXPECT_LT(w.state(id).position.x, 260.0 - 1.0);
    for (const TyreState& t : w.state(id).tyres) EXPECT_LT(t.position.x, 260.0);
}

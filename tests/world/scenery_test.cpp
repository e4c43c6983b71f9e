// Scenery is drawn, never simulated: a World built from a level with
// scenery steps bit for bit as one built from the same level without it.
#include <gtest/gtest.h>

#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

TEST(Scenery, SceneryNeverTouchesPhysics) {
    // The same level with and without its scenery, a car driven through the
    // tree's place: the same state hash, tick for tick.
    const LevelDef with = loadLevelText(R"({"format": "traction-level", "version": 1,
      "walls": [{"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "loop": true}],
      "spawns": [{"position": [50, 50]}], "scenery": [
        {"kind": "tree", "position": [70, 50], "scale": 3}, {"kind": "building", "position": [60, 50]},
        {"kind": "stand", "position": [80, 52], "rotation_deg": 90}, {"kind": "tyre_stack", "position": [65, 49]}]})",
                                        "with.json");
    LevelDef without = with;
    without.scenery.clear();
    World a(std::make_shared<const LevelDef>(with)), b(std::make_shared<const LevelDef>(without));
    const auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    const VehicleId ca = a.addVehicle(buggy, a.spawnPose(0)), cb = b.addVehicle(buggy, b.spawnPose(0));
    DriverInput in;
    in.throttle = 1.0;
    for (int t = 0; t < 240; ++t) {
        a.setInput(ca, in);
        b.setInput(cb, in);
        a.step();
        b.step();
        ASSERT_EQ(a.stateHash(), b.stateHash()) << "tick " << t;
    }
    // And the car went through where the pieces are drawn (x 60..80).
    EXPECT_GT(a.state(ca).position.x, 80.0);
}

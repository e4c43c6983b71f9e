// Steady state allocates nothing (issue 11): the event lists are cleared,
// not freed, so once they have held a tick's most a World's step allocates
// nothing of traction's (Box2D's own pool, b2Alloc, is malloc and not
// counted here). This file replaces the global operator new to count
// allocations, so it is a test binary of its own (world_alloc_tests).
#include <gtest/gtest.h>

#include <memory>

#include "../allocation_counter.hpp"
#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"


TEST(WorldAllocation, AStepWithImpactsSurfaceChangesAndTriggersAllocatesNothing) {
    using namespace traction;
    const char* text = R"({
      "format": "traction-level", "version": 1, "name": "Pen", "default_surface": "asphalt",
      "regions": [{"name": "mud", "surface": "mud", "polygon": [[0, -20], [20, -20], [20, 20], [0, 20]]}],
      "walls": [{"points": [[-20, -20], [20, -20], [20, 20], [-20, 20]], "loop": true}],
      "obstacles": [{"circle": {"center": [5, 5], "radius": 0.5}, "mass": 30}],
      "spawns": [{"position": [-10, 0], "heading_deg": 0}],
      "triggers": [{"name": "mud", "polygon": [[0, -20], [20, -20], [20, 20], [0, 20]]},
                   {"name": "west", "rect": {"center": [-10, 0], "size": [20, 40]}}]
    })";
    World w(std::make_shared<const LevelDef>(parseLevelText(text, "pen.json")));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    for (int i = 0; i < 6; ++i) {
        // The fifth on the prop, on purpose: an impact from the first step.
        const VehicleId id = w.addVehicle(buggy, Pose{{-12.0 + 4.0 * i, -8.0 + 3.0 * i}, 0.7 * i}, World::Placement::Overlap);
        DriverInput in;
        in.throttle = 0.8;
        in.steer = i % 2 ? 0.6 : -0.4;
        w.setInput(id, in);
    }
    const WorldSnapshot start = w.saveState();
    std::size_t contacts = 0, changes = 0, ends = 0, hits = 0, triggers = 0;
    for (int i = 0; i < 600; ++i) w.step();
    // The same 600 ticks again: the lists have held this run's most.
    w.restoreState(start);
    const long before = traction::test::allocations();
    for (int i = 0; i < 600; ++i) {
        w.step();
        contacts += w.contacts().size();
        changes += w.surfaceChanges().size();
        ends += w.contactEnds().size();
        hits += w.contactHits().size();
        triggers += w.triggerEvents().size();
    }
    EXPECT_EQ(traction::test::allocations() - before, 0);
    EXPECT_GT(contacts, 5u) << "cars hit the walls, each other and the barrel";
    EXPECT_GT(changes, 8u) << "and drive in and out of the mud";
    EXPECT_GT(ends, 5u) << "and part again";
    EXPECT_GT(hits, 5u);
    EXPECT_GT(triggers, 8u) << "the mud is a trigger too";
}

// RaceDriver::drive allocates nothing per tick, with rivals to look at and
// after the grip changed (it plans again in place).
#include <gtest/gtest.h>

#include <memory>

#include "../allocation_counter.hpp"
#include "traction/level_io.hpp"
#include "traction/race_driver.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

TEST(DriverAllocation, DriveAllocatesNothingPerTick) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    World world(level);
    std::vector<VehicleId> ids;
    for (int i = 0; i < 4; ++i) ids.push_back(world.addVehicle(def, world.spawnPose(i)));
    auto course = computeCourse(*level, *def);
    std::vector<RaceDriver> drivers;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        drivers.emplace_back(course, RaceDriverConfig{1.0, i});
        drivers.back().setRivals(ids);
    }
    std::vector<DriverInput> in(ids.size());
    auto tick = [&] {
        for (std::size_t i = 0; i < ids.size(); ++i) in[i] = drivers[i].drive(world, ids[i]);
        for (std::size_t i = 0; i < ids.size(); ++i) world.setInput(ids[i], in[i]);
        world.step();
    };
    for (int t = 0; t < 120; ++t) tick();  // the World's own buffers settle
    long drive_allocs = 0;
    SurfaceDef wet = builtinSurface("wet_asphalt");
    wet.name = "asphalt";
    for (int t = 0; t < 600; ++t) {
        if (t == 300) world.setSurface("asphalt", wet);
        const long before = test::allocations();
        for (std::size_t i = 0; i < ids.size(); ++i) in[i] = drivers[i].drive(world, ids[i]);
        drive_allocs += test::allocations() - before;
        for (std::size_t i = 0; i < ids.size(); ++i) world.setInput(ids[i], in[i]);
        world.step();
    }
    EXPECT_EQ(drive_allocs, 0);
    EXPECT_GE(drivers[0].replans(), 1);
}

// A whole race tick (every driver, then the World's step), eight cars of
// mixed skill on city's grid from the start through the pack's first
// bends: the drivers allocate nothing after the first seconds. (The World's
// step does, now and then, in a pack: 6 allocations in 1,020 ticks, where
// cars first come together — its lists growing to a new most, as
// world_alloc_tests allows before its steady state. Not held here.)
TEST(DriverAllocation, ARaceTickOfEightCarsAllocatesNothing) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    World world(level);
    auto course = computeCourse(*level, *def);
    std::vector<VehicleId> ids;
    for (int i = 0; i < 8; ++i) {
        Pose p = world.spawnPose(i % 4);
        p.position.x -= 15.0 * (i / 4);  // (a second row behind the spawns, where a car fits)
        ids.push_back(world.addVehicle(def, p, World::Placement::Nearest));
    }
    std::vector<RaceDriver> drivers;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        drivers.emplace_back(course, RaceDriverConfig{0.5 + 0.07 * static_cast<double>(i), i});
        drivers.back().setRivals(ids);
    }
    std::vector<DriverInput> in(ids.size());
    long drive_allocs = 0;
    for (int t = 0; t < 1200; ++t) {
        const long before = test::allocations();
        for (std::size_t i = 0; i < ids.size(); ++i) in[i] = drivers[i].drive(world, ids[i]);
        const long driven = test::allocations();
        for (std::size_t i = 0; i < ids.size(); ++i) world.setInput(ids[i], in[i]);
        world.step();
        if (t >= 180) drive_allocs += driven - before;  // (the first replans size their buffers)
    }
    EXPECT_EQ(drive_allocs, 0);
    double moved = 0.0;
    for (VehicleId id : ids) moved += world.state(id).speed_mps;
    EXPECT_GT(moved, 8 * 10.0);  // (a race under way, not a parked field)
}

}  // namespace
}  // namespace traction

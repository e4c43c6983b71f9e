// The AI drivers as state (docs/ai.md, "Rollback"): a driver restored from
// its bytes drives on exactly as the one that saved; a DriverSet travels in
// the World's state bytes and resumes a race with bots bit for bit in a fresh
// World; bad bytes are refused by name with nothing changed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "traction/driver_set.hpp"
#include "traction/level_io.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"

using namespace traction;

namespace {

struct Field {
    std::shared_ptr<const LevelDef> level = std::make_shared<const LevelDef>(loadLevel("city"));
    std::shared_ptr<const VehicleDef> buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    std::shared_ptr<CourseCache> courses = std::make_shared<CourseCache>(level);
    std::unique_ptr<World> world;
    DriverSet bots{courses};
    explicit Field(int cars = 4, bool add_cars = true) {
        WorldConfig c;
        c.neutral_saves = true;
        world = std::make_unique<World>(level, c);
        if (!add_cars) return;
        for (int i = 0; i < cars; ++i) {
            const VehicleId id = world->addVehicle(buggy, world->spawnPose(i));
            RaceDriverConfig dc;
            dc.skill = 0.5 + 0.15 * i;
            dc.seed = 7 + static_cast<std::uint64_t>(i);
            bots.add(*world, id, dc);
        }
    }
    /// The state hash after each tick from here to `to`; rain at tick 200.
    std::vector<std::uint64_t> run(std::uint64_t to) {
        std::vector<std::uint64_t> h;
        while (world->tick() < to) {
            if (world->tick() == 200) {
                SurfaceDef wet = builtinSurface("wet_asphalt");
                wet.name = "asphalt";
                world->setSurface("asphalt", wet);
            }
            bots.drive(*world);
            world->step();
            h.push_back(world->stateHash());
        }
        return h;
    }
};

}  // namespace

TEST(DriverState, ARestoredDriverDrivesAsTheOneThatSaved) {
    Field a;
    a.run(150);
    const WorldSnapshot snap = a.world->saveState();  // (neutral: changes nothing)
    std::vector<std::vector<std::uint8_t>> saved;
    for (std::size_t i = 0; i < a.bots.size(); ++i) saved.push_back(a.bots.driver(i).saveState());
    const std::vector<std::uint64_t> through = a.run(400);  // through the rain: the drivers replan
    EXPECT_GE(a.bots.driver(0).replans(), 1);
    // Back to tick 150: the World from its snapshot, each driver from its bytes.
    a.world->restoreState(snap);
    for (std::size_t i = 0; i < a.bots.size(); ++i) a.bots.driver(i).restoreState(saved[i].data(), saved[i].size());
    EXPECT_EQ(a.run(400), through);
    // And into drivers made fresh (other skill and seed: the bytes' win).
    a.world->restoreState(snap);
    for (std::size_t i = 0; i < a.bots.size(); ++i) {
        RaceDriver fresh(a.bots.driver(i).sharedCourse(), RaceDriverConfig{0.0, 99});
        fresh.restoreState(saved[i].data(), saved[i].size());
        EXPECT_EQ(fresh.config().skill, 0.5 + 0.15 * static_cast<double>(i));
        a.bots.driver(i) = fresh;
    }
    EXPECT_EQ(a.run(400), through);
    // A driver's state is small: well under the 2 KB a car and its driver may take.
    EXPECT_LT(saved[0].size(), 1024u) << saved[0].size();
}

TEST(DriverState, ARaceWithBotsResumesFromBytesInAFreshWorld) {
    Field a;
    a.run(120);
    const std::vector<std::uint8_t> bytes = a.bots.saveStateBytes(*a.world);
    const std::vector<std::uint64_t> through = a.run(420);
    // Another World, no cars, no drivers: all of it from the bytes.
    Field b(0, false);
    b.bots.restoreStateBytes(*b.world, bytes.data(), bytes.size());
    ASSERT_EQ(b.bots.size(), 4u);
    EXPECT_EQ(b.bots.cars(), a.bots.cars());
    EXPECT_EQ(b.run(420), through);
    // A World's own bytes (no extension) bring no drivers.
    Field c(0, false);
    const std::vector<std::uint8_t> plain = a.world->saveStateBytes();
    c.bots.restoreStateBytes(*c.world, plain.data(), plain.size());
    EXPECT_EQ(c.bots.size(), 0u);
}

TEST(DriverState, BadBytesAreRefusedByNameAndChangeNothing) {
    Field a;
    a.run(60);
    const std::vector<std::uint8_t> good = a.bots.driver(1).saveState();
    RaceDriver& d = a.bots.driver(2);
    const std::vector<std::uint8_t> before = d.saveState();
    auto refusal = [&](std::vector<std::uint8_t> b) {
        try {
            d.restoreState(b.data(), b.size());
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    auto truncated = good;
    truncated.resize(good.size() - 9);
    EXPECT_NE(refusal(truncated).find("RaceDriver::restoreState: truncated"), std::string::npos) << refusal(truncated);
    auto tag = good;
    tag[0] = 'X';
    EXPECT_NE(refusal(tag).find("the tag \"TRDV\" is missing"), std::string::npos);
    auto version = good;
    version[4] = 9;
    EXPECT_NE(refusal(version).find("version 9, this build reads versions 1 to 2"), std::string::npos);
    auto course = good;
    course[16] ^= 0x40;  // the course's fingerprint
    EXPECT_NE(refusal(course).find("another course"), std::string::npos) << refusal(course);
    auto skill = good;   // skill: the first number after the fingerprint
    const double two = 2.0;
    std::memcpy(skill.data() + 24, &two, 8);
    EXPECT_NE(refusal(skill).find("skill 2.000000 outside 0..1"), std::string::npos) << refusal(skill);
    auto nan = good;     // a number of its memory: its offset beside the line (after the config, then ticks, station, located, check_at)
    const double not_a_number = std::nan("");
    std::memcpy(nan.data() + 24 + 8 + 8 + 1 + 8 + 8 + 8 + 8 + 1 + 8, &not_a_number, 8);
    EXPECT_NE(refusal(nan).find("offset_m is nan"), std::string::npos) << refusal(nan);
    EXPECT_EQ(d.saveState(), before);  // every refusal left it as it was
    // A set's bytes naming a car the World has not.
    Field b(0, false);
    const std::vector<std::uint8_t> set = a.bots.saveBytes();
    try {
        b.bots.restoreBytes(*b.world, set.data(), set.size());
        FAIL() << "accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("which the World has not"), std::string::npos) << e.what();
    }
    EXPECT_EQ(b.bots.size(), 0u);
}

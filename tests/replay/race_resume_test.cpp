// A race saved part way and resumed (traction/race.hpp, Race::saveStateBytes
// and Race::resume; docs/ai.md "Rollback"): the World, its AI drivers and the
// race so far travel in the state bytes, so the resumed race ends at the
// state hash and with the results of the race played through, and its replay
// plays back to that hash.
#include <gtest/gtest.h>

#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"

using namespace traction;

namespace {

RaceConfig fourCars() {
    RaceConfig cfg;
    cfg.cars = 4;
    cfg.laps = 1;
    cfg.neutral_saves = true;
    cfg.skills = {0.2, 1.0, 0.6, 0.9};
    cfg.vehicles = {{"buggy", std::make_shared<const VehicleDef>(loadVehicle("buggy"))},
                    {"boxster_s", std::make_shared<const VehicleDef>(loadVehicle("boxster_s"))},
                    {"buggy", std::make_shared<const VehicleDef>(loadVehicle("buggy"))},
                    {"buggy_v8", std::make_shared<const VehicleDef>(loadVehicle("buggy_v8"))}};
    return cfg;
}

}  // namespace

TEST(RaceResume, EndsAsTheRacePlayedThrough) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    Race through("city", level, "buggy", buggy, fourCars());
    std::vector<std::uint8_t> bytes;
    while (!through.over()) {
        if (through.tick() == 1200) bytes = through.saveStateBytes();
        through.step();
    }
    ASSERT_FALSE(bytes.empty());
    const RaceResult a = through.result();
    ASSERT_TRUE(a.all_finished()) << raceTable(a);

    const std::unique_ptr<Race> resumed = Race::resume(bytes.data(), bytes.size());
    EXPECT_EQ(resumed->tick(), 1200u);
    EXPECT_EQ(resumed->config().skills, fourCars().skills);
    while (!resumed->over()) resumed->step();
    const RaceResult b = resumed->result();
    EXPECT_EQ(b.state_hash, a.state_hash);
    EXPECT_EQ(b.ticks, a.ticks);
    EXPECT_EQ(raceTable(b), raceTable(a));
    // The resumed race's replay is the whole race: from tick 0 to its hash.
    ASSERT_EQ(b.replay.cars.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(b.replay.cars[i].vehicle, a.replay.cars[i].vehicle);
    const std::string text = saveReplay(b.replay);
    const ReplayDef played = loadReplayText(text, "resumed.json", ".");
    EXPECT_EQ(played.neutral_saves, std::optional<bool>(true));
    EXPECT_EQ(runReplay(played).state_hash, a.state_hash);
}

TEST(RaceResume, RefusesStateBytesThatHoldNoRace) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    World w(level);
    w.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")), w.spawnPose(0));
    const std::vector<std::uint8_t> bytes = w.saveStateBytes();
    try {
        Race::resume(bytes.data(), bytes.size());
        FAIL() << "accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("Race::resume: the state bytes hold no race"), std::string::npos)
            << e.what();
    }
}

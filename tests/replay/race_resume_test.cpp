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
#include "traction/surface.hpp"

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

// Rain from the race's config (`traction race --rain-at`) and an aggression
// a car: the rain is a set_surface event in the replay for each surface
// with a wet twin (the city: asphalt, concrete, dirt) at the tick of its
// second, and both travel in the state bytes, saved before or after it fell.
TEST(RaceResume, TheRainAndTheAggressionsGoWithTheRaceAndItsReplay) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    RaceConfig cfg;
    cfg.cars = 2;
    cfg.laps = 1;
    cfg.neutral_saves = true;
    cfg.rain_at_s = 10.0;
    cfg.aggressions = {0.1, 0.9};
    Race through("city", level, "buggy", buggy, cfg);
    std::vector<std::uint8_t> before, after;
    while (!through.over()) {
        if (through.tick() == 300) before = through.saveStateBytes();
        if (through.tick() == 1200) after = through.saveStateBytes();
        through.step();
    }
    const RaceResult a = through.result();
    ASSERT_TRUE(a.all_finished()) << raceTable(a);
    std::vector<std::string> wet;
    for (const ReplayEvent& e : a.replay.events) {
        ASSERT_EQ(e.command.kind, WorldCommand::Kind::SetSurface);
        EXPECT_EQ(e.command.tick, 600u);
        EXPECT_EQ(e.command.values.name, e.command.surface);
        EXPECT_EQ(e.command.values.adhesion, builtinSurface("wet_" + e.command.surface).adhesion);
        wet.push_back(e.command.surface);
    }
    EXPECT_EQ(wet, (std::vector<std::string>{"asphalt", "concrete", "dirt"}));
    // Slower than dry: the lap is over a second longer.
    cfg.rain_at_s = -1.0;
    const RaceResult dry = runRace("city", level, "buggy", buggy, cfg);
    EXPECT_TRUE(dry.replay.events.empty());
    EXPECT_GT(a.cars[0].total_s, dry.cars[0].total_s + 1.0);
    for (const auto* bytes : {&before, &after}) {
        const std::unique_ptr<Race> resumed = Race::resume(bytes->data(), bytes->size());
        EXPECT_EQ(resumed->config().rain_at_s, 10.0);
        EXPECT_EQ(resumed->config().aggressions, (std::vector<double>{0.1, 0.9}));
        while (!resumed->over()) resumed->step();
        const RaceResult b = resumed->result();
        EXPECT_EQ(b.state_hash, a.state_hash);
        EXPECT_EQ(b.replay.events.size(), a.replay.events.size());
    }
    const ReplayDef played = loadReplayText(saveReplay(a.replay), "rain.json", ".");
    EXPECT_EQ(runReplay(played).state_hash, a.state_hash);
    // One aggression a car, each 0..1.
    cfg.aggressions = {0.5};
    EXPECT_THROW(runRace("city", level, "buggy", buggy, cfg), std::invalid_argument);
    cfg.aggressions = {0.5, 1.5};
    EXPECT_THROW(runRace("city", level, "buggy", buggy, cfg), std::invalid_argument);
}

// The racing line's margin (`traction race --line-margin`): every car's
// line is computed with it, and it travels in the state bytes (race part
// version 3), so the resumed race drives the same lines to the same hash.
TEST(RaceResume, TheLineMarginGoesWithTheRace) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    RaceConfig cfg;
    cfg.cars = 2;
    cfg.laps = 1;
    cfg.neutral_saves = true;
    cfg.line_margin_m = 2.5;
    Race through("city", level, "buggy", buggy, cfg);
    const RaceCourse& wide = through.drivers().driver(0).course();
    const auto narrow = computeCourse(*level, *buggy);
    EXPECT_NE(wide.fingerprint, narrow->fingerprint);
    // 1.7 m more kept from the walls each side: the corridor beside the line
    // 2.5 m narrower on the city on average (18.9 m against 16.4 m; less than
    // 3.4 m where the junction reach, not the walls, bounds it).
    auto corridor = [](const RacingLine& l) {
        double sum = 0.0;
        for (std::size_t i = 0; i < l.size(); ++i) sum += l.room_left_m[i] + l.room_right_m[i];
        return sum / static_cast<double>(l.size());
    };
    EXPECT_LT(corridor(wide.line), corridor(narrow->line) - 2.0)
        << corridor(wide.line) << " m against " << corridor(narrow->line) << " m";
    std::vector<std::uint8_t> bytes;
    while (!through.over()) {
        if (through.tick() == 900) bytes = through.saveStateBytes();
        through.step();
    }
    const RaceResult a = through.result();
    ASSERT_TRUE(a.all_finished()) << raceTable(a);
    const std::unique_ptr<Race> resumed = Race::resume(bytes.data(), bytes.size());
    EXPECT_EQ(resumed->config().line_margin_m, 2.5);
    EXPECT_EQ(resumed->drivers().driver(0).course().fingerprint, wide.fingerprint);
    while (!resumed->over()) resumed->step();
    EXPECT_EQ(resumed->result().state_hash, a.state_hash);
    cfg.line_margin_m = 10.5;
    EXPECT_THROW(runRace("city", level, "buggy", buggy, cfg), std::invalid_argument);
    cfg.line_margin_m = -0.1;
    EXPECT_THROW(runRace("city", level, "buggy", buggy, cfg), std::invalid_argument);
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

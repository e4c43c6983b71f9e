// Replays that carry a whole match (issue 21): a World a game drives — cars
// added and removed mid-run, impulses, forces, resets, respawns, a retune,
// rain, a wall dropped in — recorded and played back bit for bit, with and
// without neutral saves; seeking; version 1 files as they were; bad events
// refused with their JSON path.
#include <gtest/gtest.h>

#include <map>

#include "traction/level_io.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "traction/surface.hpp"
#include "traction/vehicle_io.hpp"

namespace traction {
namespace {

std::shared_ptr<const LevelDef> city() {
    static const auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    return level;
}
std::shared_ptr<const VehicleDef> vehicle(const std::string& name) {
    return std::make_shared<const VehicleDef>(loadVehicle(name));
}

struct Match {
    ReplayDef replay;
    std::vector<std::uint64_t> hashes;  ///< after each tick
    std::uint64_t hash = 0;
};

// 30 s of city as a game would drive it: three cars, a fourth joining at 5 s
// and one leaving at 20 s, a boost, a tow, a reset and a respawn, one car's
// tyres changed in code, rain from 12 s and dry again at 25 s, a barrier
// dropped on the road at 15 s, a post of its own collision category at
// 15.8 s, and the first car a ghost from 8.3 s to 13.4 s.
Match playMatch(bool neutral) {
    WorldConfig config;
    config.neutral_saves = neutral;
    World w(city(), config);
    w.setRecording(true);
    std::map<VehicleId, std::string> names;
    auto add = [&](const std::string& name, Pose at) {
        const VehicleId id = w.addVehicle(vehicle(name), at);
        names[id] = name;
        return id;
    };
    std::vector<VehicleId> cars = {add("buggy", w.spawnPose(0)), add("boxster_s", w.spawnPose(1)),
                                   add("buggy_v8", w.spawnPose(2))};
    Match m;
    for (int t = 0; t < 1800; ++t) {
        if (t == 300) cars.push_back(add("buggy", w.spawnPose(3)));
        if (t == 400) w.applyImpulse(cars[0], {1500.0, 300.0}, w.state(cars[0]).position + Vec2{0.5, 0.2});
        if (t >= 450 && t < 480) w.applyForce(cars[1], {0.0, 2500.0});
        if (t == 600) w.respawnVehicle(cars[2], w.spawnPose(2), {5.0, 0.0}, 0.1);
        if (t == 700) {
            SurfaceDef wet = builtinSurface("wet_asphalt");
            w.setSurface("asphalt", wet);
        }
        if (t == 800) {
            VehicleDef grippy = w.definition(cars[0]);
            grippy.tyres.peak_mu = 1.35;  // built in code: not what "buggy" loads
            w.setVehicleDefinition(cars[0], std::make_shared<const VehicleDef>(grippy));
        }
        if (t == 900) w.addStaticBox({120.0, 8.0}, {1.0, 3.0}, 0.3);
        if (t == 950) w.addStaticCircle({140.0, 12.0}, 1.0, {0x0100, kMaskAll});  // its own category
        // Car 0 a ghost for 5 s (through the other cars, not the walls).
        if (t == 500) w.setCollisionFilter(cars[0], {kCategoryVehicle, kMaskAll & ~kCategoryVehicle});
        if (t == 810) w.setCollisionFilter(cars[0], {kCategoryVehicle, kMaskAll});
        if (t == 1000) w.resetVehicle(cars[3], w.spawnPose(3));
        if (t == 1200) {
            w.removeVehicle(cars[1]);
            cars.erase(cars.begin() + 1);
        }
        if (t == 1500) w.resetSurface("asphalt");
        for (std::size_t i = 0; i < cars.size(); ++i) {
            DriverInput in;
            in.throttle = 0.6 + 0.1 * static_cast<double>(i);
            in.steer = 0.3 * std::sin(0.01 * t + static_cast<double>(i));
            w.setInput(cars[i], in);
        }
        w.step();
        m.hashes.push_back(w.stateHash());
    }
    m.hash = w.stateHash();
    m.replay = recordReplay(w, city(), "city", [&](VehicleId id, const VehicleDef&) { return names.at(id); });
    return m;
}

ReplayDef throughTheFile(const ReplayDef& r) { return loadReplayText(saveReplay(r), "match.json", "."); }

TEST(MatchReplay, ARecordedMatchPlaysBackBitForBit) {
    for (bool neutral : {false, true}) {
        const Match m = playMatch(neutral);
        const ReplayDef back = throughTheFile(m.replay);
        EXPECT_EQ(replayFormatVersion(back), 2);
        ASSERT_EQ(back.cars.size(), 4u);
        EXPECT_FALSE(back.cars[0].inline_definition);  // "buggy" loads to what it drove
        EXPECT_GE(back.events.size(), 4u + 1u + 30u + 1u + 1u + 1u + 1u + 1u + 1u + 1u + 1u + 2u);
        const std::string text = saveReplay(m.replay);
        EXPECT_NE(text.find(R"("kind":"filter","car":0,"category":2,"mask":65533)"), std::string::npos);
        EXPECT_NE(text.find(R"("category":256)"), std::string::npos);
        const RunSummary s = runReplay(back);
        EXPECT_EQ(s.state_hash, m.hash) << (neutral ? "neutral" : "default");
        EXPECT_TRUE(s.passed()) << summaryText(s);
        // The car that left ends where it left; the one that joined drove on.
        EXPECT_GT(s.cars[3].distance_m, 50.0);
        EXPECT_GT(s.cars[1].distance_m, 20.0);
    }
}

TEST(MatchReplay, SeekGivesWhatPlayingToTheTickGives) {
    const Match m = playMatch(true);
    ReplayPlayback p(throughTheFile(m.replay));
    p.setKeyframeInterval(120);
    p.seek(1800);  // through once: the keyframes
    EXPECT_EQ(p.world().stateHash(), m.hash);
    EXPECT_EQ(p.keyframes(), 15u);
    for (std::uint64_t t : {1234u, 17u, 1799u, 300u, 299u, 1200u, 1201u, 0u, 960u}) {
        p.seek(t);
        ASSERT_EQ(p.tick(), t);
        if (t > 0) {
            EXPECT_EQ(p.world().stateHash(), m.hashes[t - 1]) << "tick " << t;
        }
    }
    EXPECT_THROW(p.seek(1801), std::out_of_range);
}

TEST(MatchReplay, WithoutNeutralSavesASeekBackPlaysFromTheStart) {
    const Match m = playMatch(false);
    ReplayPlayback p(throughTheFile(m.replay));
    p.seek(1000);
    EXPECT_EQ(p.keyframes(), 0u);  // a keyframe would change this run
    EXPECT_EQ(p.world().stateHash(), m.hashes[999]);
    p.seek(400);
    EXPECT_EQ(p.world().stateHash(), m.hashes[399]);
    p.seek(1800);
    EXPECT_EQ(p.world().stateHash(), m.hash);
}

TEST(MatchReplay, ACarBuiltInCodeTravelsInTheFile) {
    World w(city());
    w.setRecording(true);
    VehicleDef custom = loadVehicle("buggy");
    custom.body.mass_kg += 120.0;
    const VehicleId id = w.addVehicle(std::make_shared<const VehicleDef>(custom), w.spawnPose(0));
    DriverInput in;
    in.throttle = 1.0;
    w.setInput(id, in);
    for (int t = 0; t < 240; ++t) w.step();
    const ReplayDef r = recordReplay(w, city(), "city", [](VehicleId, const VehicleDef&) { return "buggy"; });
    ASSERT_EQ(r.cars.size(), 1u);
    EXPECT_TRUE(r.cars[0].inline_definition);
    const std::string text = saveReplay(r);
    EXPECT_NE(text.find("\"definition\": {"), std::string::npos);
    EXPECT_EQ(runReplay(loadReplayText(text, "custom.json", ".")).state_hash, w.stateHash());
}

TEST(MatchReplay, ARestoreForwardPastAnAddedObstacleKeepsIt) {
    // What a seek does: back before the obstacle was added, then forward to
    // a snapshot taken after (the World kept only the count of additions).
    WorldConfig config;
    config.neutral_saves = true;
    World w(city(), config);
    const VehicleId id = w.addVehicle(vehicle("buggy"), w.spawnPose(0));
    DriverInput in;
    in.throttle = 1.0;
    w.setInput(id, in);
    const WorldSnapshot before = w.saveState();
    w.addStaticBox({60.0, 8.0}, {1.0, 6.0}, 0.0);  // across the car's way
    w.addWall({{70.0, 2.0}, {70.0, 14.0}}, false);
    for (int t = 0; t < 60; ++t) w.step();
    const WorldSnapshot after = w.saveState();
    for (int t = 0; t < 240; ++t) w.step();
    const std::uint64_t straight = w.stateHash();
    w.restoreState(before);
    w.restoreState(after);
    for (int t = 0; t < 240; ++t) w.step();
    EXPECT_EQ(w.stateHash(), straight);
    ASSERT_TRUE(w.rayCast({55.0, 8.0}, {65.0, 8.0}).has_value());
}

// ---- the file ------------------------------------------------------------

std::string errorOf(const std::string& text) {
    try {
        loadReplayText(text, "bad.json", ".");
    } catch (const LoadError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for: " << text;
    return "";
}

std::string withEvents(const std::string& events, int version = 2) {
    return R"({"format": "traction-replay", "version": )" + std::to_string(version) +
           R"(, "level": "city", "ticks": 600, "cars": [{"vehicle": "buggy", "spawn": 0}, {"vehicle": "buggy", "spawn": 1}],
        "events": [)" + events + "]}";
}

TEST(MatchReplay, AVersionOneFileIsAsItWasAndRefusesVersionTwoKeys) {
    const ReplayDef r = loadReplayFile(std::string(TRACTION_BUNDLED_REPLAYS_DIR) + "/city_lap.json");
    EXPECT_EQ(replayFormatVersion(r), 1);
    EXPECT_NE(saveReplay(r).find("\"version\": 1"), std::string::npos);
    EXPECT_EQ(errorOf(withEvents("", 1)), "bad.json: /events: needs \"version\": 2 (this file says version 1)");
    EXPECT_EQ(errorOf(R"({"format": "traction-replay", "version": 1, "level": "city", "ticks": 6,
        "world": {"neutral_saves": true}, "cars": [{"vehicle": "buggy"}]})"),
              "bad.json: /world: needs \"version\": 2 (this file says version 1)");
}

TEST(MatchReplay, BadEventsAreRefusedWithTheirPath) {
    EXPECT_NO_THROW(loadReplayText(withEvents(R"({"tick": 10, "kind": "impulse", "car": 1, "impulse": [100, 0]})"),
                                   "ok.json", "."));
    EXPECT_EQ(errorOf(withEvents(R"({"tick": 10, "kind": "impulse", "car": 2, "impulse": [100, 0]})")),
              "bad.json: /events/0/car: car 2 is out of range: the replay has 2 cars");
    EXPECT_EQ(errorOf(withEvents(R"({"tick": 600, "kind": "reset_surface", "surface": "asphalt"})")),
              "bad.json: /events/0/tick: tick 600 is past the replay's end (ticks 600)");
    EXPECT_EQ(errorOf(withEvents(R"({"tick": 10, "kind": "explode", "car": 0})")).rfind("bad.json: /events/0/kind: ", 0),
              0u);
    EXPECT_EQ(errorOf(withEvents(R"({"tick": 20, "kind": "reset_surface", "surface": "asphalt"},
                                    {"tick": 10, "kind": "reset_surface", "surface": "asphalt"})")),
              "bad.json: /events/1/tick: ticks must not decrease: 10 follows 20");
    // What only the World knows: applied to a World of the level at load.
    EXPECT_EQ(errorOf(withEvents(R"({"tick": 10, "kind": "reset_surface", "surface": "lava"})")),
              "bad.json: /events/0: World::resetSurface: the level has no surface \"lava\"");
    EXPECT_EQ(errorOf(withEvents(R"({"tick": 10, "kind": "remove_car", "car": 1},
                                    {"tick": 20, "kind": "impulse", "car": 1, "impulse": [1, 0]})")),
              "bad.json: /events/1: car 1 is not in the race at tick 20");
    const std::string wall = errorOf(withEvents(R"({"tick": 10, "kind": "wall", "points": [[1, 1]]})"));
    EXPECT_EQ(wall.rfind("bad.json: /events/0: World::addWall", 0), 0u) << wall;
    const std::string far = errorOf(
        withEvents(R"({"tick": 10, "kind": "respawn", "car": 0, "position": [1e6, 0], "heading_rad": 0})"));
    EXPECT_EQ(far.rfind("bad.json: /events/0: World::respawnVehicle", 0), 0u) << far;
    const std::string tyres = errorOf(withEvents(R"({"tick": 10, "kind": "retune", "car": 0, "definition": {"format": "traction-vehicle"}})"));
    EXPECT_EQ(tyres.rfind("bad.json: /events/0/definition: ", 0), 0u) << tyres;
}

}  // namespace
}  // namespace traction

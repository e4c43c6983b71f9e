// Saving that never changes the run (WorldConfig::neutral_saves) and the
// state as bytes (World::saveStateBytes): docs/embedding.md "Neutral saves",
// docs/state-format.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace fs = std::filesystem;
using namespace traction;

namespace {

std::vector<std::string> bundledReplays() {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(TRACTION_BUNDLED_REPLAYS_DIR))
        if (e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

WorldConfig neutral() {
    WorldConfig c;
    c.neutral_saves = true;
    return c;
}

/// How a run saves: never, every tick, at random ticks (about one in 40),
/// or every tick rolling back `rollback` ticks and simulating them again
/// (GGPO's sync test).
enum class Saves { None, EveryTick, Random, Rollback };

/// The state hash after every tick of the replay, played with saves as asked.
std::vector<std::uint64_t> hashes(const ReplayDef& r, WorldConfig config, Saves saves, int rollback = 8) {
    ReplayPlayback p(r, config);
    World& w = p.world();
    std::vector<std::uint64_t> out;
    std::mt19937 rng(21);
    std::vector<WorldSnapshot> ring;  // by tick, for the rollback
    // The inputs of every tick (a TapePlayer only goes forward).
    std::vector<std::vector<DriverInput>> inputs(r.ticks);
    for (const ReplayCar& c : r.cars) {
        TapePlayer player(c.inputs);
        for (std::uint64_t t = 0; t < r.ticks; ++t) inputs[t].push_back(player.inputAt(t));
    }
    auto stepAt = [&](std::uint64_t t) {
        for (std::size_t i = 0; i < inputs[t].size(); ++i) w.setInput(p.vehicles()[i], inputs[t][i]);
        w.step();
    };
    for (std::uint64_t t = 0; t < r.ticks; ++t) {
        if (saves == Saves::EveryTick) w.saveState();
        if (saves == Saves::Random && rng() % 40 == 0) w.saveState();
        if (saves == Saves::Rollback) ring.push_back(w.saveState());
        stepAt(t);
        if (saves == Saves::Rollback && t + 1 >= static_cast<std::uint64_t>(rollback)) {
            const std::uint64_t back = t + 1 - static_cast<std::uint64_t>(rollback);
            const std::uint64_t want = w.stateHash();
            w.restoreState(ring[back]);
            for (std::uint64_t k = back; k <= t; ++k) {
                if (k != back) ring[k] = w.saveState();
                stepAt(k);
            }
            EXPECT_EQ(w.stateHash(), want) << "re-simulated ticks " << back << " to " << t;
        }
        out.push_back(w.stateHash());
    }
    return out;
}

/// The first tick where two hash lists differ, or -1.
long firstDifference(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (a[i] != b[i]) return static_cast<long>(i);
    return a.size() == b.size() ? -1 : static_cast<long>(std::min(a.size(), b.size()));
}

}  // namespace

TEST(NeutralSaves, EveryBundledReplayGivesOneHashHoweverItSaves) {
    const auto files = bundledReplays();
    ASSERT_GE(files.size(), 3u);
    for (const std::string& f : files) {
        SCOPED_TRACE(f);
        const ReplayDef r = loadReplayFile(f);
        const auto plain = hashes(r, neutral(), Saves::None);
        ASSERT_EQ(plain.size(), r.ticks);
        EXPECT_EQ(firstDifference(plain, hashes(r, neutral(), Saves::EveryTick)), -1) << "saves every tick";
        EXPECT_EQ(firstDifference(plain, hashes(r, neutral(), Saves::Random)), -1) << "saves at random ticks";
        // runReplay in the same mode ends where the hand-fed run does.
        EXPECT_EQ(runReplay(r, nullptr, neutral()).state_hash, plain.back());
    }
}

TEST(NeutralSaves, ARollbackOfEightTicksEveryTickGivesTheStraightRun) {
    const ReplayDef r = loadReplayFile(bundledReplays().front());
    ReplayDef shorter = r;
    shorter.ticks = 900;  // 15 s: every tick rolled back costs 9 steps
    const auto plain = hashes(shorter, neutral(), Saves::None);
    EXPECT_EQ(firstDifference(plain, hashes(shorter, neutral(), Saves::Rollback, 8)), -1);
}

TEST(NeutralSaves, TheDefaultModeIsChangedBySavingAndTheNeutralOneIsNot) {
    // What the mode is for (issue 21): by default a save rebuilds the Box2D
    // world, which then starts cold, and the run goes elsewhere.
    const ReplayDef r = loadReplayFile(bundledReplays().front());
    ReplayDef shorter = r;
    shorter.ticks = 1200;
    const long by_default = firstDifference(hashes(shorter, {}, Saves::None), hashes(shorter, {}, Saves::EveryTick));
    EXPECT_GE(by_default, 0) << "the default mode's saves would be neutral: the mode could go";
    EXPECT_EQ(firstDifference(hashes(shorter, neutral(), Saves::None), hashes(shorter, neutral(), Saves::EveryTick)), -1);
}

namespace {

/// Four buggies into one another and a wall, with the game's calls between
/// ticks (an impulse, a respawn, rain): the hash after every tick.
std::vector<std::uint64_t> crash(Saves saves, WorldConfig config = neutral()) {
    World w(std::make_shared<UniformGround>(builtinSurface("asphalt")), config);
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    const double pi = physics::kPi;
    const std::vector<Pose> poses{{{-12, 0}, 0}, {{12, 0.4}, pi}, {{0.3, -12}, pi / 2}, {{-0.2, 12}, -pi / 2}};
    std::vector<VehicleId> ids;
    for (const Pose& p : poses) ids.push_back(w.addVehicle(buggy, p));
    w.addStaticBox({0, 6}, {20, 0.5}, 0.1);
    std::vector<std::uint64_t> out;
    std::vector<WorldSnapshot> ring;
    std::mt19937 rng(7);
    auto game = [&](std::uint64_t t) {  // the game's side of tick t
        for (std::size_t i = 0; i < ids.size(); ++i) {
            DriverInput in;
            in.throttle = 1.0;
            in.steer = t > 90 ? 0.3 * static_cast<double>(i % 2 ? 1 : -1) : 0.0;
            w.setInput(ids[i], in);
        }
        if (t == 100) w.applyImpulse(ids[0], {0, 4000});
        if (t == 160) w.respawnVehicle(ids[1], {{15, -5}, pi});
        if (t >= 200 && t < 230) w.applyForce(ids[2], {3000, 0});
    };
    for (std::uint64_t t = 0; t < 420; ++t) {
        if (saves == Saves::EveryTick) w.saveState();
        if (saves == Saves::Random && rng() % 13 == 0) w.saveState();
        if (saves == Saves::Rollback) ring.push_back(w.saveState());
        game(t);
        w.step();
        if (saves == Saves::Rollback && t >= 8) {
            const std::uint64_t back = t - 7;
            const std::uint64_t want = w.stateHash();
            w.restoreState(ring[back]);
            for (std::uint64_t k = back; k <= t; ++k) {
                if (k != back) ring[k] = w.saveState();
                game(k);
                w.step();
            }
            EXPECT_EQ(w.stateHash(), want) << "re-simulated ticks " << back << " to " << t;
        }
        out.push_back(w.stateHash());
    }
    return out;
}

}  // namespace

TEST(NeutralSaves, AFourCarCrashWithImpulsesAndARespawnGivesOneHashHoweverItSaves) {
    const auto plain = crash(Saves::None);
    EXPECT_EQ(firstDifference(plain, crash(Saves::EveryTick)), -1) << "saves every tick";
    EXPECT_EQ(firstDifference(plain, crash(Saves::Random)), -1) << "saves at random ticks";
    EXPECT_EQ(firstDifference(plain, crash(Saves::Rollback)), -1) << "rolls back 8 ticks every tick";
    // The crash is one: by default, saving every tick takes it elsewhere.
    EXPECT_GE(firstDifference(crash(Saves::None, {}), crash(Saves::EveryTick, {})), 0);
}


// ---- state as bytes ----

namespace {

/// A city race for the bytes: four cars (two definitions) on the spawns,
/// a wall and a box added in code, rain on the cobbles, an impulse.
struct CityRace {
    std::shared_ptr<const LevelDef> level;
    World w;
    std::vector<VehicleId> ids;
    explicit CityRace(WorldConfig c = neutral(), const std::string& level_name = "city")
        : level(std::make_shared<const LevelDef>(loadLevel(level_name))), w(level, c) {
        auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
        auto boxster = std::make_shared<const VehicleDef>(loadVehicle("boxster_s"));
        for (int i = 0; i < 4; ++i) ids.push_back(w.addVehicle(i % 2 ? boxster : buggy, w.spawnPose(i)));
    }
    void game(std::uint64_t t) {
        for (std::size_t i = 0; i < ids.size(); ++i) {
            DriverInput in;
            in.throttle = 0.8;
            in.steer = std::sin(0.01 * static_cast<double>(t) + static_cast<double>(i));
            w.setInput(ids[i], in);
        }
        if (t == 20) w.addStaticBox({5, 5}, {2, 1}, 0.3);
        if (t == 30) {
            SurfaceDef wet = level->surfaces.front();
            wet.adhesion = 0.5;
            w.setSurface(wet.name, wet);
        }
        if (t == 40 && ids.size() > 2) w.applyImpulse(ids[2], {500, 800});
    }
    std::vector<std::uint64_t> run(std::uint64_t from, std::uint64_t to) {
        std::vector<std::uint64_t> h;
        for (std::uint64_t t = from; t < to; ++t) {
            game(t);
            w.step();
            h.push_back(w.stateHash());
        }
        return h;
    }
};

std::string refusal(World& w, const std::vector<std::uint8_t>& b) {
    try {
        w.restoreStateBytes(b.data(), b.size());
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(restored)";
}

}  // namespace

TEST(StateBytes, EveryBundledReplaySavedMidwayResumesInAFreshWorldAtTheStraightRunsHash) {
    for (const std::string& f : bundledReplays()) {
        SCOPED_TRACE(f);
        const ReplayDef r = loadReplayFile(f);
        const auto inputs = inputsByTick(r);
        const std::uint64_t at = r.ticks / 3;
        ReplayPlayback straight(r, neutral());
        std::vector<std::uint8_t> bytes;
        while (!straight.done()) {
            if (straight.tick() == at) bytes = straight.world().saveStateBytes();
            straight.step();
        }
        // A fresh World of its own level, loaded again: as another process would.
        const ReplayDef again = loadReplayFile(f);
        ReplayPlayback fresh(again, neutral());
        fresh.world().restoreStateBytes(bytes.data(), bytes.size());
        EXPECT_EQ(fresh.world().tick(), at);
        for (std::uint64_t t = at; t < r.ticks; ++t) {
            for (std::size_t i = 0; i < inputs[t].size(); ++i) fresh.world().setInput(fresh.vehicles()[i], inputs[t][i]);
            fresh.world().step();
        }
        EXPECT_EQ(fresh.world().stateHash(), straight.world().stateHash());
    }
}

TEST(StateBytes, AFourCarRaceWithRainAnAddedBoxAndAnImpulseResumesFromBytes) {
    for (bool neutral_mode : {true, false}) {
        SCOPED_TRACE(neutral_mode ? "neutral" : "default");
        WorldConfig c;
        c.neutral_saves = neutral_mode;
        CityRace a(c);
        a.run(0, 120);
        // By default a save rebuilds Box2D's world and bytes restore into
        // the rebuilt one; saveState first makes the saving run that one.
        if (!neutral_mode) a.w.saveState();
        const std::vector<std::uint8_t> bytes = a.w.saveStateBytes();
        EXPECT_EQ(a.w.saveStateBytes(), bytes) << "saving bytes changes nothing";
        CityRace b(c);  // its own cars at the spawns: the bytes replace them
        b.w.restoreStateBytes(bytes.data(), bytes.size());
        EXPECT_EQ(b.w.stateHash(), a.w.stateHash());
        EXPECT_EQ(b.w.saveStateBytes(), bytes) << "restored bytes save as they were";
        EXPECT_EQ(b.run(120, 400), a.run(120, 400));
        EXPECT_EQ(b.w.surfaceAt(b.level->spawns[0].position).surface->adhesion,
                  a.w.surfaceAt(a.level->spawns[0].position).surface->adhesion);
    }
}

TEST(StateBytes, BytesPerCar) {
    CityRace one;
    for (std::size_t i = 1; i < one.ids.size(); ++i) one.w.removeVehicle(one.ids[i]);
    one.ids.resize(1);
    CityRace four;
    one.run(0, 60);
    four.run(0, 60);
    const std::size_t b1 = one.w.saveStateBytes().size(), b4 = four.w.saveStateBytes().size();
    // Two definitions' text in the four-car race, one in the one-car one:
    // what a car adds beyond its definition is (b4 - b1 - definition) / 3.
    std::printf("state bytes: 1 car %zu, 4 cars (2 definitions) %zu; definitions: buggy %zu, boxster_s %zu\n", b1, b4,
                saveVehicle(loadVehicle("buggy")).size(), saveVehicle(loadVehicle("boxster_s")).size());
    // Four buggies: three more cars than one, each the same size.
    CityRace same;
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    for (std::size_t i = 0; i < same.ids.size(); ++i) same.w.setVehicleDefinition(same.ids[i], buggy);
    same.run(0, 60);
    const std::size_t b4same = same.w.saveStateBytes().size();
    std::printf("state bytes: 4 buggies %zu: %zu a car beyond the first\n", b4same, (b4same - b1) / 3);
    EXPECT_EQ((b4same - b1) % 3, 0u);
    EXPECT_GT(b4, b1);
    EXPECT_LT(b1, 16384u);
}

// The payload's checksum as docs/state-format.md gives it (written from the
// text, not the library's code), to make bytes of another version by hand.
std::uint64_t specChecksum(const std::uint8_t* p, std::size_t n) {
    constexpr std::uint64_t kPrime = 0x100000001b3ull;
    auto word = [&](std::size_t at) {
        std::uint64_t w = 0;
        for (int b = 7; b >= 0; --b) w = (w << 8) | p[at + static_cast<std::size_t>(b)];
        return w;
    };
    std::uint64_t lane[4] = {0xcbf29ce484222325ull, 0x84222325cbf29ce4ull, 0xcbf29ce4ull, 0x84222325ull};
    std::size_t i = 0;
    for (; i + 32 <= n; i += 32)
        for (int k = 0; k < 4; ++k) {
            lane[k] = (lane[k] ^ word(i + 8 * static_cast<std::size_t>(k))) * kPrime;
            lane[k] ^= lane[k] >> 29;
        }
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (int k = 0; k < 4; ++k)
        for (int b = 0; b < 8; ++b) h = (h ^ static_cast<std::uint8_t>(lane[k] >> (8 * b))) * kPrime;
    for (; i < n; ++i) h = (h ^ p[i]) * kPrime;
    return h;
}

void putLE(std::uint8_t* p, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

TEST(StateBytes, AnExtensionTravelsUnderTheChecksumAndComesBack) {
    CityRace a;
    a.run(0, 50);
    const std::vector<std::uint8_t> ext{1, 2, 3, 0, 255, 7};
    const std::vector<std::uint8_t> with = a.w.saveStateBytes(ext), without = a.w.saveStateBytes();
    EXPECT_EQ(with[8], 5);  // version 5
    EXPECT_EQ(with.size(), without.size() + ext.size());
    EXPECT_EQ(World::stateBytesExtension(with.data(), with.size()), ext);
    EXPECT_TRUE(World::stateBytesExtension(without.data(), without.size()).empty());
    // The World restores either to the same run (the extension is not its own).
    CityRace b, c;
    b.w.restoreStateBytes(with.data(), with.size());
    c.w.restoreStateBytes(without.data(), without.size());
    EXPECT_EQ(c.w.stateHash(), b.w.stateHash());
    EXPECT_EQ(b.run(50, 80), a.run(50, 80));
    // The extension is under the checksum: a flipped bit in it is refused.
    auto damaged = with;
    damaged[damaged.size() - 2] ^= 0x01;
    EXPECT_THROW(World::stateBytesExtension(damaged.data(), damaged.size()), std::invalid_argument);
    EXPECT_NE(refusal(b.w, damaged).find("checksum mismatch"), std::string::npos) << refusal(b.w, damaged);
    EXPECT_THROW(a.w.saveStateBytes(nullptr, 3), std::invalid_argument);
}

/// The bytes of version 3's section of issue 31 with version 5's tyres
/// (docs/state-format.md: trigger words, each car's filter, user data,
/// trigger bits and tyres' deflections and torques, the additions' filters, the triggers added, the ends, hits and trigger
/// events) for a World with no trigger added in code.
std::size_t eventsSectionSize(const World& w) {
    const std::size_t words = (w.triggers().size() + 63) / 64;
    return 8 + 8 + w.vehicles().size() * (4 + 8 + 8 * words + 4 * 4 * 8) + 8 + 4 * w.addedStatics().size() + 8 +
           8 + 18 * w.contactEnds().size() + 8 + 66 * w.contactHits().size() + 8 + 17 * w.triggerEvents().size();
}

/// The bytes of version 4's flights (a count, then each car's airborne u8,
/// height, vertical speed, ramp region i32, landing load, landing time left).
std::size_t flightsSectionSize(const World& w) { return 8 + w.vehicles().size() * (1 + 8 + 8 + 4 + 8 + 8); }

TEST(StateBytes, VersionTwoBytesAreStillRead) {
    // tests/replay/data/city_race_v2.bin: this CityRace after 50 ticks as
    // the last version-2 writer saved it (the tree before issue 34, which
    // replaced the tyres' flags and slips with deflections in version 5).
    // The city as it was then (city_v2_writer.json: a colour of the city's
    // has changed since, and the bytes name their level by its content).
    const std::string city = std::string(TRACTION_REPLAY_DATA_DIR) + "/city_v2_writer.json";
    std::ifstream f(std::string(TRACTION_REPLAY_DATA_DIR) + "/city_race_v2.bin", std::ios::binary);
    const std::vector<std::uint8_t> v2((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_EQ(v2.size(), 8961u);
    ASSERT_EQ(v2[8], 2u);
    CityRace b(neutral(), city);
    b.w.restoreStateBytes(v2.data(), v2.size());
    EXPECT_TRUE(World::stateBytesExtension(v2.data(), v2.size()).empty());
    EXPECT_EQ(b.w.tick(), 50u);
    // Where the cars were (printed by the writer), their tyres undeflected.
    const Vec2 at[4] = {{71.166985, 7.939667}, {71.646759, 15.700350}, {57.167999, 7.872156}, {57.704563, 16.045237}};
    for (std::size_t i = 0; i < 4; ++i) {
        const VehicleState& s = b.w.state(b.ids[i]);
        EXPECT_NEAR(s.position.x, at[i].x, 1e-5) << i;
        EXPECT_NEAR(s.position.y, at[i].y, 1e-5) << i;
        for (const TyreState& t : s.tyres) EXPECT_EQ(t.deflection_m, Vec2{});
    }
    // They drive on from there, the same from every restore of those bytes.
    const std::vector<std::uint64_t> once = b.run(50, 80);
    CityRace c(neutral(), city);
    c.w.restoreStateBytes(v2.data(), v2.size());
    EXPECT_EQ(c.run(50, 80), once);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_GT((c.w.state(c.ids[i]).position - at[i]).length(), 0.5) << i;
    // Version 1 and 6 are refused by name.
    for (std::uint64_t v : {1u, 6u}) {
        auto other = v2;
        putLE(other.data() + 8, v, 4);
        EXPECT_NE(refusal(b.w, other).find("version " + std::to_string(v) + ", this build reads versions 2 to 5"),
                  std::string::npos)
            << refusal(b.w, other);
    }
}

TEST(StateBytes, SixKindsOfDamagedBytesAreRefusedByName) {
    CityRace a;
    a.run(0, 60);
    const std::vector<std::uint8_t> good = a.w.saveStateBytes();
    CityRace b;
    const std::uint64_t before = b.w.stateHash();

    auto truncated = good;
    truncated.resize(good.size() / 2);
    EXPECT_NE(refusal(b.w, truncated).find("truncated"), std::string::npos) << refusal(b.w, truncated);
    EXPECT_NE(refusal(b.w, {}).find("truncated"), std::string::npos);

    auto corrupted = good;
    corrupted[corrupted.size() - 100] ^= 0x10;
    EXPECT_NE(refusal(b.w, corrupted).find("checksum"), std::string::npos) << refusal(b.w, corrupted);

    auto magic = good;
    magic[0] = 'X';
    EXPECT_NE(refusal(b.w, magic).find("magic"), std::string::npos) << refusal(b.w, magic);

    auto version = good;
    version[8] = 99;
    EXPECT_NE(refusal(b.w, version).find("version 99"), std::string::npos) << refusal(b.w, version);

    auto longer = good;
    longer.push_back(0);
    EXPECT_NE(refusal(b.w, longer).find("after the end"), std::string::npos) << refusal(b.w, longer);

    World offroad(std::make_shared<const LevelDef>(loadLevel("offroad")), neutral());
    EXPECT_NE(refusal(offroad, good).find("another level"), std::string::npos) << refusal(offroad, good);

    WorldConfig fast = neutral();
    fast.tick_hz = 120.0;
    World other_rate(a.level, fast);
    EXPECT_NE(refusal(other_rate, good).find("WorldConfig"), std::string::npos) << refusal(other_rate, good);

    EXPECT_EQ(b.w.stateHash(), before) << "a refusal leaves the World as it was";
    b.w.restoreStateBytes(good.data(), good.size());
    EXPECT_EQ(b.w.stateHash(), a.w.stateHash());
}

TEST(StateBytes, AWorldWithoutALevelSaysSo) {
    World w(std::make_shared<UniformGround>(builtinSurface("asphalt")));
    EXPECT_THROW(w.saveStateBytes(), std::logic_error);
}

namespace {

// A World with everything issue 31's events and queries keep: a ghost car,
// user data, a wall of its own category, a trigger added in code with a car
// in it, contacts that end and hit.
struct EventsWorld {
    std::shared_ptr<const LevelDef> level = std::make_shared<const LevelDef>(loadLevel("city"));
    World w;
    std::vector<VehicleId> ids;
    explicit EventsWorld(WorldConfig c) : w(level, c) {
        auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
        for (int i = 0; i < 4; ++i) ids.push_back(w.addVehicle(buggy, w.spawnPose(i)));
        w.setCollisionFilter(ids[1], {kCategoryVehicle, kMaskAll & ~kCategoryVehicle});
        w.setUserData({BodyKind::Vehicle, ids[2]}, 0x1234567890abcdefull);
        w.addWall({{60.0, 20.0}, {80.0, 20.0}}, false, {0x0010, kCategoryVehicle});
        LevelTrigger t;
        t.name = "start";
        t.shape.kind = ShapeKind::Rect;
        t.shape.center = {70.0, 12.0};
        t.shape.size = {30.0, 16.0};
        w.addTrigger(t);
    }
    std::vector<std::uint64_t> run(std::uint64_t from, std::uint64_t to, std::size_t* events = nullptr) {
        std::vector<std::uint64_t> h;
        for (std::uint64_t t = from; t < to; ++t) {
            for (std::size_t i = 0; i < ids.size(); ++i) {
                DriverInput in;
                in.throttle = 0.9;
                in.steer = std::sin(0.02 * static_cast<double>(t) + 2.0 * static_cast<double>(i));
                w.setInput(ids[i], in);
            }
            w.step();
            h.push_back(w.stateHash());
            // The events of each tick, folded into the hash list: they must match too.
            std::uint64_t e = 0;
            for (const ContactEndEvent& x : w.contactEnds()) e = e * 31 + x.tick + x.b.id;
            for (const ContactEvent& x : w.contactHits()) e = e * 31 + x.tick + static_cast<std::uint64_t>(x.approach_speed_mps * 1e6);
            for (const TriggerEvent& x : w.triggerEvents()) e = e * 31 + x.tick + static_cast<std::uint64_t>(x.trigger) * 7 + x.vehicle;
            h.push_back(e);
            if (events) *events += w.contactEnds().size() + w.contactHits().size() + w.triggerEvents().size();
        }
        return h;
    }
};

}  // namespace

TEST(StateBytes, FiltersUserDataTriggersAndTheNewEventsTravelInTheBytes) {
    for (bool neutral_mode : {true, false}) {
        SCOPED_TRACE(neutral_mode ? "neutral" : "default");
        WorldConfig c;
        c.neutral_saves = neutral_mode;
        EventsWorld a(c);
        std::size_t seen = 0;
        a.run(0, 200, &seen);
        // Save at a tick whose events are not empty.
        std::uint64_t t = 200;
        while (a.w.contactHits().empty() && a.w.contactEnds().empty() && a.w.triggerEvents().empty() && t < 900)
            a.run(t, t + 1, &seen), ++t;
        ASSERT_LT(t, 900u) << "no tick with an end, a hit or a trigger event";
        if (!neutral_mode) a.w.saveState();
        const std::vector<std::uint8_t> bytes = a.w.saveStateBytes();
        EventsWorld b(c);  // its own trigger and wall: the bytes' replace them
        b.w.restoreStateBytes(bytes.data(), bytes.size());
        EXPECT_EQ(b.w.stateHash(), a.w.stateHash());
        EXPECT_EQ(b.w.saveStateBytes(), bytes) << "restored bytes save as they were";
        EXPECT_EQ(b.w.collisionFilter({BodyKind::Vehicle, a.ids[1]}), (CollisionFilter{kCategoryVehicle, kMaskAll & ~kCategoryVehicle}));
        EXPECT_EQ(b.w.userData({BodyKind::Vehicle, a.ids[2]}), 0x1234567890abcdefull);
        ASSERT_EQ(b.w.addedStatics().size(), 1u);
        EXPECT_EQ(b.w.addedStatics()[0].filter, (CollisionFilter{0x0010, kCategoryVehicle}));
        ASSERT_EQ(b.w.triggers().size(), a.w.triggers().size());
        EXPECT_EQ(b.w.triggers().back(), a.w.triggers().back());
        for (VehicleId id : a.ids) EXPECT_EQ(b.w.inTrigger(id, 0), a.w.inTrigger(id, 0));
        EXPECT_EQ(b.w.contactEnds().size(), a.w.contactEnds().size());
        EXPECT_EQ(b.w.contactHits().size(), a.w.contactHits().size());
        EXPECT_EQ(b.w.triggerEvents().size(), a.w.triggerEvents().size());
        std::size_t after = 0;
        EXPECT_EQ(b.run(t, t + 400), a.run(t, t + 400, &after)) << "the same hashes and events from there";
        EXPECT_GT(seen + after, 5u);
    }
}

TEST(StateBytes, ABadFilterOrTriggerBehindARightChecksumIsRefusedByName) {
    EventsWorld a(neutral());
    a.run(0, 30);
    std::vector<std::uint8_t> good = a.w.saveStateBytes();
    // The section's last lists are empty or not; its first field is at a
    // known place from the end: the trigger words, then the cars' extras
    // (a car's: filter, user data, trigger bits, four tyres' deflection and
    // torques).
    // The trigger added: its name (8 + 5), its kind (1), no points (8), a
    // centre, radius, size and angle (16 + 8 + 16 + 8).
    const std::size_t section =
        good.size() - 8 - flightsSectionSize(a.w) - eventsSectionSize(a.w) - (8 + 5 + 1 + 8 + 16 + 8 + 16 + 8);
    auto remade = [&](std::vector<std::uint8_t> b) {
        putLE(b.data() + 24, specChecksum(b.data() + 32, b.size() - 32), 8);
        return b;
    };
    auto words = good;
    putLE(words.data() + section, 99, 8);
    EXPECT_NE(refusal(a.w, remade(words)).find("trigger words 99"), std::string::npos) << refusal(a.w, remade(words));
    auto category = good;
    putLE(category.data() + section + 16 + (4 + 8 + 8 + 4 * 4 * 8), 0, 2);  // car 1's filter: category 0
    EXPECT_NE(refusal(a.w, remade(category)).find("car 1: a collision category of 0"), std::string::npos)
        << refusal(a.w, remade(category));
    auto bit = good;
    bit[section + 16 + 12] |= 0x80;  // car 0 in trigger 7 of 1
    EXPECT_NE(refusal(a.w, remade(bit)).find("car 0: in a trigger there is none of"), std::string::npos)
        << refusal(a.w, remade(bit));
}

TEST(StateBytes, ABadFlightBehindARightChecksumIsRefusedByName) {
    // The city has no ramp: the first car (car 0 in the message, as the
    // other refusals count) on a ramp of region 0, below the ground, or
    // above it while not flying, is a corruption.
    CityRace a;
    a.run(0, 30);
    const std::vector<std::uint8_t> good = a.w.saveStateBytes();
    // Its flight: its airborne u8, height f64, vertical speed f64, ramp i32, ...
    const std::size_t car0 = good.size() - 8 - flightsSectionSize(a.w) + 8;
    auto remade = [&](std::vector<std::uint8_t> b) {
        putLE(b.data() + 24, specChecksum(b.data() + 32, b.size() - 32), 8);
        return b;
    };
    CityRace b;
    b.w.restoreStateBytes(remade(good).data(), good.size());  // the checksum remade as the library's
    EXPECT_EQ(b.w.stateHash(), a.w.stateHash());
    auto ramp = good;
    putLE(ramp.data() + car0 + 1 + 8 + 8, 0, 4);
    EXPECT_NE(refusal(b.w, remade(ramp)).find("car 0: on a ramp of region 0, which is none"), std::string::npos)
        << refusal(b.w, remade(ramp));
    auto below = good;
    below[car0] = 1;
    putLE(below.data() + car0 + 1, 0xBFF0000000000000ull, 8);  // -1.0 m
    EXPECT_NE(refusal(b.w, remade(below)).find("car 0: its flight is out of range"), std::string::npos)
        << refusal(b.w, remade(below));
    auto grounded_up = good;
    putLE(grounded_up.data() + car0 + 1, 0x3FF0000000000000ull, 8);  // 1.0 m, not airborne
    EXPECT_NE(refusal(b.w, remade(grounded_up)).find("car 0: its flight is out of range"), std::string::npos);
    EXPECT_EQ(b.w.stateHash(), a.w.stateHash()) << "each refusal left the World as it was";
}

TEST(StateBytes, EveryFieldIsListedByAName) {
    CityRace a;
    a.run(0, 60);
    const std::vector<std::uint8_t> bytes = a.w.saveStateBytes();
    const std::vector<World::StateBytesField> fields = World::stateBytesFields(bytes.data(), bytes.size());
    std::set<std::string> names;
    for (const World::StateBytesField& f : fields) EXPECT_TRUE(names.insert(f.name).second) << "twice: " << f.name;
    ASSERT_FALSE(fields.empty());
    EXPECT_EQ(fields.front().name, "version");
    EXPECT_EQ(fields.front().value, "5");
    auto value = [&](const std::string& name) {
        for (const World::StateBytesField& f : fields)
            if (f.name == name) return f.value;
        return std::string("(none)");
    };
    EXPECT_EQ(value("tick"), "60");
    EXPECT_EQ(value("cars (count)"), "4");
    char x[32];
    std::snprintf(x, sizeof x, "%.17g", a.w.state(a.ids[3]).position.x);
    EXPECT_EQ(value("car 4.state.position.x"), x);
    EXPECT_EQ(value("car 4.state.tyre rear_right.sliding"), a.w.state(a.ids[3]).tyres[3].sliding ? "true" : "false");
    EXPECT_EQ(value("car 2.filter.category | mask << 16"), std::to_string(std::uint32_t{kCategoryVehicle} | std::uint32_t{kMaskAll} << 16));
    // Damaged bytes are refused as a restore refuses them.
    auto damaged = bytes;
    damaged[damaged.size() - 50] ^= 1;
    EXPECT_THROW(World::stateBytesFields(damaged.data(), damaged.size()), std::invalid_argument);
}

namespace {

bool namesField(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    for (const World::StateBytesField& x : World::stateBytesFields(bytes.data(), bytes.size()))
        if (x.name == name) return true;
    return false;
}

/// An EventsWorld (neutral saves) after 60 ticks as an older writer saved it
/// in tests/replay/data/`file` (`size` bytes, format `version`): restored
/// where the cars were (printed by the writer), in the trigger added in code,
/// their tyres undeflected, version 3's filters and user data kept; saved
/// again as version 5, which goes on as the old bytes' restore does.
void expectOlderEventsWorldBytesRead(const char* file, std::size_t size, std::uint8_t version) {
    std::ifstream f(std::string(TRACTION_REPLAY_DATA_DIR) + "/" + file, std::ios::binary);
    const std::vector<std::uint8_t> old((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_EQ(old.size(), size);
    ASSERT_EQ(old[8], version);
    EventsWorld b(neutral());
    b.w.restoreStateBytes(old.data(), old.size());
    EXPECT_EQ(b.w.tick(), 60u);
    const Vec2 at[4] = {{71.8596344, 7.75629663}, {71.8704605, 15.8459444}, {57.8206329, 8.36660671}, {57.8765945, 15.8460197}};
    for (std::size_t i = 0; i < 4; ++i) {
        const VehicleState& s = b.w.state(b.ids[i]);
        EXPECT_NEAR(s.position.x, at[i].x, 1e-6) << i;
        EXPECT_NEAR(s.position.y, at[i].y, 1e-6) << i;
        EXPECT_TRUE(b.w.inTrigger(b.ids[i], 0)) << i;
        for (const TyreState& t : s.tyres) EXPECT_EQ(t.deflection_m, Vec2{});
        EXPECT_FALSE(s.airborne) << i;
    }
    EXPECT_EQ(b.w.collisionFilter({BodyKind::Vehicle, b.ids[1]}), (CollisionFilter{kCategoryVehicle, kMaskAll & ~kCategoryVehicle}));
    EXPECT_EQ(b.w.userData({BodyKind::Vehicle, b.ids[2]}), 0x1234567890abcdefull);
    EXPECT_EQ(b.w.triggers().size(), 1u);
    const std::vector<std::uint8_t> v5 = b.w.saveStateBytes();
    EXPECT_EQ(v5[8], 5u);
    EXPECT_TRUE(namesField(v5, "car 4.tyre rear_right.deflection_m.x"));
    EXPECT_FALSE(namesField(old, "car 4.tyre rear_right.deflection_m.x"));
    EXPECT_TRUE(namesField(old, "car 4.user data"));
    EXPECT_EQ(namesField(old, "car 4.airborne"), version >= 4);  // version 4's flights
    EventsWorld c(neutral());
    c.w.restoreStateBytes(v5.data(), v5.size());
    const std::vector<std::uint64_t> once = b.run(60, 120);
    EXPECT_EQ(c.run(60, 120), once);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_GT((b.w.state(b.ids[i]).position - at[i]).length(), 0.5) << i;
}

}  // namespace

TEST(StateBytes, VersionThreeBytesAreStillRead) {
    // Main's version-3 writer (before main's version 4 and issue 34's tyres
    // as version 5): no flights, every car on the ground.
    expectOlderEventsWorldBytesRead("events_world_v3.bin", 7024, 3);
}

TEST(StateBytes, VersionFourBytesAreStillRead) {
    // Main's version-4 writer at c48d8fe (issue 31's flights, before issue
    // 34's tyres joined the cars' extras as version 5).
    expectOlderEventsWorldBytesRead("events_world_v4.bin", 7247, 4);
}

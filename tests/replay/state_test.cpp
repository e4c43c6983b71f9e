// Saving that never changes the run (WorldConfig::neutral_saves) and the
// state as bytes (World::saveStateBytes): docs/embedding.md "Neutral saves",
// docs/state-format.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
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


// The race's standings moved from the renderer into traction::race (issue
// 31, item 2): on every bundled replay, the test replays of many cars and a
// four-car AI race, Standings' order after every tick is the order the
// renderer's race panel computed before (CameraFrames::rank, kept here as it
// was, with the finish it counted from the first tick it saw).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/race/standings.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"

namespace traction {
namespace {

/// The renderer's order as it was (src/render/camera_frames.cpp before issue 31).
struct OldOrder {
    int race_laps = 0;
    std::vector<std::size_t> order;
    std::vector<std::uint64_t> finished_at;
    void rank(const World& world, const LevelDef& level) {
        const std::vector<VehicleId>& ids = world.vehicles();
        std::vector<int> laps(ids.size());
        order.resize(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) {
            order[i] = i;
            laps[i] = world.progress(ids[i]).laps;
        }
        const auto& cps = level.checkpoints;
        if (cps.empty()) return;
        std::vector<long> passed(ids.size());
        std::vector<double> to_next(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const RaceProgress& p = world.progress(ids[i]);
            passed[i] = static_cast<long>(p.laps) * static_cast<long>(cps.size()) + p.next_checkpoint;
            const LevelCheckpoint& cp = cps[static_cast<std::size_t>(p.next_checkpoint) % cps.size()];
            to_next[i] = (world.state(ids[i]).position - (cp.a + cp.b) * 0.5).length();
        }
        if (race_laps > 0)
            for (std::size_t i = 0; i < ids.size(); ++i)
                if (laps[i] >= race_laps) {
                    if (finished_at.size() < ids.size()) finished_at.assign(ids.size(), 0);
                    if (finished_at[i] == 0) finished_at[i] = world.tick();
                    passed[i] = static_cast<long>(race_laps) * static_cast<long>(cps.size());
                }
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            const bool fa = !finished_at.empty() && finished_at[a] > 0, fb = !finished_at.empty() && finished_at[b] > 0;
            if (fa != fb) return fa;
            if (fa) return finished_at[a] < finished_at[b];
            if (passed[a] != passed[b]) return passed[a] > passed[b];
            return to_next[a] < to_next[b];
        });
    }
};

/// Plays the replay, comparing the orders after every tick; how many
/// ticks had two or more cars to order.
long compare(const ReplayDef& r, int race_laps, const std::string& what) {
    ReplayPlayback p(r);
    OldOrder old;
    old.race_laps = race_laps;
    race::Standings now(r.level_def, {race_laps});
    long ordered = 0;
    old.rank(p.world(), *r.level_def);
    now.update(p.world());
    while (!p.done()) {
        p.step();
        old.rank(p.world(), *r.level_def);
        now.update(p.world());
        if (old.order != now.order()) {
            ADD_FAILURE() << what << ": tick " << p.world().tick() << " orders differ";
            return ordered;
        }
        if (p.world().vehicles().size() > 1) ++ordered;
    }
    return ordered;
}

std::vector<std::string> replayFiles(const char* dir) {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".json") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(StandingsOnReplays, EveryBundledReplayKeepsTheRenderersOrder) {
    for (const std::string& name : bundledReplayNames()) {
        const ReplayDef r = loadReplay(name);
        int laps = 0;  // as the renderer takes the race's laps from the replay
        if (r.expect)
            for (const ReplayCarExpect& c : r.expect->cars) laps = std::max(laps, c.laps.value_or(0));
        compare(r, laps, name);
        compare(r, 0, name + " (no end)");
    }
}

TEST(StandingsOnReplays, TheTestReplaysOfManyCarsKeepTheRenderersOrder) {
    long ordered = 0;
    for (const std::string& f : replayFiles(TRACTION_REPLAYS_DIR)) ordered += compare(loadReplayFile(f), 1, f);
    EXPECT_GT(ordered, 1000) << "ticks with cars to order";
}

TEST(StandingsOnReplays, AFourCarAIRaceKeepsTheRenderersOrderToTheFinish) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    RaceConfig c;
    c.cars = 4;
    c.laps = 1;
    const RaceResult race = runRace("city", level, "buggy", buggy, c);
    ASSERT_TRUE(race.all_finished());
    EXPECT_GT(compare(race.replay, 1, "a 4-car race"), 2000);
    // And the standings' winner is the race's.
    ReplayPlayback p(race.replay);
    race::Standings s(race.replay.level_def, {1});
    while (!p.done()) {
        p.step();
        s.update(p.world());
    }
    EXPECT_EQ(static_cast<int>(s.order().front()), race.order.front());
    for (const race::CarStanding& car : s.cars()) EXPECT_TRUE(car.finished);
}

}  // namespace
}  // namespace traction

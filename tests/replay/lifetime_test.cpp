// Made from temporaries, the players and the autopilot keep working: they own
// (or share) what they read, never a reference to the caller's object (issue
// 11). Under tools/sanitize.sh a dangling reference here is a use-after-free.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "traction/autopilot.hpp"
#include "traction/input_tape.hpp"
#include "traction/level_io.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {
std::string replays(const char* name) { return std::string(TRACTION_REPLAYS_DIR) + "/" + name; }

InputTape throttleThenBrake() {
    InputTape tape(2);
    tape[0].tick = 0;
    tape[0].throttle = 1.0;
    tape[1].tick = 3;
    tape[1].throttle = 0.0;
    tape[1].brake = 0.7;
    return tape;
}
}  // namespace

TEST(Lifetime, TapePlayerFromATemporaryTape) {
    TapePlayer p(throttleThenBrake());  // the tape dies at the end of this line
    EXPECT_EQ(p.inputAt(0).throttle, 1.0);
    EXPECT_EQ(p.inputAt(2).throttle, 1.0);
    EXPECT_EQ(p.inputAt(3).throttle, 0.0);
    EXPECT_EQ(p.inputAt(3).brake, 0.7);
    EXPECT_EQ(p.tape().size(), 2u);
}

TEST(Lifetime, TapePlayerOutlivesTheTapeItWasMadeFrom) {
    std::vector<TapePlayer> players;
    {
        const InputTape tape = throttleThenBrake();
        players.emplace_back(tape);  // a const lvalue still compiles, and is copied
    }
    EXPECT_EQ(players[0].inputAt(0).throttle, 1.0);
    EXPECT_EQ(players[0].inputAt(5).brake, 0.7);
}

TEST(Lifetime, ReplayPlaybackFromATemporaryReplay) {
    const RunSummary expected = runReplay(loadReplayFile(replays("offroad_drift.json")));
    ReplayPlayback playback(loadReplayFile(replays("offroad_drift.json")));  // a temporary
    while (!playback.done()) playback.step();
    EXPECT_EQ(playback.tick(), expected.ticks);
    EXPECT_EQ(playback.world().stateHash(), expected.state_hash);
}

TEST(Lifetime, ReplayPlaybackOutlivesItsReplay) {
    auto replay = std::make_unique<ReplayDef>(loadReplayFile(replays("offroad_drift.json")));
    const RunSummary expected = runReplay(*replay);
    ReplayPlayback playback(*replay);
    replay.reset();  // the replay, its tapes and its shared definitions go
    while (!playback.done()) playback.step();
    EXPECT_EQ(playback.world().stateHash(), expected.state_hash);
}

TEST(Lifetime, AutopilotFromATemporaryLevelAndVehicle) {
    // The trap of issue 11: both arguments are temporaries.
    Autopilot pilot(loadLevel("city"), loadVehicle("buggy"));
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    World world(level);
    const VehicleId id = world.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")),
                                          world.spawnPose(0));
    const std::size_t start = [&] {
        world.setInput(id, pilot.drive(world.state(id)));
        return pilot.pathIndex();
    }();
    double max_speed = 0.0;
    for (int t = 0; t < 600; ++t) {  // 10 s
        world.setInput(id, pilot.drive(world.state(id)));
        world.step();
        max_speed = std::max(max_speed, world.state(id).speed_mps);
    }
    EXPECT_GT(max_speed, 5.0);
    EXPECT_NE(pilot.pathIndex(), start);  // it drove along the line
}

TEST(Lifetime, AutopilotSameDriveFromATemporaryOrAKeptVehicle) {
    const LevelDef level = loadLevel("city");
    const VehicleDef kept = loadVehicle("buggy");
    Autopilot a(level, kept);
    Autopilot b(level, loadVehicle("buggy"));
    VehicleState s;
    s.position = level.driving_line.points.empty() ? Vec2{} : level.driving_line.points[0];
    s.speed_mps = 12.0;
    const DriverInput ia = a.drive(s), ib = b.drive(s);
    EXPECT_EQ(ia.steer, ib.steer);
    EXPECT_EQ(ia.throttle, ib.throttle);
    EXPECT_EQ(ia.brake, ib.brake);
}

// Replays are input tapes: a fresh world fed the same tape gives the same
// run, bit for bit, and a recorded drive plays back to the same hash.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include "traction/autopilot.hpp"
#include "traction/level_io.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"

using namespace traction;

namespace {
std::string replays(const char* name) { return std::string(TRACTION_REPLAYS_DIR) + "/" + name; }
std::string data(const char* name) { return std::string(TRACTION_REPLAY_DATA_DIR) + "/" + name; }
}  // namespace

TEST(ReplayDeterminism, SameReplayTwiceInOneProcessGivesTheSameHash) {
    const ReplayDef r = loadReplayFile(replays("offroad_drift.json"));
    const RunSummary a = runReplay(r);
    const RunSummary b = runReplay(loadReplayFile(replays("offroad_drift.json")));
    EXPECT_EQ(a.state_hash, b.state_hash);
    EXPECT_EQ(summaryJson(a), summaryJson(b));
}

TEST(ReplayDeterminism, TelemetryDoesNotChangeTheRun) {
    const ReplayDef r = loadReplayFile(data("short_drive.json"));
    std::ostringstream csv;
    TelemetryWriter tw(csv);
    const RunSummary with = runReplay(r, &tw);
    const RunSummary without = runReplay(r);
    EXPECT_EQ(with.state_hash, without.state_hash);
    // A row per tick per car, after the header.
    const std::string text = csv.str();
    const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    EXPECT_EQ(lines, 1 + 240u * 2);
}

TEST(ReplayDeterminism, DifferentInputsGiveDifferentHashes) {
    ReplayDef r = loadReplayFile(data("short_drive.json"));
    const std::uint64_t h = runReplay(r).state_hash;
    r.cars[0].inputs[1].steer = -0.49;  // one control, slightly different
    EXPECT_NE(runReplay(r).state_hash, h);
}

TEST(ReplayDeterminism, ARecordedDrivePlaysBackToTheSameHash) {
    auto level = std::make_shared<const LevelDef>(loadLevel("offroad"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    // The autopilot drives 20 s with recording on; its world's final hash is
    // in the expect block.
    const ReplayDef recorded = autodrive("offroad", level, "buggy", buggy, 0, 1, 60.0, 60 * 20);
    ASSERT_TRUE(recorded.expect && recorded.expect->state_hash);
    EXPECT_GT(recorded.cars[0].inputs.size(), 10u);
    // Written out, read back, played in a fresh world: the same hash.
    const ReplayDef loaded = loadReplayText(saveReplay(recorded), "recorded.json", "");
    const RunSummary s = runReplay(loaded);
    EXPECT_EQ(s.state_hash, *recorded.expect->state_hash);
    EXPECT_TRUE(s.passed());
}

TEST(ReplayDeterminism, WorldRecordingKeepsOnlyChanges) {
    World w(std::make_shared<UniformGround>(builtinSurface("asphalt")));
    const VehicleId id = w.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")), Pose{});
    w.setRecording(true);
    DriverInput in;
    in.throttle = 1.0;
    w.setInput(id, in);
    for (int i = 0; i < 10; ++i) w.step();
    in.steer = 0.5;
    w.setInput(id, in);
    for (int i = 0; i < 10; ++i) w.step();
    const InputTape& tape = w.recordedInputs(id);
    ASSERT_EQ(tape.size(), 2u);
    EXPECT_EQ(tape[0].tick, 0u);
    EXPECT_EQ(*tape[0].throttle, 1.0);
    EXPECT_FALSE(tape[0].steer.has_value());
    EXPECT_EQ(tape[1].tick, 10u);
    EXPECT_EQ(*tape[1].steer, 0.5);
    EXPECT_FALSE(tape[1].throttle.has_value());
}

TEST(ReplayDeterminism, TapePlayerHoldsControlsUntilChanged) {
    InputTape tape(2);
    tape[0].tick = 0;
    tape[0].throttle = 1.0;
    tape[1].tick = 5;
    tape[1].brake = 0.5;
    TapePlayer p(tape);
    for (std::uint64_t t = 0; t < 5; ++t) EXPECT_EQ(p.inputAt(t).throttle, 1.0);
    const DriverInput& at5 = p.inputAt(5);
    EXPECT_EQ(at5.throttle, 1.0);  // kept
    EXPECT_EQ(at5.brake, 0.5);
    EXPECT_EQ(at5.steer, 0.0);     // never set: 0
}

// Issue 10: a bundled lap does not depend on the tick rate. The autopilot
// laps each bundled level at 60, 120, 240 and 480 Hz; every lap is within
// 2 % of the 60 Hz one (measured: within 0.25 %).
TEST(TickRate, ABundledLapIsWithinTwoPercentAtEveryTickRate) {
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    for (const char* name : {"city", "offroad", "snow"}) {
        auto level = std::make_shared<const LevelDef>(loadLevel(name));
        double at60 = 0.0;
        for (const double hz : {60.0, 120.0, 240.0, 480.0}) {
            AutodriveReport report;
            autodrive(name, level, "buggy", buggy, 0, 1, hz, static_cast<std::uint64_t>(300.0 * hz), {}, &report);
            ASSERT_EQ(report.laps, 1) << name << " at " << hz << " Hz: " << report.summary(1);
            if (hz == 60.0) at60 = report.first_lap_s;
            EXPECT_NEAR(report.first_lap_s, at60, 0.02 * at60) << name << " at " << hz << " Hz";
            std::printf("%s at %.0f Hz: lap %.2f s (%+.2f %% of 60 Hz)\n", name, hz, report.first_lap_s,
                        100.0 * (report.first_lap_s / at60 - 1.0));
        }
    }
}

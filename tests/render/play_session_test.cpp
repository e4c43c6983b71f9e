// Playing by hand without a window: controls drive the car, fixed ticks come
// from real time with an accumulator, drawing interpolates, a restart starts
// over, and the recording replays to the same state hash. And the window
// itself under SDL's dummy video driver, with injected key events.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render_test_util.hpp"
#include "traction/render/play_session.hpp"
#include "traction/render/play_window.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::render {
namespace {

std::shared_ptr<const VehicleDef> buggy() {
    return std::make_shared<const VehicleDef>(loadVehicle("buggy"));
}

// The replay through its file form, as `traction run` would read it.
std::uint64_t replayedHash(const PlaySession& s) {
    const std::string text = saveReplay(s.recordedReplay("ice_pad.json", "buggy"));
    return runReplay(loadReplayText(text, "played.json", TRACTION_RENDER_TEST_DATA_DIR)).state_hash;
}

TEST(PlaySession, ControlsDriveTheCarAndTheRecordingReplaysToTheSameHash) {
    PlaySession s(test::icePad(), buggy());
    const Vec2 start = s.world().state(s.vehicle()).position;
    s.setHeld(Control::Throttle, true);
    for (int i = 0; i < 120; ++i) s.step();
    s.setHeld(Control::SteerLeft, true);
    for (int i = 0; i < 30; ++i) s.step();
    s.setHeld(Control::SteerLeft, false);
    s.setHeld(Control::Throttle, false);
    s.setAnalog({0.3, 0.0, 0.37, 0.0});  // a gamepad takes over
    for (int i = 0; i < 40; ++i) s.step();
    s.setAnalog({});
    s.setHeld(Control::Brake, true);
    s.setHeld(Control::Handbrake, true);
    for (int i = 0; i < 60; ++i) s.step();
    EXPECT_EQ(s.ticks(), 250u);
    const VehicleState& st = s.world().state(s.vehicle());
    EXPECT_GT(st.position.x - start.x, 15.0);
    EXPECT_GT(st.position.y - start.y, 0.5);  // steered left (+y)
    EXPECT_EQ(replayedHash(s), s.stateHash());
    const ReplayDef r = s.recordedReplay("ice_pad.json", "buggy");
    EXPECT_EQ(r.ticks, 250u);
    ASSERT_TRUE(r.expect && r.expect->state_hash);
    EXPECT_EQ(*r.expect->state_hash, s.stateHash());
}

TEST(PlaySession, KeysAndGamepadCombine) {
    PlaySession s(test::icePad(), buggy());
    s.setAnalog({0.456, 0.2, -0.333, 0.0});
    DriverInput in = s.input();
    EXPECT_DOUBLE_EQ(in.throttle, 0.46);  // hundredths
    EXPECT_DOUBLE_EQ(in.steer, -0.33);
    s.setHeld(Control::SteerRight, true);
    s.setHeld(Control::Brake, true);
    in = s.input();
    EXPECT_DOUBLE_EQ(in.steer, 1.0);  // the keys steer when they do
    EXPECT_DOUBLE_EQ(in.brake, 1.0);  // the larger pedal wins
    s.selectReverse(true);
    EXPECT_TRUE(s.input().reverse);
    s.setAnalog({5.0, -1.0, 9.0, 0.0});  // clamped into range
    s.setHeld(Control::SteerRight, false);
    EXPECT_DOUBLE_EQ(s.input().throttle, 1.0);
    EXPECT_DOUBLE_EQ(s.input().steer, 1.0);
}

TEST(PlaySession, AdvanceRunsWholeTicksAndKeepsTheRest) {
    PlayConfig no_countdown;  // (a race's countdown runs no ticks: race_test.cpp)
    no_countdown.countdown_s = 0.0;
    PlaySession s(test::icePad(), buggy(), no_countdown);
    EXPECT_EQ(s.advance(0.5 / 60.0), 0);
    EXPECT_NEAR(s.alpha(), 0.5, 1e-9);
    EXPECT_EQ(s.advance(0.75 / 60.0), 1);
    EXPECT_NEAR(s.alpha(), 0.25, 1e-9);
    EXPECT_EQ(s.advance(1.0), 10);  // capped: a stall does not race ahead
    EXPECT_LT(s.alpha(), 1.0);
    EXPECT_EQ(s.ticks(), 11u);
    EXPECT_EQ(s.advance(-1.0), 0);
}

TEST(PlaySession, DrawingInterpolatesBetweenTheLastTwoTicks) {
    PlaySession s(test::icePad(), buggy());
    s.setHeld(Control::Throttle, true);
    for (int i = 0; i < 60; ++i) s.step();
    const double before = s.currentScene().cars[0].position.x;
    s.step();
    const double after = s.currentScene().cars[0].position.x;
    ASSERT_GT(after, before);
    s.advance(0.5 / 60.0);  // half a tick into the next
    const double drawn = s.drawScene().cars[0].position.x;
    EXPECT_NEAR(drawn, 0.5 * (before + after), 1e-9);
}

TEST(PlaySession, RestartStartsAFreshRunAndRecording) {
    PlaySession s(test::icePad(), buggy());
    int restarted = 0;
    s.onRestart([&] { ++restarted; });
    s.setHeld(Control::Throttle, true);
    for (int i = 0; i < 90; ++i) s.step();
    s.restart();
    EXPECT_EQ(restarted, 1);
    EXPECT_EQ(s.ticks(), 0u);
    EXPECT_EQ(s.restarts(), 1);
    EXPECT_NEAR(s.world().state(s.vehicle()).position.x, 15.0, 1e-6);
    for (int i = 0; i < 40; ++i) s.step();
    EXPECT_EQ(s.recordedReplay("ice_pad.json", "buggy").ticks, 40u);
    EXPECT_EQ(replayedHash(s), s.stateHash());
}

TEST(PlayWindow, ParsesKeyScriptsAndRejectsBadOnes) {
    const auto keys = parseKeyScript("30:up:Up, 0:down:Up,10:down:Space");
    ASSERT_EQ(keys.size(), 3u);
    EXPECT_EQ(keys[0].tick, 0u);  // sorted by tick
    EXPECT_TRUE(keys[0].down);
    EXPECT_EQ(keys[2].key, "Up");
    EXPECT_FALSE(keys[2].down);
    EXPECT_THROW(parseKeyScript("0:down"), std::invalid_argument);
    EXPECT_THROW(parseKeyScript("x:down:Up"), std::invalid_argument);
    EXPECT_THROW(parseKeyScript("0:press:Up"), std::invalid_argument);
    EXPECT_THROW(parseKeyScript("0:down:NoSuchKey"), std::invalid_argument);
}

TEST(PlayWindow, WithoutADisplayItSaysSo) {
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    unsetenv("SDL_VIDEODRIVER");
    PlaySession s(test::icePad(), buggy());
    std::string error;
    EXPECT_EQ(runPlayWindow(s, PlayWindowOptions{}, error), 2);
    EXPECT_NE(error.find("no display"), std::string::npos) << error;
    EXPECT_EQ(s.ticks(), 0u);
}

TEST(PlayWindow, InjectedKeysDriveTheCarUnderTheDummyDriver) {
    setenv("SDL_VIDEODRIVER", "dummy", 1);
    PlaySession s(test::icePad(), buggy());
    PlayWindowOptions o;
    o.width = 160;
    o.height = 90;
    o.max_ticks = 150;
    o.script = parseKeyScript("0:down:W,60:down:A,90:up:A,120:up:W,120:down:S");
    std::string error;
    ASSERT_EQ(runPlayWindow(s, o, error), 0) << error;
    EXPECT_EQ(s.ticks(), 150u);
    const VehicleState& st = s.world().state(s.vehicle());
    EXPECT_GT(st.position.x, 15.0 + 5.0);  // W drove it forward
    EXPECT_GT(st.position.y, 20.0);        // A steered it left
    EXPECT_EQ(replayedHash(s), s.stateHash());
}

}  // namespace
}  // namespace traction::render

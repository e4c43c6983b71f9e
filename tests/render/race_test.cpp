// Playing a race: AI opponents (RaceDriver), positions and lap times, the finish,
// the gearbox selector that brakes before it engages the other way, a car
// that idles on known ground before the first tick, and the overlay a
// driver sees.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "render_test_util.hpp"
#include "traction/autopilot.hpp"
#include "traction/race_driver.hpp"
#include "traction/render/palette.hpp"
#include "traction/level_ground.hpp"
#include "traction/render/play_overlay.hpp"
#include "traction/render/play_session.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::render {
namespace {

std::shared_ptr<const VehicleDef> buggy() { return std::make_shared<const VehicleDef>(loadVehicle("buggy")); }
std::shared_ptr<const LevelDef> city() { return std::make_shared<const LevelDef>(loadLevel("city")); }

PlayConfig race(int opponents, int laps) {
    PlayConfig c;
    c.opponents = opponents;
    c.laps = laps;
    return c;
}

TEST(Race, OpponentsStartAheadOfAStandingPlayerAndLapUnhindered) {
    PlaySession s(city(), buggy(), race(3, 1));
    // The AI drivers' lap as their speed plan predicts it (from a standing start: a little more).
    const double predicted = RaceDriver(computeCourse(*city(), *buggy())).plan().lap_time_s;
    ASSERT_EQ(s.standings().size(), 4u);
    EXPECT_TRUE(s.standings()[0].player);
    ASSERT_NE(s.message(0), nullptr);
    EXPECT_EQ(s.message(0)->text, "LAP 1 OF 1");
    for (int i = 0; i < 100 * 60 && !(s.standings()[1].finished && s.standings()[2].finished && s.standings()[3].finished); ++i)
        s.step();
    const auto& st = s.standings();
    std::set<int> positions;
    for (const RaceStanding& r : st) positions.insert(r.position);
    EXPECT_EQ(positions, (std::set<int>{1, 2, 3, 4}));
    EXPECT_EQ(st[0].position, 4) << "the player never moved";
    EXPECT_FALSE(st[0].finished);
    for (std::size_t k = 1; k < 4; ++k) {
        SCOPED_TRACE(k);
        EXPECT_TRUE(st[k].finished);
        EXPECT_EQ(st[k].laps, 1);
        EXPECT_GT(st[k].last_lap_s, predicted);
        // The player starts behind them: nobody waits for a car that has not
        // moved (three AI cars racing alone, `traction race city --cars 3
        // --laps 1`, lap in 54.0, 56.0 and 57.2 s; these in 56.0 and 57.3).
        EXPECT_LT(st[k].last_lap_s, 1.2 * predicted);
        EXPECT_EQ(st[k].best_lap_s, st[k].last_lap_s);
        EXPECT_EQ(st[k].finish_time_s, st[k].last_lap_s) << "one lap from the start";
    }
    // Finishers rank by their time.
    std::vector<const RaceStanding*> by_pos;
    for (const RaceStanding& r : st) by_pos.push_back(&r);
    std::sort(by_pos.begin(), by_pos.end(), [](auto a, auto b) { return a->position < b->position; });
    EXPECT_LE(by_pos[0]->finish_time_s, by_pos[1]->finish_time_s);
    EXPECT_LE(by_pos[1]->finish_time_s, by_pos[2]->finish_time_s);
    // Every car is in the recording, and it replays to the same state.
    const ReplayDef r = s.recordedReplay("city", "buggy");
    ASSERT_EQ(r.cars.size(), 4u);
    EXPECT_EQ(s.playerSpawn(), 3);
    EXPECT_EQ(r.cars[0].spawn, 3) << "the player, the World's first car, on the grid's last spawn";
    EXPECT_EQ(r.cars[1].spawn, 0);
    EXPECT_EQ(r.cars[3].spawn, 2);
    EXPECT_EQ(runReplay(loadReplayText(saveReplay(r), "race.json", "")).state_hash, s.stateHash());
}

TEST(Race, ThePlayersLapsAndFinishAreAnnounced) {
    // The player drives the autopilot's way: its inputs are the player's own.
    auto level = city();
    auto car = buggy();
    PlaySession s(level, car, race(0, 1));
    Autopilot pilot(*level, *car);
    std::string finished;
    for (int i = 0; i < 100 * 60 && finished.empty(); ++i) {
        const DriverInput in = pilot.drive(s.world().state(s.vehicle()));
        s.setAnalog({in.throttle, in.brake, in.steer, in.handbrake});
        s.step();
        if (const RaceMessage* m = s.message(0); m && m->text.rfind("FINISHED", 0) == 0) finished = m->text;
    }
    EXPECT_EQ(finished.substr(0, 16), "FINISHED 1ST IN ") << finished;
    EXPECT_TRUE(s.standings()[0].finished);
    EXPECT_NEAR(s.standings()[0].finish_time_s, 70.1, 1.5) << "about the autopilot's own lap";
}

TEST(Race, ARaceStartsAfterACountdownInWhichNoCarMoves) {
    PlaySession s(city(), buggy(), race(3, 1));
    EXPECT_DOUBLE_EQ(s.countdown(), 3.0);
    EXPECT_EQ(s.advance(1.0), 0) << "no tick in the countdown";
    EXPECT_EQ(s.advance(1.5), 0);
    EXPECT_DOUBLE_EQ(s.countdown(), 0.5);
    EXPECT_EQ(s.ticks(), 0u);
    // The frame that ends it runs what is left of its time: 0.1 s, 6 ticks at 60 Hz.
    EXPECT_EQ(s.advance(0.6 + 1e-9), 6);
    EXPECT_EQ(s.countdown(), 0.0);
    ASSERT_NE(s.message(60), nullptr);
    EXPECT_EQ(s.message(60)->text, "GO!   LAP 1 OF 1");
    // A restart counts down again; free driving and a scripted step() do not.
    s.restart();
    EXPECT_DOUBLE_EQ(s.countdown(), 3.0);
    s.step();
    EXPECT_EQ(s.countdown(), 0.0);
    PlaySession free_drive(city(), buggy(), race(0, 0));
    EXPECT_EQ(free_drive.countdown(), 0.0);
    EXPECT_EQ(free_drive.advance(0.1 + 1e-9), 6);
}

TEST(Race, OpponentsNeedARacingLineAndSpawns) {
    EXPECT_THROW(PlaySession(test::icePad(), buggy(), race(1, 1)), std::invalid_argument);
    try {
        PlaySession(city(), buggy(), race(4, 1));
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "PlaySession: 4 opponents after spawn 0 need 5 spawns; the level has 4");
    }
}

TEST(Selector, DriveChosenWhileRollingBackBrakesToAStopThenDrives) {
    PlaySession s(test::icePad(), buggy(), race(0, 0));
    s.selectReverse(true);
    s.setHeld(Control::Throttle, true);
    for (int i = 0; i < 120; ++i) s.step();
    const VehicleState& st = s.world().state(s.vehicle());
    ASSERT_EQ(st.gear, -1);
    const double back = -st.local_velocity.x;
    ASSERT_GT(back, 2.0) << "rolling backwards";
    EXPECT_EQ(s.selector(), Selector::Reverse);
    s.selectReverse(false);  // E, throttle still held
    EXPECT_EQ(s.selector(), Selector::ToDrive);
    EXPECT_EQ(s.input().throttle, 0.0) << "the pedal brakes";
    EXPECT_EQ(s.input().brake, 1.0);
    double fastest_back = back;
    int ticks = 0;
    while (s.world().state(s.vehicle()).gear < 0 && ticks < 600) {
        s.step();
        ++ticks;
        fastest_back = std::max(fastest_back, -s.world().state(s.vehicle()).local_velocity.x);
    }
    EXPECT_LT(ticks, 600) << "drive engaged";
    EXPECT_LE(fastest_back, back + 1e-9) << "never faster backwards after E";
    EXPECT_EQ(s.selector(), Selector::Drive);
    for (int i = 0; i < 120; ++i) s.step();
    EXPECT_GT(s.world().state(s.vehicle()).local_velocity.x, 2.0) << "and then forwards";
}

TEST(Selector, AManualGearboxSaysSo) {
    VehicleDef manual = loadVehicle("buggy");
    manual.transmission.automatic = false;
    PlaySession s(test::icePad(), std::make_shared<const VehicleDef>(manual), race(0, 0));
    EXPECT_EQ(s.selector(), Selector::Manual);
}

TEST(FirstFrame, TheCarIdlesOnKnownGroundBeforeTheFirstTick) {
    auto car = buggy();
    PlaySession s(city(), car);
    const CarSnapshot& c = s.currentScene().cars.at(0);
    EXPECT_EQ(c.engine_rpm, car->engine.idle_rpm);
    for (const TyreSnapshot& t : c.tyres) EXPECT_EQ(t.surface, "asphalt");
}

TEST(Overlay, ShowsTheRacePanelTheMinimapAndTheMessage) {
    auto level = city();
    PlaySession s(level, buggy(), race(1, 3));
    SceneOptions so;
    so.width = 640;
    so.height = 360;
    so.hud = false;
    so.follow_view_height_m = 50.0;
    SceneRenderer r(level, so);
    r.draw(s.drawScene(), CameraMode::Follow, 0);
    const Image before = r.frame().image();
    PlayOverlay overlay(level, 640, 360);
    PlayOverlayOptions o;
    o.help = "HELP";
    overlay.draw(r.frame(), s, r.view(), o);
    const Image after = r.frame().image();
    auto darker = [&](int x, int y) {
        const Rgb a = before.at(x, y), b = after.at(x, y);
        return b.r + b.g + b.b < a.r + a.g + a.b;
    };
    // The race panel darkens the top-right corner; the message band the top middle.
    EXPECT_TRUE(darker(634, 5)) << "the panel's margin";
    EXPECT_TRUE(darker(255, 56)) << "LAP 1 OF 3, on its band";
    // The minimap shows the level small, in the bottom-right corner: the
    // town's blocks show in it.
    const RectI mini = overlay.minimapRect();
    EXPECT_GT(mini.x, 400);
    EXPECT_GT(mini.y, 200);
    bool town = false;
    for (int y = mini.y; y < mini.y + mini.h && !town; ++y)
        for (int x = mini.x; x < mini.x + mini.w && !town; ++x) town = after.at(x, y) == kBlockColor;
    EXPECT_TRUE(town);
    // The help line sits on a dark band at the bottom left.
    EXPECT_TRUE(darker(2, 358));
    // Later, the message is gone; the panel stays.
    for (int i = 0; i < 200; ++i) s.step();
    r.draw(s.drawScene(), CameraMode::Follow, 0);
    const Image again_before = r.frame().image();
    overlay.draw(r.frame(), s, r.view(), PlayOverlayOptions{});
    EXPECT_EQ(r.frame().image().at(255, 56), again_before.at(255, 56));
}

TEST(Overlay, TargetLinesSayTheMedalsAndWhichTheBestLapBeat) {
    LevelTargetTimes t;
    t.gold_s = 44.5;
    t.silver_s = 50.4;
    t.bronze_s = 63.0;
    auto texts = [&](double best) {
        std::vector<std::string> out;
        for (const TargetLine& l : targetLines(t, best)) out.push_back(l.text);
        return out;
    };
    EXPECT_EQ(texts(0.0), (std::vector<std::string>{"GOLD 44.50", "SILVER 50.40", "BRONZE 1:03.00", "MEDAL -"}));
    EXPECT_EQ(texts(47.25).back(), "MEDAL SILVER");
    EXPECT_EQ(texts(44.5).back(), "MEDAL GOLD");
    EXPECT_EQ(texts(70.0).back(), "MEDAL -");
    EXPECT_EQ(targetLines(t, 60.0).back().medal, Medal::Bronze);
}

TEST(Overlay, TheRacePanelShowsTheLevelsTargetTimesInTheirColours) {
    // City with target times and without: the panel's text in gold, silver
    // and bronze only with them, below the lap times (the panel grows down).
    auto panelColours = [](std::shared_ptr<const LevelDef> level, int& bottom) {
        PlaySession s(level, buggy(), race(0, 3));
        SceneOptions so;
        so.width = 640;
        so.height = 360;
        so.hud = false;
        SceneRenderer r(level, so);
        r.draw(s.drawScene(), CameraMode::Follow, 0);
        PlayOverlay overlay(level, 640, 360);
        overlay.draw(r.frame(), s, r.view(), PlayOverlayOptions{});
        const Image img = r.frame().image();
        std::set<std::tuple<int, int, int>> seen;
        bottom = 0;
        for (int y = 0; y < 180; ++y)
            for (int x = 480; x < 640; ++x) {
                const Rgb c = img.at(x, y);
                for (Medal m : {Medal::Gold, Medal::Silver, Medal::Bronze})
                    if (c == medalColor(m)) {
                        seen.insert({c.r, c.g, c.b});
                        bottom = std::max(bottom, y);
                    }
            }
        return seen.size();
    };
    int bottom_without = 0, bottom_with = 0;
    EXPECT_EQ(panelColours(city(), bottom_without), 0u);
    LevelDef with = *city();
    with.target_times = targetTimesFromLap(52.0, "buggy");
    EXPECT_EQ(panelColours(std::make_shared<const LevelDef>(with), bottom_with), 3u);
    // Seven lines of 9 px down from the top (POS, LAP, TIME, LAST, BEST, then
    // the medals), the bronze line the last coloured one.
    EXPECT_GT(bottom_with, 4 + 7 * 9);
    EXPECT_LT(bottom_with, 4 + 8 * 9 + 9);
}

}  // namespace
}  // namespace traction::render

namespace traction::render {
namespace {

TEST(ChaseCamera, TheCarsForwardPointsUpAndTheLevelTurnsWithIt) {
    auto level = city();
    PlaySession s(level, buggy(), race(0, 0));
    s.setHeld(Control::Throttle, true);
    s.setHeld(Control::SteerLeft, true);
    for (int i = 0; i < 150; ++i) s.step();  // turning left: heading well off east
    const CarSnapshot& car = s.currentScene().cars[0];
    ASSERT_GT(std::fabs(car.heading_rad), 0.5);
    SceneOptions so;
    so.width = 320;
    so.height = 240;
    so.follow_view_height_m = 50.0;
    so.hud = false;  // the panel covers a fifth of the samples below, more when its text is wider
    SceneRenderer r(level, so);
    r.draw(s.currentScene(), CameraMode::Chase, 0);
    const View& v = r.view();
    ASSERT_TRUE(v.turned());
    const Vec2 fwd{std::cos(car.heading_rad), std::sin(car.heading_rad)};
    const PointF at = v.toScreen(car.position), ahead = v.toScreen(car.position + fwd * 10.0);
    EXPECT_NEAR(ahead.x, at.x, 0.5) << "straight up the screen";
    EXPECT_NEAR(at.y - ahead.y, 10.0 * v.pixels_per_metre, 0.5);
    EXPECT_GT(at.y, 0.5 * so.height) << "below the middle: the road ahead shows";
    // The picture is the level's, turned: a point's pixel is its surface's colour.
    const LevelGround ground(*level);
    const Image img = r.frame().image();
    int match = 0, total = 0;
    for (int y = 5; y < so.height; y += 23)
        for (int x = 5; x < so.width; x += 23) {
            const Vec2 p = v.toWorld(x + 0.5, y + 0.5);
            ++total;
            const Rgb got = img.at(x, y), want = ground.sample(p).surface->color;
            match += got == want || got == kBlockColor || got == outOfPlay(want) ? 1 : 0;
        }
    EXPECT_GT(match, total * 80 / 100) << match << " of " << total;
}

}  // namespace
}  // namespace traction::render

// The race cameras (camera_frames.hpp) draw what they say: the car followed
// at the frame's centre, the leader followed as the lead changes, the
// overview with every car where it is and the racing line, four cars in
// four quarters. Pixels read back from frames of a short AI race on city.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "render_test_util.hpp"
#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/render/camera_frames.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/palette.hpp"
#include "traction/replay_runner.hpp"
#include "traction/speed_plan.hpp"
#include "traction/vehicle_io.hpp"

namespace traction::render {
namespace {

constexpr int kW = 320, kH = 180;

// Four AI cars on city for 25 s (by then the lead has changed hands).
const RaceResult& race() {
    static const RaceResult r = [] {
        auto level = std::make_shared<const LevelDef>(loadLevel("city"));
        auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
        RaceConfig cfg;
        cfg.cars = 4;
        cfg.laps = 1;
        cfg.max_seconds = 25;
        return runRace("city", level, "buggy", buggy, cfg);
    }();
    return r;
}

bool near(Rgb a, Rgb b, int tolerance = 0) {
    return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

// The centre of a rectangle, px.
PointF centre(RectI r) { return {static_cast<float>(r.x) + 0.5f * static_cast<float>(r.w), static_cast<float>(r.y) + 0.5f * static_cast<float>(r.h)}; }

// Whether a pixel within `r` px of (x, y) has colour c.
bool colourNear(const Image& img, PointF p, Rgb c, int r = 1) {
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int x = static_cast<int>(std::lround(p.x)) + dx, y = static_cast<int>(std::lround(p.y)) + dy;
            if (x >= 0 && y >= 0 && x < img.width && y < img.height && near(img.at(x, y), c)) return true;
        }
    return false;
}

// Plays the race, drawing every `every`-th tick and calling `check(frames,
// scene)` on it, until check returns false or the race ends.
template <typename Check>
void play(CameraFramesOptions o, std::uint64_t every, Check check) {
    if (o.width == CameraFramesOptions{}.width) {  // not chosen: small
        o.width = kW;
        o.height = kH;
    }
    ReplayPlayback playback(race().replay);
    CameraFrames frames(race().replay.level_def, o);
    for (;;) {
        const SceneSnapshot scene = captureScene(playback.world());
        frames.addTick(scene, playback.world());
        if (scene.tick % every == 0) {
            frames.draw(scene);
            if (!check(frames, scene)) return;
        }
        if (playback.done()) return;
        playback.step();
    }
}

TEST(Cameras, FollowKeepsTheChosenCarAtTheCentre) {
    CameraFramesOptions o;
    o.camera = CameraMode::Follow;
    o.car = 2;
    int checked = 0;
    play(o, 300, [&](const CameraFrames& f, const SceneSnapshot& s) {
        const Image img = f.frame().image();
        EXPECT_TRUE(colourNear(img, {kW / 2.0f, kH / 2.0f}, carColor(2))) << "tick " << s.tick;
        EXPECT_FALSE(colourNear(img, {kW / 2.0f, kH / 2.0f}, carColor(0), 0)) << "tick " << s.tick;
        ++checked;
        return true;
    });
    EXPECT_EQ(checked, 6);  // ticks 0, 300, .., 1500
}

TEST(Cameras, LeaderFollowsWhoeverLeads) {
    // The camera follows the leader once it has led a second (60 ticks),
    // and never a car that has not led.
    CameraFramesOptions o;
    o.camera = CameraMode::Leader;
    std::set<std::size_t> followed, leaders;
    std::size_t lead = 0;
    std::uint64_t lead_since = 0;
    int held = 0;
    play(o, 1, [&](const CameraFrames& f, const SceneSnapshot& s) {
        if (s.tick == 0 || f.order().front() != lead) {
            lead = f.order().front();
            lead_since = s.tick;
        }
        leaders.insert(lead);
        const std::size_t car = f.followedLeader();
        followed.insert(car);
        if (s.tick - lead_since >= 60) {
            EXPECT_EQ(car, lead) << "tick " << s.tick << ": led since " << lead_since;
            ++held;
        }
        if (s.tick % 60 == 0) {
            const Image img = f.frame().image();
            EXPECT_TRUE(colourNear(img, {kW / 2.0f, kH / 2.0f}, carColor(car))) << "tick " << s.tick << " car " << car;
        }
        return true;
    });
    EXPECT_GE(followed.size(), 2u) << "the lead never changed: the test cannot tell leader from car 0";
    for (const std::size_t car : followed) EXPECT_EQ(leaders.count(car), 1u) << "car " << car << " never led";
    EXPECT_GT(held, 1000);
}

TEST(Cameras, OverviewShowsTheWholeLevelEveryCarAndTheRacingLine) {
    CameraFramesOptions o;
    o.camera = CameraMode::Overview;
    o.race_panel = false;
    auto level = race().replay.level_def;
    auto course = computeCourse(*level, *race().replay.cars.front().def);
    o.racing_line = course->line.points;
    play(o, 900, [&](const CameraFrames& f, const SceneSnapshot& s) {
        if (s.tick != 900) return true;
        const Image img = f.frame().image();
        const View& v = f.view();
        // The level's bounds lie inside the frame.
        const Aabb box = levelBounds(*level);
        for (const Vec2 corner : {box.min, box.max}) {
            const PointF p = v.toScreen(corner);
            EXPECT_TRUE(p.x >= 0 && p.y >= 0 && p.x <= kW && p.y <= kH) << p.x << ", " << p.y;
        }
        for (std::size_t i = 0; i < s.cars.size(); ++i)
            EXPECT_TRUE(colourNear(img, v.toScreen(s.cars[i].position), carColor(i))) << "car " << i;
        // The racing line: its colour at most of its points (where no car or HUD covers it).
        int on = 0, n = 0;
        for (std::size_t k = 0; k < course->line.points.size(); k += 10, ++n)
            on += colourNear(img, v.toScreen(course->line.points[k]), kRacingLineColor) ? 1 : 0;
        EXPECT_GT(on, n * 3 / 4) << on << " of " << n;
        return false;
    });
    // And without a line given, none is drawn.
    o.racing_line.clear();
    play(o, 1, [&](const CameraFrames& f, const SceneSnapshot&) {
        const Image img = f.frame().image();
        int on = 0;
        for (std::size_t k = 0; k < course->line.points.size(); k += 10)
            on += colourNear(img, f.view().toScreen(course->line.points[k]), kRacingLineColor) ? 1 : 0;
        EXPECT_EQ(on, 0);
        return false;
    });
}

TEST(Cameras, SplitShowsFourCarsInFourQuarters) {
    CameraFramesOptions o;
    o.camera = CameraMode::Split;
    o.race_panel = false;
    // Quarters of 320×180: each one's HUD (top left, ≈ 170×75 px) clear of its centre.
    o.width = 2 * kW;
    o.height = 2 * kH;
    int checked = 0;
    play(o, 500, [&](const CameraFrames& f, const SceneSnapshot& s) {
        const Image img = f.frame().image();
        for (int q = 0; q < 4; ++q) {
            const RectI r = f.quarter(q);
            EXPECT_EQ(r.w, kW);
            EXPECT_EQ(r.h, kH);
            EXPECT_TRUE(colourNear(img, centre(r), carColor(static_cast<std::size_t>(q)))) << "quarter " << q << " tick " << s.tick;
        }
        ++checked;
        return true;
    });
    EXPECT_EQ(checked, 4);  // ticks 0, 500, 1000, 1500
    // From car 2 of four: two quarters, the rest empty.
    o.car = 2;
    play(o, 1, [&](const CameraFrames& f, const SceneSnapshot&) {
        const Image img = f.frame().image();
        const RectI r2 = f.quarter(2), r3 = f.quarter(3);
        EXPECT_TRUE(colourNear(img, centre(f.quarter(0)), carColor(2)));
        EXPECT_TRUE(near(img.at(r2.x + r2.w / 2, r2.y + r2.h / 2), img.at(r3.x + r3.w / 2, r3.y + r3.h / 2)));
        EXPECT_FALSE(colourNear(img, centre(r2), carColor(0), 3));
        return false;
    });
}

}  // namespace
}  // namespace traction::render

namespace traction::render {
namespace {

TEST(Cameras, TheStandingsEndAsTheRaceResultsDo) {
    // A whole one-lap race: finishers keep the place they finished in (the
    // World counts on as they roll past the line), the order ends as
    // traction race's results table.
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    RaceConfig cfg;
    cfg.cars = 3;
    cfg.laps = 1;
    const RaceResult result = runRace("city", level, "buggy", buggy, cfg);
    ASSERT_TRUE(result.all_finished());
    CameraFramesOptions o;
    o.width = 64;
    o.height = 36;
    o.race_laps = 1;
    ReplayPlayback playback(result.replay);
    CameraFrames frames(level, o);
    frames.addTick(captureScene(playback.world()), playback.world());
    while (!playback.done()) {
        playback.step();
        frames.addTick(captureScene(playback.world()), playback.world());
    }
    ASSERT_EQ(frames.order().size(), 3u);
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(frames.order()[k], static_cast<std::size_t>(result.order[k])) << "position " << k + 1;
}

}  // namespace
}  // namespace traction::render

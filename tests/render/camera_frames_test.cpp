// The race cameras (camera_frames.hpp) draw what they say: the car followed
// at the frame's centre, the leader followed as the lead changes, the
// overview with every car where it is and the racing line, four cars in
// four quarters. Pixels read back from frames of a short AI race on city.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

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

// The view shows nothing beyond the level and its 10 m margin (the
// following cameras are clamped to it; issue 38: the first 8 s were half
// empty ground outside the town).
void expectWithinLevel(const View& v, int w, int h, std::uint64_t tick) {
    Aabb box = levelBounds(*race().replay.level_def);
    const Vec2 a = v.toWorld(0, 0), b = v.toWorld(w, h);
    EXPECT_GE(std::min(a.x, b.x), box.min.x - 10.0 - 1e-6) << "tick " << tick;
    EXPECT_LE(std::max(a.x, b.x), box.max.x + 10.0 + 1e-6) << "tick " << tick;
    EXPECT_GE(std::min(a.y, b.y), box.min.y - 10.0 - 1e-6) << "tick " << tick;
    // The top band may reach past it (the car kept out from under the HUD),
    // at most half the view.
    EXPECT_LE(std::max(a.y, b.y), box.max.y + 10.0 + 0.5 * (std::max(a.y, b.y) - std::min(a.y, b.y)) + 1e-6)
        << "tick " << tick;
}

TEST(Cameras, FollowKeepsTheChosenCarInViewAndTheViewInTheLevel) {
    CameraFramesOptions o;
    o.camera = CameraMode::Follow;
    o.car = 2;
    int checked = 0;
    play(o, 300, [&](const CameraFrames& f, const SceneSnapshot& s) {
        const Image img = f.frame().image();
        const PointF at = f.view().toScreen(s.cars[2].position);
        EXPECT_TRUE(colourNear(img, at, carColor(2))) << "tick " << s.tick;
        expectWithinLevel(f.view(), kW, kH, s.tick);
        EXPECT_GT(at.y, static_cast<float>(f.overlays().front().box.y + f.overlays().front().box.h))
            << "tick " << s.tick << ": the car under the HUD";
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
            const PointF at = f.view().toScreen(s.cars[car].position);
            EXPECT_TRUE(colourNear(img, at, carColor(car)))
                << "tick " << s.tick << " car " << car << " at " << at.x << ", " << at.y;
            expectWithinLevel(f.view(), kW, kH, s.tick);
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
            const PointF at = f.view(q).toScreen(s.cars[static_cast<std::size_t>(q)].position);
            EXPECT_TRUE(colourNear(img, {at.x + static_cast<float>(r.x), at.y + static_cast<float>(r.y)},
                                   carColor(static_cast<std::size_t>(q))))
                << "quarter " << q << " tick " << s.tick;
        }
        ++checked;
        return true;
    });
    EXPECT_EQ(checked, 4);  // ticks 0, 500, 1000, 1500
    // From car 2 of four: two quarters, the rest empty.
    o.car = 2;
    play(o, 1, [&](const CameraFrames& f, const SceneSnapshot& s0) {
        const Image img = f.frame().image();
        const RectI r2 = f.quarter(2), r3 = f.quarter(3);
        const PointF at = f.view(0).toScreen(s0.cars[2].position);
        EXPECT_TRUE(colourNear(img, at, carColor(2)));
        EXPECT_TRUE(near(img.at(r2.x + r2.w / 2, r2.y + r2.h / 2), img.at(r3.x + r3.w / 2, r3.y + r3.h / 2)));
        EXPECT_FALSE(colourNear(img, centre(r2), carColor(0), 3));
        return false;
    });
}

}  // namespace
}  // namespace traction::render

namespace traction::render {
namespace {

// A whole race of three AI cars, one lap of city.
const RaceResult& threeCarLap() {
    static const RaceResult r = [] {
        auto level = std::make_shared<const LevelDef>(loadLevel("city"));
        auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
        RaceConfig cfg;
        cfg.cars = 3;
        cfg.laps = 1;
        return runRace("city", level, "buggy", buggy, cfg);
    }();
    return r;
}

TEST(Cameras, TheStandingsEndAsTheRaceResultsDo) {
    // A whole one-lap race: finishers keep the place they finished in (the
    // World counts on as they roll past the line), the order ends as
    // traction race's results table.
    const RaceResult& result = threeCarLap();
    const auto level = result.replay.level_def;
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

namespace traction::render {
namespace {

bool intersects(RectI a, RectI b) {
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// A short race of `cars` AI cars on city: enough ticks for the panel's rows.
ReplayDef shortRace(int cars) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    RaceConfig cfg;
    cfg.cars = cars;
    cfg.laps = 2;
    cfg.max_seconds = 2;
    return runRace("city", level, "buggy", buggy, cfg).replay;
}

TEST(Cameras, NoPanelCoversAHudOrAnotherPanelInAnyCamera) {
    // Every camera at both video sizes, with 4 cars (a full split) and 8 (a
    // panel longer than the split shows): the HUDs and the race panel drawn
    // side by side, never over each other, each inside the frame; the
    // overview's level beside the panel, not under it (issue 38: the split's
    // panel covered car 4's HUD in every frame).
    for (const int cars : {4, 8}) {
        const ReplayDef replay = shortRace(cars);
        for (const auto& [w, h] : {std::pair{640, 360}, std::pair{1280, 720}})
            for (const CameraMode cam : {CameraMode::Follow, CameraMode::LookAhead, CameraMode::Chase,
                                         CameraMode::Leader, CameraMode::Overview, CameraMode::Split}) {
                SCOPED_TRACE(::testing::Message() << cars << " cars, " << w << "x" << h << ", camera "
                                                  << static_cast<int>(cam));
                CameraFramesOptions o;
                o.width = w;
                o.height = h;
                o.camera = cam;
                o.race_laps = 2;
                ReplayPlayback playback(replay);
                CameraFrames frames(replay.level_def, o);
                SceneSnapshot scene;
                for (int t = 0; t <= 60; ++t, playback.step()) {
                    scene = captureScene(playback.world());
                    frames.addTick(scene, playback.world());
                }
                frames.draw(scene);
                const auto& boxes = frames.overlays();
                const std::size_t huds = std::count_if(boxes.begin(), boxes.end(), [](const CameraFrames::Overlay& b) {
                    return b.kind == CameraFrames::Overlay::Kind::Hud;
                });
                EXPECT_EQ(huds, cam == CameraMode::Split ? 4u : cam == CameraMode::Overview ? 0u : 1u);
                ASSERT_EQ(boxes.back().kind, CameraFrames::Overlay::Kind::Panel);
                EXPECT_EQ(frames.panelRows().size(), static_cast<std::size_t>(cars));
                for (std::size_t i = 0; i < boxes.size(); ++i) {
                    const RectI b = boxes[i].box;
                    EXPECT_TRUE(b.w > 20 && b.h > 10) << "overlay " << i << ": " << b.w << "x" << b.h;
                    EXPECT_TRUE(b.x >= 0 && b.y >= 0 && b.x + b.w <= w && b.y + b.h <= h) << "overlay " << i;
                    for (std::size_t j = i + 1; j < boxes.size(); ++j)
                        EXPECT_FALSE(intersects(b, boxes[j].box)) << "overlays " << i << " and " << j;
                }
                if (cam == CameraMode::Overview) {
                    const Aabb level = levelBounds(*replay.level_def);
                    const PointF a = frames.view().toScreen(level.min), b = frames.view().toScreen(level.max);
                    const RectI drawn{static_cast<int>(std::min(a.x, b.x)), static_cast<int>(std::min(a.y, b.y)),
                                      static_cast<int>(std::fabs(b.x - a.x)), static_cast<int>(std::fabs(b.y - a.y))};
                    EXPECT_FALSE(intersects(drawn, boxes.back().box)) << "the level under the panel";
                }
                // The results card over the last frame: clear of every HUD
                // (issue 38: in the split it covered car 4's HUD), and of the
                // panel but where there is no room (8 cars at 640x360 split:
                // then over the panel, which it stands for); inside the frame.
                const std::vector<CameraFrames::Overlay> before = boxes;
                frames.drawResults();
                const auto& after = frames.overlays();
                const bool over_the_panel = cars == 8 && w == 640 && cam == CameraMode::Split;
                ASSERT_EQ(after.size(), before.size() + (over_the_panel ? 0 : 1)) << [&] {
                    std::string m = "the card over the HUDs or the panel: card " + std::to_string(after.back().box.w) +
                                    "x" + std::to_string(after.back().box.h) + "; boxes";
                    for (const CameraFrames::Overlay& b : before)
                        m += " " + std::to_string(b.box.x) + "," + std::to_string(b.box.y) + " " +
                             std::to_string(b.box.w) + "x" + std::to_string(b.box.h);
                    return m;
                }();
                const RectI card = after.back().box;
                EXPECT_EQ(after.back().kind, CameraFrames::Overlay::Kind::Results);
                EXPECT_TRUE(card.x >= 0 && card.y >= 0 && card.x + card.w <= w && card.y + card.h <= h);
                for (const CameraFrames::Overlay& b : before) {
                    if (b.kind == CameraFrames::Overlay::Kind::Hud || !over_the_panel) {
                        EXPECT_FALSE(intersects(card, b.box));
                    }
                }
            }
    }
}

TEST(Cameras, ARaceEndsOnItsResultsCard) {
    // The card's rows are the standings' end: finishers by their finishing
    // time, numbered from 1 as the HUD and the panel number them.
    const RaceResult& result = threeCarLap();
    const auto level = result.replay.level_def;
    ASSERT_TRUE(result.all_finished());
    CameraFramesOptions o;
    o.width = 640;
    o.height = 360;
    o.camera = CameraMode::Leader;
    o.race_laps = 1;
    ReplayPlayback playback(result.replay);
    CameraFrames frames(level, o);
    SceneSnapshot scene = captureScene(playback.world());
    frames.addTick(scene, playback.world());
    while (!playback.done()) {
        playback.step();
        scene = captureScene(playback.world());
        frames.addTick(scene, playback.world());
    }
    frames.draw(scene);
    frames.drawResults();
    ASSERT_EQ(frames.resultRows().size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const RaceCarResult& c = result.cars[static_cast<std::size_t>(result.order[k])];
        char want[64];
        std::snprintf(want, sizeof want, "%2zu  CAR %-2d  %7.2f S", k + 1, c.car + 1, c.total_s);
        EXPECT_EQ(frames.resultRows()[k].rfind(want, 0), 0u) << frames.resultRows()[k] << " / " << want;
        // The panel said the same order, finished.
        EXPECT_EQ(frames.panelRows()[k], std::to_string(k + 1) + "  CAR " + std::to_string(c.car + 1) + "  FIN");
    }
    // Beside the HUD and the panel, not over them.
    ASSERT_EQ(frames.overlays().size(), 3u);
    EXPECT_EQ(frames.overlays().back().kind, CameraFrames::Overlay::Kind::Results);
}

}  // namespace
}  // namespace traction::render

namespace traction::render {
namespace {

TEST(Cameras, OneNumberingInTheTableTheResultsFileAndTheVideo) {
    // The same race as the results table prints it, as the results file
    // (raceResultsJson) writes it, and as its video's panel, results card and
    // HUD draw it (all from carName): each position the same car number,
    // from 1 (issue 38: the terminal's winner "car 1" was "CAR 2" on screen).
    const RaceResult& result = threeCarLap();
    std::vector<int> table;  // car by position, from the table's rows
    {
        std::istringstream rows(raceTable(result));
        std::string line;
        std::getline(rows, line);  // the header
        for (int pos, car; rows >> pos >> car && std::getline(rows, line);) {
            EXPECT_EQ(pos, static_cast<int>(table.size()) + 1);
            table.push_back(car);
        }
    }
    ASSERT_EQ(table.size(), 3u);
    std::vector<int> file(3, 0);  // car by position, from the results file
    const nlohmann::json doc = nlohmann::json::parse(raceResultsJson(result));
    for (const auto& c : doc.at("cars"))
        file.at(c.at("position").get<std::size_t>() - 1) = c.at("car").get<int>();
    EXPECT_EQ(file, table);

    CameraFramesOptions o;
    o.width = 640;
    o.height = 360;
    o.camera = CameraMode::Leader;
    o.race_laps = 1;
    ReplayPlayback playback(result.replay);
    CameraFrames frames(result.replay.level_def, o);
    SceneSnapshot scene = captureScene(playback.world());
    frames.addTick(scene, playback.world());
    while (!playback.done()) {
        playback.step();
        scene = captureScene(playback.world());
        frames.addTick(scene, playback.world());
    }
    frames.draw(scene);
    const std::vector<std::string> panel = frames.panelRows();
    frames.drawResults();
    for (std::size_t k = 0; k < 3; ++k) {
        const std::string name = carName(static_cast<std::size_t>(table[k] - 1));
        EXPECT_EQ(name, "CAR " + std::to_string(table[k]));
        EXPECT_NE(panel[k].find("  " + name + "  "), std::string::npos) << panel[k];
        EXPECT_NE(frames.resultRows()[k].find("  " + name + "  "), std::string::npos) << frames.resultRows()[k];
        EXPECT_EQ(frames.order()[k] + 1, static_cast<std::size_t>(table[k]));
    }
    // The HUD of the car the leader camera follows at the end: the winner's.
    EXPECT_EQ(frames.followedLeader() + 1, static_cast<std::size_t>(table[0]));
}

}  // namespace
}  // namespace traction::render

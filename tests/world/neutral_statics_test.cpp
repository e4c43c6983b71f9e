// Neutral saves rebuild the Box2D world at every step with only the statics
// a moving body could reach in it (src/world/static_pieces.hpp): the level
// must still be all there for what a game sees of it. Ray casts meet the same
// walls as in the default mode wherever the cars are, a wall far from a car
// stops it when it gets there, and walls added and dropped by a restore come
// and go as they do by default.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include "drive_helpers.hpp"
#include "traction/level_io.hpp"
#include "traction/world.hpp"

namespace traction {
namespace {

using test::bundled;

WorldConfig mode(bool neutral) {
    WorldConfig c;
    c.neutral_saves = neutral;
    return c;
}

std::shared_ptr<const LevelDef> city() { return std::make_shared<const LevelDef>(loadLevel("city")); }

TEST(NeutralStatics, RayCastsMeetWhatTheDefaultModeMeetsAcrossTheWholeLevel) {
    auto level = city();
    World plain(level, mode(false)), neutral(level, mode(true));
    for (World* w : {&plain, &neutral}) {
        w->addVehicle(bundled("buggy"), w->spawnPose(0));
        w->step();  // the neutral world is now rebuilt with the statics near the car only
    }
    // Rays criss-crossing the city's 328 × 228 m, most of them far from the car.
    int hits = 0;
    for (int i = 0; i <= 40; ++i) {
        const double t = i / 40.0;
        const std::vector<std::pair<Vec2, Vec2>> rays = {{{-5, 5 + 218 * t}, {333, 223 - 218 * t}},
                                                         {{5 + 318 * t, -5}, {323 - 318 * t, 233}},
                                                         {{164, 114}, {164 + 300 * (t - 0.5), -20}}};
        for (const auto& [from, to] : rays) {
            const std::optional<RayHit> a = plain.rayCast(from, to), b = neutral.rayCast(from, to);
            ASSERT_EQ(a.has_value(), b.has_value()) << from.x << "," << from.y << " → " << to.x << "," << to.y;
            if (!a) continue;
            ++hits;
            EXPECT_EQ(a->body.kind, b->body.kind);
            EXPECT_EQ(a->body.id, b->body.id);
            EXPECT_NEAR(a->fraction, b->fraction, 1e-6);
            EXPECT_NEAR(a->point.x, b->point.x, 1e-4);
            EXPECT_NEAR(a->point.y, b->point.y, 1e-4);
            EXPECT_NEAR(a->normal.x * b->normal.x + a->normal.y * b->normal.y, 1.0, 1e-6);
        }
    }
    EXPECT_EQ(hits, 123) << "every ray starts outside the outer wall or inside the level and meets a wall";
}

// A car sent at 110 m/s (Box2D moves a body 2 m a step at most: 120 m/s at 60 Hz) along the city's first straight into a wall added
// 50 m ahead (the first 45 m of the way hold no static but the side walls).
struct IntoAWall {
    explicit IntoAWall(bool neutral) : w(city(), mode(neutral)) {
        car = w.addVehicle(bundled("buggy"), w.spawnPose(0));
        w.addWall({{120, 1}, {120, 23}}, false);
        w.resetVehicle(car, w.spawnPose(0), {110, 0});
    }
    double maxX() {
        double x = 0.0;
        for (int i = 0; i < 120; ++i) {
            w.step();
            x = std::max(x, w.state(car).position.x);
            for (const ContactEvent& c : w.contacts())
                if (c.b.kind == BodyKind::Wall && c.b.id == w.level()->walls.size()) wall_hits++;
        }
        return x;
    }
    World w;
    VehicleId car = 0;
    int wall_hits = 0;
};

TEST(NeutralStatics, AWallFarFromTheCarStopsItWhenItGetsThere) {
    IntoAWall plain(false), neutral(true);
    const double x_plain = plain.maxX(), x_neutral = neutral.maxX();
    EXPECT_LT(x_plain, 120.0) << "the car went through the wall";
    EXPECT_GT(x_plain, 117.0) << "the car stopped short of the wall";
    // As far as the default mode's car, whose world had the wall all along
    // (time of impact included): not further into it before the wall came in.
    EXPECT_NEAR(x_neutral, x_plain, 0.02);
    EXPECT_GE(plain.wall_hits, 1);
    EXPECT_GE(neutral.wall_hits, 1);
}

TEST(NeutralStatics, WallsARestoreDropsAreGoneAndOthersOfTheSameCountAreThere) {
    World w(city(), mode(true));
    w.addVehicle(bundled("buggy"), w.spawnPose(0));
    w.step();
    const WorldSnapshot before = w.saveState();
    const Vec2 from{110, 12}, to{140, 12};  // along the first straight
    ASSERT_FALSE(w.rayCast(from, to).has_value());
    w.addWall({{120, 1}, {120, 23}}, false);
    w.step();
    ASSERT_TRUE(w.rayCast(from, to).has_value());
    EXPECT_NEAR(w.rayCast(from, to)->point.x, 120.0, 1e-4);
    ASSERT_EQ(w.addedStatics().size(), 1u);
    w.restoreState(before);
    EXPECT_TRUE(w.addedStatics().empty());
    EXPECT_FALSE(w.rayCast(from, to).has_value()) << "the wall added after the save is still there";
    w.addWall({{130, 1}, {130, 23}}, false);  // one addition again, another wall
    w.addStaticCircle({140, 30}, 1.5);
    w.step();
    ASSERT_TRUE(w.rayCast(from, to).has_value());
    EXPECT_NEAR(w.rayCast(from, to)->point.x, 130.0, 1e-4);
    // What a renderer draws of them, and what contacts call them.
    const std::vector<AddedStatic> added = w.addedStatics();
    ASSERT_EQ(added.size(), 2u);
    EXPECT_EQ(added[0].kind, AddedStatic::Kind::Wall);
    EXPECT_EQ(added[0].points, (std::vector<Vec2>{{130, 1}, {130, 23}}));
    EXPECT_EQ(added[0].body.kind, BodyKind::Wall);
    EXPECT_EQ(added[0].body.id, w.level()->walls.size());
    EXPECT_EQ(added[1].kind, AddedStatic::Kind::Circle);
    EXPECT_EQ(added[1].radius, 1.5);
    EXPECT_EQ(added[1].body.kind, BodyKind::Obstacle);
    EXPECT_EQ(added[1].body.id, w.level()->obstacles.size());
}

}  // namespace
}  // namespace traction

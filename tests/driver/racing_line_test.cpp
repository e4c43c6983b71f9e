// The racing line from a level's gates, walls, obstacles and surfaces, on
// levels built here (no driving line), and its optimiser on its own.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/racing_line.hpp"

namespace traction {
namespace {

constexpr double kCarWidth = 2.1;

// A ring road 20 m wide round a 160 × 80 m block, lapped counter-clockwise,
// a checkpoint across each side.
LevelDef ringRoad() {
    LevelDef l;
    l.name = "ring";
    l.surfaces = builtinSurfaces();
    l.default_surface = 0;  // asphalt
    l.walls.push_back({{{0, 0}, {200, 0}, {200, 120}, {0, 120}}, true});
    l.walls.push_back({{{20, 20}, {180, 20}, {180, 100}, {20, 100}}, true});
    l.checkpoints.push_back({{100, 0}, {100, 20}});
    l.checkpoints.push_back({{180, 60}, {200, 60}});
    l.checkpoints.push_back({{100, 100}, {100, 120}});
    l.checkpoints.push_back({{0, 60}, {20, 60}});
    l.spawns.push_back({{80, 10}, 0.0});
    return l;
}

double wallClearance(const LevelDef& l, Vec2 p) {
    double d = 1e300;
    for (const LevelWall& w : l.walls)
        for (std::size_t i = 0; i < w.points.size(); ++i)
            d = std::min(d, distanceToSegment(p, w.points[i], w.points[(i + 1) % w.points.size()]));
    for (const LevelObstacle& o : l.obstacles) d = std::min(d, distanceToShape(o.shape, p));
    return d;
}

TEST(RacingLine, CurvatureIsSignedLeftPositive) {
    EXPECT_NEAR(curvatureThrough({0, 0}, {10, 10}, {20, 0}), -1.0 / 10.0, 1e-12);  // a right turn
    EXPECT_NEAR(curvatureThrough({20, 0}, {10, 10}, {0, 0}), 1.0 / 10.0, 1e-12);
    EXPECT_EQ(curvatureThrough({0, 0}, {1, 0}, {2, 0}), 0.0);
    EXPECT_EQ(curvatureThrough({0, 0}, {0, 0}, {2, 0}), 0.0);
}

TEST(RacingLine, ARingRoadGivesAClosedLineThroughEveryGateClearOfTheWalls) {
    const LevelDef l = ringRoad();
    const RacingLineConfig cfg;
    const RacingLine line = computeRacingLine(l, kCarWidth, cfg);
    ASSERT_GT(line.size(), 100u);
    EXPECT_EQ(line.gate_misses, 0);
    for (int g : line.gate_station) EXPECT_GE(g, 0);
    // Clear of the walls by half the car and the margin (less the grid's half cell).
    for (Vec2 p : line.points) EXPECT_GE(wallClearance(l, p), 0.5 * kCarWidth + cfg.margin_m - 0.5 * cfg.cell_m);
    // Between the inner block's perimeter and the road's centre line: a
    // racing line cuts the corners.
    EXPECT_GT(line.length_m, 2.0 * (160 + 80));
    EXPECT_LT(line.length_m, 2.0 * (180 + 100));
    // Closed and evenly spaced; s runs to the length.
    for (std::size_t i = 0; i < line.size(); ++i) {
        const double ds = (line.points[(i + 1) % line.size()] - line.points[i]).length();
        EXPECT_GT(ds, 0.5);
        EXPECT_LT(ds, 4.0);
    }
    EXPECT_NEAR(line.s_m.back() + (line.points.front() - line.points.back()).length(), line.length_m, 1e-9);
    // It turns left all the way round, as the lap does.
    double turned = 0.0;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const Vec2 a = line.tangents[i], b = line.tangents[(i + 1) % line.size()];
        turned += std::atan2(cross(a, b), dot(a, b));
    }
    EXPECT_NEAR(turned, 2.0 * 3.14159265358979, 1e-6);
}

TEST(RacingLine, ItUsesTheWidthOfTheRoadInTheCorners) {
    const RacingLine line = computeRacingLine(ringRoad(), kCarWidth);
    // On the long bottom straight's middle it runs near the outside (the
    // turn-in) or crosses the road; at the corners it clips the inside: the
    // closest point to the inner block's corner (180, 20) is near the block.
    double nearest = 1e300;
    for (Vec2 p : line.points) nearest = std::min(nearest, (p - Vec2{180, 20}).length());
    EXPECT_LT(nearest, 0.5 * kCarWidth + 0.8 + 2.0);
}

TEST(RacingLine, TheLineKeepsToTheAsphaltBesideAMudBand) {
    LevelDef l = ringRoad();
    // Mud on the inner (north) half of the bottom straight, 100 m of it.
    LevelRegion mud;
    mud.surface = l.findSurface("mud");
    mud.shape.kind = ShapeKind::Rect;
    mud.shape.center = {100, 15};
    mud.shape.size = {100, 10};
    l.regions.push_back(mud);
    const RacingLine line = computeRacingLine(l, kCarWidth);
    EXPECT_EQ(line.gate_misses, 0);
    const LevelGround ground(l);
    int on_straight = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const Vec2 p = line.points[i];
        if (p.x < 55 || p.x > 145 || p.y > 20) continue;
        ++on_straight;
        // The car's centre and both its sides on asphalt.
        for (double side : {-1.0, 0.0, 1.0}) {
            const Vec2 q = p + line.normals[i] * (side * 0.5 * kCarWidth);
            EXPECT_EQ(ground.sample(q).surface->name, "asphalt") << "at (" << q.x << ", " << q.y << ")";
        }
    }
    EXPECT_GT(on_straight, 30);
}

TEST(RacingLine, ItGoesRoundAnObstacleInTheRoad) {
    LevelDef l = ringRoad();
    LevelObstacle o;
    o.shape.kind = ShapeKind::Circle;
    o.shape.center = {60, 8};
    o.shape.radius = 1.0;
    l.obstacles.push_back(o);
    const RacingLineConfig cfg;
    const RacingLine line = computeRacingLine(l, kCarWidth, cfg);
    for (Vec2 p : line.points)
        EXPECT_GE(distanceToShape(o.shape, p), 0.5 * kCarWidth + cfg.margin_m - 0.5 * cfg.cell_m);
}

TEST(RacingLine, ALevelThatGivesNoLineSaysWhy) {
    LevelDef l = ringRoad();
    l.checkpoints.resize(1);
    EXPECT_THROW(computeRacingLine(l, kCarWidth), RacingLineError);
    // A wall across the road between checkpoints 0 and 1.
    l = ringRoad();
    l.walls.push_back({{{150, 0}, {150, 20}}, false});
    try {
        computeRacingLine(l, kCarWidth);
        FAIL() << "no error";
    } catch (const RacingLineError& e) {
        EXPECT_NE(std::string(e.what()).find("from checkpoint 1 (/checkpoints/0) to checkpoint 2 (/checkpoints/1)"), std::string::npos) << e.what();
    }
    // A car too wide for the road.
    EXPECT_THROW(computeRacingLine(ringRoad(), 19.0), RacingLineError);
}

// The ring road's south side narrowed to a passage between two blocks, `gap`
// metres wide from y = 10 − gap/2 to 10 + gap/2, 20 m long (x 50..70).
LevelDef ringWithPassage(double gap) {
    LevelDef l = ringRoad();
    for (int side = -1; side <= 1; side += 2) {
        LevelObstacle o;
        o.shape.kind = ShapeKind::Rect;
        const double inner = 10.0 + side * 0.5 * gap, outer = side < 0 ? -1.0 : 21.0;
        o.shape.center = {60.0, 0.5 * (inner + outer)};
        o.shape.size = {20.0, std::fabs(outer - inner)};
        l.obstacles.push_back(o);
    }
    return l;
}

TEST(RacingLine, APassageOfAtLeastOnePointThreeCarWidthsIsRaceableSingleFile) {
    // 4.5 m (2.1 widths) and 2.8 m (1.33): the margin cannot be kept there,
    // the line goes through the middle with no room beside it; 2.5 m (1.19
    // widths) is refused by name.
    for (double gap : {4.5, 2.8}) {
        const LevelDef l = ringWithPassage(gap);
        const RacingLine line = computeRacingLine(l, kCarWidth);
        EXPECT_EQ(line.gate_misses, 0) << gap;
        int inside = 0;
        for (std::size_t i = 0; i < line.size(); ++i) {
            const Vec2 p = line.points[i];
            if (p.x < 52.0 || p.x > 68.0 || p.y > 20.0) continue;
            ++inside;
            EXPECT_GE(wallClearance(l, p), 0.5 * kCarWidth) << gap << " m at station " << i;
            EXPECT_LT(line.room_left_m[i] + line.room_right_m[i], 0.5) << gap << " m at station " << i;
        }
        EXPECT_GE(inside, 7) << gap;
    }
    try {
        computeRacingLine(ringWithPassage(2.5), kCarWidth);
        FAIL() << "a 2.5 m passage accepted";
    } catch (const RacingLineError& e) {
        EXPECT_NE(std::string(e.what()).find("no way for a car 2.1"), std::string::npos) << e.what();
    }
}

TEST(RacingLine, TheOptimiserLowersTheCurvatureWithinItsBounds) {
    // A square loop of stations 1 m apart round a 40 m square, free 4 m either side.
    std::vector<Vec2> c, n;
    for (int side = 0; side < 4; ++side)
        for (int k = 0; k < 40; ++k) {
            const double t = k;
            const Vec2 p = side == 0 ? Vec2{t, 0} : side == 1 ? Vec2{40, t} : side == 2 ? Vec2{40 - t, 40} : Vec2{0, 40 - t};
            const Vec2 d = side == 0 ? Vec2{1, 0} : side == 1 ? Vec2{0, 1} : side == 2 ? Vec2{-1, 0} : Vec2{0, -1};
            c.push_back(p);
            n.push_back({-d.y, d.x});
        }
    const std::vector<double> lo(c.size(), -4.0), hi(c.size(), 4.0);
    auto energy = [&](const std::vector<double>& a) {
        double e = 0.0;
        const std::size_t m = c.size();
        for (std::size_t i = 0; i < m; ++i) {
            const Vec2 x0 = c[(i + m - 1) % m] + n[(i + m - 1) % m] * a[(i + m - 1) % m];
            const Vec2 x1 = c[i] + n[i] * a[i];
            const Vec2 x2 = c[(i + 1) % m] + n[(i + 1) % m] * a[(i + 1) % m];
            const Vec2 d2 = x0 - x1 * 2.0 + x2;
            e += dot(d2, d2);
        }
        return e;
    };
    int sweeps = 0;
    const std::vector<double> a = minimumCurvatureOffsets(c, n, lo, hi, 4000, &sweeps);
    EXPECT_LT(energy(a), 0.2 * energy(std::vector<double>(c.size(), 0.0)));
    for (double x : a) {
        EXPECT_GE(x, -4.0);
        EXPECT_LE(x, 4.0);
    }
    EXPECT_GT(sweeps, 0);
    // The least-curved loop in this square annulus rounds it off: out to
    // the wall mid-side (a circle of radius 24 would touch it there).
    EXPECT_LT(a[20], -3.0);
    // With a length weight the line is shorter still.
    const std::vector<double> b = minimumCurvatureOffsets(c, n, lo, hi, 4000, nullptr, 1.0);
    auto length = [&](const std::vector<double>& w) {
        double s = 0.0;
        for (std::size_t i = 0; i < c.size(); ++i)
            s += ((c[(i + 1) % c.size()] + n[(i + 1) % c.size()] * w[(i + 1) % c.size()]) - (c[i] + n[i] * w[i])).length();
        return s;
    };
    EXPECT_LT(length(b), length(a));
}

}  // namespace
}  // namespace traction

// The track tool's geometry without a window: the centreline spline, its
// offsets, the folds cut from a tight inside edge, and where the checkpoints,
// the grid and the driving line go.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/track_shape.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_driving_line.hpp"

using namespace traction;

namespace {

// Control points on a circle of radius r about c, counter-clockwise.
std::vector<TrackControl> circle(Vec2 c, double r, int n, double width) {
    std::vector<TrackControl> out;
    for (int k = 0; k < n; ++k) out.push_back({c + directionFromDegrees(360.0 * k / n - 90.0) * r, width});
    return out;
}

double meanDistance(const std::vector<Vec2>& pts, Vec2 c) {
    double sum = 0.0;
    for (Vec2 p : pts) sum += (p - c).length();
    return sum / static_cast<double>(pts.size());
}

}  // namespace

TEST(TrackShape, TheSplinePassesThroughItsPointsAndRoundsACircle) {
    const auto c = circle({0, 0}, 50, 8, 10);
    for (int k = 0; k < 8; ++k) {
        EXPECT_NEAR((splinePoint(c, k, 0.0) - c[static_cast<std::size_t>(k)].point).length(), 0.0, 1e-9);
        // Half way it bulges out to the circle (a chord's middle is at 46.2 m).
        EXPECT_NEAR(splinePoint(c, k, 0.5).length(), 50.0, 0.6);
    }
    const auto s = sampleCentreline(c, 2.0);
    ASSERT_GT(s.size(), 100u);
    const double length = s.back().s_m + (s.front().p - s.back().p).length();
    EXPECT_NEAR(length, 2.0 * M_PI * 50.0, 2.0);
    // The first station is the first control point, the way round counter-clockwise.
    EXPECT_NEAR((s.front().p - c.front().point).length(), 0.0, 1e-9);
    EXPECT_GT(s.front().dir.x, 0.99);
}

TEST(TrackShape, OffsetsLieHalfTheWidthAndTheMarginOut) {
    const auto s = sampleCentreline(circle({0, 0}, 50, 12, 10), 2.0);
    // Left of counter-clockwise is the inside.
    EXPECT_NEAR(meanDistance(offsetLoop(s, 0.0, +1.0), {0, 0}), 45.0, 0.3);
    EXPECT_NEAR(meanDistance(offsetLoop(s, 0.0, -1.0), {0, 0}), 55.0, 0.3);
    EXPECT_NEAR(meanDistance(offsetLoop(s, 3.0, -1.0), {0, 0}), 58.0, 0.3);
    // The width follows the points: wider on one side of the loop.
    auto wide = circle({0, 0}, 50, 4, 10);
    wide[2].width_m = 30;
    const auto w = sampleCentreline(wide, 2.0);
    double widest = 0;
    for (const TrackSample& t : w) widest = std::max(widest, t.width_m);
    EXPECT_NEAR(widest, 30.0, 0.1);
}

TEST(TrackShape, AFoldOnTheInsideOfATightCornerIsCutOut) {
    // A square with a loop folded into its top edge: the fold goes, the
    // crossing point takes its place, the rest stays.
    // (10, 10) → (3, 10) → (5, 12) → (7, 8) crosses itself at (6, 10).
    const std::vector<Vec2> folded = {{0, 0}, {10, 0}, {10, 10}, {3, 10}, {5, 12}, {7, 8}, {0, 10}};
    ASSERT_NE(findSelfIntersection(folded).first, -1);
    const std::vector<Vec2> clean = removeFolds(folded);
    EXPECT_EQ(findSelfIntersection(clean).first, -1);
    ASSERT_EQ(clean.size(), 6u);
    EXPECT_NEAR((clean[3] - Vec2{6, 10}).length(), 0.0, 1e-9);
    EXPECT_EQ(clean[4], (Vec2{7, 8}));
    // A corner tighter than the offset: the inside edge would cross itself.
    std::vector<TrackControl> hairpin = {{{0, 0}, 12}, {{100, 0}, 12}, {{104, 8}, 12}, {{100, 16}, 12}, {{0, 16}, 12}, {{-4, 8}, 12}};
    const auto s = sampleCentreline(hairpin, 2.0);
    std::vector<Vec2> raw_inside;  // what the fold cutting mends: the inside 10 m out, round ends of radius ~8 m
    for (const TrackSample& t : s) raw_inside.push_back(t.p + Vec2{-t.dir.y, t.dir.x} * 10.0);
    ASSERT_NE(findSelfIntersection(raw_inside).first, -1);
    EXPECT_EQ(findSelfIntersection(offsetLoop(s, 4.0, +1.0)).first, -1);
    EXPECT_EQ(findSelfIntersection(offsetLoop(s, 4.0, -1.0)).first, -1);
}

TEST(TrackShape, CheckpointsGridAndLineGoRoundTheWayTheCentrelineRuns) {
    TrackSpec spec;
    spec.controls = circle({0, 0}, 80, 10, 14);
    spec.checkpoints = 6;
    spec.spawns = 4;
    spec.margin_m = 2;
    const TrackGeometry g = buildTrack(spec);
    ASSERT_EQ(g.problem, "");
    ASSERT_EQ(g.surface.size(), 2u);
    for (const auto& piece : g.surface) EXPECT_EQ(findSelfIntersection(piece).first, -1);
    ASSERT_EQ(g.checkpoints.size(), 6u);
    // The finish (the last) crosses the track at the first control point, wall to wall less 0.2 m.
    const auto& finish = g.checkpoints.back();
    EXPECT_NEAR(((finish.first + finish.second) * 0.5 - spec.controls[0].point).length(), 0.0, 0.5);
    EXPECT_NEAR((finish.first - finish.second).length(), 14.0 + 2 * 2.0 - 0.4, 0.05);
    // Evenly spaced: each a sixth of the way round (60° on the circle).
    for (std::size_t k = 0; k < 6; ++k) {
        const Vec2 m = (g.checkpoints[k].first + g.checkpoints[k].second) * 0.5;
        const double deg = std::atan2(m.y, m.x) * 180.0 / M_PI;
        EXPECT_NEAR(std::remainder(deg - (-90.0 + 60.0 * static_cast<double>(k + 1)), 360.0), 0.0, 1.0) << k;
    }
    // The grid: ahead of the finish, before checkpoint 1, facing the way round
    // (at the bottom of a counter-clockwise circle: east), pole first.
    ASSERT_EQ(g.spawns.size(), 4u);
    for (const auto& [p, heading] : g.spawns) {
        EXPECT_GT(p.x, 5.0);
        EXPECT_LT(std::atan2(p.y, p.x) * 180.0 / M_PI, -90.0 + 60.0);
        EXPECT_NEAR(std::remainder(heading - (std::atan2(p.y, p.x) * 180.0 / M_PI + 90.0), 360.0), 0.0, 2.0);
    }
    EXPECT_GT(g.spawns[0].first.x, g.spawns[3].first.x);
    // The driving line is a valid one: every leg holds the arcs at its ends.
    LevelDrivingLine line;
    line.points = g.line;
    line.corner_radius = g.line_radius_m;
    const auto corners = drivingLineCorners(line);
    ASSERT_EQ(corners.size(), g.line.size());
    for (std::size_t k = 0; k < corners.size(); ++k) {
        const std::size_t next = (k + 1) % corners.size();
        EXPECT_LE(corners[k].tangent_length + corners[next].tangent_length, (g.line[next] - g.line[k]).length()) << k;
    }
    EXPECT_NEAR(drivingLineLength(line), 2.0 * M_PI * 80.0, 4.0);
}

TEST(TrackShape, WhatCannotBeATrackSaysWhy) {
    TrackSpec spec;
    spec.controls = {{{0, 0}, 10}, {{10, 0}, 10}, {{10, 0}, 10}};
    EXPECT_NE(buildTrack(spec).problem, "");
    spec.controls = circle({0, 0}, 20, 6, 10);
    spec.controls[1].width_m = -1;
    EXPECT_NE(buildTrack(spec).problem.find("width"), std::string::npos);
    // 130 m round, 20 checkpoints 6.5 m apart: no room for a grid of 8.
    spec.controls = circle({0, 0}, 20, 6, 10);
    spec.checkpoints = 20;
    spec.spawns = 8;
    const TrackGeometry g = buildTrack(spec);
    EXPECT_NE(g.problem.find("grid of 8"), std::string::npos) << g.problem;
    EXPECT_TRUE(g.surface.empty() && g.checkpoints.empty());
}

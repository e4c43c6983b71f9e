// Plane geometry under the level code: closed point-in-polygon on concave
// shapes, segment tests, self-intersection, rect corners and distances.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/level_geometry.hpp"

using namespace traction;

namespace {

// A U open to the north: outer 0..60 × 0..60, the notch 20..40 × 20..60.
const std::vector<Vec2> kU = {{0, 0}, {60, 0}, {60, 60}, {40, 60}, {40, 20}, {20, 20}, {20, 60}, {0, 60}};

}  // namespace

TEST(LevelGeometry, ConcavePolygonInsideOutsideAndNotch) {
    EXPECT_TRUE(pointInPolygon(kU, {10, 30}));   // left arm
    EXPECT_TRUE(pointInPolygon(kU, {50, 30}));   // right arm
    EXPECT_TRUE(pointInPolygon(kU, {30, 10}));   // base
    EXPECT_FALSE(pointInPolygon(kU, {30, 40}));  // in the notch
    EXPECT_FALSE(pointInPolygon(kU, {-1, 30}));
    EXPECT_FALSE(pointInPolygon(kU, {30, 61}));
    // A ray from the notch passes through both arms (two crossings): outside.
    EXPECT_FALSE(pointInPolygon(kU, {30, 59.999}));
}

TEST(LevelGeometry, PolygonEdgesAndCornersCountAsInside) {
    // On edges, including the notch's edges and its reflex corners.
    for (Vec2 p : {Vec2{0, 30}, Vec2{30, 0}, Vec2{60, 45}, Vec2{20, 40}, Vec2{40, 40}, Vec2{30, 20},
                   Vec2{10, 60}, Vec2{50, 60}})
        EXPECT_TRUE(pointInPolygon(kU, p)) << p.x << ", " << p.y;
    for (Vec2 p : kU) EXPECT_TRUE(pointInPolygon(kU, p)) << p.x << ", " << p.y;
    // A millimetre off each edge, on the outside.
    for (Vec2 p : {Vec2{-0.001, 30}, Vec2{30, -0.001}, Vec2{60.001, 45}, Vec2{20.001, 40},
                   Vec2{39.999, 40}, Vec2{30, 20.001}, Vec2{10, 60.001}})
        EXPECT_FALSE(pointInPolygon(kU, p)) << p.x << ", " << p.y;
    // ... and on the inside.
    for (Vec2 p : {Vec2{0.001, 30}, Vec2{30, 0.001}, Vec2{59.999, 45}, Vec2{19.999, 40},
                   Vec2{40.001, 40}, Vec2{30, 19.999}, Vec2{10, 59.999}})
        EXPECT_TRUE(pointInPolygon(kU, p)) << p.x << ", " << p.y;
}

TEST(LevelGeometry, WindingDoesNotMatter) {
    std::vector<Vec2> cw(kU.rbegin(), kU.rend());
    for (double x = -5; x <= 65; x += 2.5)
        for (double y = -5; y <= 65; y += 2.5)
            EXPECT_EQ(pointInPolygon(cw, {x, y}), pointInPolygon(kU, {x, y})) << x << ", " << y;
}

TEST(LevelGeometry, DirectionFromDegreesIsExactOnQuadrants) {
    EXPECT_EQ(directionFromDegrees(0), (Vec2{1, 0}));
    EXPECT_EQ(directionFromDegrees(90), (Vec2{0, 1}));
    EXPECT_EQ(directionFromDegrees(-90), (Vec2{0, -1}));
    EXPECT_EQ(directionFromDegrees(540), (Vec2{-1, 0}));
    const Vec2 d = directionFromDegrees(30);
    EXPECT_NEAR(d.x, std::sqrt(3.0) / 2, 1e-15);
    EXPECT_NEAR(d.y, 0.5, 1e-15);
}

TEST(LevelGeometry, RectCornersCounterClockwise) {
    const auto c = rectCorners({10, 20}, {4, 2}, 90);
    EXPECT_EQ(c[0], (Vec2{11, 18}));
    EXPECT_EQ(c[1], (Vec2{11, 22}));
    EXPECT_EQ(c[2], (Vec2{9, 22}));
    EXPECT_EQ(c[3], (Vec2{9, 18}));
    EXPECT_GT(polygonSignedArea({c.begin(), c.end()}), 0.0);
}

TEST(LevelGeometry, SegmentsIntersect) {
    EXPECT_TRUE(segmentsIntersect({0, 0}, {10, 10}, {0, 10}, {10, 0}));   // cross
    EXPECT_TRUE(segmentsIntersect({0, 0}, {10, 0}, {5, 0}, {5, 5}));      // T touch
    EXPECT_TRUE(segmentsIntersect({0, 0}, {10, 0}, {10, 0}, {20, 5}));    // share an end
    EXPECT_TRUE(segmentsIntersect({0, 0}, {10, 0}, {5, 0}, {15, 0}));     // collinear overlap
    EXPECT_FALSE(segmentsIntersect({0, 0}, {10, 0}, {11, 0}, {15, 0}));   // collinear apart
    EXPECT_FALSE(segmentsIntersect({0, 0}, {10, 0}, {0, 1}, {10, 1}));    // parallel
    EXPECT_FALSE(segmentsIntersect({0, 0}, {10, 10}, {6, 5}, {20, 5}));   // would meet if longer
}

TEST(LevelGeometry, SegmentIntersectsBox) {
    const Aabb box{{0, 0}, {10, 10}};
    EXPECT_TRUE(segmentIntersectsBox({-5, 5}, {15, 5}, box));
    EXPECT_TRUE(segmentIntersectsBox({2, 2}, {3, 3}, box));      // inside
    EXPECT_TRUE(segmentIntersectsBox({-5, 10}, {15, 10}, box));  // along the top side
    EXPECT_TRUE(segmentIntersectsBox({-5, 5}, {5, 15}, box));    // touches the corner (0, 10) only
    EXPECT_FALSE(segmentIntersectsBox({-5, 11}, {15, 11}, box));
    EXPECT_FALSE(segmentIntersectsBox({11, -5}, {20, 5}, box));
    EXPECT_FALSE(segmentIntersectsBox({9, 12}, {12, 9}, box));   // passes 0.7 m outside the corner (10, 10)
}

TEST(LevelGeometry, SelfIntersection) {
    EXPECT_FALSE(findSelfIntersection(kU).found());
    const EdgePair bow = findSelfIntersection({{0, 0}, {10, 10}, {10, 0}, {0, 10}});
    EXPECT_EQ(bow.first, 0);
    EXPECT_EQ(bow.second, 2);
    // A corner touching a non-neighbouring edge counts.
    const EdgePair touch = findSelfIntersection({{0, 0}, {20, 0}, {20, 20}, {10, 0}, {0, 20}});
    EXPECT_TRUE(touch.found());
    // Neighbours that fold back over each other.
    const EdgePair fold = findSelfIntersection({{0, 0}, {10, 0}, {5, 0}, {5, 5}});
    EXPECT_EQ(fold.first, 0);
    EXPECT_EQ(fold.second, 1);
}

TEST(LevelGeometry, DistanceToShapes) {
    LevelShape circle;
    circle.kind = ShapeKind::Circle;
    circle.center = {0, 0};
    circle.radius = 2;
    EXPECT_DOUBLE_EQ(distanceToShape(circle, {5, 0}), 3.0);
    EXPECT_EQ(distanceToShape(circle, {1, 1}), 0.0);
    LevelShape rect;
    rect.kind = ShapeKind::Rect;
    rect.center = {0, 0};
    rect.size = {4, 2};
    rect.angle_deg = 90;  // now 2 wide along x, 4 along y
    EXPECT_DOUBLE_EQ(distanceToShape(rect, {4, 0}), 3.0);
    EXPECT_DOUBLE_EQ(distanceToShape(rect, {0, 5}), 3.0);
    EXPECT_DOUBLE_EQ(distanceToShape(rect, {4, 6}), std::hypot(3.0, 4.0));
    EXPECT_DOUBLE_EQ(distanceToSegment({5, 5}, {0, 0}, {10, 0}), 5.0);
    EXPECT_DOUBLE_EQ(distanceToSegment({-3, 4}, {0, 0}, {10, 0}), 5.0);
}

TEST(LevelGeometry, AreasAndBounds) {
    LevelShape u;
    u.kind = ShapeKind::Polygon;
    u.points = kU;
    EXPECT_DOUBLE_EQ(shapeArea(u), 3600.0 - 800.0);
    const Aabb b = shapeBounds(u);
    EXPECT_EQ(b.min, (Vec2{0, 0}));
    EXPECT_EQ(b.max, (Vec2{60, 60}));
    LevelShape rect;
    rect.kind = ShapeKind::Rect;
    rect.center = {0, 0};
    rect.size = {2, 2};
    rect.angle_deg = 45;
    EXPECT_NEAR(shapeBounds(rect).max.x, std::sqrt(2.0), 1e-12);
    EXPECT_DOUBLE_EQ(shapeArea(rect), 4.0);
}

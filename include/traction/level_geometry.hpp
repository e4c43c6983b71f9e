#pragma once
// Plane geometry the level code needs: point in polygon, segments, distances,
// bounding boxes and the outline of a rotated rect. Pure functions on
// traction::Vec2, metres throughout; no allocation except where a vector is
// returned.
//
// Boundaries count as inside everywhere (closed sets): a point exactly on a
// polygon's edge, a circle's rim or a rect's side is in the shape. So two
// regions that share an edge both claim it, and the later one wins (paint order).
#include <array>
#include <cstddef>
#include <vector>

#include "traction/level.hpp"
#include "traction/vec2.hpp"

namespace traction {

/// An axis-aligned box, min <= max on both axes (for a non-empty box).
struct Aabb {
    Vec2 min{1e300, 1e300};
    Vec2 max{-1e300, -1e300};

    bool empty() const { return min.x > max.x || min.y > max.y; }
    bool contains(Vec2 p) const {
        return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
    }
    bool overlaps(const Aabb& o) const {
        return min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y && o.min.y <= max.y;
    }
    /// Grows the box to include p.
    void add(Vec2 p);
    /// Grows the box to include another box.
    void add(const Aabb& o);
};

/// The unit vector at `deg` degrees counter-clockwise from +x; exact at
/// multiples of 90° so axis-aligned rects have exact sides.
Vec2 directionFromDegrees(double deg);

/// Corners of a rect (centre, full size, rotation in degrees), counter-clockwise.
std::array<Vec2, 4> rectCorners(Vec2 center, Vec2 size, double angle_deg);

/// Closed point-in-polygon test (crossing number with an exact on-edge check);
/// either winding, concave allowed.
bool pointInPolygon(const Vec2* points, std::size_t count, Vec2 p);
bool pointInPolygon(const std::vector<Vec2>& points, Vec2 p);

/// Closed test for any shape kind.
bool pointInShape(const LevelShape& shape, Vec2 p);

/// The shape's bounding box.
Aabb shapeBounds(const LevelShape& shape);

/// A scenery piece's footprint as a shape: a circle (a tree's crown, a tyre
/// stack) or a turned rect (a stand, a building), its kind's size × scale.
LevelShape sceneryShape(const LevelScenery& piece);
/// Its footprint's bounds, m.
Aabb sceneryBounds(const LevelScenery& piece);

/// Area in m²: |shoelace| for polygons (simple ones), π·r², width·height.
double shapeArea(const LevelShape& shape);

/// Signed shoelace area, m²; > 0 for counter-clockwise corners.
double polygonSignedArea(const std::vector<Vec2>& points);

/// The polygon a rect or polygon shape outlines (a circle has none: empty).
std::vector<Vec2> shapeOutline(const LevelShape& shape);

/// Distance between a and b once both are rounded to floats, as Box2D is
/// given them, m: far from the origin it can be much less than in doubles.
double floatDistance(Vec2 a, Vec2 b);

/// Shortest distance from p to the segment a–b, m.
double distanceToSegment(Vec2 p, Vec2 a, Vec2 b);

/// Shortest distance from p to the shape's area, m: 0 inside or on it.
double distanceToShape(const LevelShape& shape, Vec2 p);

/// Whether the closed segments a–b and c–d share at least one point
/// (a proper crossing, a touch, or a collinear overlap).
bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Whether the closed segment a–b meets the closed box.
bool segmentIntersectsBox(Vec2 a, Vec2 b, const Aabb& box);

/// Two edges of a polygon that meet where they should not: edge i runs from
/// point i to point i+1 (the last edge closes back to point 0).
struct EdgePair {
    int first = -1;
    int second = -1;
    bool found() const { return first >= 0; }
};

/// A pair of edges that cross or touch other than at the corner two
/// neighbours share, or where neighbours fold back over each other; none for a
/// simple polygon. Below 64 points every pair is tested and the first pair in
/// (first, second) order is reported; from 64 on, a sweep line finds a pair in
/// O(n log n) (a 100,000-point outline takes milliseconds). Meant for loading,
/// not per tick. Assumes no two consecutive points are equal.
EdgePair findSelfIntersection(const std::vector<Vec2>& points);

}  // namespace traction

#include "traction/level_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace traction {

namespace {

constexpr double kPi = 3.14159265358979323846;

// p lies on the line through a and b (caller checked); is it between them?
bool withinSegmentBox(Vec2 a, Vec2 b, Vec2 p) {
    return p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) && p.y >= std::min(a.y, b.y) &&
           p.y <= std::max(a.y, b.y);
}

bool oppositeSides(double s, double t) { return (s > 0.0 && t < 0.0) || (s < 0.0 && t > 0.0); }

}  // namespace

void Aabb::add(Vec2 p) {
    min.x = std::min(min.x, p.x);
    min.y = std::min(min.y, p.y);
    max.x = std::max(max.x, p.x);
    max.y = std::max(max.y, p.y);
}

void Aabb::add(const Aabb& o) {
    if (o.empty()) return;
    add(o.min);
    add(o.max);
}

Vec2 directionFromDegrees(double deg) {
    // Exact quadrants: cos(π/2) is 6e-17, not 0, and a designer's "angle_deg": 90
    // rect should have sides exactly where its numbers say.
    double turns = std::fmod(deg, 360.0);
    if (turns < 0.0) turns += 360.0;
    if (turns == 0.0) return {1.0, 0.0};
    if (turns == 90.0) return {0.0, 1.0};
    if (turns == 180.0) return {-1.0, 0.0};
    if (turns == 270.0) return {0.0, -1.0};
    const double rad = deg * kPi / 180.0;
    return {std::cos(rad), std::sin(rad)};
}

std::array<Vec2, 4> rectCorners(Vec2 center, Vec2 size, double angle_deg) {
    const Vec2 u = directionFromDegrees(angle_deg);
    const Vec2 v{-u.y, u.x};
    const Vec2 hu = u * (0.5 * size.x);
    const Vec2 hv = v * (0.5 * size.y);
    return {center - hu - hv, center + hu - hv, center + hu + hv, center - hu + hv};
}

bool pointInPolygon(const Vec2* pts, std::size_t n, Vec2 p) {
    // Crossing number along a ray towards +x, half-open in y so a vertex on the
    // ray counts once; a point exactly on an edge returns true straight away.
    bool inside = false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 a = pts[j];
        const Vec2 b = pts[i];
        if ((a.y <= p.y && p.y <= b.y) || (b.y <= p.y && p.y <= a.y)) {
            const double c = cross(b - a, p - a);
            if (c == 0.0 && p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x)) return true;
            // The edge straddles the ray's line; it is to the right of p when p
            // is on the left of an upward edge or the right of a downward one.
            if ((a.y > p.y) != (b.y > p.y) && (c > 0.0) == (b.y > a.y)) inside = !inside;
        }
    }
    return inside;
}

bool pointInPolygon(const std::vector<Vec2>& points, Vec2 p) {
    return !points.empty() && pointInPolygon(points.data(), points.size(), p);
}

bool pointInShape(const LevelShape& s, Vec2 p) {
    switch (s.kind) {
        case ShapeKind::Polygon: return pointInPolygon(s.points, p);
        case ShapeKind::Circle: {
            const Vec2 d = p - s.center;
            return dot(d, d) <= s.radius * s.radius;
        }
        case ShapeKind::Rect: {
            const Vec2 u = directionFromDegrees(s.angle_deg);
            const Vec2 d = p - s.center;
            return std::fabs(dot(d, u)) <= 0.5 * s.size.x && std::fabs(cross(u, d)) <= 0.5 * s.size.y;
        }
    }
    return false;
}

Aabb shapeBounds(const LevelShape& s) {
    Aabb box;
    switch (s.kind) {
        case ShapeKind::Polygon:
            for (const Vec2& p : s.points) box.add(p);
            break;
        case ShapeKind::Circle:
            box.add(s.center - Vec2{s.radius, s.radius});
            box.add(s.center + Vec2{s.radius, s.radius});
            break;
        case ShapeKind::Rect:
            for (const Vec2& p : rectCorners(s.center, s.size, s.angle_deg)) box.add(p);
            break;
    }
    return box;
}

double polygonSignedArea(const std::vector<Vec2>& pts) {
    double twice = 0.0;
    for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) twice += cross(pts[j], pts[i]);
    return pts.empty() ? 0.0 : 0.5 * twice;
}

double shapeArea(const LevelShape& s) {
    switch (s.kind) {
        case ShapeKind::Polygon: return std::fabs(polygonSignedArea(s.points));
        case ShapeKind::Circle: return kPi * s.radius * s.radius;
        case ShapeKind::Rect: return s.size.x * s.size.y;
    }
    return 0.0;
}

std::vector<Vec2> shapeOutline(const LevelShape& s) {
    if (s.kind == ShapeKind::Polygon) return s.points;
    if (s.kind == ShapeKind::Rect) {
        const auto c = rectCorners(s.center, s.size, s.angle_deg);
        return {c.begin(), c.end()};
    }
    return {};
}

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return (p - (a + ab * t)).length();
}

double distanceToShape(const LevelShape& s, Vec2 p) {
    switch (s.kind) {
        case ShapeKind::Circle: return std::max(0.0, (p - s.center).length() - s.radius);
        case ShapeKind::Rect: {
            const Vec2 u = directionFromDegrees(s.angle_deg);
            const Vec2 d = p - s.center;
            const double ox = std::max(0.0, std::fabs(dot(d, u)) - 0.5 * s.size.x);
            const double oy = std::max(0.0, std::fabs(cross(u, d)) - 0.5 * s.size.y);
            return std::hypot(ox, oy);
        }
        case ShapeKind::Polygon: {
            if (pointInPolygon(s.points, p)) return 0.0;
            double best = 1e300;
            for (std::size_t i = 0, j = s.points.size() - 1; i < s.points.size(); j = i++)
                best = std::min(best, distanceToSegment(p, s.points[j], s.points[i]));
            return best;
        }
    }
    return 0.0;
}

bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double d1 = cross(d - c, a - c);
    const double d2 = cross(d - c, b - c);
    const double d3 = cross(b - a, c - a);
    const double d4 = cross(b - a, d - a);
    if (oppositeSides(d1, d2) && oppositeSides(d3, d4)) return true;
    // Touching or collinear: an end of one lies on the other.
    return (d1 == 0.0 && withinSegmentBox(c, d, a)) || (d2 == 0.0 && withinSegmentBox(c, d, b)) ||
           (d3 == 0.0 && withinSegmentBox(a, b, c)) || (d4 == 0.0 && withinSegmentBox(a, b, d));
}

bool segmentIntersectsBox(Vec2 a, Vec2 b, const Aabb& box) {
    // Liang–Barsky: clip the parameter range [0, 1] against each side.
    double t0 = 0.0, t1 = 1.0;
    auto clip = [&](double p, double q) {
        if (p == 0.0) return q >= 0.0;
        const double r = q / p;
        if (p < 0.0) {
            if (r > t1) return false;
            t0 = std::max(t0, r);
        } else {
            if (r < t0) return false;
            t1 = std::min(t1, r);
        }
        return true;
    };
    const Vec2 d = b - a;
    return clip(-d.x, a.x - box.min.x) && clip(d.x, box.max.x - a.x) && clip(-d.y, a.y - box.min.y) &&
           clip(d.y, box.max.y - a.y);
}

EdgePair findSelfIntersection(const std::vector<Vec2>& pts) {
    const int n = static_cast<int>(pts.size());
    auto at = [&](int i) { return pts[static_cast<std::size_t>(i % n)]; };
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
            const Vec2 a = at(i), b = at(i + 1), c = at(j), d = at(j + 1);
            const bool next = j == i + 1;
            const bool wraps = i == 0 && j == n - 1;
            if (next || wraps) {
                // Neighbours share a corner; they are wrong only if they run
                // back along each other from it.
                const Vec2 e1 = next ? b - a : d - c;  // edge arriving at the shared corner
                const Vec2 e2 = next ? d - c : b - a;  // edge leaving it
                if (cross(e1, e2) == 0.0 && dot(e1, e2) < 0.0) return {i, j};
                continue;
            }
            if (segmentsIntersect(a, b, c, d)) return {i, j};
        }
    }
    return {};
}

}  // namespace traction

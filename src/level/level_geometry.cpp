#include "traction/level_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "traction/physics/constants.hpp"

namespace traction {

namespace {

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
    const double rad = physics::degToRad(deg);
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

LevelShape sceneryShape(const LevelScenery& piece) {
    const SceneryKindDef& d = sceneryKindDef(piece.kind);
    LevelShape s;
    s.center = piece.position;
    if (d.round) {
        s.kind = ShapeKind::Circle;
        s.radius = 0.5 * d.length_m * piece.scale;
    } else {
        s.kind = ShapeKind::Rect;
        s.size = {d.length_m * piece.scale, d.width_m * piece.scale};
        s.angle_deg = piece.rotation_deg;
    }
    return s;
}

Aabb sceneryBounds(const LevelScenery& piece) { return shapeBounds(sceneryShape(piece)); }

double polygonSignedArea(const std::vector<Vec2>& pts) {
    double twice = 0.0;
    for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) twice += cross(pts[j], pts[i]);
    return pts.empty() ? 0.0 : 0.5 * twice;
}

double shapeArea(const LevelShape& s) {
    switch (s.kind) {
        case ShapeKind::Polygon: return std::fabs(polygonSignedArea(s.points));
        case ShapeKind::Circle: return physics::kPi * s.radius * s.radius;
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

double floatDistance(Vec2 a, Vec2 b) {
    const double dx = static_cast<double>(static_cast<float>(b.x)) - static_cast<double>(static_cast<float>(a.x));
    const double dy = static_cast<double>(static_cast<float>(b.y)) - static_cast<double>(static_cast<float>(a.y));
    return std::sqrt(dx * dx + dy * dy);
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

namespace {

// Every pair of edges, in order: O(n²), but it reports the first pair (i, j)
// in that order, which small polygons' messages keep.
EdgePair allPairs(const std::vector<Vec2>& pts) {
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

bool lexLess(Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

EdgePair ordered(int i, int j) { return i < j ? EdgePair{i, j} : EdgePair{j, i}; }

// A sweep line from left to right (Shamos and Hoey): edges enter the status
// at their left end and leave at their right end; only edges that become
// neighbours in the status are tested, and before the first crossing the
// status order is consistent, so the first crossing is always found.
// O(n log n) comparisons (plus moving the status vector, which stays short
// for real outlines). The status is a plain sorted vector searched with
// std::partition_point: a comparison made inconsistent by rounding can only
// misplace an edge, never step outside the vector.
EdgePair sweep(const std::vector<Vec2>& pts) {
    const int n = static_cast<int>(pts.size());
    auto next = [n](int i) { return i + 1 == n ? 0 : i + 1; };
    auto adjacent = [&](int i, int j) { return next(i) == j || next(j) == i; };

    // Neighbours that fold back over each other at their shared corner.
    for (int i = 0; i < n; ++i) {
        const int j = next(i);
        const Vec2 e1 = pts[static_cast<std::size_t>(j)] - pts[static_cast<std::size_t>(i)];
        const Vec2 e2 = pts[static_cast<std::size_t>(next(j))] - pts[static_cast<std::size_t>(j)];
        if (cross(e1, e2) == 0.0 && dot(e1, e2) < 0.0) return ordered(i, j);
    }
    // Corners in sweep order; two equal corners are two edges meeting.
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const Vec2 pa = pts[static_cast<std::size_t>(a)], pb = pts[static_cast<std::size_t>(b)];
        return lexLess(pa, pb) || (pa == pb && a < b);
    });
    for (std::size_t k = 1; k < order.size(); ++k)
        if (pts[static_cast<std::size_t>(order[k])] == pts[static_cast<std::size_t>(order[k - 1])])
            return ordered(order[k - 1], order[k]);

    struct Edge {
        Vec2 l, r;  // left and right end, lexicographically
    };
    std::vector<Edge> edges(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const Vec2 a = pts[static_cast<std::size_t>(i)], b = pts[static_cast<std::size_t>(next(i))];
        edges[static_cast<std::size_t>(i)] = lexLess(a, b) ? Edge{a, b} : Edge{b, a};
    }
    auto side = [](const Edge& e, Vec2 p) { return cross(e.r - e.l, p - e.l); };  // > 0: p above e
    // Whether edge s lies below edge t where both are in the status.
    auto below = [&](int s, int t) {
        const Edge& S = edges[static_cast<std::size_t>(s)];
        const Edge& T = edges[static_cast<std::size_t>(t)];
        if (!lexLess(T.l, S.l)) {  // T entered at or after S's left end: where is T against S?
            double o = side(S, T.l);
            if (o == 0.0) o = side(S, T.r);
            if (o != 0.0) return o > 0.0;
        } else {
            double o = side(T, S.l);
            if (o == 0.0) o = side(T, S.r);
            if (o != 0.0) return o < 0.0;
        }
        return s < t;
    };
    auto meets = [&](int i, int j) {
        if (adjacent(i, j)) return false;  // their shared corner; folds were checked above
        return segmentsIntersect(pts[static_cast<std::size_t>(i)], pts[static_cast<std::size_t>(next(i))],
                                 pts[static_cast<std::size_t>(j)], pts[static_cast<std::size_t>(next(j))]);
    };

    std::vector<int> status;  // bottom to top
    EdgePair found;
    auto test = [&](std::ptrdiff_t a, std::ptrdiff_t b) {
        if (a < 0 || b < 0 || a >= static_cast<std::ptrdiff_t>(status.size()) ||
            b >= static_cast<std::ptrdiff_t>(status.size()))
            return false;
        const int i = status[static_cast<std::size_t>(a)], j = status[static_cast<std::size_t>(b)];
        if (!meets(i, j)) return false;
        found = ordered(i, j);
        return true;
    };
    auto remove = [&](int e) {
        auto it = std::partition_point(status.begin(), status.end(), [&](int x) { return below(x, e); });
        if (it == status.end() || *it != e) it = std::find(status.begin(), status.end(), e);
        if (it == status.end()) return false;
        const std::ptrdiff_t i = it - status.begin();
        status.erase(it);
        return test(i - 1, i);  // its neighbours meet now
    };
    auto insert = [&](int e) {
        auto it = std::partition_point(status.begin(), status.end(), [&](int x) { return below(x, e); });
        const auto at = status.insert(it, e);  // may reallocate: take begin() after
        const std::ptrdiff_t i = at - status.begin();
        return test(i - 1, i) || test(i, i + 1);
    };
    for (int v : order) {
        const Vec2 p = pts[static_cast<std::size_t>(v)];
        const int incident[2] = {v == 0 ? n - 1 : v - 1, v};
        for (int e : incident)
            if (edges[static_cast<std::size_t>(e)].r == p && remove(e)) return found;
        for (int e : incident)
            if (edges[static_cast<std::size_t>(e)].l == p && insert(e)) return found;
    }
    return {};
}

// Below this many points every pair is tested (and the first pair reported).
constexpr std::size_t kSweepFrom = 64;

}  // namespace

EdgePair findSelfIntersection(const std::vector<Vec2>& pts) {
    if (pts.size() < 3) return {};
    return pts.size() < kSweepFrom ? allPairs(pts) : sweep(pts);
}

}  // namespace traction

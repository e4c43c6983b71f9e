#include "traction/editor/level_snap.hpp"

#include <algorithm>
#include <cmath>

#include "traction/level_geometry.hpp"

namespace traction::editor {

namespace {

// The point of segment a–b nearest to p.
Vec2 nearestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = ab.x * ab.x + ab.y * ab.y;
    if (len2 == 0.0) return a;
    const double t = std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2, 0.0, 1.0);
    return a + ab * t;
}

// Calls f(a, b) for each edge of the object; circles give their rim as
// f(centre, centre + radius along p's way) with `rim` true.
template <typename F>
void eachEdge(const LevelDef& level, ObjectRef ref, F f) {
    const auto i = static_cast<std::size_t>(ref.index);
    auto polyline = [&](const std::vector<Vec2>& pts, bool closed) {
        const std::size_t n = pts.size();
        for (std::size_t k = 0; k + 1 < n + (closed && n > 2 ? 1 : 0); ++k) f(pts[k], pts[(k + 1) % n]);
    };
    auto shape = [&](const LevelShape& s) {
        if (s.kind == ShapeKind::Circle) return;  // its rim: below
        polyline(shapeOutline(s), true);
    };
    switch (ref.kind) {
        case ObjectKind::Region: shape(level.regions[i].shape); break;
        case ObjectKind::Obstacle: shape(level.obstacles[i].shape); break;
        case ObjectKind::Wall: polyline(level.walls[i].points, level.walls[i].loop); break;
        case ObjectKind::Checkpoint: f(level.checkpoints[i].a, level.checkpoints[i].b); break;
        case ObjectKind::Scenery: shape(sceneryShape(level.scenery[i])); break;
        case ObjectKind::Spawn:
        case ObjectKind::DrivingLine: break;  // a line to follow, not an edge to build against
    }
}

const LevelShape* circleOf(const LevelDef& level, ObjectRef ref) {
    const auto i = static_cast<std::size_t>(ref.index);
    if (ref.kind == ObjectKind::Region && level.regions[i].shape.kind == ShapeKind::Circle) return &level.regions[i].shape;
    if (ref.kind == ObjectKind::Obstacle && level.obstacles[i].shape.kind == ShapeKind::Circle) return &level.obstacles[i].shape;
    return nullptr;
}

constexpr ObjectKind kSnapKinds[] = {ObjectKind::Region, ObjectKind::Wall, ObjectKind::Obstacle, ObjectKind::Spawn,
                                     ObjectKind::Checkpoint, ObjectKind::Scenery};

}  // namespace

std::vector<Vec2> snapCorners(const LevelDef& level, ObjectRef ref) {
    std::vector<Vec2> out;
    if (!exists(level, ref)) return out;
    const auto i = static_cast<std::size_t>(ref.index);
    auto shape = [&](const LevelShape& s) {
        if (s.kind == ShapeKind::Circle) out.push_back(s.center);
        else out = shapeOutline(s);
    };
    switch (ref.kind) {
        case ObjectKind::Region: shape(level.regions[i].shape); break;
        case ObjectKind::Obstacle: shape(level.obstacles[i].shape); break;
        case ObjectKind::Wall: out = level.walls[i].points; break;
        case ObjectKind::Spawn: out.push_back(level.spawns[i].position); break;
        case ObjectKind::Checkpoint: out = {level.checkpoints[i].a, level.checkpoints[i].b}; break;
        case ObjectKind::DrivingLine: out = level.driving_line.points; break;
        case ObjectKind::Scenery: {
            const LevelShape s = sceneryShape(level.scenery[i]);
            shape(s);
            if (s.kind == ShapeKind::Rect) out.push_back(s.center);
            break;
        }
    }
    return out;
}

std::optional<ObjectSnap> snapToObjects(const LevelDef& level, Vec2 p, double tol, const std::vector<ObjectRef>& exclude) {
    std::optional<ObjectSnap> corner, edge;
    double corner_d = tol, edge_d = tol;
    const Aabb near{p - Vec2{tol, tol}, p + Vec2{tol, tol}};
    for (ObjectKind k : kSnapKinds)
        for (int n = 0; n < countOf(level, k); ++n) {
            const ObjectRef ref{k, n};
            if (std::find(exclude.begin(), exclude.end(), ref) != exclude.end()) continue;
            Aabb b = objectBounds(level, ref);
            if (!b.overlaps(near)) continue;
            for (Vec2 c : snapCorners(level, ref))
                if (const double d = (c - p).length(); d <= corner_d) {
                    corner_d = d;
                    corner = ObjectSnap{c, true, ref};
                }
            eachEdge(level, ref, [&](Vec2 a, Vec2 b2) {
                const Vec2 q = nearestOnSegment(p, a, b2);
                if (const double d = (q - p).length(); d <= edge_d) {
                    edge_d = d;
                    edge = ObjectSnap{q, false, ref};
                }
            });
            if (const LevelShape* c = circleOf(level, ref)) {
                const Vec2 v = p - c->center;
                const double len = v.length();
                if (len > 0.0) {
                    const Vec2 q = c->center + v * (c->radius / len);
                    if (const double d = (q - p).length(); d <= edge_d) {
                        edge_d = d;
                        edge = ObjectSnap{q, false, ref};
                    }
                }
            }
        }
    if (corner) return corner;  // a corner wins over an edge within reach
    return edge;
}

std::optional<Vec2> snapMove(const LevelDef& level, const std::vector<ObjectRef>& moving, Vec2 offset, double tol,
                             ObjectSnap* hit) {
    // The moving objects' parts made by a track move with it: leave them all
    // out of the targets, and snap with each one's corners.
    std::optional<Vec2> best;
    double best_pull = 1e300;
    bool best_corner = false;
    for (const ObjectRef& ref : moving)
        for (Vec2 c : snapCorners(level, ref)) {
            const Vec2 at = c + offset;
            const std::optional<ObjectSnap> s = snapToObjects(level, at, tol, moving);
            if (!s) continue;
            const double pull = (s->point - at).length();
            // A corner on a corner beats any corner on an edge.
            if ((s->corner && !best_corner) || (s->corner == best_corner && pull < best_pull)) {
                best_pull = pull;
                best_corner = s->corner;
                best = offset + (s->point - at);
                if (hit) *hit = *s;
            }
        }
    return best;
}

std::string snapText(const ObjectSnap& s) {
    return std::string(s.corner ? "corner of " : "edge of ") + objectShortName(s.object);
}

}  // namespace traction::editor

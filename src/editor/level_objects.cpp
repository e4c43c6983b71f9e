#include "traction/editor/level_objects.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "editor_note.hpp"
#include "traction/editor/level_tracks.hpp"

namespace traction::editor {

namespace {

constexpr ObjectKind kKinds[] = {ObjectKind::Region, ObjectKind::Wall, ObjectKind::Obstacle,
                                 ObjectKind::Spawn, ObjectKind::Checkpoint, ObjectKind::DrivingLine,
                                 ObjectKind::Scenery};

// A spawn is drawn as a car-sized arrow (level_art.cpp): 4.8 m long, 3 m wide
// with its rim; picked within this radius of its centre, m.
constexpr double kSpawnPickRadius = 2.6;

double distanceToPolyline(const std::vector<Vec2>& pts, bool closed, Vec2 p) {
    double best = 1e300;
    const std::size_t n = pts.size();
    if (n == 1) return (p - pts[0]).length();
    for (std::size_t i = 0; i + 1 < n + (closed && n > 2 ? 1 : 0); ++i)
        best = std::min(best, distanceToSegment(p, pts[i], pts[(i + 1) % n]));
    return best;
}

Aabb pointsBounds(const std::vector<Vec2>& pts) {
    Aabb b;
    for (Vec2 p : pts) b.add(p);
    return b;
}

void addEdgeHandles(std::vector<Handle>& out, ObjectRef ref, const std::vector<Vec2>& pts, bool closed) {
    const std::size_t n = pts.size();
    for (std::size_t i = 0; i < n; ++i) out.push_back({ref, HandleKind::Vertex, static_cast<int>(i), pts[i]});
    for (std::size_t i = 0; i + 1 < n + (closed && n > 2 ? 1 : 0); ++i)
        out.push_back({ref, HandleKind::EdgeMiddle, static_cast<int>(i), (pts[i] + pts[(i + 1) % n]) * 0.5});
}

void shapeHandles(std::vector<Handle>& out, ObjectRef ref, const LevelShape& s, double knob_m) {
    switch (s.kind) {
        case ShapeKind::Polygon: addEdgeHandles(out, ref, s.points, true); break;
        case ShapeKind::Circle:
            out.push_back({ref, HandleKind::CircleRim, 0, s.center + Vec2{s.radius, 0.0}});
            break;
        case ShapeKind::Rect: {
            const auto c = rectCorners(s.center, s.size, s.angle_deg);
            for (int k = 0; k < 4; ++k) out.push_back({ref, HandleKind::RectCorner, k, c[static_cast<std::size_t>(k)]});
            const Vec2 up = directionFromDegrees(s.angle_deg + 90.0);
            out.push_back({ref, HandleKind::RectRotate, 0, s.center + up * (0.5 * s.size.y + knob_m)});
            break;
        }
    }
}

bool noteHas(const LevelRegion& r, const char* flag) {
    const nlohmann::json note = editorNote(r.notes);
    return note.contains(flag) && note[flag].is_boolean() && note[flag].get<bool>();
}

// Sets or clears one flag, leaving the note's other keys (a track's tag) as they are.
void setNoteFlag(LevelRegion& r, const char* flag, bool on) {
    nlohmann::json note = editorNote(r.notes);
    if (on) note[flag] = true;
    else note.erase(flag);
    setEditorNote(r.notes, note);
}

bool pickable(const LevelDef& level, ObjectRef ref, const PickFilter& filter) {
    if (ref.kind != ObjectKind::Region) return true;
    if (!filter.regions) return false;
    const LevelRegion& r = level.regions[static_cast<std::size_t>(ref.index)];
    return !filter.skip_hidden || (!regionHidden(r) && !regionLocked(r));
}

}  // namespace

const char* sectionName(ObjectKind kind) {
    switch (kind) {
        case ObjectKind::Region: return "regions";
        case ObjectKind::Wall: return "walls";
        case ObjectKind::Obstacle: return "obstacles";
        case ObjectKind::Spawn: return "spawns";
        case ObjectKind::Checkpoint: return "checkpoints";
        case ObjectKind::DrivingLine: return "driving_line";
        case ObjectKind::Scenery: return "scenery";
    }
    return "?";
}

const char* kindLabel(ObjectKind kind) {
    switch (kind) {
        case ObjectKind::Region: return "region";
        case ObjectKind::Wall: return "wall";
        case ObjectKind::Obstacle: return "obstacle";
        case ObjectKind::Spawn: return "spawn";
        case ObjectKind::Checkpoint: return "checkpoint";
        case ObjectKind::DrivingLine: return "driving line";
        case ObjectKind::Scenery: return "scenery";
    }
    return "?";
}

std::string objectPointer(ObjectRef ref) {
    if (ref.kind == ObjectKind::DrivingLine) return "/driving_line";
    return std::string("/") + sectionName(ref.kind) + "/" + std::to_string(ref.index);
}

std::string objectShortName(ObjectRef ref) {
    if (ref.kind == ObjectKind::DrivingLine) return kindLabel(ref.kind);
    return std::string(kindLabel(ref.kind)) + " " + std::to_string(ref.index + 1);
}

std::string objectName(ObjectRef ref) { return objectShortName(ref) + " (" + objectPointer(ref) + ")"; }

std::optional<ObjectRef> objectAtPointer(const std::string& pointer) {
    for (ObjectKind k : kKinds) {
        const std::string section = std::string("/") + sectionName(k);
        if (pointer.compare(0, section.size(), section) != 0) continue;
        const std::string rest = pointer.substr(section.size());
        if (!rest.empty() && rest[0] != '/') continue;  // "/regionsX"
        if (k == ObjectKind::DrivingLine) return ObjectRef{k, 0};
        if (rest.size() < 2) return std::nullopt;  // the section itself ("/spawns")
        char* end = nullptr;
        const long i = std::strtol(rest.c_str() + 1, &end, 10);
        if (end == rest.c_str() + 1 || (*end && *end != '/') || i < 0) return std::nullopt;
        return ObjectRef{k, static_cast<int>(i)};
    }
    return std::nullopt;
}

int countOf(const LevelDef& level, ObjectKind kind) {
    switch (kind) {
        case ObjectKind::Region: return static_cast<int>(level.regions.size());
        case ObjectKind::Wall: return static_cast<int>(level.walls.size());
        case ObjectKind::Obstacle: return static_cast<int>(level.obstacles.size());
        case ObjectKind::Spawn: return static_cast<int>(level.spawns.size());
        case ObjectKind::Checkpoint: return static_cast<int>(level.checkpoints.size());
        case ObjectKind::DrivingLine: return level.driving_line.points.empty() ? 0 : 1;
        case ObjectKind::Scenery: return static_cast<int>(level.scenery.size());
    }
    return 0;
}

bool exists(const LevelDef& level, ObjectRef ref) { return ref.index >= 0 && ref.index < countOf(level, ref.kind); }

Aabb objectBounds(const LevelDef& level, ObjectRef ref) {
    const auto i = static_cast<std::size_t>(ref.index);
    switch (ref.kind) {
        case ObjectKind::Region: return shapeBounds(level.regions[i].shape);
        case ObjectKind::Wall: return pointsBounds(level.walls[i].points);
        case ObjectKind::Obstacle: return shapeBounds(level.obstacles[i].shape);
        case ObjectKind::Spawn: {
            const Vec2 p = level.spawns[i].position;
            Aabb b;
            b.add(p - Vec2{3.0, 3.0});
            b.add(p + Vec2{3.0, 3.0});
            return b;
        }
        case ObjectKind::Checkpoint: {
            Aabb b;
            b.add(level.checkpoints[i].a);
            b.add(level.checkpoints[i].b);
            return b;
        }
        case ObjectKind::DrivingLine: return pointsBounds(level.driving_line.points);
        case ObjectKind::Scenery: return sceneryBounds(level.scenery[i]);
    }
    return {};
}

Vec2 objectCenter(const LevelDef& level, ObjectRef ref) {
    const auto i = static_cast<std::size_t>(ref.index);
    switch (ref.kind) {
        case ObjectKind::Region:
            if (level.regions[i].shape.kind != ShapeKind::Polygon) return level.regions[i].shape.center;
            break;
        case ObjectKind::Obstacle: return level.obstacles[i].shape.center;
        case ObjectKind::Spawn: return level.spawns[i].position;
        case ObjectKind::Checkpoint: return (level.checkpoints[i].a + level.checkpoints[i].b) * 0.5;
        case ObjectKind::Scenery: return level.scenery[i].position;
        default: break;
    }
    const Aabb b = objectBounds(level, ref);
    return (b.min + b.max) * 0.5;
}

std::vector<Handle> handlesOf(const LevelDef& level, ObjectRef ref, double knob_m) {
    std::vector<Handle> out;
    if (!exists(level, ref)) return out;
    if (const int track = madeBy(level, ref)) return trackHandles(level, ref, track);
    const auto i = static_cast<std::size_t>(ref.index);
    switch (ref.kind) {
        case ObjectKind::Region: {
            const LevelRegion& r = level.regions[i];
            shapeHandles(out, ref, r.shape, knob_m);
            if (r.has_slope) {
                const Vec2 c = objectCenter(level, ref);
                out.push_back({ref, HandleKind::SlopeArrow, 0,
                               c + directionFromDegrees(r.slope.downhill_deg) * (2.0 * knob_m)});
            }
            break;
        }
        case ObjectKind::Wall: addEdgeHandles(out, ref, level.walls[i].points, level.walls[i].loop); break;
        case ObjectKind::Obstacle: shapeHandles(out, ref, level.obstacles[i].shape, knob_m); break;
        case ObjectKind::Spawn: {
            const LevelSpawn& s = level.spawns[i];
            out.push_back({ref, HandleKind::SpawnHeading, 0,
                           s.position + directionFromDegrees(s.heading_deg) * (2.4 + knob_m)});
            break;
        }
        case ObjectKind::Checkpoint:
            out.push_back({ref, HandleKind::CheckpointEnd, 0, level.checkpoints[i].a});
            out.push_back({ref, HandleKind::CheckpointEnd, 1, level.checkpoints[i].b});
            break;
        case ObjectKind::DrivingLine: addEdgeHandles(out, ref, level.driving_line.points, true); break;
        case ObjectKind::Scenery: {
            // A knob out along its length for the turn, a square at the far
            // end of it for the size (a round piece: its rim).
            const LevelScenery& s = level.scenery[i];
            const double half = 0.5 * sceneryKindDef(s.kind).length_m * s.scale;
            const Vec2 along = directionFromDegrees(s.rotation_deg), across = directionFromDegrees(s.rotation_deg + 90.0);
            const double side = sceneryKindDef(s.kind).round ? half : 0.5 * sceneryKindDef(s.kind).width_m * s.scale;
            out.push_back({ref, HandleKind::SceneryScale, 0, s.position + along * half});
            out.push_back({ref, HandleKind::SceneryTurn, 0, s.position + across * (side + knob_m)});
            break;
        }
    }
    return out;
}

bool hits(const LevelDef& level, ObjectRef ref, Vec2 p, double tol) {
    if (!exists(level, ref)) return false;
    const auto i = static_cast<std::size_t>(ref.index);
    switch (ref.kind) {
        case ObjectKind::Region: return distanceToShape(level.regions[i].shape, p) <= 0.0;
        case ObjectKind::Obstacle: return distanceToShape(level.obstacles[i].shape, p) <= tol;
        case ObjectKind::Wall: return distanceToPolyline(level.walls[i].points, level.walls[i].loop, p) <= tol;
        case ObjectKind::Spawn: return (level.spawns[i].position - p).length() <= kSpawnPickRadius + tol;
        case ObjectKind::Checkpoint:
            return distanceToSegment(p, level.checkpoints[i].a, level.checkpoints[i].b) <= tol;
        case ObjectKind::DrivingLine: return distanceToPolyline(level.driving_line.points, true, p) <= tol;
        case ObjectKind::Scenery: return distanceToShape(sceneryShape(level.scenery[i]), p) <= tol;
    }
    return false;
}

namespace {
// Calls `f` with each object at `p`, top first, until it returns true.
template <typename F>
void eachAt(const LevelDef& level, Vec2 p, double tol, PickFilter filter, F f) {
    for (ObjectKind k : {ObjectKind::Spawn, ObjectKind::Checkpoint, ObjectKind::Obstacle, ObjectKind::Wall,
                         ObjectKind::DrivingLine, ObjectKind::Scenery, ObjectKind::Region})
        for (int i = countOf(level, k) - 1; i >= 0; --i) {
            const ObjectRef ref{k, i};
            if (pickable(level, ref, filter) && hits(level, ref, p, tol) && f(ref)) return;
        }
}
}  // namespace

std::optional<ObjectRef> pickObject(const LevelDef& level, Vec2 p, double tol, PickFilter filter) {
    std::optional<ObjectRef> top;
    eachAt(level, p, tol, filter, [&](ObjectRef r) {
        top = r;
        return true;
    });
    return top;
}

std::vector<ObjectRef> objectsAt(const LevelDef& level, Vec2 p, double tol, PickFilter filter) {
    std::vector<ObjectRef> out;
    eachAt(level, p, tol, filter, [&](ObjectRef r) {
        out.push_back(r);
        return false;
    });
    return out;
}

std::vector<ObjectRef> objectsInBox(const LevelDef& level, const Aabb& box, PickFilter filter) {
    std::vector<ObjectRef> out;
    for (ObjectKind k : kKinds)
        for (int i = 0; i < countOf(level, k); ++i) {
            const ObjectRef ref{k, i};
            const Aabb b = objectBounds(level, ref);
            if (pickable(level, ref, filter) && box.contains(b.min) && box.contains(b.max)) out.push_back(ref);
        }
    return out;
}

bool regionHidden(const LevelRegion& region) { return noteHas(region, "hidden"); }
bool regionLocked(const LevelRegion& region) { return noteHas(region, "locked"); }
void setRegionHidden(LevelRegion& region, bool hidden) { setNoteFlag(region, "hidden", hidden); }
void setRegionLocked(LevelRegion& region, bool locked) { setNoteFlag(region, "locked", locked); }

}  // namespace traction::editor

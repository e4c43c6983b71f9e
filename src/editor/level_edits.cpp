#include "traction/editor/level_edits.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "editor_note.hpp"
#include "traction/editor/level_tracks.hpp"
#include "traction/physics/constants.hpp"

namespace traction::editor {

namespace {

// Whether v is a whole number of centimetres (as the panels, the grid and
// snapping give them), to within float noise.
bool onCentimetre(double v) { return std::fabs(v * 100.0 - std::round(v * 100.0)) < 1e-6; }

// p moved by d: where both are in centimetres, so is the result (-10 + 6.86
// is -3.1399999999999997 in doubles, and the file would say so).
Vec2 shifted(Vec2 p, Vec2 d) {
    Vec2 r = p + d;
    if (onCentimetre(p.x) && onCentimetre(d.x)) r.x = std::round(r.x * 100.0) / 100.0;
    if (onCentimetre(p.y) && onCentimetre(d.y)) r.y = std::round(r.y * 100.0) / 100.0;
    return r;
}

void translateShape(LevelShape& s, Vec2 d) {
    if (s.kind == ShapeKind::Polygon)
        for (Vec2& p : s.points) p = shifted(p, d);
    else
        s.center = shifted(s.center, d);
}

double headingDeg(Vec2 from, Vec2 to, double step) {
    const Vec2 d = to - from;
    if (d.length() == 0.0) return 0.0;
    double deg = physics::radToDeg(std::atan2(d.y, d.x));
    if (step > 0.0) deg = std::round(deg / step) * step;
    // To the tenth of a degree the panels show (the steps, 5° and 0.1°, are
    // tenths): 12.3, not 12.300000000000001 in the file (issue 23).
    deg = std::round(deg * 10.0) / 10.0;
    if (deg <= -180.0) deg += 360.0;
    if (deg > 180.0) deg -= 360.0;
    return deg == 0.0 ? 0.0 : deg;  // no "-0" in files
}

LevelShape* shapeOf(LevelDef& level, ObjectRef ref) {
    const auto i = static_cast<std::size_t>(ref.index);
    if (ref.kind == ObjectKind::Region) return &level.regions[i].shape;
    if (ref.kind == ObjectKind::Obstacle) return &level.obstacles[i].shape;
    return nullptr;
}

void dragShapeHandle(LevelShape& s, const Handle& h, Vec2 to, double step) {
    switch (h.kind) {
        case HandleKind::Vertex:
            if (s.kind == ShapeKind::Polygon && h.index >= 0 && h.index < static_cast<int>(s.points.size()))
                s.points[static_cast<std::size_t>(h.index)] = to;
            break;
        // To the centimetre, as shown (issue 23: the rim saved 6.430007776045072).
        case HandleKind::CircleRim: s.radius = std::max(0.01, std::round((to - s.center).length() * 100.0) / 100.0); break;
        case HandleKind::RectCorner: {
            // The opposite corner stays; the rect keeps its angle.
            const auto c = rectCorners(s.center, s.size, s.angle_deg);
            const Vec2 fixed = c[static_cast<std::size_t>((h.index + 2) % 4)];
            const Vec2 u = directionFromDegrees(s.angle_deg), v{-u.y, u.x};
            const Vec2 d = to - fixed;
            // To the centimetre, as the fields show (a turned rect's
            // projections are never round).
            auto cm = [](double x) { return std::round(x * 100.0) / 100.0 + 0.0; };
            s.center = {cm(0.5 * (fixed.x + to.x)), cm(0.5 * (fixed.y + to.y))};
            s.size = {std::max(0.01, cm(std::fabs(dot(d, u)))), std::max(0.01, cm(std::fabs(dot(d, v))))};
            break;
        }
        case HandleKind::RectRotate: {
            double a = headingDeg(s.center, to, step) - 90.0;
            if (a <= -180.0) a += 360.0;
            a = std::round(a * 10.0) / 10.0;  // the subtraction's noise off again
            s.angle_deg = a == 0.0 ? 0.0 : a;
            break;
        }
        default: break;
    }
}

// Indices of objects of one kind, descending, so erasing goes back to front.
std::vector<int> indicesOf(const std::vector<ObjectRef>& objects, ObjectKind kind) {
    std::vector<int> out;
    for (const ObjectRef& r : objects)
        if (r.kind == kind) out.push_back(r.index);
    std::sort(out.rbegin(), out.rend());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

template <typename T>
void eraseIndices(std::vector<T>& items, const std::vector<int>& descending) {
    for (int i : descending)
        if (i >= 0 && i < static_cast<int>(items.size())) items.erase(items.begin() + i);
}

template <typename T>
ObjectRef moveItem(std::vector<T>& items, ObjectRef ref, int to) {
    const int n = static_cast<int>(items.size());
    if (ref.index < 0 || ref.index >= n) return ref;
    to = std::clamp(to, 0, n - 1);
    T item = std::move(items[static_cast<std::size_t>(ref.index)]);
    items.erase(items.begin() + ref.index);
    items.insert(items.begin() + to, std::move(item));
    return {ref.kind, to};
}

}  // namespace

void translate(LevelDef& level, const std::vector<ObjectRef>& objects, Vec2 d) {
    // What a track made moves with its centreline, once however many of its
    // objects are in the list.
    std::vector<int> tracks;
    for (const ObjectRef& ref : objects)
        if (const int id = madeBy(level, ref); id && std::find(tracks.begin(), tracks.end(), id) == tracks.end())
            tracks.push_back(id);
    std::vector<ObjectRef> plain;
    for (const ObjectRef& ref : objects)
        if (!madeBy(level, ref)) plain.push_back(ref);
    for (int id : tracks) {
        auto t = findTrack(level, id);
        for (TrackControl& c : t->spec.controls) c.point = shifted(c.point, d);
        setTrack(level, *t);
    }
    for (const ObjectRef& ref : plain) {
        if (!exists(level, ref)) continue;
        const auto i = static_cast<std::size_t>(ref.index);
        switch (ref.kind) {
            case ObjectKind::Region: translateShape(level.regions[i].shape, d); break;
            case ObjectKind::Obstacle: translateShape(level.obstacles[i].shape, d); break;
            case ObjectKind::Wall:
                for (Vec2& p : level.walls[i].points) p = shifted(p, d);
                break;
            case ObjectKind::Spawn: level.spawns[i].position = shifted(level.spawns[i].position, d); break;
            case ObjectKind::Checkpoint:
                level.checkpoints[i].a = shifted(level.checkpoints[i].a, d);
                level.checkpoints[i].b = shifted(level.checkpoints[i].b, d);
                break;
            case ObjectKind::DrivingLine:
                for (Vec2& p : level.driving_line.points) p = shifted(p, d);
                break;
            case ObjectKind::Scenery: level.scenery[i].position = shifted(level.scenery[i].position, d); break;
        }
    }
}

std::vector<Vec2>* pointsOf(LevelDef& level, ObjectRef ref) {
    if (!exists(level, ref)) return nullptr;
    const auto i = static_cast<std::size_t>(ref.index);
    switch (ref.kind) {
        case ObjectKind::Region:
            return level.regions[i].shape.kind == ShapeKind::Polygon ? &level.regions[i].shape.points : nullptr;
        case ObjectKind::Wall: return &level.walls[i].points;
        case ObjectKind::DrivingLine: return &level.driving_line.points;
        default: return nullptr;
    }
}

bool pointsClosed(const LevelDef& level, ObjectRef ref) {
    if (ref.kind == ObjectKind::Wall) return exists(level, ref) && level.walls[static_cast<std::size_t>(ref.index)].loop;
    return ref.kind == ObjectKind::Region || ref.kind == ObjectKind::DrivingLine;
}

void dragHandle(LevelDef& level, const Handle& h, Vec2 to, double step) {
    if (!exists(level, h.object)) return;
    if (h.kind == HandleKind::TrackPoint || h.kind == HandleKind::TrackWidth) {
        dragTrackHandle(level, h, to);
        return;
    }
    const auto i = static_cast<std::size_t>(h.object.index);
    if (LevelShape* s = shapeOf(level, h.object)) {
        if (h.kind == HandleKind::SlopeArrow && h.object.kind == ObjectKind::Region) {
            level.regions[i].slope.downhill_deg = headingDeg(objectCenter(level, h.object), to, step);
            return;
        }
        dragShapeHandle(*s, h, to, step);
        return;
    }
    switch (h.kind) {
        case HandleKind::Vertex:
            if (std::vector<Vec2>* pts = pointsOf(level, h.object))
                if (h.index >= 0 && h.index < static_cast<int>(pts->size())) (*pts)[static_cast<std::size_t>(h.index)] = to;
            break;
        case HandleKind::SpawnHeading:
            level.spawns[i].heading_deg = headingDeg(level.spawns[i].position, to, step);
            break;
        case HandleKind::CheckpointEnd: (h.index == 0 ? level.checkpoints[i].a : level.checkpoints[i].b) = to; break;
        case HandleKind::SceneryTurn:
            // The knob sits across the piece: its heading less a quarter turn.
            if (h.object.kind == ObjectKind::Scenery)
                level.scenery[i].rotation_deg = std::remainder(headingDeg(level.scenery[i].position, to, step) - 90.0, 360.0) + 0.0;
            break;
        case HandleKind::SceneryScale:
            if (h.object.kind == ObjectKind::Scenery) {
                LevelScenery& s = level.scenery[i];
                const double half = 0.5 * sceneryKindDef(s.kind).length_m;
                // To the hundredth, within the loader's (0, 100].
                s.scale = std::clamp(std::round((to - s.position).length() / half * 100.0) / 100.0, 0.01, 100.0);
            }
            break;
        default: break;
    }
}

int insertVertex(LevelDef& level, ObjectRef ref, int edge, Vec2 p) {
    std::vector<Vec2>* pts = pointsOf(level, ref);
    if (!pts || edge < 0 || edge >= static_cast<int>(pts->size())) return -1;
    pts->insert(pts->begin() + edge + 1, p);
    return edge + 1;
}

bool deleteVertex(LevelDef& level, ObjectRef ref, int vertex) {
    std::vector<Vec2>* pts = pointsOf(level, ref);
    if (!pts || vertex < 0 || vertex >= static_cast<int>(pts->size())) return false;
    const std::size_t need = pointsClosed(level, ref) ? 3 : 2;
    if (pts->size() <= need) return false;
    pts->erase(pts->begin() + vertex);
    return true;
}

std::vector<ObjectRef> duplicate(LevelDef& level, const std::vector<ObjectRef>& objects, Vec2 offset) {
    std::vector<ObjectRef> added;
    for (const ObjectRef& ref : objects) {
        if (!exists(level, ref) || ref.kind == ObjectKind::DrivingLine) continue;
        const auto i = static_cast<std::size_t>(ref.index);
        ObjectRef copy{ref.kind, countOf(level, ref.kind)};
        switch (ref.kind) {
            case ObjectKind::Region: level.regions.push_back(level.regions[i]); break;
            case ObjectKind::Wall: level.walls.push_back(level.walls[i]); break;
            case ObjectKind::Obstacle: level.obstacles.push_back(level.obstacles[i]); break;
            case ObjectKind::Spawn: level.spawns.push_back(level.spawns[i]); break;
            case ObjectKind::Checkpoint: level.checkpoints.push_back(level.checkpoints[i]); break;
            case ObjectKind::Scenery: level.scenery.push_back(level.scenery[i]); break;
            case ObjectKind::DrivingLine: break;
        }
        // A copy is plain: the track it came from makes its own objects.
        nlohmann::json note;
        auto untag = [&](LevelNotes& notes) {
            note = editorNote(notes);
            note.erase("track");
            setEditorNote(notes, note);
        };
        const auto c = static_cast<std::size_t>(copy.index);
        switch (copy.kind) {
            case ObjectKind::Region: untag(level.regions[c].notes); break;
            case ObjectKind::Wall: untag(level.walls[c].notes); break;
            case ObjectKind::Obstacle: untag(level.obstacles[c].notes); break;
            case ObjectKind::Spawn: untag(level.spawns[c].notes); break;
            case ObjectKind::Checkpoint: untag(level.checkpoints[c].notes); break;
            case ObjectKind::Scenery: untag(level.scenery[c].notes); break;
            case ObjectKind::DrivingLine: break;
        }
        translate(level, {copy}, offset);
        added.push_back(copy);
    }
    return added;
}

RepaintResult repaintTargets(const LevelDef& level, const std::vector<ObjectRef>& objects) {
    RepaintResult out;
    for (const ObjectRef& ref : objects) {
        if (ref.kind != ObjectKind::Region || !exists(level, ref)) continue;
        if (const int id = madeBy(level, ref)) {
            if (std::find(out.tracks.begin(), out.tracks.end(), id) == out.tracks.end()) out.tracks.push_back(id);
        } else {
            ++out.regions;
        }
    }
    return out;
}

void repaint(LevelDef& level, const std::vector<ObjectRef>& objects, int surface) {
    if (surface < 0 || surface >= static_cast<int>(level.surfaces.size())) return;
    for (int id : repaintTargets(level, objects).tracks) {
        auto t = findTrack(level, id);
        t->surface = level.surfaces[static_cast<std::size_t>(surface)].name;
        setTrack(level, *t);
    }
    for (const ObjectRef& ref : objects)
        if (ref.kind == ObjectKind::Region && exists(level, ref) && !madeBy(level, ref))
            level.regions[static_cast<std::size_t>(ref.index)].surface = surface;
}

std::string repaintText(const RepaintResult& painted) {
    std::string text;
    for (int id : painted.tracks) {
        if (!text.empty()) text += ", ";
        text += "track " + std::to_string(id) + " (its 2 surface regions)";
    }
    if (painted.regions > 0) {
        if (!text.empty()) text += " and ";
        text += std::to_string(painted.regions) + (painted.regions == 1 ? " region" : " regions");
    }
    return text;
}

void erase(LevelDef& level, std::vector<ObjectRef> objects) {
    // A part of a track goes with the whole track (detach it to delete one part).
    std::vector<int> tracks;
    for (const ObjectRef& ref : objects)
        if (const int id = madeBy(level, ref)) tracks.push_back(id);
    for (int id : tracks)
        for (const ObjectRef& ref : trackObjects(level, id)) objects.push_back(ref);
    std::vector<LevelTrack> gone;
    for (int id : tracks)
        if (auto t = findTrack(level, id)) gone.push_back(*t);
    eraseIndices(level.regions, indicesOf(objects, ObjectKind::Region));
    eraseIndices(level.walls, indicesOf(objects, ObjectKind::Wall));
    eraseIndices(level.obstacles, indicesOf(objects, ObjectKind::Obstacle));
    eraseIndices(level.spawns, indicesOf(objects, ObjectKind::Spawn));
    eraseIndices(level.checkpoints, indicesOf(objects, ObjectKind::Checkpoint));
    eraseIndices(level.scenery, indicesOf(objects, ObjectKind::Scenery));
    if (!indicesOf(objects, ObjectKind::DrivingLine).empty()) level.driving_line = LevelDrivingLine{};
    for (const LevelTrack& t : gone) detachTrack(level, t.id);  // its definition (its objects are gone)
}

ObjectRef reorder(LevelDef& level, ObjectRef ref, int to) {
    if (ref.kind == ObjectKind::Region) return moveItem(level.regions, ref, to);
    if (ref.kind == ObjectKind::Checkpoint) return moveItem(level.checkpoints, ref, to);
    if (ref.kind == ObjectKind::Spawn) return moveItem(level.spawns, ref, to);
    if (ref.kind == ObjectKind::Scenery) return moveItem(level.scenery, ref, to);
    return ref;
}

int addSurface(LevelDef& level, const SurfaceDef& surface) {
    const int existing = level.findSurface(surface.name);
    if (existing >= 0) {
        level.surfaces[static_cast<std::size_t>(existing)] = surface;
        return existing;
    }
    const std::size_t builtins = builtinSurfaces().size();
    std::size_t at = builtins;
    while (at < level.surfaces.size() && level.surfaces[at].name < surface.name) ++at;
    level.surfaces.insert(level.surfaces.begin() + static_cast<std::ptrdiff_t>(at), surface);
    const int inserted = static_cast<int>(at);
    auto shift = [&](int& index) {
        if (index >= inserted) ++index;
    };
    for (LevelRegion& r : level.regions) shift(r.surface);
    shift(level.default_surface);
    return inserted;
}

bool removeSurface(LevelDef& level, int index) {
    const int builtins = static_cast<int>(builtinSurfaces().size());
    if (index < builtins || index >= static_cast<int>(level.surfaces.size()) || level.default_surface == index)
        return false;
    for (const LevelRegion& r : level.regions)
        if (r.surface == index) return false;
    const std::string name = level.surfaces[static_cast<std::size_t>(index)].name;
    level.surfaces.erase(level.surfaces.begin() + index);
    for (LevelRegion& r : level.regions)
        if (r.surface > index) --r.surface;
    if (level.default_surface > index) --level.default_surface;
    level.surface_notes.erase(std::remove_if(level.surface_notes.begin(), level.surface_notes.end(),
                                             [&](const LevelSurfaceNotes& n) { return n.surface == name; }),
                              level.surface_notes.end());
    return true;
}

LevelDef newLevel(const std::string& name, Vec2 size_m) {
    LevelDef level;
    level.name = name;
    level.surfaces = builtinSurfaces();
    level.default_surface = level.findSurface("asphalt");
    level.walls.push_back({{{0, 0}, {size_m.x, 0}, {size_m.x, size_m.y}, {0, size_m.y}}, true});
    level.spawns.push_back({{20, 0.5 * size_m.y}, 0.0});
    return level;
}

}  // namespace traction::editor

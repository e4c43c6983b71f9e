#include "traction/editor/level_transform.hpp"

#include <algorithm>
#include <cmath>

#include "traction/editor/level_edits.hpp"
#include "traction/editor/level_tracks.hpp"
#include "traction/physics/constants.hpp"

namespace traction::editor {

namespace {

// To the centimetre (m) and the tenth of a degree, as the fields show; no "-0".
double cm(double x) { return std::round(x * 100.0) / 100.0 + 0.0; }
Vec2 cm(Vec2 p) { return {cm(p.x), cm(p.y)}; }

// What moves as one: a plain object, or a track (all its parts).
struct Unit {
    std::vector<ObjectRef> refs;
    int track = 0;
};
std::vector<Unit> unitsOf(const LevelDef& level, const std::vector<ObjectRef>& objects) {
    std::vector<Unit> out;
    for (const ObjectRef& r : objects) {
        if (!exists(level, r)) continue;
        const int id = madeBy(level, r);
        if (id == 0) {
            out.push_back({{r}, 0});
            continue;
        }
        if (std::any_of(out.begin(), out.end(), [&](const Unit& u) { return u.track == id; })) continue;
        out.push_back({trackObjects(level, id), id});
    }
    return out;
}
Aabb unitBounds(const LevelDef& level, const Unit& u) {
    Aabb b;
    for (const ObjectRef& r : u.refs) b.add(objectBounds(level, r));
    return b;
}
Vec2 centreOf(const Aabb& b) { return (b.min + b.max) * 0.5; }

void mapShape(LevelShape& s, const PlaneMap& m) {
    if (s.kind == ShapeKind::Polygon) {
        for (Vec2& p : s.points) p = cm(m.apply(p));
        return;
    }
    s.center = cm(m.apply(s.center));
    if (s.kind == ShapeKind::Circle) s.radius = std::max(0.01, cm(s.radius * m.scale));
    if (s.kind == ShapeKind::Rect) {
        s.size = {std::max(0.01, cm(s.size.x * m.scale)), std::max(0.01, cm(s.size.y * m.scale))};
        // A rect is the same turned half round: its angle in (−90, 90].
        double a = m.heading(s.angle_deg);
        if (a > 90.0) a -= 180.0;
        if (a <= -90.0) a += 180.0;
        s.angle_deg = a + 0.0;
    }
}

}  // namespace

Vec2 PlaneMap::apply(Vec2 p) const {
    const Vec2 d = p - pivot;
    return pivot + x * d.x + y * d.y;
}

double PlaneMap::heading(double deg) const {
    const Vec2 u = directionFromDegrees(deg);
    const Vec2 v = x * u.x + y * u.y;
    double a = std::round(physics::radToDeg(std::atan2(v.y, v.x)) * 10.0) / 10.0;
    if (a <= -180.0) a += 360.0;
    return a + 0.0;
}

PlaneMap rotation(Vec2 pivot, double deg) {
    const Vec2 u = directionFromDegrees(deg);
    return {pivot, u, {-u.y, u.x}, 1.0};
}

PlaneMap scaling(Vec2 pivot, double factor) { return {pivot, {factor, 0}, {0, factor}, factor}; }

PlaneMap mirroring(Vec2 pivot, bool up_down) {
    return up_down ? PlaneMap{pivot, {1, 0}, {0, -1}, 1.0} : PlaneMap{pivot, {-1, 0}, {0, 1}, 1.0};
}

Aabb selectionBounds(const LevelDef& level, const std::vector<ObjectRef>& objects) {
    Aabb b;
    for (const Unit& u : unitsOf(level, objects)) b.add(unitBounds(level, u));
    return b;
}

Vec2 selectionPivot(const LevelDef& level, const std::vector<ObjectRef>& objects) {
    Vec2 sum;
    std::size_t n = 0;
    auto mean = [](const std::vector<Vec2>& pts) {
        Vec2 m;
        for (Vec2 p : pts) m = m + p;
        return pts.empty() ? m : m * (1.0 / static_cast<double>(pts.size()));
    };
    for (const Unit& u : unitsOf(level, objects)) {
        Vec2 c;
        const ObjectRef r = u.refs[0];
        const auto i = static_cast<std::size_t>(r.index);
        auto shapeCentre = [&](const LevelShape& s) { return s.kind == ShapeKind::Polygon ? mean(s.points) : s.center; };
        if (u.track) {
            std::vector<Vec2> pts;
            const auto track = findTrack(level, u.track);  // held: a member of a temporary would dangle
            for (const TrackControl& t : track->spec.controls) pts.push_back(t.point);
            c = mean(pts);
        } else if (r.kind == ObjectKind::Region) c = shapeCentre(level.regions[i].shape);
        else if (r.kind == ObjectKind::Obstacle) c = shapeCentre(level.obstacles[i].shape);
        else if (r.kind == ObjectKind::Wall) c = mean(level.walls[i].points);
        else if (r.kind == ObjectKind::Spawn) c = level.spawns[i].position;
        else if (r.kind == ObjectKind::Checkpoint) c = (level.checkpoints[i].a + level.checkpoints[i].b) * 0.5;
        else if (r.kind == ObjectKind::Scenery) c = level.scenery[i].position;
        else c = mean(level.driving_line.points);
        sum = sum + c;
        ++n;
    }
    return n ? sum * (1.0 / static_cast<double>(n)) : sum;
}

void transform(LevelDef& level, const std::vector<ObjectRef>& objects, const PlaneMap& m) {
    for (const Unit& u : unitsOf(level, objects)) {
        if (u.track) {
            auto t = findTrack(level, u.track);
            for (TrackControl& c : t->spec.controls) {
                c.point = cm(m.apply(c.point));
                c.width_m = std::max(0.01, cm(c.width_m * m.scale));
            }
            setTrack(level, *t);
            continue;
        }
        const ObjectRef r = u.refs[0];
        const auto i = static_cast<std::size_t>(r.index);
        switch (r.kind) {
            case ObjectKind::Region: {
                LevelRegion& g = level.regions[i];
                mapShape(g.shape, m);
                if (g.has_slope) g.slope.downhill_deg = m.heading(g.slope.downhill_deg);
                if (g.has_ramp) g.ramp.heading_deg = m.heading(g.ramp.heading_deg);
                break;
            }
            case ObjectKind::Obstacle: mapShape(level.obstacles[i].shape, m); break;
            case ObjectKind::Wall:
                for (Vec2& p : level.walls[i].points) p = cm(m.apply(p));
                break;
            case ObjectKind::Spawn:
                level.spawns[i].position = cm(m.apply(level.spawns[i].position));
                level.spawns[i].heading_deg = m.heading(level.spawns[i].heading_deg);
                break;
            case ObjectKind::Checkpoint:
                level.checkpoints[i].a = cm(m.apply(level.checkpoints[i].a));
                level.checkpoints[i].b = cm(m.apply(level.checkpoints[i].b));
                break;
            case ObjectKind::DrivingLine:
                for (Vec2& p : level.driving_line.points) p = cm(m.apply(p));
                level.driving_line.corner_radius = std::max(0.01, cm(level.driving_line.corner_radius * m.scale));
                break;
            case ObjectKind::Scenery: {
                LevelScenery& s = level.scenery[i];
                s.position = cm(m.apply(s.position));
                // A mirror turns the piece's own axes' handedness: half a
                // turn more keeps a stand facing the way its mirror image does.
                const bool mirrored = m.x.x * m.y.y - m.x.y * m.y.x < 0.0;
                double a = m.heading(s.rotation_deg) + (mirrored ? 180.0 : 0.0);
                if (a > 180.0) a -= 360.0;
                s.rotation_deg = a + 0.0;
                s.scale = std::clamp(std::round(s.scale * m.scale * 1000.0) / 1000.0, 0.001, 100.0);
                break;
            }
        }
    }
}

void align(LevelDef& level, const std::vector<ObjectRef>& objects, AlignTo to) {
    const std::vector<Unit> units = unitsOf(level, objects);
    const Aabb all = selectionBounds(level, objects);
    for (const Unit& u : units) {
        const Aabb b = unitBounds(level, u);
        Vec2 d;
        switch (to) {
            case AlignTo::Left: d.x = all.min.x - b.min.x; break;
            case AlignTo::Right: d.x = all.max.x - b.max.x; break;
            case AlignTo::CentreX: d.x = centreOf(all).x - centreOf(b).x; break;
            case AlignTo::Bottom: d.y = all.min.y - b.min.y; break;
            case AlignTo::Top: d.y = all.max.y - b.max.y; break;
            case AlignTo::CentreY: d.y = centreOf(all).y - centreOf(b).y; break;
        }
        d = cm(d);
        if (d.x != 0.0 || d.y != 0.0) translate(level, {u.refs[0]}, d);
    }
}

void distribute(LevelDef& level, const std::vector<ObjectRef>& objects, bool up) {
    std::vector<Unit> units = unitsOf(level, objects);
    if (units.size() < 3) return;
    auto along = [&](const Unit& u) {
        const Vec2 c = centreOf(unitBounds(level, u));
        return up ? c.y : c.x;
    };
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t k = 0; k < units.size(); ++k) order.push_back({along(units[k]), k});
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    const double first = order.front().first, last = order.back().first;
    const double gap = (last - first) / static_cast<double>(units.size() - 1);
    for (std::size_t k = 1; k + 1 < order.size(); ++k) {
        const double want = first + gap * static_cast<double>(k);
        const double d = cm(want - order[k].first);
        if (d != 0.0) translate(level, {units[order[k].second].refs[0]}, up ? Vec2{0, d} : Vec2{d, 0});
    }
}

}  // namespace traction::editor

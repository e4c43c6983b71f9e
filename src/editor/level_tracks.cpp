#include "traction/editor/level_tracks.hpp"

#include <algorithm>
#include <cmath>

#include "editor_note.hpp"
#include "traction/level_geometry.hpp"
#include "traction/limits.hpp"

namespace traction::editor {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxControls = 1000;  // control points a track keeps (a circuit needs tens)
constexpr double kMinWidth = 1.0, kMaxWidth = 200.0;  // m

double finite(const json& j, double fallback) {
    return j.is_number() && std::isfinite(j.get<double>()) ? j.get<double>() : fallback;
}

std::optional<LevelTrack> trackFromJson(const json& j) {
    if (!j.is_object() || !j.contains("id") || !j["id"].is_number_integer() || !j.contains("points") ||
        !j["points"].is_array())
        return std::nullopt;
    LevelTrack t;
    const long long id = j["id"].get<long long>();
    if (id <= 0 || id > 1000000) return std::nullopt;
    t.id = static_cast<int>(id);
    for (const json& p : j["points"]) {
        if (t.spec.controls.size() >= kMaxControls) break;
        if (!p.is_array() || p.size() != 3) return std::nullopt;
        TrackControl c{{finite(p[0], NAN), finite(p[1], NAN)}, finite(p[2], NAN)};
        if (!std::isfinite(c.point.x) || !std::isfinite(c.point.y) || std::fabs(c.point.x) > limits::kWorldExtent ||
            std::fabs(c.point.y) > limits::kWorldExtent || !(c.width_m >= kMinWidth && c.width_m <= kMaxWidth))
            return std::nullopt;
        t.spec.controls.push_back(c);
    }
    if (j.contains("margin")) t.spec.margin_m = std::clamp(finite(j["margin"], 2.0), 0.0, 100.0);
    if (j.contains("checkpoints") && j["checkpoints"].is_number_integer())
        t.spec.checkpoints = static_cast<int>(std::clamp<long long>(j["checkpoints"].get<long long>(), 2, 100));
    if (j.contains("spawns") && j["spawns"].is_number_integer())
        t.spec.spawns = static_cast<int>(std::clamp<long long>(j["spawns"].get<long long>(), 1, 32));
    if (j.contains("surface") && j["surface"].is_string()) t.surface = j["surface"].get<std::string>();
    if (j.contains("lap") && j["lap"].is_boolean()) t.lap = j["lap"].get<bool>();
    return t;
}

json trackToJson(const LevelTrack& t) {
    json pts = json::array();
    for (const TrackControl& c : t.spec.controls) pts.push_back({c.point.x, c.point.y, c.width_m});
    return {{"id", t.id},         {"points", pts},         {"margin", t.spec.margin_m}, {"checkpoints", t.spec.checkpoints},
            {"spawns", t.spec.spawns}, {"surface", t.surface}, {"lap", t.lap}};
}

void storeTracks(LevelDef& level, const std::vector<LevelTrack>& tracks) {
    json note = editorNote(level.notes);
    if (tracks.empty()) note.erase("tracks");
    else {
        json list = json::array();
        for (const LevelTrack& t : tracks) list.push_back(trackToJson(t));
        note["tracks"] = list;
    }
    setEditorNote(level.notes, note);
}

int tagOf(const LevelNotes& notes) {
    const json note = editorNote(notes);
    if (!note.contains("track") || !note["track"].is_number_integer()) return 0;
    const long long id = note["track"].get<long long>();
    return id > 0 && id <= 1000000 ? static_cast<int>(id) : 0;
}

void tag(LevelNotes& notes, int id) {
    json note = editorNote(notes);
    if (id > 0) note["track"] = id;
    else note.erase("track");
    setEditorNote(notes, note);
}

const LevelNotes* notesOf(const LevelDef& level, ObjectRef ref) {
    if (!exists(level, ref)) return nullptr;
    const auto i = static_cast<std::size_t>(ref.index);
    switch (ref.kind) {
        case ObjectKind::Region: return &level.regions[i].notes;
        case ObjectKind::Wall: return &level.walls[i].notes;
        case ObjectKind::Obstacle: return &level.obstacles[i].notes;
        case ObjectKind::Spawn: return &level.spawns[i].notes;
        case ObjectKind::Checkpoint: return &level.checkpoints[i].notes;
        case ObjectKind::DrivingLine: return &level.driving_line.notes;
        case ObjectKind::Scenery: return &level.scenery[i].notes;
    }
    return nullptr;
}

// Takes out of `items` those the track made; returns where the first of them
// was (or the end), so the new ones go back in their place.
template <typename T>
std::size_t takeOut(std::vector<T>& items, int id) {
    std::size_t first = items.size();
    std::vector<T> kept;
    for (std::size_t k = 0; k < items.size(); ++k) {
        if (tagOf(items[k].notes) == id) first = std::min(first, kept.size());
        else kept.push_back(std::move(items[k]));
    }
    items = std::move(kept);
    return std::min(first, items.size());
}

// The items, each tagged as made by track `id`.
template <typename T>
std::vector<T> tagged(std::vector<T> items, int id) {
    for (T& item : items) tag(item.notes, id);
    return items;
}

template <typename T>
void putIn(std::vector<T>& items, std::size_t at, std::vector<T> made) {
    items.insert(items.begin() + static_cast<std::ptrdiff_t>(at), std::make_move_iterator(made.begin()),
                 std::make_move_iterator(made.end()));
}

// Replaces what track `t` made with `g` (already checked to be whole).
void place(LevelDef& level, const LevelTrack& t, const TrackGeometry& g) {
    int surface = level.findSurface(t.surface);
    if (surface < 0) surface = level.default_surface;

    TrackPieces pieces = trackPieces(g, surface);
    putIn(level.regions, takeOut(level.regions, t.id), tagged(std::move(pieces.regions), t.id));
    putIn(level.walls, takeOut(level.walls, t.id), tagged(std::move(pieces.walls), t.id));

    const std::size_t cp_at = takeOut(level.checkpoints, t.id);
    const std::size_t sp_at = takeOut(level.spawns, t.id);
    // The driving line is the track's when it made it or there is none (one
    // drawn by hand since is the designer's).
    const bool line_ours = tagOf(level.driving_line.notes) == t.id || level.driving_line.points.empty();
    const LevelNotes line_notes = tagOf(level.driving_line.notes) == t.id ? level.driving_line.notes : LevelNotes{};
    if (tagOf(level.driving_line.notes) == t.id) level.driving_line = LevelDrivingLine{};
    if (!t.lap) return;
    putIn(level.checkpoints, cp_at, tagged(std::move(pieces.checkpoints), t.id));
    putIn(level.spawns, sp_at, tagged(std::move(pieces.spawns), t.id));
    if (!line_ours) return;
    level.driving_line = std::move(pieces.driving_line);
    level.driving_line.notes = line_notes;
    tag(level.driving_line.notes, t.id);
}

double round1(double v) { return std::round(v * 10.0) / 10.0 + 0.0; }

}  // namespace

std::vector<LevelTrack> levelTracks(const LevelDef& level) {
    std::vector<LevelTrack> out;
    const json note = editorNote(level.notes);
    if (!note.contains("tracks") || !note["tracks"].is_array()) return out;
    for (const json& j : note["tracks"])
        if (auto t = trackFromJson(j))
            if (std::none_of(out.begin(), out.end(), [&](const LevelTrack& o) { return o.id == t->id; })) out.push_back(*t);
    return out;
}

std::optional<LevelTrack> findTrack(const LevelDef& level, int id) {
    if (id <= 0) return std::nullopt;
    for (const LevelTrack& t : levelTracks(level))
        if (t.id == id) return t;
    return std::nullopt;
}

int madeBy(const LevelDef& level, ObjectRef ref) {
    const LevelNotes* notes = notesOf(level, ref);
    if (!notes) return 0;
    const int id = tagOf(*notes);
    return id > 0 && findTrack(level, id) ? id : 0;
}

std::vector<ObjectRef> trackObjects(const LevelDef& level, int id) {
    std::vector<ObjectRef> out;
    if (id <= 0) return out;
    for (ObjectKind k : {ObjectKind::Region, ObjectKind::Wall, ObjectKind::Obstacle, ObjectKind::Spawn,
                         ObjectKind::Checkpoint, ObjectKind::DrivingLine})
        for (int i = 0; i < countOf(level, k); ++i)
            if (tagOf(*notesOf(level, {k, i})) == id) out.push_back({k, i});
    return out;
}

int addTrack(LevelDef& level, LevelTrack track, std::string& report) {
    const TrackGeometry g = buildTrack(track.spec);
    if (!g.problem.empty()) {
        report = g.problem;
        return 0;
    }
    std::vector<LevelTrack> tracks = levelTracks(level);
    int id = 1;
    for (const LevelTrack& t : tracks) id = std::max(id, t.id + 1);
    track.id = id;
    track.lap = true;
    // The lap is the newest track's: the others keep their surface and walls.
    for (LevelTrack& t : tracks) t.lap = false;
    tracks.push_back(track);
    storeTracks(level, tracks);

    // Loop walls round the whole track would make its ground a block inside
    // a block (closed walls nest: docs/level-format.md, "Walls").
    int removed = 0;
    for (std::size_t k = level.walls.size(); k-- > 0;) {
        const LevelWall& w = level.walls[k];
        if (!w.loop || w.points.size() < 3) continue;
        const bool encloses = std::all_of(g.left_wall.begin(), g.left_wall.end(), [&](Vec2 p) { return pointInPolygon(w.points, p); }) &&
                              std::all_of(g.right_wall.begin(), g.right_wall.end(), [&](Vec2 p) { return pointInPolygon(w.points, p); });
        if (encloses) {
            level.walls.erase(level.walls.begin() + static_cast<std::ptrdiff_t>(k));
            ++removed;
        }
    }
    const std::size_t old_spawns = level.spawns.size(), old_checkpoints = level.checkpoints.size();
    const bool old_line = !level.driving_line.points.empty();
    level.spawns.clear();
    level.checkpoints.clear();
    level.driving_line = LevelDrivingLine{};
    place(level, track, g);

    char buf[200];
    std::snprintf(buf, sizeof buf, "track %d: %.0f m, 2 surface regions, 2 walls, %zu checkpoints, %zu spawns, a driving line",
                  id, g.length_m, g.checkpoints.size(), g.spawns.size());
    report = buf;
    if (old_spawns || old_checkpoints || old_line)
        report += " (in place of " + std::to_string(old_spawns) + " spawn(s), " + std::to_string(old_checkpoints) +
                  " checkpoint(s)" + (old_line ? " and the driving line" : "") + ")";
    if (removed) report += "; " + std::to_string(removed) + " loop wall(s) round it removed";
    return id;
}

bool setTrack(LevelDef& level, const LevelTrack& track, std::string* why) {
    std::vector<LevelTrack> tracks = levelTracks(level);
    auto it = std::find_if(tracks.begin(), tracks.end(), [&](const LevelTrack& t) { return t.id == track.id; });
    if (it == tracks.end()) {
        if (why) *why = "no track " + std::to_string(track.id);
        return false;
    }
    *it = track;
    storeTracks(level, tracks);
    const TrackGeometry g = buildTrack(track.spec);
    if (!g.problem.empty()) {
        if (why) *why = g.problem;
        return false;
    }
    place(level, track, g);
    return true;
}

void detachTrack(LevelDef& level, int id) {
    for (const ObjectRef& ref : trackObjects(level, id)) {
        const auto i = static_cast<std::size_t>(ref.index);
        switch (ref.kind) {
            case ObjectKind::Region: tag(level.regions[i].notes, 0); break;
            case ObjectKind::Wall: tag(level.walls[i].notes, 0); break;
            case ObjectKind::Obstacle: tag(level.obstacles[i].notes, 0); break;
            case ObjectKind::Spawn: tag(level.spawns[i].notes, 0); break;
            case ObjectKind::Checkpoint: tag(level.checkpoints[i].notes, 0); break;
            case ObjectKind::DrivingLine: tag(level.driving_line.notes, 0); break;
            case ObjectKind::Scenery: tag(level.scenery[i].notes, 0); break;
        }
    }
    std::vector<LevelTrack> tracks = levelTracks(level);
    tracks.erase(std::remove_if(tracks.begin(), tracks.end(), [&](const LevelTrack& t) { return t.id == id; }), tracks.end());
    storeTracks(level, tracks);
}

void deleteTrack(LevelDef& level, int id) {
    takeOut(level.regions, id);
    takeOut(level.walls, id);
    takeOut(level.obstacles, id);
    takeOut(level.spawns, id);
    takeOut(level.checkpoints, id);
    if (tagOf(level.driving_line.notes) == id) level.driving_line = LevelDrivingLine{};
    detachTrack(level, id);
}

std::vector<Handle> trackHandles(const LevelDef& level, ObjectRef on, int id) {
    std::vector<Handle> out;
    const auto t = findTrack(level, id);
    if (!t) return out;
    const std::vector<TrackControl>& c = t->spec.controls;
    const int n = static_cast<int>(c.size());
    for (int k = 0; k < n; ++k) {
        const Vec2 p = c[static_cast<std::size_t>(k)].point;
        out.push_back({on, HandleKind::TrackPoint, k, p});
        // The tangent there, from the spline either side.
        Vec2 d = splinePoint(c, k, 0.02) - splinePoint(c, k - 1, 0.98);
        if (d.length() == 0.0) d = {1.0, 0.0};
        d = d * (1.0 / d.length());
        out.push_back({on, HandleKind::TrackWidth, k, p + Vec2{-d.y, d.x} * (0.5 * c[static_cast<std::size_t>(k)].width_m)});
        out.push_back({on, HandleKind::TrackInsert, k, splinePoint(c, k, 0.5)});
    }
    return out;
}

void dragTrackHandle(LevelDef& level, const Handle& h, Vec2 to) {
    auto t = findTrack(level, madeBy(level, h.object));
    if (!t || h.index < 0 || h.index >= static_cast<int>(t->spec.controls.size())) return;
    TrackControl& c = t->spec.controls[static_cast<std::size_t>(h.index)];
    if (h.kind == HandleKind::TrackPoint) c.point = to;
    else if (h.kind == HandleKind::TrackWidth) c.width_m = std::clamp(round1(2.0 * (to - c.point).length()), kMinWidth, kMaxWidth);
    else return;
    setTrack(level, *t);
}

int insertTrackPoint(LevelDef& level, int id, int segment, Vec2 p) {
    auto t = findTrack(level, id);
    if (!t) return -1;
    std::vector<TrackControl>& c = t->spec.controls;
    const int n = static_cast<int>(c.size());
    if (segment < 0 || segment >= n || c.size() >= kMaxControls) return -1;
    const double w = round1(0.5 * (c[static_cast<std::size_t>(segment)].width_m + c[static_cast<std::size_t>((segment + 1) % n)].width_m));
    c.insert(c.begin() + segment + 1, TrackControl{p, w});
    setTrack(level, *t);
    return segment + 1;
}

bool deleteTrackPoint(LevelDef& level, int id, int point) {
    auto t = findTrack(level, id);
    if (!t || t->spec.controls.size() <= 3 || point < 0 || point >= static_cast<int>(t->spec.controls.size())) return false;
    t->spec.controls.erase(t->spec.controls.begin() + point);
    setTrack(level, *t);
    return true;
}

int regionToWall(LevelDef& level, int region) {
    if (region < 0 || region >= static_cast<int>(level.regions.size())) return -1;
    const LevelShape& s = level.regions[static_cast<std::size_t>(region)].shape;
    LevelWall w;
    w.loop = true;
    if (s.kind == ShapeKind::Circle) {
        constexpr int kSides = 32;
        for (int k = 0; k < kSides; ++k) {
            const Vec2 p = s.center + directionFromDegrees(360.0 * k / kSides) * s.radius;
            w.points.push_back({std::round(p.x * 100.0) / 100.0 + 0.0, std::round(p.y * 100.0) / 100.0 + 0.0});
        }
    } else {
        for (Vec2 p : shapeOutline(s)) w.points.push_back({std::round(p.x * 100.0) / 100.0 + 0.0, std::round(p.y * 100.0) / 100.0 + 0.0});
    }
    level.walls.push_back(std::move(w));
    return static_cast<int>(level.walls.size()) - 1;
}

int wallToRegion(LevelDef& level, int wall, int surface) {
    if (wall < 0 || wall >= static_cast<int>(level.walls.size()) || level.walls[static_cast<std::size_t>(wall)].points.size() < 3)
        return -1;
    LevelRegion r;
    r.surface = surface >= 0 && surface < static_cast<int>(level.surfaces.size()) ? surface : level.default_surface;
    r.shape.kind = ShapeKind::Polygon;
    r.shape.points = level.walls[static_cast<std::size_t>(wall)].points;
    level.regions.push_back(std::move(r));
    return static_cast<int>(level.regions.size()) - 1;
}

}  // namespace traction::editor

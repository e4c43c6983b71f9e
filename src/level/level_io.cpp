// Parsing a level file into a LevelDef: types, structure and names here;
// every value and geometry check is validateLevel's (level_validate.cpp), so
// levels built in code get the same checks and the same messages.
#include "traction/level_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <initializer_list>

#include "json/json_reader.hpp"
#include "traction/data_paths.hpp"

namespace traction {

using jsonio::JsonObject;
using nlohmann::json;

namespace {

constexpr const char* kLevelFormat = "traction-level";

Vec2 readXY(JsonObject& o, const std::string& key) {
    const jsonio::XY xy = jsonio::checkedXY(o.raw(key), o.file(), o.pointerOf(key));
    return {xy.x, xy.y};
}

std::vector<Vec2> readPoints(JsonObject& o, const std::string& key) {
    const json& a = o.array(key);
    const std::string at = o.pointerOf(key);
    std::vector<Vec2> points;
    points.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const jsonio::XY xy = jsonio::checkedXY(a[i], o.file(), at + "/" + std::to_string(i));
        points.push_back({xy.x, xy.y});
    }
    return points;
}

std::string unknownSurface(const std::string& name) {
    return "unknown surface " + jsonio::quote(name) + " (not built in and not under \"surfaces\")";
}

// The `_` keys of a JSON object (comments for people), in the file's key
// order; each nested object in `nested` contributes its own as
// `_<nested>.<key>` (a note in "circle" is kept with the region).
LevelNotes readNotes(const json& obj, std::initializer_list<const char*> nested = {}) {
    LevelNotes notes;
    if (!obj.is_object()) return notes;
    for (auto it = obj.begin(); it != obj.end(); ++it)
        if (it.key().rfind('_', 0) == 0) notes.push_back({it.key(), it.value().dump()});
    for (const char* key : nested) {
        auto sub = obj.find(key);
        if (sub == obj.end() || !sub->is_object()) continue;
        for (auto it = sub->begin(); it != sub->end(); ++it)
            if (it.key().rfind('_', 0) == 0)
                notes.push_back({std::string("_") + key + "." + it.key(), it.value().dump()});
    }
    // By key, as the file's own keys come, so a hoisted note reads back in place.
    std::sort(notes.begin(), notes.end(), [](const LevelNote& a, const LevelNote& b) { return a.key < b.key; });
    return notes;
}

bool isSurfaceName(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

// ---- surfaces -------------------------------------------------------------

SurfaceDef readSurface(JsonObject e, const std::string& name) {
    SurfaceDef s;
    std::string base;
    e.string("base", base);
    const SurfaceDef* builtin = findBuiltinSurface(name);
    if (!base.empty()) {
        const SurfaceDef* b = findBuiltinSurface(base);
        if (!b) e.fail("base", "unknown built-in surface " + jsonio::quote(base));
        s = *b;
    } else if (builtin) {
        s = *builtin;  // an override: only the keys given change
    } else {
        s = SurfaceDef{};
        s.adhesion = e.requireNumber("adhesion");  // a new surface must say how it grips
    }
    s.name = name;
    // A new peak without a sliding value: the sliding value follows it.
    if (e.has("adhesion") && !e.has("sliding_adhesion")) s.sliding_adhesion = 0.0;
    e.number("adhesion", s.adhesion);
    e.number("sliding_adhesion", s.sliding_adhesion);
    e.number("rolling_resistance", s.rolling_resistance);
    e.number("sink_drag_per_mps", s.sink_drag_per_mps);
    if (e.has("color")) {
        const json& c = e.raw("color");
        const std::string at = e.pointerOf("color");
        if (!c.is_array() || c.size() != 3)
            throw LoadError(e.file(), at, std::string("expected a colour [r, g, b], got ") +
                                              (c.is_array() ? "an array of " + std::to_string(c.size())
                                                            : std::string(jsonio::typeName(c))));
        std::uint8_t rgb[3];
        for (std::size_t k = 0; k < 3; ++k) {
            const std::string p = at + "/" + std::to_string(k);
            rgb[k] = static_cast<std::uint8_t>(jsonio::checkedInteger(c[k], 0, 255, e.file(), p, "an integer 0..255"));
        }
        s.color = {rgb[0], rgb[1], rgb[2]};
    }
    e.finish();
    return s;
}

void readSurfaces(JsonObject& o, LevelDef& level) {
    JsonObject table = o.object("surfaces");
    const json& raw = o.raw("surfaces");
    std::vector<SurfaceDef> added;
    if (LevelNotes n = readNotes(raw); !n.empty()) level.surface_notes.push_back({"", std::move(n)});
    for (auto it = raw.begin(); it != raw.end(); ++it) {
        const std::string& name = it.key();
        if (name.rfind('_', 0) == 0) continue;  // a comment
        if (!isSurfaceName(name))
            table.fail(name, "a surface name uses letters, digits and _, got " + jsonio::quote(name));
        SurfaceDef s = readSurface(JsonObject(table.raw(name), o.file(), table.pointerOf(name)), name);
        if (LevelNotes n = readNotes(it.value()); !n.empty()) level.surface_notes.push_back({name, std::move(n)});
        const int at = level.findSurface(name);
        if (at >= 0) level.surfaces[static_cast<std::size_t>(at)] = s;
        else added.push_back(s);
    }
    // nlohmann::json keeps object keys sorted, so additions come by name.
    level.surfaces.insert(level.surfaces.end(), added.begin(), added.end());
}

int surfaceIndex(JsonObject& o, const std::string& key, const std::string& name,
                 const LevelDef& level) {
    const int i = level.findSurface(name);
    if (i < 0) o.fail(key, unknownSurface(name));
    return i;
}

// ---- shapes ---------------------------------------------------------------

LevelShape readShape(JsonObject& o, bool allow_polygon) {
    static const char* const kinds[] = {"polygon", "circle", "rect"};
    const char* found = nullptr;
    for (const char* k : kinds) {
        if (!o.has(k)) continue;
        if (!allow_polygon && std::string(k) == "polygon")
            o.fail(k, "an obstacle is a \"circle\" or a \"rect\", not a polygon");
        if (found)
            o.fail(k, std::string("has both \"") + found + "\" and \"" + k + "\"; give one shape");
        found = k;
    }
    if (!found) {
        o.finish();  // a misspelt shape key is the likelier mistake: report it first
        o.failHere(allow_polygon ? "needs a shape: \"polygon\", \"circle\" or \"rect\""
                                 : "needs a shape: \"circle\" or \"rect\"");
    }
    LevelShape s;
    const std::string kind = found;
    if (kind == "polygon") {
        s.kind = ShapeKind::Polygon;
        s.points = readPoints(o, "polygon");
    } else if (kind == "circle") {
        s.kind = ShapeKind::Circle;
        JsonObject c = o.object("circle");
        s.center = readXY(c, "center");
        s.radius = c.requireNumber("radius");
        c.finish();
    } else {
        s.kind = ShapeKind::Rect;
        JsonObject r = o.object("rect");
        s.center = readXY(r, "center");
        s.size = readXY(r, "size");
        r.number("angle_deg", s.angle_deg);
        r.finish();
    }
    return s;
}

// A wall's or an obstacle's optional collision filter: "category" (its
// bits, 1..65535) and "mask" (the categories it touches, 0..65535).
void readFilter(JsonObject& o, std::uint16_t& category, std::uint16_t& mask) {
    int c = category, m = mask;
    o.integer("category", c, 1, 0xFFFF);
    o.integer("mask", m, 0, 0xFFFF);
    category = static_cast<std::uint16_t>(c);
    mask = static_cast<std::uint16_t>(m);
}

// ---- sections -------------------------------------------------------------

// read_one(element, its notes) for each element of the array `key`.
template <typename ReadOne>
void readArray(JsonObject& o, const std::string& key, ReadOne read_one) {
    const json& a = o.array(key);
    const std::string at = o.pointerOf(key);
    for (std::size_t i = 0; i < a.size(); ++i) {
        JsonObject e(a[i], o.file(), at + "/" + std::to_string(i));
        read_one(e, readNotes(a[i], {"circle", "rect", "slope", "ramp"}));
        e.finish();
    }
}

LevelDef readLevelDocument(const json& doc, const std::string& file) {
    JsonObject o(doc, file, "");
    jsonio::requireFormat(o, kLevelFormat, kLevelFormatVersion);
    LevelDef level;
    level.notes = readNotes(doc);
    o.string("name", level.name);
    level.surfaces = builtinSurfaces();
    if (o.has("surfaces")) readSurfaces(o, level);
    std::string default_name = "asphalt";
    o.string("default_surface", default_name);
    level.default_surface = surfaceIndex(o, "default_surface", default_name, level);

    if (o.has("regions"))
        readArray(o, "regions", [&](JsonObject& r, LevelNotes notes) {
            LevelRegion region;
            region.notes = std::move(notes);
            r.string("name", region.name);
            region.surface = surfaceIndex(r, "surface", r.requireString("surface"), level);
            if (r.has("slope")) {
                JsonObject s = r.object("slope");
                region.has_slope = true;
                region.slope.grade_deg = s.requireNumber("grade_deg");
                region.slope.downhill_deg = s.requireNumber("downhill_deg");
                s.finish();
            }
            if (r.has("ramp")) {
                JsonObject s = r.object("ramp");
                region.has_ramp = true;
                region.ramp.angle_deg = s.requireNumber("angle_deg");
                s.number("heading_deg", region.ramp.heading_deg);
                s.finish();
            }
            region.shape = readShape(r, true);
            level.regions.push_back(std::move(region));
        });

    if (o.has("walls"))
        readArray(o, "walls", [&](JsonObject& w, LevelNotes notes) {
            LevelWall wall;
            wall.notes = std::move(notes);
            wall.points = readPoints(w, "points");
            w.boolean("loop", wall.loop);
            readFilter(w, wall.filter.category, wall.filter.mask);
            w.number("friction", wall.friction);
            w.number("restitution", wall.restitution);
            w.number("height", wall.height_m);
            level.walls.push_back(std::move(wall));
        });

    if (o.has("obstacles"))
        readArray(o, "obstacles", [&](JsonObject& b, LevelNotes notes) {
            LevelObstacle ob;
            ob.notes = std::move(notes);
            b.number("mass", ob.mass_kg);
            b.number("friction", ob.friction);
            b.number("ground_friction", ob.ground_friction);
            b.number("restitution", ob.restitution);
            readFilter(b, ob.category, ob.mask);
            b.number("height", ob.height_m);
            ob.shape = readShape(b, false);
            level.obstacles.push_back(std::move(ob));
        });

    readArray(o, "spawns", [&](JsonObject& s, LevelNotes notes) {
        LevelSpawn spawn;
        spawn.notes = std::move(notes);
        spawn.position = readXY(s, "position");
        s.number("heading_deg", spawn.heading_deg);
        level.spawns.push_back(spawn);
    });

    if (o.has("checkpoints"))
        readArray(o, "checkpoints", [&](JsonObject& c, LevelNotes notes) {
            LevelCheckpoint cp;
            cp.notes = std::move(notes);
            cp.a = readXY(c, "a");
            cp.b = readXY(c, "b");
            level.checkpoints.push_back(cp);
        });

    if (o.has("triggers"))
        readArray(o, "triggers", [&](JsonObject& t, LevelNotes notes) {
            LevelTrigger trigger;
            trigger.notes = std::move(notes);
            trigger.name = t.requireString("name");
            trigger.shape = readShape(t, true);
            level.triggers.push_back(std::move(trigger));
        });

    if (o.has("driving_line")) {
        JsonObject d = o.object("driving_line");
        level.driving_line.notes = readNotes(o.raw("driving_line"));
        level.driving_line.points = readPoints(d, "points");
        level.driving_line.corner_radius = d.requireNumber("corner_radius");
        d.finish();
    }

    if (o.has("scenery"))
        readArray(o, "scenery", [&](JsonObject& e, LevelNotes notes) {
            LevelScenery piece;
            piece.notes = std::move(notes);
            const std::string kind = e.requireString("kind");
            const std::optional<SceneryKind> k = findSceneryKind(kind);
            if (!k) {
                std::string names;
                for (const SceneryKindDef& d : sceneryKinds()) names += std::string(names.empty() ? "" : ", ") + d.name;
                e.fail("kind", "unknown scenery kind " + jsonio::quote(kind) + " (one of " + names + ")");
            }
            piece.kind = *k;
            piece.position = readXY(e, "position");
            e.number("rotation_deg", piece.rotation_deg);
            e.number("scale", piece.scale);
            level.scenery.push_back(std::move(piece));
        });

    if (o.has("target_times")) {
        JsonObject t = o.object("target_times");
        LevelTargetTimes targets;
        targets.notes = readNotes(o.raw("target_times"));
        targets.gold_s = t.requireNumber("gold_s");
        targets.silver_s = t.requireNumber("silver_s");
        targets.bronze_s = t.requireNumber("bronze_s");
        t.number("predicted_lap_s", targets.predicted_lap_s);
        t.string("vehicle", targets.vehicle);
        t.finish();
        level.target_times = std::move(targets);
    }
    o.finish();
    return level;
}

}  // namespace

LevelDef parseLevelText(const std::string& text, const std::string& file_label) {
    return jsonio::guarded(file_label, [&] { return readLevelDocument(jsonio::parse(text, file_label), file_label); });
}

LevelDef parseLevelFile(const std::string& path) { return parseLevelText(jsonio::readFile(path), path); }

LevelDef loadLevelText(const std::string& text, const std::string& file_label) {
    LevelDef level = parseLevelText(text, file_label);
    validateLevel(level, file_label);
    return level;
}

LevelDef loadLevelFile(const std::string& path) {
    return loadLevelText(jsonio::readFile(path), path);
}

std::vector<std::string> bundledLevelNames() { return bundledNames(""); }

LevelDef loadLevel(const std::string& name_or_path) {
    const std::string bundled = bundledNameFor(name_or_path, "");
    return loadLevelFile(bundled.empty() ? name_or_path : bundledPath(bundled + ".json", "level"));
}

}  // namespace traction

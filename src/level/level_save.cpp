// saveLevelText: a LevelDef as the file the loader reads back to an equal
// LevelDef. The layout is fixed (key order, one element a line, long point
// lists eight points a line, shortest exact numbers) so that a level saved
// twice is the same bytes and a change to one region is a one-line diff.
#include <cmath>
#include <stdexcept>

#include "json/json_reader.hpp"
#include "traction/level_io.hpp"

namespace traction {

namespace {

const LevelShape kDefaultShape{};
constexpr std::size_t kPointsPerLine = 8;
const LevelObstacle kDefaultObstacle{};
const LevelWall kDefaultWall{};
const LevelRamp kDefaultRamp{};

// One JSON object written key by key on one line; `at` is its JSON pointer,
// for the error a non-finite value gets.
class Line {
public:
    explicit Line(std::string at) : at_(std::move(at)) {}

    Line& notes(const LevelNotes& notes) {
        for (const LevelNote& n : notes) raw(n.key, n.json);
        return *this;
    }
    Line& raw(const std::string& key, const std::string& json_text) {
        out_ += out_.empty() ? "{" : ", ";
        out_ += nlohmann::json(key).dump() + ": " + json_text;
        return *this;
    }
    Line& string(const std::string& key, const std::string& v) { return raw(key, nlohmann::json(v).dump()); }
    Line& number(const std::string& key, double v) { return raw(key, num(v, at_ + "/" + key)); }
    Line& integer(const std::string& key, long long v) { return raw(key, std::to_string(v)); }
    Line& boolean(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
    Line& point(const std::string& key, Vec2 p) { return raw(key, xy(p, at_ + "/" + key)); }
    // A long list runs kPointsPerLine to a line, so moving one corner of a
    // big polygon changes one line of the file.
    Line& points(const std::string& key, const std::vector<Vec2>& pts) {
        const bool wrap = pts.size() > kPointsPerLine;
        std::string s = wrap ? "[\n      " : "[";
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (i > 0) s += wrap && i % kPointsPerLine == 0 ? ",\n      " : ", ";
            s += xy(pts[i], at_ + "/" + key + "/" + std::to_string(i));
        }
        return raw(key, s + (wrap ? "\n    ]" : "]"));
    }
    Line& object(const std::string& key, const Line& inner) { return raw(key, inner.text()); }
    std::string text() const { return out_.empty() ? "{}" : out_ + "}"; }
    const std::string& at() const { return at_; }

    static std::string num(double v, const std::string& at) {
        if (!std::isfinite(v))
            throw std::invalid_argument(at + ": " + jsonio::formatNumber(v) + " cannot be written to JSON");
        return jsonio::formatNumber(v);
    }
    static std::string xy(Vec2 p, const std::string& at) {
        return "[" + num(p.x, at + "/0") + ", " + num(p.y, at + "/1") + "]";
    }

private:
    std::string at_;
    std::string out_;
};

// Writes "key": [ one line per element ] into `doc`.
template <typename T, typename Write>
void section(std::string& doc, const std::string& key, const std::vector<T>& items, Write write) {
    if (items.empty()) return;
    doc += ",\n  \"" + key + "\": [\n";
    for (std::size_t i = 0; i < items.size(); ++i) {
        Line l("/" + key + "/" + std::to_string(i));
        write(l, items[i]);
        doc += "    " + l.text() + (i + 1 < items.size() ? ",\n" : "\n");
    }
    doc += "  ]";
}

void shape(Line& l, const LevelShape& s) {
    switch (s.kind) {
        case ShapeKind::Polygon: l.points("polygon", s.points); break;
        case ShapeKind::Circle: {
            Line c(l.at() + "/circle");
            l.object("circle", c.point("center", s.center).number("radius", s.radius));
            break;
        }
        case ShapeKind::Rect: {
            Line r(l.at() + "/rect");
            r.point("center", s.center).point("size", s.size);
            if (s.angle_deg != kDefaultShape.angle_deg) r.number("angle_deg", s.angle_deg);
            l.object("rect", r);
            break;
        }
    }
}

const LevelNotes* surfaceNotes(const LevelDef& level, const std::string& name) {
    for (const LevelSurfaceNotes& n : level.surface_notes)
        if (n.surface == name) return &n.notes;
    return nullptr;
}

std::string color(Rgb c) {
    return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}

// The "surfaces" table: overrides with the keys that differ from the
// built-in, added surfaces in full. Empty when the level changes nothing.
std::string surfaces(const LevelDef& level) {
    const auto& builtins = builtinSurfaces();
    std::vector<std::string> lines;
    if (const LevelNotes* table = surfaceNotes(level, "")) {
        for (const LevelNote& n : *table) lines.push_back(nlohmann::json(n.key).dump() + ": " + n.json);
    }
    for (std::size_t i = 0; i < level.surfaces.size(); ++i) {
        const SurfaceDef& s = level.surfaces[i];
        Line l("/surfaces/" + s.name);
        if (const LevelNotes* n = surfaceNotes(level, s.name)) l.notes(*n);
        const SurfaceDef* base = i < builtins.size() ? &builtins[i] : nullptr;
        if (base && base->name != s.name)
            throw std::invalid_argument("/surfaces/" + s.name + ": surface " + std::to_string(i) +
                                        " must be the built-in \"" + base->name + "\"");
        if (base && s == *base && !surfaceNotes(level, s.name)) continue;  // unchanged
        if (!base || s.adhesion != base->adhesion) l.number("adhesion", s.adhesion);
        // The reader derives the sliding value (0) for a new peak given alone.
        const double implied = !base || s.adhesion != base->adhesion ? 0.0 : base->sliding_adhesion;
        if (s.sliding_adhesion != implied) l.number("sliding_adhesion", s.sliding_adhesion);
        if (!base || s.rolling_resistance != base->rolling_resistance)
            l.number("rolling_resistance", s.rolling_resistance);
        if (!base || s.sink_drag_per_mps != base->sink_drag_per_mps)
            l.number("sink_drag_per_mps", s.sink_drag_per_mps);
        if (!base || !(s.color == base->color)) l.raw("color", color(s.color));
        lines.push_back(nlohmann::json(s.name).dump() + ": " + l.text());
    }
    if (lines.empty()) return "";
    std::string out = "{\n";
    for (std::size_t i = 0; i < lines.size(); ++i) out += "    " + lines[i] + (i + 1 < lines.size() ? ",\n" : "\n");
    return out + "  }";
}

std::string surfaceName(const LevelDef& level, int index, const std::string& at) {
    if (index < 0 || index >= static_cast<int>(level.surfaces.size()))
        throw std::invalid_argument(at + ": surface index " + std::to_string(index) + " is out of range");
    return level.surfaces[static_cast<std::size_t>(index)].name;
}

}  // namespace

std::string saveLevelText(const LevelDef& level) {
    std::string doc = "{\n";
    for (const LevelNote& n : level.notes) doc += "  " + nlohmann::json(n.key).dump() + ": " + n.json + ",\n";
    doc += "  \"format\": \"traction-level\",\n  \"version\": " + std::to_string(kLevelFormatVersion);
    doc += ",\n  \"name\": " + nlohmann::json(level.name).dump();
    doc += ",\n  \"default_surface\": " +
           nlohmann::json(surfaceName(level, level.default_surface, "/default_surface")).dump();
    if (const std::string s = surfaces(level); !s.empty()) doc += ",\n  \"surfaces\": " + s;

    section(doc, "regions", level.regions, [&](Line& l, const LevelRegion& r) {
        l.notes(r.notes);
        if (!r.name.empty()) l.string("name", r.name);
        l.string("surface", surfaceName(level, r.surface, l.at() + "/surface"));
        if (r.has_slope) {
            Line s(l.at() + "/slope");
            l.object("slope", s.number("grade_deg", r.slope.grade_deg).number("downhill_deg", r.slope.downhill_deg));
        }
        if (r.has_ramp) {
            Line s(l.at() + "/ramp");
            s.number("angle_deg", r.ramp.angle_deg);
            if (r.ramp.heading_deg != kDefaultRamp.heading_deg) s.number("heading_deg", r.ramp.heading_deg);
            l.object("ramp", s);
        }
        shape(l, r.shape);
    });
    section(doc, "walls", level.walls, [](Line& l, const LevelWall& w) {
        l.notes(w.notes).points("points", w.points);
        if (w.loop) l.boolean("loop", true);
        if (w.filter.category != kCategoryStatic) l.integer("category", w.filter.category);
        if (w.filter.mask != kMaskAll) l.integer("mask", w.filter.mask);
        if (w.friction != kDefaultWall.friction) l.number("friction", w.friction);
        if (w.restitution != kDefaultWall.restitution) l.number("restitution", w.restitution);
        if (w.height_m != kDefaultWall.height_m) l.number("height", w.height_m);
    });
    section(doc, "obstacles", level.obstacles, [](Line& l, const LevelObstacle& o) {
        l.notes(o.notes);
        shape(l, o.shape);
        if (o.mass_kg != kDefaultObstacle.mass_kg) l.number("mass", o.mass_kg);
        if (o.friction != kDefaultObstacle.friction) l.number("friction", o.friction);
        if (o.ground_friction != kDefaultObstacle.ground_friction) l.number("ground_friction", o.ground_friction);
        if (o.restitution != kDefaultObstacle.restitution) l.number("restitution", o.restitution);
        if (o.category != kDefaultObstacle.category) l.integer("category", o.category);
        if (o.mask != kDefaultObstacle.mask) l.integer("mask", o.mask);
        if (o.height_m != kDefaultObstacle.height_m) l.number("height", o.height_m);
    });
    section(doc, "spawns", level.spawns, [](Line& l, const LevelSpawn& s) {
        l.notes(s.notes).point("position", s.position).number("heading_deg", s.heading_deg);
    });
    section(doc, "checkpoints", level.checkpoints, [](Line& l, const LevelCheckpoint& c) {
        l.notes(c.notes).point("a", c.a).point("b", c.b);
    });
    section(doc, "triggers", level.triggers, [](Line& l, const LevelTrigger& t) {
        l.notes(t.notes).string("name", t.name);
        shape(l, t.shape);
    });
    if (!level.driving_line.points.empty()) {
        Line d("/driving_line");
        d.notes(level.driving_line.notes)
            .points("points", level.driving_line.points)
            .number("corner_radius", level.driving_line.corner_radius);
        doc += ",\n  \"driving_line\": " + d.text();
    }
    section(doc, "scenery", level.scenery, [](Line& l, const LevelScenery& p) {
        l.notes(p.notes).string("kind", sceneryKindDef(p.kind).name).point("position", p.position);
        if (p.rotation_deg != 0.0) l.number("rotation_deg", p.rotation_deg);
        if (p.scale != 1.0) l.number("scale", p.scale);
    });
    if (level.target_times) {
        const LevelTargetTimes& t = *level.target_times;
        Line l("/target_times");
        l.notes(t.notes).number("gold_s", t.gold_s).number("silver_s", t.silver_s).number("bronze_s", t.bronze_s);
        if (t.predicted_lap_s != 0.0) l.number("predicted_lap_s", t.predicted_lap_s);
        if (!t.vehicle.empty()) l.string("vehicle", t.vehicle);
        doc += ",\n  \"target_times\": " + l.text();
    }
    return doc + "\n}\n";
}

}  // namespace traction

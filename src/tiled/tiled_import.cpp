// importTiledMap: a Tiled JSON map (.tmj) into a LevelDef, by the
// conventions of docs/tiled.md. Structure and types are read here; the
// level's value and geometry checks are validateLevel's, whose messages are
// then pointed back at the Tiled object they came from.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <map>
#include <cmath>
#include <optional>

#include "json/json_reader.hpp"
#include "tiled/conventions.hpp"
#include "tiled/decimal.hpp"
#include "tiled/tile_data.hpp"
#include "tiled/tiled_geometry.hpp"
#include "traction/level_io.hpp"
#include "traction/limits.hpp"
#include "traction/tiled.hpp"

namespace traction {

using jsonio::JsonObject;
using nlohmann::json;
using tiled::Kind;

namespace {

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

std::string fmt(double v) { return jsonio::formatNumber(v); }

std::string fmtPoint(Vec2 p) { return "[" + fmt(p.x) + ", " + fmt(p.y) + "]"; }

Kind kindOfName(const std::string& s) {
    for (const auto& k : tiled::kKinds)
        if (s == k.layer || s == k.type) return k.kind;
    return Kind::None;
}

const tiled::KindNames& namesOf(Kind kind) {
    for (const auto& k : tiled::kKinds)
        if (k.kind == kind) return k;
    return tiled::kKinds[0];
}

std::string layerList() {
    std::string s;
    for (const auto& k : tiled::kKinds) s += (s.empty() ? "" : ", ") + std::string(k.layer);
    return s;
}

// The custom properties of a map, layer or object ("properties": [{"name",
// "type", "value"}]). Each read marks its property used; finish() refuses
// the unknown ones, so a misspelt "mas" is an error, not a static obstacle.
class Properties {
public:
    Properties(const json& owner, const std::string& file, const std::string& owner_pointer, std::string what)
        : file_(file), what_(std::move(what)) {
        auto it = owner.find("properties");
        if (it == owner.end()) return;
        const std::string at = owner_pointer + "/properties";
        if (!it->is_array())
            throw LoadError(file, at, std::string("expected an array, got ") + jsonio::typeName(*it));
        for (std::size_t i = 0; i < it->size(); ++i) {
            const std::string p = at + "/" + std::to_string(i);
            JsonObject o((*it)[i], file, p);
            Property prop;
            prop.name = o.requireString("name");
            prop.type = "string";
            o.string("type", prop.type);
            prop.value = &o.raw("value");
            prop.pointer = p;
            props_.push_back(std::move(prop));
        }
    }

    const std::string& what() const { return what_; }

    bool has(const char* name) const { return find(name) != nullptr; }

    /// A float or int property.
    std::optional<double> number(const char* name) {
        Property* p = use(name);
        if (!p) return std::nullopt;
        if ((p->type != "float" && p->type != "int") || !p->value->is_number())
            fail(*p, "expected a number (a float or int property), got " + describe(*p));
        const double v = p->value->get<double>();
        if (!std::isfinite(v)) fail(*p, "must be finite, got " + fmt(v));
        return v;
    }

    std::optional<long long> integer(const char* name) {
        Property* p = use(name);
        if (!p) return std::nullopt;
        if (!p->value->is_number_integer() && !p->value->is_number_unsigned())
            fail(*p, "expected an integer (an int property), got " + describe(*p));
        return p->value->get<long long>();
    }

    std::optional<std::string> string(const char* name) {
        Property* p = use(name);
        if (!p) return std::nullopt;
        if (p->type != "string" || !p->value->is_string())
            fail(*p, "expected a string property, got " + describe(*p));
        return p->value->get<std::string>();
    }

    /// The pointer of a property (for errors about its value), or "".
    std::string pointerOf(const char* name) const {
        const Property* p = find(name);
        return p ? p->pointer : "";
    }

    /// Every property whose name starts with `_`: a note, its value as JSON
    /// (a string property holding JSON text is that JSON; any other text is
    /// the string itself), sorted by key as the level loader sorts them.
    LevelNotes notes() {
        LevelNotes notes;
        for (Property& p : props_) {
            if (p.name.rfind('_', 0) != 0) continue;
            p.used = true;
            std::string text;
            if (p.value->is_string()) {
                const json parsed = json::parse(p.value->get<std::string>(), nullptr, false);
                text = parsed.is_discarded() ? p.value->dump() : parsed.dump();
            } else {
                text = p.value->dump();
            }
            notes.push_back({p.name, text});
        }
        std::sort(notes.begin(), notes.end(), [](const LevelNote& a, const LevelNote& b) { return a.key < b.key; });
        return notes;
    }

    /// Throws for the first property nobody read; `reads` lists what this
    /// kind of thing does read, for the message.
    void finish(const std::string& reads) const {
        for (const Property& p : props_)
            if (!p.used)
                fail(p, "unknown property " + inQuotes(p.name) + " (" + reads +
                            "; a property whose name starts with _ is kept as a note)");
    }

    [[noreturn]] void failAt(const char* name, const std::string& detail) const {
        const Property* p = find(name);
        if (p) fail(*p, detail);
        throw LoadError(file_, "", what_ + ": " + detail);
    }

private:
    struct Property {
        std::string name, type;
        const json* value = nullptr;
        std::string pointer;
        bool used = false;
    };

    const Property* find(const char* name) const {
        for (const Property& p : props_)
            if (p.name == name) return &p;
        return nullptr;
    }
    Property* use(const char* name) {
        for (Property& p : props_)
            if (p.name == name) {
                p.used = true;
                return &p;
            }
        return nullptr;
    }
    static std::string describe(const Property& p) {
        return "a " + p.type + " property (" + p.value->dump() + ")";
    }
    [[noreturn]] void fail(const Property& p, const std::string& detail) const {
        throw LoadError(file_, p.pointer, what_ + ": property " + inQuotes(p.name) + ": " + detail);
    }

    const std::string& file_;
    std::string what_;
    std::vector<Property> props_;
};

// Where a level element came from in the map.
struct Origin {
    std::string pointer;  ///< the object's JSON pointer in the map
    std::string what;     ///< `object 4 in layer "regions"`
};

enum class Shape { Rect, Ellipse, Point, Polygon, Polyline };

const char* shapeName(Shape s) {
    switch (s) {
        case Shape::Rect: return "a rectangle";
        case Shape::Ellipse: return "an ellipse";
        case Shape::Point: return "a point";
        case Shape::Polygon: return "a polygon";
        case Shape::Polyline: return "a polyline";
    }
    return "?";
}

struct Layer {
    std::string name;
    std::string pointer;
    Kind kind = Kind::None;
    Vec2 offset;  ///< px, this layer's and its groups' offsets
    int ignored = 0;
};

// One Tiled object's geometry in map pixels, before it means anything.
struct Geometry {
    Shape shape = Shape::Rect;
    Vec2 origin;  ///< x, y plus the layers' offsets, px
    double width = 0.0, height = 0.0, rotation = 0.0;
    std::vector<Vec2> points;  ///< polygon or polyline, relative to origin, px
};

struct PendingCheckpoint {
    LevelCheckpoint checkpoint;
    std::optional<long long> order;
    Origin origin;
};

class Importer {
public:
    Importer(const std::string& file, const TiledImportOptions& options, std::vector<LoadError>* warnings)
        : file_(file), options_(options), warnings_(warnings) {}

    LevelDef run(const std::string& text) {
        const std::size_t first = text.find_first_not_of(" \t\r\n");
        if (first != std::string::npos && text[first] == '<')
            throw LoadError(file_, "",
                            "a .tmx (XML) map is not read; convert it to JSON with Tiled first: "
                            "QT_QPA_PLATFORM=offscreen tiled --export-map json MAP.tmx MAP.tmj");
        const json doc = jsonio::parse(text, file_);
        JsonObject map(doc, file_, "");
        readMap(doc, map);
        orderCheckpoints();
        if (options_.validate) {
            try {
                validateLevel(level_, file_);
            } catch (const LoadError& e) {
                throw located(e);
            }
        }
        return std::move(level_);
    }

private:
    // ---- the map ----------------------------------------------------------

    void readMap(const json& doc, JsonObject& map) {
        if (map.has("type")) {
            const std::string type = map.requireString("type");
            if (type != "map") map.fail("type", "expected \"map\" (a Tiled map), got " + inQuotes(type));
        }
        const std::string orientation = map.requireString("orientation");
        if (orientation != "orthogonal")
            map.fail("orientation", "only orthogonal maps are read, got " + inQuotes(orientation));
        bool infinite = false;
        map.boolean("infinite", infinite);
        if (infinite)
            map.fail("infinite",
                     "an infinite map has no bottom edge to put the world's origin on: untick Infinite in "
                     "Map > Map Properties");
        const int rows = requiredInteger(map, "height");
        const int tile_height = requiredInteger(map, "tileheight");
        requiredInteger(map, "width");
        height_px_ = static_cast<double>(rows) * tile_height;
        tile_height_ = tile_height;
        tile_width_ = requiredInteger(map, "tilewidth");
        if (map.has("tilesets")) tilesets_ = &map.array("tilesets");

        Properties props(doc, file_, "", "the map");
        if (options_.metres_per_pixel > 0.0) {
            props.number(tiled::kMetresPerPixel);  // still checked, then overridden
            mpp_ = options_.metres_per_pixel;
        } else {
            const std::optional<double> m = props.number(tiled::kMetresPerPixel);
            if (!m)
                throw LoadError(file_, "/properties",
                                std::string("the map has no float property \"") + tiled::kMetresPerPixel +
                                    "\" saying how many metres a pixel is (Map > Map Properties; or give "
                                    "--metres-per-pixel)");
            if (!(*m > 0.0)) props.failAt(tiled::kMetresPerPixel, "must be > 0, got " + fmt(*m));
            mpp_ = *m;
        }
        level_.surfaces = builtinSurfaces();
        if (std::optional<std::string> table = props.string(tiled::kSurfaces))
            readSurfaces(*table, props.pointerOf(tiled::kSurfaces));
        if (std::optional<std::string> name = props.string(tiled::kName)) level_.name = *name;
        if (std::optional<std::string> d = props.string(tiled::kDefaultSurface))
            level_.default_surface = surfaceIndex(props, tiled::kDefaultSurface, *d);
        else
            level_.default_surface = level_.findSurface("asphalt");
        level_.notes = props.notes();
        props.finish("a map reads metres_per_pixel, name, default_surface and surfaces");

        readLayers(map.array("layers"), "/layers", Kind::None, {});
    }

    static int requiredInteger(JsonObject& o, const std::string& key) {
        if (!o.has(key)) o.fail(key, "required key is missing");
        int v = 0;
        o.integer(key, v, 1, INT_MAX);
        return v;
    }

    // The map property "surfaces": the level format's "surfaces" table as
    // JSON text, read by the level loader itself.
    void readSurfaces(const std::string& text, const std::string& at) {
        const std::string label = "map property \"surfaces\"";
        try {
            json wrapper = {{"format", "traction-level"}, {"version", kLevelFormatVersion}, {"spawns", json::array()}};
            wrapper["surfaces"] = jsonio::parse(text, label);
            LevelDef parsed = parseLevelText(wrapper.dump(), label);
            level_.surfaces = std::move(parsed.surfaces);
            level_.surface_notes = std::move(parsed.surface_notes);
        } catch (const LoadError& e) {
            std::string where = e.where();
            if (where.rfind("/surfaces", 0) == 0) where = where.substr(9);
            throw LoadError(file_, at, label + ": " + (where.empty() ? "" : where + ": ") + e.detail());
        }
        surfaces_pointer_ = at;
    }

    int surfaceIndex(Properties& props, const char* name, const std::string& surface) const {
        const int i = level_.findSurface(surface);
        if (i < 0)
            props.failAt(name, "unknown surface " + inQuotes(surface) +
                                   " (not built in and not in the map property \"surfaces\")");
        return i;
    }

    // ---- layers -----------------------------------------------------------

    void readLayers(const json& layers, const std::string& at, Kind inherited, Vec2 offset) {
        for (std::size_t i = 0; i < layers.size(); ++i) {
            Layer layer;
            layer.pointer = at + "/" + std::to_string(i);
            JsonObject l(layers[i], file_, layer.pointer);
            l.string("name", layer.name);
            layer.kind = kindOfName(layer.name);
            if (layer.kind == Kind::None) layer.kind = inherited;
            double dx = 0.0, dy = 0.0;
            l.number("offsetx", dx);
            l.number("offsety", dy);
            layer.offset = {tiled::decimalAdd(offset.x, dx), tiled::decimalAdd(offset.y, dy)};
            const std::string what = "layer " + inQuotes(layer.name);
            if (l.has("properties")) {
                Properties props(layers[i], file_, layer.pointer, what);
                if (!props.notes().empty())
                    warn(layer.pointer, what + ": a layer's notes (_ properties) are not kept: a level keeps notes "
                                               "on the map and on objects");
                props.finish("a layer reads no properties");
            }
            const std::string type = l.requireString("type");
            if (type == "group") {
                readLayers(l.array("layers"), layer.pointer + "/layers", layer.kind, layer.offset);
            } else if (type == "objectgroup") {
                readObjectLayer(l, layer);
            } else if (type == "tilelayer") {
                readTileLayer(l, layer, what);
            } else if (type == "imagelayer") {
                warn(layer.pointer, what + ": an image layer is a picture: not read");
            } else {
                l.fail("type", "unknown layer type " + inQuotes(type));
            }
        }
    }

    void readObjectLayer(JsonObject& l, Layer& layer) {
        const json& objects = l.array("objects");
        std::string draworder = "topdown";
        l.string("draworder", draworder);
        const std::size_t first_region = level_.regions.size();
        for (std::size_t i = 0; i < objects.size(); ++i)
            readObject(objects[i], layer.pointer + "/objects/" + std::to_string(i), layer);
        // Tiled draws a "topdown" layer's objects by their y, the later on
        // top where equal; regions paint in the order Tiled draws them.
        if (draworder == "topdown") sortRegionsByY(first_region);
        if (layer.ignored > 0)
            warn(layer.pointer, "layer " + inQuotes(layer.name) + " is not a traction layer (" + layerList() +
                                    ") and " + std::to_string(layer.ignored) +
                                    (layer.ignored == 1 ? " object in it has" : " objects in it have") +
                                    " no traction type: not read");
    }

    void sortRegionsByY(std::size_t first) {
        std::vector<std::size_t> order(level_.regions.size() - first);
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = first + i;
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return region_y_[a] < region_y_[b]; });
        std::vector<LevelRegion> regions;
        std::vector<Origin> origins;
        std::vector<double> ys;
        for (std::size_t k : order) {
            regions.push_back(level_.regions[k]);
            origins.push_back(region_origins_[k]);
            ys.push_back(region_y_[k]);
        }
        std::copy(regions.begin(), regions.end(), level_.regions.begin() + static_cast<std::ptrdiff_t>(first));
        std::copy(origins.begin(), origins.end(), region_origins_.begin() + static_cast<std::ptrdiff_t>(first));
        std::copy(ys.begin(), ys.end(), region_y_.begin() + static_cast<std::ptrdiff_t>(first));
    }

    // A tile layer paints the surfaces its tiles name: each run of cells in
    // a row whose tiles have the same "surface" property is a rect region,
    // painted where the layer stands among the others. An empty layer (Tiled
    // starts every map with one) is nothing; tiles without a surface are
    // warned of, not read.
    void readTileLayer(JsonObject& l, const Layer& layer, const std::string& what) {
        if (!l.has("data")) {
            if (l.has("chunks")) l.fail("chunks", what + ": a tile layer of an infinite map is not read");
            return;
        }
        const int columns = requiredInteger(l, "width"), rows = requiredInteger(l, "height");
        std::string encoding = "csv", compression;
        l.string("encoding", encoding);
        l.string("compression", compression);
        const std::string at = l.pointerOf("data");
        // Budgets before work (issue 24): the cells a layer declares before
        // they are decoded (a 1.8 KB map declaring 30000 × 30000 tiles took
        // 3.5 GB), then the regions its runs would make before they are
        // built (alternating tiles, 4000 × 4000: 101 s and 5 GB before the
        // region limit said no).
        const std::size_t cell_count = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
        if (cell_count > limits::kMaxTileCells)
            l.fail("width", what + ": " + std::to_string(columns) + " × " + std::to_string(rows) + " tiles (" +
                                std::to_string(cell_count) + ") are more than a layer may have (" +
                                std::to_string(limits::kMaxTileCells) + ")");
        const std::vector<std::uint32_t> gids =
            tiled::decodeTileData(l.raw("data"), encoding, compression, cell_count, file_, at, what);
        {
            std::size_t runs = 0;
            for (int row = 0; row < rows; ++row) {
                const std::uint32_t* cells_row = gids.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(columns);
                int last = -1;
                for (int col = 0; col < columns; ++col) {
                    const int surface = tileSurface(cells_row[col], at, what);
                    if (surface >= 0 && surface != last) ++runs;
                    last = surface;
                }
            }
            if (level_.regions.size() + runs > limits::kMaxRegions)
                throw LoadError(file_, at,
                                what + ": its runs of tiles would make " + std::to_string(runs) +
                                    " regions, more than a level may have (" + std::to_string(limits::kMaxRegions) +
                                    (level_.regions.empty() ? "" : ", with the " + std::to_string(level_.regions.size()) + " before it") + ")");
        }
        std::size_t without = 0, painted = 0;
        for (int row = 0; row < rows; ++row) {
            const std::uint32_t* cells = gids.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(columns);
            for (int col = 0; col < columns;) {
                const int surface = tileSurface(cells[col], at, what);
                if (surface < 0) {
                    if ((cells[col] & ~tiled::kGidFlags) != 0) ++without;
                    ++col;
                    continue;
                }
                int end = col + 1;
                while (end < columns && tileSurface(cells[end], at, what) == surface) ++end;
                addTileRun(layer, what, at, row, col, end, surface);
                painted += static_cast<std::size_t>(end - col);
                col = end;
            }
        }
        if (painted == 0 && without > 0)
            warn(layer.pointer, what + ": none of its tiles has a \"surface\" property: not read");
        else if (without > 0)
            warn(layer.pointer, what + ": " + std::to_string(without) +
                                    (without == 1 ? " tile has" : " tiles have") +
                                    " no \"surface\" property: not read");
    }

    void addTileRun(const Layer& layer, const std::string& what, const std::string& at, int row, int first, int end,
                    int surface) {
        const double tw = tile_width_, th = tile_height_;
        const double width = (end - first) * tw;
        const Vec2 corner{tiled::decimalAdd(layer.offset.x, first * tw), tiled::decimalAdd(layer.offset.y, row * th)};
        LevelRegion r;
        r.name = layer.name;
        r.surface = surface;
        r.shape.kind = ShapeKind::Rect;
        r.shape.center = world({tiled::decimalAdd(corner.x, tiled::decimalMul(width, 0.5)),
                                tiled::decimalAdd(corner.y, tiled::decimalMul(th, 0.5))});
        r.shape.size = {metres(width), metres(th)};
        level_.regions.push_back(std::move(r));
        region_origins_.push_back({at, what + ", row " + std::to_string(row) + ", columns " + std::to_string(first) +
                                           " to " + std::to_string(end - 1)});
        region_y_.push_back(corner.y);
    }

    // The surface a gid's tile names with its "surface" property, or -1.
    int tileSurface(std::uint32_t gid, const std::string& at, const std::string& what) {
        gid &= ~tiled::kGidFlags;
        if (gid == 0) return -1;
        if (auto it = tile_surfaces_.find(gid); it != tile_surfaces_.end()) return it->second;
        const json* set = nullptr;
        std::size_t set_index = 0;
        std::uint32_t first = 0;
        for (std::size_t i = 0; i < tilesets_->size(); ++i) {
            const json& t = (*tilesets_)[i];
            const std::uint32_t f = t.value("firstgid", 0u);
            if (f <= gid && f >= first) {
                set = &t;
                set_index = i;
                first = f;
            }
        }
        if (!set || first == 0)
            throw LoadError(file_, at, what + ": tile " + std::to_string(gid) + " is in no tileset of the map");
        const std::string set_at = "/tilesets/" + std::to_string(set_index);
        if (set->contains("source"))
            throw LoadError(file_, at,
                            what + ": its tiles come from the external tileset " +
                                inQuotes(set->value("source", "")) + " (" + set_at +
                                "), which is not read: embed it in the map (the tileset's Embed Tileset button, or "
                                "tiled --export-map --embed-tilesets json MAP.tmx MAP.tmj)");
        int surface = -1;
        const std::uint32_t id = gid - first;
        std::optional<std::size_t> found;  // the entry for this tile, k
        if (auto tiles = set->find("tiles"); tiles != set->end() && tiles->is_array())
            for (std::size_t k = 0; k < tiles->size(); ++k) {
                const json& tile = (*tiles)[k];
                if (!tile.is_object() || tile.value("id", -1LL) != static_cast<long long>(id)) continue;
                // Two entries for one tile: which surface it paints would be
                // the file's order, not the designer's (it was the last).
                if (found)
                    throw LoadError(file_, set_at + "/tiles/" + std::to_string(k) + "/id",
                                    "tile " + std::to_string(id) + " of tileset " + inQuotes(set->value("name", "")) +
                                        " is listed twice (also at " + set_at + "/tiles/" + std::to_string(*found) +
                                        ")");
                found = k;
                // Only "surface" is read: a tileset's tiles carry whatever else the game needs.
                Properties props(tile, file_, set_at + "/tiles/" + std::to_string(k),
                                 "tile " + std::to_string(id) + " of tileset " + inQuotes(set->value("name", "")));
                if (std::optional<std::string> name = props.string(tiled::kSurface))
                    surface = surfaceIndex(props, tiled::kSurface, *name);
            }
        tile_surfaces_[gid] = surface;
        return surface;
    }

    // ---- objects ----------------------------------------------------------

    void readObject(const json& v, const std::string& at, Layer& layer) {
        JsonObject o(v, file_, at);
        int id = 0;
        o.integer("id", id, 0, INT_MAX);
        const Origin origin{at, "object " + std::to_string(id) + " in layer " + inQuotes(layer.name)};

        std::string type;
        o.string("type", type);
        if (type.empty()) o.string("class", type);
        const Kind type_kind = kindOfName(type);
        if (type_kind != Kind::None && layer.kind != Kind::None && type_kind != layer.kind)
            fail(origin, "has type " + inQuotes(type) + " in a layer of " + namesOf(layer.kind).layer + ": move it to a " +
                 namesOf(type_kind).layer + " layer or clear its type");
        const Kind kind = type_kind != Kind::None ? type_kind : layer.kind;
        if (kind == Kind::None) {
            ++layer.ignored;
            return;
        }
        if (o.has("template"))
            fail(origin, "is a template instance: detach it in Tiled, or export with tiled --export-map --detach-templates");
        if (o.has("text")) {
            std::string label;
            if (v["text"].is_object() && v["text"].contains("text") && v["text"]["text"].is_string())
                label = v["text"]["text"].get<std::string>();
            warn(at, origin.what + ": a text object (" + inQuotes(label) + ") is a label: not read");
            return;
        }
        if (o.has("gid"))
            fail(origin, "is a tile object: traction reads shapes (rectangles, ellipses, polygons, polylines and points), "
                 "not tiles");

        Geometry g = readGeometry(o, layer);
        std::string name;
        o.string("name", name);
        Properties props(v, file_, at, origin.what);
        switch (kind) {
            case Kind::Region: readRegion(g, name, props, origin); break;
            case Kind::Wall: readWall(g, props, origin); break;
            case Kind::Obstacle: readObstacle(g, props, origin); break;
            case Kind::Spawn: readSpawn(g, props, origin); break;
            case Kind::Checkpoint: readCheckpoint(g, props, origin); break;
            case Kind::DrivingLine: readDrivingLine(g, props, origin); break;
            case Kind::None: break;
        }
    }

    Geometry readGeometry(JsonObject& o, const Layer& layer) const {
        Geometry g;
        const double x = o.requireNumber("x"), y = o.requireNumber("y");
        g.origin = {tiled::decimalAdd(layer.offset.x, x), tiled::decimalAdd(layer.offset.y, y)};
        o.number("width", g.width);
        o.number("height", g.height);
        o.number("rotation", g.rotation);
        bool ellipse = false, point = false;
        o.boolean("ellipse", ellipse);
        o.boolean("point", point);
        for (const char* key : {"polygon", "polyline"}) {
            if (!o.has(key)) continue;
            g.shape = std::string(key) == "polygon" ? Shape::Polygon : Shape::Polyline;
            const json& pts = o.array(key);
            for (std::size_t i = 0; i < pts.size(); ++i) {
                JsonObject p(pts[i], file_, o.pointerOf(key) + "/" + std::to_string(i));
                g.points.push_back({p.requireNumber("x"), p.requireNumber("y")});
            }
        }
        if (ellipse) g.shape = Shape::Ellipse;
        if (point) g.shape = Shape::Point;
        return g;
    }

    // Map pixels to world metres: x · m, (map height − y) · m.
    Vec2 world(Vec2 px) const {
        return {tiled::decimalMul(px.x, mpp_), tiled::decimalMul(tiled::decimalSub(height_px_, px.y), mpp_)};
    }
    double metres(double px) const { return tiled::decimalMul(px, mpp_); }

    std::vector<Vec2> worldPoints(const Geometry& g) const {
        std::vector<Vec2> out;
        for (Vec2 r : g.points) out.push_back(world(tiled::placePoint(g.origin, r, g.rotation)));
        return out;
    }

    LevelShape closedShape(const Geometry& g, Properties& props, const Origin& origin, bool polygon_ok) {
        LevelShape s;
        if (g.shape == Shape::Polygon && polygon_ok) {
            s.kind = ShapeKind::Polygon;
            s.points = worldPoints(g);
        } else if (g.shape == Shape::Ellipse) {
            if (std::fabs(g.width - g.height) > 1e-9 * std::max(std::fabs(g.width), std::fabs(g.height)))
                fail(origin, "is an ellipse of " + fmt(g.width) + " x " + fmt(g.height) +
                     " px: traction has circles, not ellipses (make its width equal its height)");
            s.kind = ShapeKind::Circle;
            const double r = tiled::decimalMul(g.width, 0.5);
            s.center = world(tiled::placePoint(g.origin, {r, r}, g.rotation));
            s.radius = metres(r);
        } else if (g.shape == Shape::Rect) {
            s.kind = ShapeKind::Rect;
            const Vec2 half{tiled::decimalMul(g.width, 0.5), tiled::decimalMul(g.height, 0.5)};
            s.center = world(tiled::placePoint(g.origin, half, g.rotation));
            s.size = {metres(g.width), metres(g.height)};
            s.angle_deg = g.rotation == 0.0 ? 0.0 : -g.rotation;
            useCenterHint(s, g, props, origin);
        } else {
            fail(origin, std::string(shapeName(g.shape)) + " is not " +
                 (polygon_ok ? "a region: a region is a polygon, a rectangle or a round ellipse"
                             : "an obstacle: an obstacle is a round ellipse (a circle) or a rectangle"));
        }
        return s;
    }

    // A rotated rectangle's exact centre, as the export wrote it, when the
    // rectangle is still where it was (within Tiled's own rounding).
    void useCenterHint(LevelShape& s, const Geometry& g, Properties& props, const Origin& origin) {
        const std::optional<double> cx = props.number(tiled::kCenterX), cy = props.number(tiled::kCenterY);
        if (!cx && !cy) return;
        if (!cx || !cy)
            props.failAt(cx ? tiled::kCenterX : tiled::kCenterY,
                         "a rectangle has both center_x and center_y, or neither");
        const Vec2 hint{*cx, *cy};
        const double tolerance_px = 1e-5 * (1.0 + std::fabs(g.origin.x) + std::fabs(g.origin.y)) +
                                    2e-5 * (std::fabs(g.width) + std::fabs(g.height));
        if ((hint - s.center).length() <= tolerance_px * mpp_) {
            s.center = hint;
            return;
        }
        warn(origin.pointer, origin.what + ": center_x, center_y " + fmtPoint(hint) +
                                 " are not the rectangle's centre " + fmtPoint(s.center) +
                                 " (moved in Tiled?): the rectangle's geometry is used");
    }

    // An element read: its notes (the `_` properties), no unknown property
    // left, and where it came from for later messages.
    template <typename T>
    static void keep(T item, Properties& props, const char* reads, std::vector<T>& items,
                     std::vector<Origin>& origins, const Origin& origin) {
        item.notes = props.notes();
        props.finish(reads);
        items.push_back(std::move(item));
        origins.push_back(origin);
    }

    void readRegion(const Geometry& g, const std::string& name, Properties& props, const Origin& origin) {
        LevelRegion r;
        r.name = name;
        const std::optional<std::string> surface = props.string(tiled::kSurface);
        if (!surface)
            fail(origin, "a region needs a string property \"surface\" (a surface built in or in the map property "
                 "\"surfaces\")");
        r.surface = surfaceIndex(props, tiled::kSurface, *surface);
        const std::optional<double> grade = props.number(tiled::kGrade), downhill = props.number(tiled::kDownhill);
        if (grade.has_value() != downhill.has_value())
            props.failAt(grade ? tiled::kGrade : tiled::kDownhill,
                         "a sloped region has both grade_deg and downhill_deg, a level one neither");
        if (grade) {
            r.has_slope = true;
            r.slope = {*grade, *downhill};
        }
        r.shape = closedShape(g, props, origin, true);
        keep(std::move(r), props, "a region reads surface, grade_deg, downhill_deg, center_x and center_y",
             level_.regions, region_origins_, origin);
        region_y_.push_back(g.origin.y);
    }

    void readWall(const Geometry& g, Properties& props, const Origin& origin) {
        LevelWall w;
        if (g.shape == Shape::Polyline || g.shape == Shape::Polygon) {
            w.points = worldPoints(g);
            w.loop = g.shape == Shape::Polygon;
        } else if (g.shape == Shape::Rect) {
            for (Vec2 c : {Vec2{0, 0}, Vec2{g.width, 0}, Vec2{g.width, g.height}, Vec2{0, g.height}})
                w.points.push_back(world(tiled::placePoint(g.origin, c, g.rotation)));
            w.loop = true;
        } else {
            fail(origin, std::string(shapeName(g.shape)) +
                 " is not a wall: a wall is a polyline, or a polygon or rectangle for a closed loop");
        }
        keep(std::move(w), props, "a wall reads no properties", level_.walls, wall_origins_, origin);
    }

    void readObstacle(const Geometry& g, Properties& props, const Origin& origin) {
        LevelObstacle ob;
        ob.shape = closedShape(g, props, origin, false);
        if (auto v = props.number(tiled::kMass)) ob.mass_kg = *v;
        if (auto v = props.number(tiled::kFriction)) ob.friction = *v;
        if (auto v = props.number(tiled::kGroundFriction)) ob.ground_friction = *v;
        if (auto v = props.number(tiled::kRestitution)) ob.restitution = *v;
        keep(std::move(ob), props, "an obstacle reads mass, friction, ground_friction, restitution, center_x and center_y",
             level_.obstacles, obstacle_origins_, origin);
    }

    void readSpawn(const Geometry& g, Properties& props, const Origin& origin) {
        if (g.shape != Shape::Point) fail(origin, std::string(shapeName(g.shape)) + " is not a spawn: a spawn is a point");
        LevelSpawn s;
        s.position = world(g.origin);
        if (auto h = props.number(tiled::kHeading)) s.heading_deg = *h;
        keep(std::move(s), props, "a spawn reads heading_deg", level_.spawns, spawn_origins_, origin);
    }

    void readCheckpoint(const Geometry& g, Properties& props, const Origin& origin) {
        if (g.shape != Shape::Polyline)
            fail(origin, std::string(shapeName(g.shape)) + " is not a checkpoint: a checkpoint is a polyline of 2 points");
        if (g.points.size() != 2)
            fail(origin, "a checkpoint is a polyline of 2 points, got " + std::to_string(g.points.size()));
        PendingCheckpoint c;
        const std::vector<Vec2> ends = worldPoints(g);
        c.checkpoint.a = ends[0];
        c.checkpoint.b = ends[1];
        c.order = props.integer(tiled::kOrder);
        c.checkpoint.notes = props.notes();
        c.origin = origin;
        props.finish("a checkpoint reads order");
        checkpoints_.push_back(std::move(c));
    }

    void readDrivingLine(const Geometry& g, Properties& props, const Origin& origin) {
        if (has_driving_line_)
            fail(origin, "a second driving line (the first is " + driving_line_origin_.what + ")");
        if (g.shape != Shape::Polygon)
            fail(origin, std::string(shapeName(g.shape)) +
                 " is not a driving line: the driving line is a polygon, its corners in driving order");
        LevelDrivingLine& d = level_.driving_line;
        d.points = worldPoints(g);
        const std::optional<double> r = props.number(tiled::kCornerRadius);
        if (!r) fail(origin, "the driving line needs a float property \"corner_radius\" (m)");
        d.corner_radius = *r;
        d.notes = props.notes();
        props.finish("the driving line reads corner_radius");
        has_driving_line_ = true;
        driving_line_origin_ = origin;
    }

    // Checkpoints cross in their "order" when they have one (all of them,
    // each different), else in the layers' object order.
    void orderCheckpoints() {
        const PendingCheckpoint* with = nullptr;
        const PendingCheckpoint* without = nullptr;
        for (const PendingCheckpoint& c : checkpoints_) (c.order ? with : without) = &c;
        if (with && without)
            throw LoadError(file_, without->origin.pointer,
                            without->origin.what + ": has no \"order\" property, but " + with->origin.what +
                                " has one: give every checkpoint its order, or none");
        if (with) {
            std::stable_sort(checkpoints_.begin(), checkpoints_.end(),
                             [](const PendingCheckpoint& a, const PendingCheckpoint& b) { return *a.order < *b.order; });
            for (std::size_t i = 1; i < checkpoints_.size(); ++i)
                if (*checkpoints_[i].order == *checkpoints_[i - 1].order)
                    throw LoadError(file_, checkpoints_[i].origin.pointer,
                                    checkpoints_[i].origin.what + ": order " + std::to_string(*checkpoints_[i].order) +
                                        " is also " + checkpoints_[i - 1].origin.what + "'s");
        }
        for (PendingCheckpoint& c : checkpoints_) {
            level_.checkpoints.push_back(std::move(c.checkpoint));
            checkpoint_origins_.push_back(c.origin);
        }
    }

    // ---- messages ---------------------------------------------------------

    const std::vector<Origin>* originsOf(const std::string& section) const {
        if (section == "regions") return &region_origins_;
        if (section == "walls") return &wall_origins_;
        if (section == "obstacles") return &obstacle_origins_;
        if (section == "spawns") return &spawn_origins_;
        if (section == "checkpoints") return &checkpoint_origins_;
        return nullptr;
    }

    // "/walls/3" in a message gets the Tiled object it came from beside it.
    std::string mentionObjects(std::string detail) const {
        for (const char* section : {"walls", "obstacles"}) {
            const std::string prefix = std::string("/") + section + "/";
            for (std::size_t at = detail.find(prefix); at != std::string::npos; at = detail.find(prefix, at + 1)) {
                std::size_t end = at + prefix.size();
                while (end < detail.size() && std::isdigit(static_cast<unsigned char>(detail[end]))) ++end;
                if (end == at + prefix.size()) continue;
                const std::size_t index = std::stoul(detail.substr(at + prefix.size(), end - at - prefix.size()));
                const std::vector<Origin>& origins = *originsOf(section);
                if (index >= origins.size()) continue;
                const std::string insert = " (" + origins[index].what + ")";
                detail.insert(end, insert);
                at = end + insert.size() - 1;
            }
        }
        return detail;
    }

    // A validateLevel error at a level pointer, moved to the Tiled object.
    LoadError located(const LoadError& e) const {
        const std::string& where = e.where();
        const std::string detail = mentionObjects(e.detail());
        if (where.size() < 2) return LoadError(file_, "", detail);
        const std::size_t slash = where.find('/', 1);
        const std::string section = where.substr(1, slash == std::string::npos ? std::string::npos : slash - 1);
        if (section == "surfaces")
            return LoadError(file_, surfaces_pointer_, "map property \"surfaces\": " + where.substr(9) + ": " + detail);
        if (section == "driving_line" && has_driving_line_)
            return LoadError(file_, driving_line_origin_.pointer,
                             driving_line_origin_.what + ": " + detail + " (the level's " + where + ")");
        if (const std::vector<Origin>* origins = originsOf(section); origins && slash != std::string::npos) {
            const std::size_t end = where.find('/', slash + 1);
            const std::size_t index = std::stoul(where.substr(slash + 1, end - slash - 1));
            if (index < origins->size())
                return LoadError(file_, (*origins)[index].pointer,
                                 (*origins)[index].what + ": " + detail + " (the level's " + where + ")");
        }
        if (where == "/spawns")
            return LoadError(file_, "/layers", detail + ": put a point object in a layer named spawns");
        return LoadError(file_, "", detail + " (the level's " + where + ")");
    }

    [[noreturn]] void fail(const Origin& origin, const std::string& detail) const {
        throw LoadError(file_, origin.pointer, origin.what + ": " + detail);
    }

    void warn(const std::string& where, const std::string& detail) {
        if (warnings_) warnings_->emplace_back(file_, where, detail);
    }

    const std::string& file_;
    const TiledImportOptions& options_;
    std::vector<LoadError>* warnings_;
    LevelDef level_;
    double mpp_ = 1.0;
    double height_px_ = 0.0;
    int tile_width_ = 1, tile_height_ = 1;
    const json kNoTilesets = json::array();
    const json* tilesets_ = &kNoTilesets;
    std::map<std::uint32_t, int> tile_surfaces_;
    std::string surfaces_pointer_ = "/properties";
    std::vector<Origin> region_origins_, wall_origins_, obstacle_origins_, spawn_origins_, checkpoint_origins_;
    std::vector<double> region_y_;
    std::vector<PendingCheckpoint> checkpoints_;
    bool has_driving_line_ = false;
    Origin driving_line_origin_;
};

}  // namespace

LevelDef importTiledMap(const std::string& text, const std::string& file_label, const TiledImportOptions& options,
                        std::vector<LoadError>* warnings) {
    return Importer(file_label, options, warnings).run(text);
}

LevelDef importTiledFile(const std::string& path, const TiledImportOptions& options, std::vector<LoadError>* warnings) {
    return importTiledMap(jsonio::readFile(path), path, options, warnings);
}

}  // namespace traction

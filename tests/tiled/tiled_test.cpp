// Tiled maps in and out (traction/tiled.hpp): the geometry against numbers
// worked by hand (the y flip, rotation about a rectangle's corner), the JSON
// the export writes, round trips of every bundled level, and the messages a
// bad map gets.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tiled/decimal.hpp"
#include "traction/level_io.hpp"
#include "traction/tiled.hpp"

using namespace traction;
using nlohmann::json;

namespace {

// A map of 10 x 10 tiles of 16 px (so 160 px high) at 0.25 m a pixel, with
// the given layers (JSON text) and extra map properties.
std::string map(const std::string& layers, const std::string& extra_properties = "") {
    return R"({"type": "map", "orientation": "orthogonal", "infinite": false,
      "width": 10, "height": 10, "tilewidth": 16, "tileheight": 16,
      "properties": [{"name": "metres_per_pixel", "type": "float", "value": 0.25})" +
           extra_properties + R"(],
      "layers": [)" + layers + "]}";
}

std::string layer(const std::string& name, const std::string& objects, const std::string& draworder = "index") {
    return R"({"type": "objectgroup", "name": ")" + name + R"(", "draworder": ")" + draworder +
           R"(", "objects": [)" + objects + "]}";
}

const std::string kSpawn = layer("spawns", R"({"id": 90, "x": 80, "y": 80, "point": true})");

LevelDef import(const std::string& text, std::vector<LoadError>* warnings = nullptr) {
    return importTiledMap(text, "map.tmj", {}, warnings);
}

std::string importError(const std::string& text) {
    try {
        import(text);
    } catch (const LoadError& e) {
        return e.what();
    }
    return "(no error)";
}

// The object with this id in the exported map.
json exportedObject(const std::string& tmj, int id) {
    const json doc = json::parse(tmj);
    for (const json& l : doc["layers"])
        for (const json& o : l["objects"])
            if (o["id"] == id) return o;
    return {};
}

json property(const json& object, const std::string& name) {
    for (const json& p : object["properties"])
        if (p["name"] == name) return p;
    return {};
}

// A small level with a note in every place a note can be.
const char* const kNotedLevel = R"({
  "_about": ["a test level", "noted everywhere"],
  "format": "traction-level", "version": 1, "name": "Noted",
  "default_surface": "grass",
  "surfaces": {
    "_table": {"kept": true},
    "dirt": {"_why": "grippier here", "adhesion": 0.72},
    "slush": {"base": "snow", "adhesion": 0.18, "color": [200, 210, 220]}
  },
  "regions": [
    {"_note": "a pit", "name": "pit", "surface": "slush", "circle": {"_inside": 3, "center": [12, 14], "radius": 3.5}},
    {"surface": "dirt", "slope": {"grade_deg": 6, "downhill_deg": 135}, "rect": {"center": [30.3, 20.7], "size": [8, 3.1], "angle_deg": 33.3}},
    {"surface": "ice", "polygon": [[40, 2], [44.5, 2], [40.25, 6.75]]}
  ],
  "walls": [{"_w": "outer", "points": [[0.5, 0.5], [59.5, 0.5], [59.5, 39.5], [0.5, 39.5]], "loop": true},
            {"points": [[20, 30], [25.125, 30]]}],
  "obstacles": [{"circle": {"center": [50, 30], "radius": 0.3}, "mass": 4, "ground_friction": 0.8, "_o": 1},
                {"rect": {"center": [50, 10], "size": [2, 1]}, "friction": 0.9, "restitution": 0.3}],
  "spawns": [{"_s": "pole", "position": [8, 30], "heading_deg": -90}, {"position": [14, 30]}],
  "checkpoints": [{"_c": "first", "a": [0.5, 20], "b": [10, 20]}, {"a": [50, 20], "b": [59.5, 20]}],
  "driving_line": {"_d": "line", "points": [[6, 6], [54, 6], [54, 34], [6, 34]], "corner_radius": 5}
})";

}  // namespace

// ---- decimal placement --------------------------------------------------

TEST(TiledDecimal, AddsNumbersAsWritten) {
    EXPECT_NE(0.3 - 5.0 + 5.0, 0.3);  // what binary doubles do
    EXPECT_EQ(tiled::decimalAdd(tiled::decimalSub(0.3, 5.0), 5.0), 0.3);
    EXPECT_EQ(tiled::decimalSub(0.3, 5.0), -4.7);
    EXPECT_EQ(tiled::decimalMul(2969.0, 0.1), 296.9);
    bool exact = false;
    EXPECT_EQ(tiled::decimalDiv(296.9, 0.1, exact), 2969.0);  // 296.9 / 0.1 is 2968.9999999999995
    EXPECT_TRUE(exact);
    EXPECT_EQ(tiled::significantDigits(2300.0), 2);
    EXPECT_EQ(tiled::significantDigits(123.457), 6);
    EXPECT_EQ(tiled::significantDigits(0.1 + 0.2), 17);
}

// ---- geometry against hand-worked numbers -------------------------------

TEST(TiledImport, FlipsYAboutTheMapsBottomEdge) {
    // y_world = (160 px − y) · 0.25 m: the map's bottom-left corner is the origin.
    const LevelDef level = import(map(layer("spawns", R"({"id": 1, "x": 30, "y": 20, "point": true,
        "properties": [{"name": "heading_deg", "type": "float", "value": 90}]})")));
    ASSERT_EQ(level.spawns.size(), 1u);
    EXPECT_EQ(level.spawns[0].position.x, 7.5);    // 30 · 0.25
    EXPECT_EQ(level.spawns[0].position.y, 35.0);   // (160 − 20) · 0.25
    EXPECT_EQ(level.spawns[0].heading_deg, 90.0);  // north: up in Tiled too
}

TEST(TiledImport, TurnsRectanglesAboutTheirTopLeftCorner) {
    // x 100, y 40, 40 x 20 px turned 30° clockwise on screen about (100, 40):
    // centre = (100 + 20·cos30 − 10·sin30, 40 + 20·sin30 + 10·cos30) px
    //        = (112.320508075688772, 58.660254037844386) px;
    // world  = (28.080127018922193, (160 − 58.660254037844386) · 0.25 = 25.334936490538903) m.
    const LevelDef level = import(map(layer("regions", R"({"id": 3, "x": 100, "y": 40, "width": 40, "height": 20,
        "rotation": 30, "properties": [{"name": "surface", "type": "string", "value": "mud"}]})") + "," + kSpawn));
    ASSERT_EQ(level.regions.size(), 1u);
    const LevelShape& s = level.regions[0].shape;
    ASSERT_EQ(s.kind, ShapeKind::Rect);
    EXPECT_NEAR(s.center.x, 28.080127018922193, 1e-12);
    EXPECT_NEAR(s.center.y, 25.334936490538903, 1e-12);
    EXPECT_EQ(s.size.x, 10.0);
    EXPECT_EQ(s.size.y, 5.0);
    EXPECT_EQ(s.angle_deg, -30.0);  // clockwise on screen is clockwise in the world: −30° counter-clockwise
}

TEST(TiledExport, PutsATurnedRectanglesCornerWhereTiledTurnsIt) {
    // Centre (10, 20) m, 4 x 2 m, turned 90° counter-clockwise: it covers
    // x 9..11, y 18..22. At 1 m a pixel in a 100 px map: x 9..11 px, y 78..82 px.
    // Tiled turns −90° (counter-clockwise on screen) about the corner, so the
    // corner is where the width starts going up the screen: (9, 82).
    LevelDef level;
    level.surfaces = builtinSurfaces();
    LevelRegion r;
    r.surface = level.findSurface("mud");
    r.shape.kind = ShapeKind::Rect;
    r.shape.center = {10, 20};
    r.shape.size = {4, 2};
    r.shape.angle_deg = 90;
    level.regions.push_back(r);
    level.spawns.push_back({{50, 50}, 0});
    const std::string tmj = exportTiledMap(level, {1.0, 100});
    const json o = exportedObject(tmj, 1);
    EXPECT_NEAR(o["x"].get<double>(), 9.0, 1e-12);
    EXPECT_NEAR(o["y"].get<double>(), 82.0, 1e-12);
    EXPECT_EQ(o["width"], 4.0);
    EXPECT_EQ(o["height"], 2.0);
    EXPECT_EQ(o["rotation"], -90.0);
    EXPECT_EQ(property(o, "center_x")["value"], 10.0);
    EXPECT_EQ(property(o, "center_y")["value"], 20.0);
    // And back, exactly.
    EXPECT_TRUE(importTiledMap(tmj, "x.tmj") == level);
}

TEST(TiledExport, WritesAKnownObject) {
    LevelDef level;
    level.name = "One pit";
    level.surfaces = builtinSurfaces();
    level.default_surface = level.findSurface("grass");
    LevelRegion pit;
    pit.name = "mud pit";
    pit.surface = level.findSurface("mud");
    pit.shape.kind = ShapeKind::Circle;
    pit.shape.center = {10, 4};
    pit.shape.radius = 2;
    pit.has_slope = true;
    pit.slope = {5, 180};
    pit.notes = {{"_why", "\"soft\""}};
    level.regions.push_back(pit);
    level.spawns.push_back({{3, 3.5}, 45});
    // 0.5 m a pixel, 10 px tiles: 12 m reach -> 24 px -> 3 columns; 6 m -> 12 px -> 2 rows, 20 px high.
    const json doc = json::parse(exportTiledMap(level, {0.5, 10}));
    EXPECT_EQ(doc["width"], 3);
    EXPECT_EQ(doc["height"], 2);
    EXPECT_EQ(doc["tilewidth"], 10);
    EXPECT_EQ(doc["orientation"], "orthogonal");
    EXPECT_EQ(doc["backgroundcolor"], "#50963c") << "grass's colour";
    EXPECT_EQ(doc["layers"][0]["name"], "regions");
    EXPECT_EQ(doc["layers"][0]["draworder"], "index");
    const json expected_pit = json::parse(R"({
        "id": 1, "name": "mud pit", "type": "", "ellipse": true, "visible": true,
        "x": 16.0, "y": 8.0, "width": 8.0, "height": 8.0, "rotation": 0.0,
        "properties": [
          {"name": "_why", "type": "string", "value": "\"soft\""},
          {"name": "downhill_deg", "type": "float", "value": 180.0},
          {"name": "grade_deg", "type": "float", "value": 5.0},
          {"name": "surface", "type": "string", "value": "mud"}]})");
    EXPECT_EQ(doc["layers"][0]["objects"][0], expected_pit);  // x = (10 − 2)/0.5, y = 20 − (4 + 2)/0.5
    const json expected_spawn = json::parse(R"({
        "id": 2, "name": "", "type": "", "point": true, "visible": true,
        "x": 6.0, "y": 13.0, "width": 0.0, "height": 0.0, "rotation": 0.0,
        "properties": [{"name": "heading_deg", "type": "float", "value": 45.0}]})");
    EXPECT_EQ(doc["layers"][3]["name"], "spawns");
    EXPECT_EQ(doc["layers"][3]["objects"][0], expected_spawn);  // y = 20 − 3.5/0.5
    const json props = doc["properties"];
    EXPECT_EQ(props, json::parse(R"([
        {"name": "default_surface", "type": "string", "value": "grass"},
        {"name": "metres_per_pixel", "type": "float", "value": 0.5},
        {"name": "name", "type": "string", "value": "One pit"}])"));
}

// ---- round trips ----------------------------------------------------------

TEST(TiledRoundTrip, EveryBundledLevelComesBackEqual) {
    for (const std::string& name : bundledLevelNames()) {
        for (const TiledExportOptions& options : {TiledExportOptions{}, TiledExportOptions{1.0, 16},
                                                  TiledExportOptions{0.25, 32}, TiledExportOptions{0.05, 64}}) {
            SCOPED_TRACE(name + " at " + std::to_string(options.metres_per_pixel) + " m/px");
            const LevelDef original = loadLevel(name);
            std::vector<LoadError> warnings;
            const std::string tmj = exportTiledMap(original, options, &warnings);
            for (const LoadError& w : warnings) ADD_FAILURE() << w.what();
            const LevelDef back = importTiledMap(tmj, name + ".tmj");
            EXPECT_TRUE(back == original);
            EXPECT_EQ(exportTiledMap(back, options), tmj) << "the same level, the same bytes";
        }
    }
}

TEST(TiledRoundTrip, SlidingAdhesionComesBack) {
    // Issue 10's optional surface key, on a surface of the level's own and on
    // a built-in one it overrides; the map carries the "surfaces" table as
    // the level format's JSON text.
    const char* text = R"({"format": "traction-level", "version": 1, "name": "Slides",
      "surfaces": {"setts": {"adhesion": 0.7, "sliding_adhesion": 0.52, "color": [120, 110, 100]},
                   "ice": {"sliding_adhesion": 0.05}},
      "regions": [{"surface": "setts", "rect": {"center": [10, 10], "size": [8, 8]}},
                  {"surface": "ice", "circle": {"center": [30, 10], "radius": 4}}],
      "spawns": [{"position": [0, 0], "heading_deg": 0}]})";
    const LevelDef original = loadLevelText(text, "slides.json");
    const LevelDef back = importTiledMap(exportTiledMap(original), "slides.tmj");
    EXPECT_TRUE(back == original);
    const auto sliding = [&](const char* name) {
        return back.surfaces.at(static_cast<std::size_t>(back.findSurface(name))).sliding_adhesion;
    };
    EXPECT_EQ(sliding("setts"), 0.52);
    EXPECT_EQ(sliding("ice"), 0.05);
}

TEST(TiledRoundTrip, NotesEverywhereComeBack) {
    const LevelDef original = loadLevelText(kNotedLevel, "noted.json");
    const LevelDef back = importTiledMap(exportTiledMap(original), "noted.tmj");
    EXPECT_TRUE(back == original);
    EXPECT_EQ(back.notes.at(0).key, "_about");
    EXPECT_EQ(back.regions.at(0).notes.at(0).key, "_circle._inside");  // sorted, as the loader sorts them
    EXPECT_EQ(back.surface_notes.size(), 2u);
}

TEST(TiledRoundTrip, AMovedRectangleTakesItsNewPlaceWithAWarning) {
    LevelDef level = loadLevelText(kNotedLevel, "noted.json");
    json doc = json::parse(exportTiledMap(level));
    json& rect = doc["layers"][0]["objects"][1];  // the turned rect, centre (30.3, 20.7)
    rect["x"] = rect["x"].get<double>() + 10.0;   // 1 m east at 10 px a metre
    std::vector<LoadError> warnings;
    const LevelDef back = importTiledMap(doc.dump(), "moved.tmj", {}, &warnings);
    EXPECT_NEAR(back.regions[1].shape.center.x, 31.3, 1e-9);
    EXPECT_NEAR(back.regions[1].shape.center.y, 20.7, 1e-9);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(std::string(warnings[0].what()),
              "moved.tmj: /layers/0/objects/1: object 2 in layer \"regions\": center_x, center_y [30.3, 20.7] are "
              "not the rectangle's centre [31.3, 20.7] (moved in Tiled?): the rectangle's geometry is used");
}

TEST(TiledExport, WarnsOfWhatTmxWouldRound) {
    LevelDef level = loadLevelText(kNotedLevel, "noted.json");
    level.walls[1].points[1] = {25.1234567, 30};
    std::vector<LoadError> warnings;
    exportTiledMap(level, {}, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].where(), "/walls/1");
    EXPECT_EQ(warnings[0].detail(),
              "a point's x 51.234567 has more than 6 significant digits: Tiled writes it to .tmx as 51.2346");
}

// ---- what Tiled draws, traction paints ----------------------------------

TEST(TiledImport, PaintsATopDownLayerInTheOrderTiledDrawsIt) {
    // Tiled draws a "topdown" layer's objects by y: the object lower on the
    // screen is on top, whatever its place in the list.
    const std::string regions = layer("regions", R"(
        {"id": 1, "x": 0, "y": 50, "width": 10, "height": 10, "properties": [{"name": "surface", "type": "string", "value": "mud"}]},
        {"id": 2, "x": 0, "y": 10, "width": 10, "height": 10, "properties": [{"name": "surface", "type": "string", "value": "ice"}]},
        {"id": 3, "x": 0, "y": 50, "width": 10, "height": 10, "properties": [{"name": "surface", "type": "string", "value": "dirt"}]})",
                                      "topdown");
    const LevelDef level = import(map(regions + "," + kSpawn));
    ASSERT_EQ(level.regions.size(), 3u);
    EXPECT_EQ(level.surfaces[static_cast<std::size_t>(level.regions[0].surface)].name, "ice");
    EXPECT_EQ(level.surfaces[static_cast<std::size_t>(level.regions[1].surface)].name, "mud");
    EXPECT_EQ(level.surfaces[static_cast<std::size_t>(level.regions[2].surface)].name, "dirt");
}

TEST(TiledImport, ReadsGroupsOffsetsTypesAndOrder) {
    // A group "track" of layers with their own names holds regions by type;
    // the group's offset moves them; checkpoints cross in their "order".
    const std::string text = map(R"({"type": "group", "name": "track", "offsetx": 8, "offsety": -4, "layers": [
        {"type": "objectgroup", "name": "mud patches", "objects": [
          {"id": 1, "type": "region", "x": 0, "y": 100, "width": 8, "height": 8, "ellipse": true,
           "properties": [{"name": "surface", "type": "string", "value": "mud"}]}]}]},
      )" + layer("checkpoints", R"(
        {"id": 5, "x": 40, "y": 60, "polyline": [{"x": 0, "y": 0}, {"x": 20, "y": 0}], "properties": [{"name": "order", "type": "int", "value": 2}]},
        {"id": 6, "x": 40, "y": 20, "polyline": [{"x": 0, "y": 0}, {"x": 20, "y": 0}], "properties": [{"name": "order", "type": "int", "value": 1}]})") +
                                 "," + kSpawn);
    const LevelDef level = import(text);
    ASSERT_EQ(level.regions.size(), 1u);
    EXPECT_EQ(level.regions[0].shape.kind, ShapeKind::Circle);
    EXPECT_EQ(level.regions[0].shape.center.x, 3.0);   // (8 + 0 + 4) · 0.25
    EXPECT_EQ(level.regions[0].shape.center.y, 15.0);  // (160 − (−4 + 100 + 4)) · 0.25
    EXPECT_EQ(level.regions[0].shape.radius, 1.0);
    ASSERT_EQ(level.checkpoints.size(), 2u);
    EXPECT_EQ(level.checkpoints[0].a.y, 35.0);  // object 6, order 1: (160 − 20) · 0.25
    EXPECT_EQ(level.checkpoints[1].a.y, 25.0);
}

TEST(TiledImport, TakesTheScaleFromTheOptionsOverTheMap) {
    TiledImportOptions options;
    options.metres_per_pixel = 1.0;
    const LevelDef level = importTiledMap(map(kSpawn), "map.tmj", options);
    EXPECT_EQ(level.spawns[0].position.x, 80.0);
}

TEST(TiledImport, KeepsPlainTextNotes) {
    const LevelDef level = import(map(kSpawn, R"(, {"name": "_comment", "type": "string", "value": "typed in Tiled"},
        {"name": "_weight", "type": "float", "value": 2.5})"));
    ASSERT_EQ(level.notes.size(), 2u);
    EXPECT_EQ(level.notes[0].json, "\"typed in Tiled\"");
    EXPECT_EQ(level.notes[1].json, "2.5");
}

TEST(TiledImport, WarnsOfWhatItLeavesOut) {
    std::vector<LoadError> warnings;
    const LevelDef level = import(
        map(R"({"type": "tilelayer", "name": "Tile Layer 1", "width": 2, "height": 1, "data": [0, 0]},
            {"type": "imagelayer", "name": "backdrop", "image": "sky.png"},)" +
            layer("decor", R"({"id": 20, "x": 1, "y": 1, "point": true}, {"id": 21, "x": 2, "y": 2, "point": true})") +
            "," + layer("regions", R"({"id": 22, "x": 5, "y": 5, "text": {"text": "Start here"}})") + "," + kSpawn),
        &warnings);
    EXPECT_EQ(level.regions.size(), 0u);
    ASSERT_EQ(warnings.size(), 3u) << "an empty tile layer is nothing to warn of";
    EXPECT_EQ(std::string(warnings[0].what()), "map.tmj: /layers/1: layer \"backdrop\": an image layer is a picture: not read");
    EXPECT_EQ(std::string(warnings[1].what()),
              "map.tmj: /layers/2: layer \"decor\" is not a traction layer (regions, walls, obstacles, spawns, "
              "checkpoints, driving_line) and 2 objects in it have no traction type: not read");
    EXPECT_EQ(std::string(warnings[2].what()),
              "map.tmj: /layers/3/objects/0: object 22 in layer \"regions\": a text object (\"Start here\") is a "
              "label: not read");
}

// A tileset whose tiles 0 and 1 are mud and ice and tile 2 has no surface,
// and a 4 x 2 layer of them: mud mud ice - / (tile 2, flipped) mud mud mud.
std::string tileMap(const std::string& data) {
    return R"({"type": "map", "orientation": "orthogonal", "width": 4, "height": 2, "tilewidth": 16, "tileheight": 16,
      "properties": [{"name": "metres_per_pixel", "type": "float", "value": 0.25}],
      "tilesets": [{"firstgid": 1, "name": "ground", "tilecount": 3, "tiles": [
        {"id": 0, "properties": [{"name": "surface", "type": "string", "value": "mud"},
                                 {"name": "sound", "type": "string", "value": "squelch"}]},
        {"id": 1, "properties": [{"name": "surface", "type": "string", "value": "ice"}]},
        {"id": 2, "properties": [{"name": "sound", "type": "string", "value": "crunch"}]}]}],
      "layers": [{"type": "tilelayer", "name": "ground", "width": 4, "height": 2, )" + data + R"(},
        {"type": "objectgroup", "name": "spawns", "objects": [{"id": 1, "x": 8, "y": 8, "point": true}]}]})";
}

TEST(TiledImport, PaintsTileLayersByTheirTilesSurfaces) {
    for (const std::string& data : {
             std::string(R"("data": [1, 1, 2, 0, 2147483651, 1, 1, 1])"),
             std::string(R"("encoding": "base64", "data": "AQAAAAEAAAACAAAAAAAAAAMAAIABAAAAAQAAAAEAAAA=")"),
             std::string(R"("encoding": "base64", "compression": "zlib", "data": "eJxjZGBgYARiJgYIYGZgaGCEioEwAAdUAIs=")"),
             std::string(R"("encoding": "base64", "compression": "gzip",
                            "data": "H4sIAAAAAAACA2NkYGBgBGImBghgZmBoYISKgTAAZNtPViAAAAA=")")}) {
        SCOPED_TRACE(data);
        std::vector<LoadError> warnings;
        const LevelDef level = importTiledMap(tileMap(data), "tiles.tmj", {}, &warnings);
        // Runs along each row: (row 0, cols 0-1 mud), (row 0, col 2 ice), (row 1, cols 1-3 mud).
        ASSERT_EQ(level.regions.size(), 3u);
        const LevelShape& a = level.regions[0].shape;
        EXPECT_EQ(level.surfaces[static_cast<std::size_t>(level.regions[0].surface)].name, "mud");
        EXPECT_EQ(a.kind, ShapeKind::Rect);
        EXPECT_EQ(a.center.x, 4.0);  // 16 px · 0.25
        EXPECT_EQ(a.center.y, 6.0);  // (32 − 8) px · 0.25
        EXPECT_EQ(a.size.x, 8.0);
        EXPECT_EQ(a.size.y, 4.0);
        EXPECT_EQ(level.surfaces[static_cast<std::size_t>(level.regions[1].surface)].name, "ice");
        EXPECT_EQ(level.regions[1].shape.center.x, 10.0);
        const LevelShape& c = level.regions[2].shape;
        EXPECT_EQ(c.center.x, 10.0);  // columns 1..3: 16..64 px
        EXPECT_EQ(c.center.y, 2.0);
        EXPECT_EQ(c.size.x, 12.0);
        EXPECT_EQ(level.regions[2].name, "ground");
        ASSERT_EQ(warnings.size(), 1u);
        EXPECT_EQ(std::string(warnings[0].what()),
                  "tiles.tmj: /layers/0: layer \"ground\": 1 tile has no \"surface\" property: not read");
    }
}

// ---- errors ---------------------------------------------------------------

TEST(TiledErrors, NameTheFileThePathTheObjectAndWhatWasExpected) {
    const std::string mud = R"({"name": "surface", "type": "string", "value": "mud"})";
    struct Case {
        std::string text, message;
    };
    const Case cases[] = {
        {map(layer("obstacles", R"({"id": 7, "x": 0, "y": 0, "width": 20, "height": 10, "ellipse": true})")),
         "map.tmj: /layers/0/objects/0: object 7 in layer \"obstacles\": is an ellipse of 20 x 10 px: traction has "
         "circles, not ellipses (make its width equal its height)"},
        {map(layer("obstacles", R"({"id": 8, "gid": 3, "x": 0, "y": 0, "width": 16, "height": 16})")),
         "map.tmj: /layers/0/objects/0: object 8 in layer \"obstacles\": is a tile object: traction reads shapes "
         "(rectangles, ellipses, polygons, polylines and points), not tiles"},
        {map(layer("regions", R"({"id": 2, "x": 0, "y": 0, "polyline": [{"x": 0, "y": 0}, {"x": 5, "y": 0}],
            "properties": [)" + mud + "]}")),
         "map.tmj: /layers/0/objects/0: object 2 in layer \"regions\": a polyline is not a region: a region is a "
         "polygon, a rectangle or a round ellipse"},
        {map(layer("regions", R"({"id": 2, "x": 0, "y": 0, "width": 5, "height": 5})")),
         "map.tmj: /layers/0/objects/0: object 2 in layer \"regions\": a region needs a string property \"surface\" "
         "(a surface built in or in the map property \"surfaces\")"},
        {map(layer("regions", R"({"id": 2, "x": 0, "y": 0, "width": 5, "height": 5,
            "properties": [{"name": "surface", "type": "string", "value": "lava"}]})")),
         "map.tmj: /layers/0/objects/0/properties/0: object 2 in layer \"regions\": property \"surface\": unknown "
         "surface \"lava\" (not built in and not in the map property \"surfaces\")"},
        {map(layer("obstacles", R"({"id": 4, "x": 0, "y": 0, "width": 5, "height": 5,
            "properties": [{"name": "mas", "type": "float", "value": 4}]})")),
         "map.tmj: /layers/0/objects/0/properties/0: object 4 in layer \"obstacles\": property \"mas\": unknown "
         "property \"mas\" (an obstacle reads mass, friction, ground_friction, restitution, center_x and center_y; "
         "a property whose name starts with _ is kept as a note)"},
        {map(layer("obstacles", R"({"id": 4, "x": 0, "y": 0, "width": 5, "height": 5,
            "properties": [{"name": "mass", "type": "string", "value": "heavy"}]})")),
         "map.tmj: /layers/0/objects/0/properties/0: object 4 in layer \"obstacles\": property \"mass\": expected a "
         "number (a float or int property), got a string property (\"heavy\")"},
        {map(layer("regions", R"({"id": 9, "type": "spawn", "x": 0, "y": 0, "point": true})")),
         "map.tmj: /layers/0/objects/0: object 9 in layer \"regions\": has type \"spawn\" in a layer of regions: "
         "move it to a spawns layer or clear its type"},
        {map(layer("spawns", R"({"id": 9, "x": 0, "y": 0, "width": 4, "height": 4})")),
         "map.tmj: /layers/0/objects/0: object 9 in layer \"spawns\": a rectangle is not a spawn: a spawn is a point"},
        {map(layer("checkpoints", R"({"id": 3, "x": 0, "y": 0, "polyline": [{"x": 0, "y": 0}, {"x": 5, "y": 0}, {"x": 5, "y": 5}]})")),
         "map.tmj: /layers/0/objects/0: object 3 in layer \"checkpoints\": a checkpoint is a polyline of 2 points, got 3"},
        {map(layer("checkpoints", R"({"id": 3, "x": 0, "y": 0, "polyline": [{"x": 0, "y": 0}, {"x": 5, "y": 0}],
              "properties": [{"name": "order", "type": "int", "value": 1}]},
            {"id": 4, "x": 0, "y": 9, "polyline": [{"x": 0, "y": 0}, {"x": 5, "y": 0}]})")),
         "map.tmj: /layers/0/objects/1: object 4 in layer \"checkpoints\": has no \"order\" property, but object 3 in "
         "layer \"checkpoints\" has one: give every checkpoint its order, or none"},
        {map(layer("driving_line", R"({"id": 3, "x": 0, "y": 0, "polygon": [{"x": 0, "y": 0}, {"x": 50, "y": 0}, {"x": 50, "y": 50}]})")),
         "map.tmj: /layers/0/objects/0: object 3 in layer \"driving_line\": the driving line needs a float property "
         "\"corner_radius\" (m)"},
        {map(layer("regions", R"({"id": 3, "template": "pit.tx", "x": 0, "y": 0})")),
         "map.tmj: /layers/0/objects/0: object 3 in layer \"regions\": is a template instance: detach it in Tiled, or "
         "export with tiled --export-map --detach-templates"},
        {map(R"({"type": "tilelayer", "name": "ground", "width": 2, "height": 1, "data": [0, 5]})"),
         "map.tmj: /layers/0/data: layer \"ground\": tile 5 is in no tileset of the map"},
        {map(R"({"type": "tilelayer", "name": "ground", "width": 2, "height": 1, "data": [0, 5, 1]})"),
         "map.tmj: /layers/0/data: layer \"ground\": has 3 tiles for its 2 cells"},
        {map(R"({"type": "tilelayer", "name": "ground", "width": 2, "height": 1, "data": "AQ==", "encoding": "base64",
                 "compression": "zstd"})"),
         "map.tmj: /layers/0/data: layer \"ground\": zstd-compressed tile data is not read: choose CSV or Base64 "
         "(zlib) as the Tile Layer Format in Map > Map Properties"},
        {R"({"type": "map", "orientation": "orthogonal", "width": 2, "height": 1, "tilewidth": 8, "tileheight": 8,
             "properties": [{"name": "metres_per_pixel", "type": "float", "value": 1}],
             "tilesets": [{"firstgid": 1, "source": "ground.tsx"}],
             "layers": [{"type": "tilelayer", "name": "ground", "width": 2, "height": 1, "data": [1, 1]}]})",
         "map.tmj: /layers/0/data: layer \"ground\": its tiles come from the external tileset \"ground.tsx\" "
         "(/tilesets/0), which is not read: embed it in the map (the tileset's Embed Tileset button, or tiled "
         "--export-map --embed-tilesets json MAP.tmx MAP.tmj)"},
        {map(kSpawn, R"(, {"name": "surfaces", "type": "string", "value": "{\"goo\": {\"adhesion\": \"low\"}}"})"),
         "map.tmj: /properties/1: map property \"surfaces\": /goo/adhesion: expected a number, got a string"},
        {map(kSpawn, R"(, {"name": "surfaces", "type": "string", "value": "{\"goo\": "})"),
         "map.tmj: /properties/1: map property \"surfaces\": 1:9: not valid JSON: syntax error while parsing value - "
         "unexpected end of input; expected '[', '{', or a literal"},
        {map(kSpawn, R"(, {"name": "default_surface", "type": "string", "value": "lava"})"),
         "map.tmj: /properties/1: the map: property \"default_surface\": unknown surface \"lava\" (not built in and "
         "not in the map property \"surfaces\")"},
        {R"({"type": "map", "orientation": "isometric", "layers": []})",
         "map.tmj: /orientation: only orthogonal maps are read, got \"isometric\""},
        {R"({"type": "map", "orientation": "orthogonal", "infinite": true, "layers": []})",
         "map.tmj: /infinite: an infinite map has no bottom edge to put the world's origin on: untick Infinite in "
         "Map > Map Properties"},
        {R"({"type": "tileset", "name": "trees"})", "map.tmj: /type: expected \"map\" (a Tiled map), got \"tileset\""},
        {R"({"type": "map", "orientation": "orthogonal", "width": 1, "height": 1, "tilewidth": 1, "tileheight": 1, "layers": []})",
         "map.tmj: /properties: the map has no float property \"metres_per_pixel\" saying how many metres a pixel is "
         "(Map > Map Properties; or give --metres-per-pixel)"},
        {"<?xml version=\"1.0\"?>\n<map/>",
         "map.tmj: a .tmx (XML) map is not read; convert it to JSON with Tiled first: QT_QPA_PLATFORM=offscreen "
         "tiled --export-map json MAP.tmx MAP.tmj"},
        {"{\"type\": \"map\",}", "map.tmj: 1:16: not valid JSON: syntax error while parsing object key - unexpected '}'; expected string literal"},
        {map(""), "map.tmj: /layers: a level needs at least one spawn: put a point object in a layer named spawns"},
    };
    for (const Case& c : cases) EXPECT_EQ(importError(c.text), c.message);
}

TEST(TiledErrors, LevelChecksNameTheTiledObjects) {
    // A spawn 1 m from a wall: validateLevel's message, pointed at both objects.
    const std::string text = map(layer("walls", R"({"id": 12, "x": 0, "y": 100,
        "polyline": [{"x": 0, "y": 0}, {"x": 100, "y": 0}]})") + "," +
                                 layer("spawns", R"({"id": 30, "x": 50, "y": 96, "point": true})"));
    EXPECT_EQ(importError(text),
              "map.tmj: /layers/1/objects/0: object 30 in layer \"spawns\": is 1 m from wall /walls/0 (object 12 in "
              "layer \"walls\"); a spawn needs 2.5 m of clearance (the level's /spawns/0/position)");
    const std::string crossed = map(layer("regions", R"({"id": 5, "x": 0, "y": 0,
        "polygon": [{"x": 0, "y": 0}, {"x": 40, "y": 40}, {"x": 40, "y": 0}, {"x": 0, "y": 40}],
        "properties": [{"name": "surface", "type": "string", "value": "mud"}]})") + "," + kSpawn);
    EXPECT_EQ(importError(crossed),
              "map.tmj: /layers/0/objects/0: object 5 in layer \"regions\": crosses itself: edge 0 (points 0 to 1) "
              "meets edge 2 (points 2 to 3) (the level's /regions/0/polygon)");
    TiledImportOptions unchecked;
    unchecked.validate = false;
    EXPECT_EQ(importTiledMap(crossed, "map.tmj", unchecked).regions.size(), 1u);
}

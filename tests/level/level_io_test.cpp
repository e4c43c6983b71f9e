// Loading: the issue's example verbatim, defaults, surface overrides and
// additions, bundled names.
#include <gtest/gtest.h>

#include "traction/level_io.hpp"

using namespace traction;

namespace {

std::string dataFile(const std::string& name) {
    return std::string(TRACTION_LEVEL_TEST_DATA_DIR) + "/" + name;
}

std::string level(const std::string& members) {
    return R"({"format": "traction-level", "version": 1, "spawns": [{"position": [0, 0]}])" +
           std::string(members.empty() ? "" : ", ") + members + "}";
}

const SurfaceDef& surface(const LevelDef& l, const std::string& name) {
    const int i = l.findSurface(name);
    EXPECT_GE(i, 0) << name;
    return l.surfaces.at(static_cast<std::size_t>(i < 0 ? 0 : i));
}

}  // namespace

TEST(LevelIo, IssueExampleLoadsAsWritten) {
    const LevelDef l = loadLevelFile(dataFile("issue_example.json"));
    EXPECT_EQ(l.name, "Frozen lake");
    EXPECT_EQ(l.surfaces[static_cast<std::size_t>(l.default_surface)].name, "snow");
    ASSERT_EQ(l.surfaces.size(), builtinSurfaces().size() + 1);
    EXPECT_EQ(l.surfaces.back().name, "slush");
    EXPECT_DOUBLE_EQ(l.surfaces.back().adhesion, 0.3);
    EXPECT_DOUBLE_EQ(l.surfaces.back().rolling_resistance, 0.05);
    EXPECT_EQ(l.surfaces.back().sink_drag_per_mps, 0.0);

    ASSERT_EQ(l.regions.size(), 4u);
    EXPECT_EQ(l.regions[0].shape.kind, ShapeKind::Polygon);
    EXPECT_EQ(l.regions[0].shape.points.size(), 4u);
    EXPECT_EQ(l.regions[1].shape.kind, ShapeKind::Circle);
    EXPECT_EQ(l.regions[1].shape.center, (Vec2{120, 60}));
    EXPECT_EQ(l.regions[1].shape.radius, 35.0);
    EXPECT_EQ(l.surfaces[static_cast<std::size_t>(l.regions[1].surface)].name, "ice");
    EXPECT_EQ(l.regions[2].shape.kind, ShapeKind::Rect);
    EXPECT_EQ(l.regions[2].shape.size, (Vec2{20, 8}));
    EXPECT_EQ(l.regions[2].shape.angle_deg, 30.0);
    EXPECT_FALSE(l.regions[2].has_slope);
    EXPECT_TRUE(l.regions[3].has_slope);
    EXPECT_EQ(l.regions[3].slope.grade_deg, 6.0);
    EXPECT_EQ(l.regions[3].slope.downhill_deg, 270.0);

    ASSERT_EQ(l.walls.size(), 1u);
    EXPECT_TRUE(l.walls[0].loop);
    EXPECT_EQ(l.walls[0].points.size(), 4u);
    ASSERT_EQ(l.obstacles.size(), 1u);
    EXPECT_EQ(l.obstacles[0].mass_kg, 30.0);
    EXPECT_EQ(l.obstacles[0].shape.radius, 0.4);
    ASSERT_EQ(l.spawns.size(), 1u);
    EXPECT_EQ(l.spawns[0].position, (Vec2{10, 6}));
    ASSERT_EQ(l.checkpoints.size(), 1u);
    EXPECT_EQ(l.checkpoints[0].b, (Vec2{150, 12}));
    EXPECT_TRUE(l.driving_line.points.empty());
}

TEST(LevelIo, Defaults) {
    const LevelDef l = loadLevelText(
        level(R"("regions": [{"surface": "mud", "rect": {"center": [5, 5], "size": [2, 2]}}],
                 "obstacles": [{"rect": {"center": [50, 50], "size": [1, 1]}}],
                 "walls": [{"points": [[-50, -50], [50, -50]]}])"),
        "d.json");
    EXPECT_EQ(l.name, "");
    EXPECT_EQ(l.surfaces[static_cast<std::size_t>(l.default_surface)].name, "asphalt");
    EXPECT_EQ(l.surfaces.size(), builtinSurfaces().size());
    EXPECT_EQ(l.regions[0].shape.angle_deg, 0.0);
    EXPECT_EQ(l.regions[0].name, "");
    EXPECT_FALSE(l.walls[0].loop);
    const LevelObstacle& o = l.obstacles[0];
    EXPECT_EQ(o.mass_kg, 0.0);  // static
    EXPECT_EQ(o.friction, 0.5);
    EXPECT_EQ(o.ground_friction, 0.5);
    EXPECT_EQ(o.restitution, 0.1);
    EXPECT_EQ(l.spawns[0].heading_deg, 0.0);
    EXPECT_TRUE(l.checkpoints.empty());
}

TEST(LevelIo, SurfacesOverrideAddAndInherit) {
    const LevelDef l = loadLevelText(
        level(R"("surfaces": {
                   "_comment": "keys starting with _ are comments here too",
                   "ice": {"adhesion": 0.05},
                   "powder": {"base": "snow", "adhesion": 0.15, "sink_drag_per_mps": 0.004},
                   "lava": {"adhesion": 0.9, "color": [255, 80, 0]}
                 },
                 "default_surface": "powder")"),
        "s.json");
    // An override stays in its built-in slot and keeps the keys it does not give.
    const SurfaceDef& ice = surface(l, "ice");
    EXPECT_EQ(l.findSurface("ice"), 8);
    EXPECT_EQ(ice.adhesion, 0.05);
    EXPECT_EQ(ice.rolling_resistance, findBuiltinSurface("ice")->rolling_resistance);
    EXPECT_EQ(ice.color, findBuiltinSurface("ice")->color);
    // Additions follow the built-ins, sorted by name; "base" copies a built-in.
    EXPECT_EQ(l.surfaces.size(), builtinSurfaces().size() + 2);
    EXPECT_EQ(l.surfaces[11].name, "lava");
    EXPECT_EQ(l.surfaces[12].name, "powder");
    const SurfaceDef& powder = surface(l, "powder");
    EXPECT_EQ(powder.rolling_resistance, findBuiltinSurface("snow")->rolling_resistance);
    EXPECT_EQ(powder.sink_drag_per_mps, 0.004);
    EXPECT_EQ(l.default_surface, 12);
    const SurfaceDef& lava = surface(l, "lava");
    EXPECT_EQ(lava.color, (Rgb{255, 80, 0}));
    EXPECT_EQ(lava.rolling_resistance, 0.015);  // a new surface's default
}

TEST(LevelIo, CommentsAnywhere) {
    EXPECT_NO_THROW(loadLevelText(
        level(R"("_comment": "top", "regions": [{"_note": "r", "surface": "ice",
                 "circle": {"_why": "c", "center": [0, 0], "radius": 1}}],
                 "driving_line": {"_comment": "corners", "points": [[0, 0], [100, 0], [100, 100]], "corner_radius": 5})"),
        "c.json"));
}

TEST(LevelIo, DrivingLine) {
    const LevelDef l = loadLevelText(
        level(R"("driving_line": {"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "corner_radius": 20})"),
        "l.json");
    EXPECT_EQ(l.driving_line.points.size(), 4u);
    EXPECT_EQ(l.driving_line.corner_radius, 20.0);
}

TEST(LevelIo, BundledNamesAndPaths) {
    for (const std::string& name : bundledLevelNames()) {
        const LevelDef by_name = loadLevel(name);
        EXPECT_FALSE(by_name.name.empty()) << name;
    }
    EXPECT_EQ(loadLevel(dataFile("issue_example.json")).name, "Frozen lake");
    try {
        loadLevel("atlantis");
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(e.file(), "atlantis.json");
        EXPECT_NE(std::string(e.what()).find("no bundled level of that name"), std::string::npos);
        // It names every folder it looked in (data_paths.hpp).
        for (const auto& dir : dataDirs()) EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << dir;
    }
}

TEST(LevelIo, ValidateLevelBuiltInCode) {
    LevelDef l;
    l.surfaces = builtinSurfaces();
    l.spawns.push_back({{0, 0}, 0});
    LevelRegion r;
    r.shape.kind = ShapeKind::Polygon;
    r.shape.points = {{0, 0}, {1, 0}};
    l.regions.push_back(r);
    try {
        validateLevel(l, "code");
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), "code: /regions/0/polygon: needs at least 3 points, got 2");
    }
    l.regions[0].shape.points.push_back({0, 1});
    EXPECT_NO_THROW(validateLevel(l, "code"));
}

// Bad level input: each error names the file and the JSON path (or
// line:column), checked to the letter.
#include <gtest/gtest.h>

#include "traction/level_io.hpp"

using namespace traction;

namespace {

std::string dataFile(const std::string& name) {
    return std::string(TRACTION_LEVEL_TEST_DATA_DIR) + "/" + name;
}

// The error that loading `text` as "bad.json" throws, as `traction check` prints it.
std::string errorOf(const std::string& text) {
    try {
        loadLevelText(text, "bad.json");
    } catch (const LoadError& e) {
        EXPECT_EQ(e.file(), "bad.json");
        return e.what();
    }
    ADD_FAILURE() << "no error for: " << text;
    return "";
}

const char* const kSquare = R"([{"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "loop": true}])";

// A valid level around `members`: by default a 100 m walled square with a
// spawn in the middle.
std::string level(const std::string& members, const std::string& spawns = R"([{"position": [50, 50]}])",
                  const std::string& walls = kSquare) {
    return R"({"format": "traction-level", "version": 1, "walls": )" + walls + R"(, "spawns": )" + spawns +
           (members.empty() ? "" : ", ") + members + "}";
}

std::string region(const std::string& body) { return level(R"("regions": [)" + body + "]"); }

}  // namespace

TEST(LevelErrors, TheBaseLevelIsValid) { EXPECT_NO_THROW(loadLevelText(level(""), "ok.json")); }

TEST(LevelErrors, UnknownSurface) {
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "circle": {"center": [1, 1], "radius": 1}}, {"surface": "lava", "circle": {"center": [1, 1], "radius": 1}})")),
              "bad.json: /regions/1/surface: unknown surface \"lava\" (not built in and not under \"surfaces\")");
    EXPECT_EQ(errorOf(level(R"("default_surface": "lava")")),
              "bad.json: /default_surface: unknown surface \"lava\" (not built in and not under \"surfaces\")");
}

TEST(LevelErrors, AHugeButFiniteNumberIsRefusedByItsSize) {
    EXPECT_EQ(errorOf(level(R"("surfaces": {"tarmac": {"adhesion": 1e308}})")),
              "bad.json: /surfaces/tarmac/adhesion: must be within ±1e+300, got 1e+308");
}

TEST(LevelErrors, PolygonWithTooFewPoints) {
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polygon": [[0, 0], [10, 0]]})")),
              "bad.json: /regions/0/polygon: needs at least 3 points, got 2");
}

TEST(LevelErrors, SelfIntersectingPolygon) {
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polygon": [[0, 0], [10, 10], [10, 0], [0, 10]]})")),
              "bad.json: /regions/0/polygon: crosses itself: edge 0 (points 0 to 1) meets edge 2 "
              "(points 2 to 3)");
    // Folding back along itself is crossing too.
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polygon": [[0, 0], [10, 0], [5, 0], [5, 5]]})")),
              "bad.json: /regions/0/polygon: crosses itself: edge 0 (points 0 to 1) meets edge 1 "
              "(points 1 to 2)");
}

TEST(LevelErrors, RepeatedPolygonPoints) {
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polygon": [[0, 0], [10, 0], [10, 0], [0, 10]]})")),
              "bad.json: /regions/0/polygon/2: is the same point as the one before it [10, 0]");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polygon": [[0, 0], [10, 0], [0, 10], [0, 0]]})")),
              "bad.json: /regions/0/polygon/3: repeats the first point; a polygon closes itself, leave it out");
}

TEST(LevelErrors, NegativeRadiusOrSize) {
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "circle": {"center": [5, 5], "radius": -3}})")),
              "bad.json: /regions/0/circle/radius: must be > 0, got -3");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "circle": {"center": [5, 5], "radius": 0}})")),
              "bad.json: /regions/0/circle/radius: must be > 0, got 0");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "rect": {"center": [5, 5], "size": [-2, 4]}})")),
              "bad.json: /regions/0/rect/size/0: must be > 0, got -2");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "rect": {"center": [5, 5], "size": [2, -0.5]}})")),
              "bad.json: /regions/0/rect/size/1: must be > 0, got -0.5");
    // An obstacle's size has a minimum of its own: that is the message.
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": -0.4}}])")),
              "bad.json: /obstacles/0/circle/radius: must be within [0.05, 20000], got -0.4");
    // A denormal region radius means nothing (issue 24: 1e-320 was accepted).
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "circle": {"center": [5, 5], "radius": 1e-320}})")),
              "bad.json: /regions/0/circle/radius: must be at least 1e-09 (smaller means nothing here), got 1e-320");
}

TEST(LevelErrors, SpawnInsideAWall) {
    // 1.5 m from the west wall of the square.
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 50]}, {"position": [1.5, 40]}])")),
              "bad.json: /spawns/1/position: is 1.5 m from wall /walls/0; a spawn needs 2.5 m of clearance");
    // Near an open chain inside the square.
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 21]}])",
                            R"([{"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "loop": true},
                                 {"points": [[20, 20], [80, 20]]}])")),
              "bad.json: /spawns/0/position: is 1 m from wall /walls/1; a spawn needs 2.5 m of clearance");
    // Inside a closed block of houses within the outer wall.
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 50]}])",
                            R"([{"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "loop": true},
                                 {"points": [[30, 30], [70, 30], [70, 70], [30, 70]], "loop": true}])")),
              "bad.json: /spawns/0/position: is inside the closed wall /walls/1");
}

TEST(LevelErrors, SpawnInsideOrAgainstAnObstacle) {
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"rect": {"center": [50, 50], "size": [4, 2]}, "mass": 40}])")),
              "bad.json: /spawns/0/position: is inside obstacle /obstacles/0");
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 1}},
                                              {"circle": {"center": [52, 50], "radius": 0.5}}])")),
              "bad.json: /spawns/0/position: is 1.5 m from obstacle /obstacles/1; a spawn needs 2.5 m of "
              "clearance");
}

TEST(LevelErrors, SpawnOutsideTheWalls) {
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 50]}, {"position": [150, 50], "heading_deg": 90}])")),
              "bad.json: /spawns/1/position: is outside the walls: no loop wall encloses it");
}

TEST(LevelErrors, NoSpawn) {
    EXPECT_EQ(errorOf(level("", "[]")), "bad.json: /spawns: a level needs at least one spawn");
    EXPECT_EQ(errorOf(R"({"format": "traction-level", "version": 1})"),
              "bad.json: /spawns: required key is missing");
}

TEST(LevelErrors, CheckpointOfZeroLength) {
    EXPECT_EQ(errorOf(level(R"("checkpoints": [{"a": [10, 0], "b": [10, 20]}, {"a": [60, 40], "b": [60, 40]}])")),
              "bad.json: /checkpoints/1: has zero length: a and b are the same point [60, 40]");
    EXPECT_EQ(errorOf(level(R"("checkpoints": [{"a": [60, 40], "b": [60, 40.001]}])")),
              "bad.json: /checkpoints/0: is 0.001 m long; a checkpoint needs at least 0.01 m");
}

TEST(LevelErrors, CheckpointsThatCross) {
    EXPECT_EQ(errorOf(level(R"("checkpoints": [{"a": [10, 0], "b": [10, 20]}, {"a": [0, 10], "b": [20, 10]}])")),
              "bad.json: /checkpoints/1: crosses checkpoint 1 (/checkpoints/0); a car could cross both in one move");
}

TEST(LevelErrors, WrongFormatOrVersion) {
    EXPECT_EQ(errorOf(R"({"format": "traction-vehicle", "version": 1})"),
              "bad.json: /format: expected \"traction-level\", got \"traction-vehicle\"");
    EXPECT_EQ(errorOf(R"({"format": "traction-level", "version": 2})"),
              "bad.json: /version: unsupported version 2 (this build reads 1..1)");
    EXPECT_EQ(errorOf(R"({"format": "traction-level", "version": "1"})"),
              "bad.json: /version: expected an integer, got a string");
    EXPECT_EQ(errorOf(R"({"version": 1})"), "bad.json: /format: required key is missing");
}

TEST(LevelErrors, UnknownKey) {
    EXPECT_EQ(errorOf(level(R"("gravity": 9.81)")), "bad.json: /gravity: unknown key \"gravity\"");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "circle": {"center": [1, 1], "radius": 1, "radious": 2}})")),
              "bad.json: /regions/0/circle/radious: unknown key \"radious\"");
    EXPECT_EQ(errorOf(level(R"("surfaces": {"slush": {"adhesion": 0.3, "grip": 1}})")),
              "bad.json: /surfaces/slush/grip: unknown key \"grip\"");
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 50], "heading": 90}])")),
              "bad.json: /spawns/0/heading: unknown key \"heading\"");
    // A misspelt shape key is reported as such, not as a missing shape.
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polgon": [[0, 0], [1, 0], [0, 1]]})")),
              "bad.json: /regions/0/polgon: unknown key \"polgon\"");
}

TEST(LevelErrors, Shapes) {
    EXPECT_EQ(errorOf(region(R"({"surface": "ice"})")),
              "bad.json: /regions/0: needs a shape: \"polygon\", \"circle\" or \"rect\"");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polygon": [[0, 0], [1, 0], [0, 1]],
                                 "circle": {"center": [0, 0], "radius": 1}})")),
              "bad.json: /regions/0/circle: has both \"polygon\" and \"circle\"; give one shape");
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"polygon": [[0, 0], [1, 0], [0, 1]]}])")),
              "bad.json: /obstacles/0/polygon: an obstacle is a \"circle\" or a \"rect\", not a polygon");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "polygon": [[0, 0], [1], [0, 1]]})")),
              "bad.json: /regions/0/polygon/1: expected a point [x, y], got an array of 1");
    EXPECT_EQ(errorOf(region(R"({"surface": "ice", "circle": {"center": [0, "x"], "radius": 1}})")),
              "bad.json: /regions/0/circle/center/1: expected a number, got a string");
}

TEST(LevelErrors, Slopes) {
    EXPECT_EQ(errorOf(region(R"({"surface": "dirt", "rect": {"center": [5, 5], "size": [2, 2]},
                                 "slope": {"grade_deg": 50, "downhill_deg": 0}})")),
              "bad.json: /regions/0/slope/grade_deg: must be within [0, 45], got 50");
    EXPECT_EQ(errorOf(region(R"({"surface": "dirt", "rect": {"center": [5, 5], "size": [2, 2]},
                                 "slope": {"grade_deg": 5}})")),
              "bad.json: /regions/0/slope/downhill_deg: required key is missing");
}

TEST(LevelErrors, Walls) {
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 50]}])", R"([{"points": [[0, 0]]}])")),
              "bad.json: /walls/0/points: a wall needs at least 2 points, got 1");
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 50]}])", R"([{"points": [[0, 0], [5, 5]], "loop": true}])")),
              "bad.json: /walls/0/points: a loop needs at least 3 points, got 2");
    EXPECT_EQ(errorOf(level("", R"([{"position": [50, 50]}])",
                            R"([{"points": [[0, 0], [10, 0], [10, 0.005], [20, 20]]}])")),
              "bad.json: /walls/0/points/2: is within 0.01 m of the point before it [10, 0]");
}

TEST(LevelErrors, SurfaceValues) {
    EXPECT_EQ(errorOf(level(R"("surfaces": {"slush": {"rolling_resistance": 0.05}})")),
              "bad.json: /surfaces/slush/adhesion: required key is missing");
    EXPECT_EQ(errorOf(level(R"("surfaces": {"slush": {"adhesion": 0}})")),
              "bad.json: /surfaces/slush/adhesion: must be within (0, 2], got 0");
    EXPECT_EQ(errorOf(level(R"("surfaces": {"ice": {"rolling_resistance": 1.5}})")),
              "bad.json: /surfaces/ice/rolling_resistance: must be within [0, 1), got 1.5");
    EXPECT_EQ(errorOf(level(R"("surfaces": {"slush": {"adhesion": 0.3, "color": [10, 300, 0]}})")),
              "bad.json: /surfaces/slush/color/1: must be within [0, 255], got 300");
    EXPECT_EQ(errorOf(level(R"("surfaces": {"wet snow": {"adhesion": 0.3}})")),
              "bad.json: /surfaces/wet snow: a surface name uses letters, digits and _, got \"wet snow\"");
    EXPECT_EQ(errorOf(level(R"("surfaces": {"slush": {"base": "lava"}})")),
              "bad.json: /surfaces/slush/base: unknown built-in surface \"lava\"");
}

TEST(LevelErrors, Obstacles) {
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 1}, "mass": -1}])")),
              "bad.json: /obstacles/0/mass: must be >= 0, got -1");
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 1}, "restitution": 2}])")),
              "bad.json: /obstacles/0/restitution: must be within [0, 1], got 2");
}

TEST(LevelErrors, DrivingLine) {
    EXPECT_EQ(errorOf(level(R"("driving_line": {"points": [[0, 0], [100, 0]], "corner_radius": 20})")),
              "bad.json: /driving_line/points: needs at least 3 points, got 2");
    EXPECT_EQ(errorOf(level(R"("driving_line": {"points": [[10, 10], [90, 10], [90, 30], [10, 30]], "corner_radius": 20})")),
              "bad.json: /driving_line/points/1: the leg to corner 2 is 20 m, too short for the arcs at both "
              "ends (40 m at corner_radius 20 m)");
    EXPECT_EQ(errorOf(level(R"("driving_line": {"points": [[10, 10], [90, 10], [90, 90]], "corner_radius": 0})")),
              "bad.json: /driving_line/corner_radius: must be > 0, got 0");
}

TEST(LevelErrors, MissingFile) {
    try {
        loadLevelFile("/nonexistent/level.json");
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/level.json: cannot open: No such file or directory");
    }
}

TEST(LevelErrors, NotJsonGivesLineAndColumn) {
    // "version": 1 lacks its comma; the reader reports where it noticed: at the
    // end of the next key's string, line 4 column 8.
    const std::string file = dataFile("not_json.json");
    try {
        loadLevelFile(file);
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(e.where(), "4:8");
        const std::string prefix = file + ": 4:8: not valid JSON: syntax error while parsing object - "
                                          "unexpected string literal; expected '}'";
        EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
    EXPECT_EQ(errorOf("{\n  \"format\": \"traction-level\",\n  \"version\": 1,,\n}").rfind("bad.json: 3:16: not valid JSON: ", 0), 0u);
}

TEST(LevelErrors, BadSpawnFileUsedByTheCliTest) {
    try {
        loadLevelFile(dataFile("bad_spawn.json"));
        FAIL();
    } catch (const LoadError& e) {
        EXPECT_EQ(e.where(), "/spawns/0/position");
        EXPECT_EQ(e.detail(), "is 1 m from wall /walls/0; a spawn needs 2.5 m of clearance");
    }
}

TEST(LevelErrors, DynamicPropsMustStartApart) {
    // Issue 24: props piled on one another made one contact island.
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"circle": {"center": [20, 20], "radius": 0.5}, "mass": 5},
                                             {"circle": {"center": [20.9, 20], "radius": 0.5}, "mass": 5}])")),
              "bad.json: /obstacles/1: a dynamic prop overlaps the one at /obstacles/0 at the start; props must start apart");
    // A circle in a rotated box's corner.
    EXPECT_EQ(errorOf(level(R"("obstacles": [{"rect": {"center": [20, 20], "size": [2, 1], "angle_deg": 45}, "mass": 20},
                                             {"circle": {"center": [20.6, 20.6], "radius": 0.2}, "mass": 5}])")),
              "bad.json: /obstacles/1: a dynamic prop overlaps the one at /obstacles/0 at the start; props must start apart");
    // Apart: two rotated boxes whose bounding boxes overlap but which do not
    // touch, a cone beside a box, and a static post inside a prop (static
    // obstacles are not props).
    EXPECT_NO_THROW(loadLevelText(
        R"({"format": "traction-level", "version": 1, "spawns": [{"position": [0, 0]}], "obstacles": [
            {"rect": {"center": [20, 20], "size": [4, 0.5], "angle_deg": 45}, "mass": 20},
            {"rect": {"center": [22, 20], "size": [4, 0.5], "angle_deg": 45}, "mass": 20},
            {"circle": {"center": [30, 20], "radius": 0.25}, "mass": 4},
            {"rect": {"center": [31, 20], "size": [1, 1]}, "mass": 10},
            {"circle": {"center": [40, 40], "radius": 0.3}},
            {"circle": {"center": [40, 40], "radius": 0.5}, "mass": 5}]})",
        "apart.json"));
}

TEST(LevelErrors, BadSceneryIsRefusedAtItsPath) {
    EXPECT_EQ(errorOf(level(R"("scenery": [{"kind": "tree", "position": [1, 1]}, {"kind": "palm", "position": [1, 1]}])")),
              "bad.json: /scenery/1/kind: unknown scenery kind \"palm\" (one of tree, stand, tyre_stack, building)");
    EXPECT_EQ(errorOf(level(R"("scenery": [{"position": [1, 1]}])")), "bad.json: /scenery/0/kind: required key is missing");
    EXPECT_EQ(errorOf(level(R"("scenery": [{"kind": "tree", "position": [1, 1], "scale": 0}])")),
              "bad.json: /scenery/0/scale: must be within (0, 100], got 0");
    EXPECT_EQ(errorOf(level(R"("scenery": [{"kind": "tree", "position": [1, 1], "scale": 101}])")),
              "bad.json: /scenery/0/scale: must be within (0, 100], got 101");
    EXPECT_EQ(errorOf(level(R"("scenery": [{"kind": "tree", "position": [1, 20000]}])")),
              "bad.json: /scenery/0/position/1: must be within [-10000, 10000], got 20000");
    EXPECT_EQ(errorOf(level(R"("scenery": [{"kind": "tree", "position": [1, 1], "rotation_deg": 400}])")),
              "bad.json: /scenery/0/rotation_deg: must be within [-360, 360], got 400");
    EXPECT_EQ(errorOf(level(R"("scenery": [{"kind": "tree", "position": [1, 1], "colour": 3}])")),
              "bad.json: /scenery/0/colour: unknown key \"colour\"");
    EXPECT_EQ(errorOf(level(R"("scenery": {"kind": "tree"})")), "bad.json: /scenery: expected an array, got an object");
}

TEST(LevelErrors, BadTargetTimesAreRefusedAtTheirPath) {
    EXPECT_EQ(errorOf(level(R"("target_times": {"gold_s": 40, "silver_s": 45})")),
              "bad.json: /target_times/bronze_s: required key is missing");
    EXPECT_EQ(errorOf(level(R"("target_times": {"gold_s": 0, "silver_s": 45, "bronze_s": 50})")),
              "bad.json: /target_times/gold_s: must be within (0, 86400], got 0");
    EXPECT_EQ(errorOf(level(R"("target_times": {"gold_s": 40, "silver_s": 39.5, "bronze_s": 50})")),
              "bad.json: /target_times/silver_s: must be at least gold_s (40 s), got 39.5");
    EXPECT_EQ(errorOf(level(R"("target_times": {"gold_s": 40, "silver_s": 45, "bronze_s": 44})")),
              "bad.json: /target_times/bronze_s: must be at least silver_s (45 s), got 44");
    EXPECT_EQ(errorOf(level(R"("target_times": {"gold_s": "fast", "silver_s": 45, "bronze_s": 50})")),
              "bad.json: /target_times/gold_s: expected a number, got a string");
    EXPECT_EQ(errorOf(level(R"("target_times": {"gold_s": 40, "silver_s": 45, "bronze_s": 50, "platinum_s": 30})")),
              "bad.json: /target_times/platinum_s: unknown key \"platinum_s\"");
    EXPECT_EQ(errorOf(level(R"("target_times": {"gold_s": 40, "silver_s": 45, "bronze_s": 50, "predicted_lap_s": -1})")),
              "bad.json: /target_times/predicted_lap_s: must be within (0, 86400], got -1");
}

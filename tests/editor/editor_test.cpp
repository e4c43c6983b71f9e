// The level editor driven as a designer drives it: scripts of mouse and
// keyboard events through the real UI (headless, SDL's dummy driver), and
// the level that results compared with what was meant.
#include <SDL.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "traction/editor/editor.hpp"
#include "traction/editor/level_checks.hpp"
#include "traction/editor/level_edits.hpp"
#include "traction/editor/level_background.hpp"
#include "traction/editor/level_measure.hpp"
#include "traction/editor/level_tracks.hpp"
#include "traction/editor/level_transform.hpp"
#include "traction/editor/level_snap.hpp"
#include "traction/race.hpp"
#include "traction/race_driver.hpp"
#include "traction/speed_plan.hpp"
#include "traction/racing_line.hpp"
#include "traction/vehicle_io.hpp"
#include "frame_pace.hpp"
#include "test_run.hpp"
#include "traction/level_drivability.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_io.hpp"
#include "traction/render/image.hpp"
#include "traction/render/palette.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"

using namespace traction;
using namespace traction::editor;
namespace fs = std::filesystem;

namespace {

std::string tempDir(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("traction_editor_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

// An editor on a level, started headless, with a fixed view: 4 px/m centred
// on (100, 60), the grid's snap at 1 m, so script points land exactly.
class Session {
public:
    explicit Session(EditorDocument doc) : ed_(std::move(doc), options()) {
        std::string error;
        started_ = ed_.start(error);
        EXPECT_TRUE(started_) << error;
        if (started_) run("view 100 60 4");
    }
    explicit Session(LevelDef level) : Session(EditorDocument(std::move(level), "", "test.json")) {}

    static EditorOptions options() {
        EditorOptions o;
        o.headless = true;
        return o;
    }
    void run(const std::string& script) {
        ASSERT_TRUE(started_);
        std::string error;
        ASSERT_TRUE(ed_.runScript(script, "script", error)) << error;
    }
    std::string fails(const std::string& script) {
        std::string error;
        EXPECT_FALSE(ed_.runScript(script, "script", error)) << "the script should fail";
        return error;
    }
    const LevelDef& level() const { return ed_.document().level(); }
    std::string saved() const { return saveLevelText(level()); }
    Editor& editor() { return ed_; }

private:
    Editor ed_;
    bool started_ = false;
};

// A 200 m × 120 m walled square, one spawn, nothing painted (editor::newLevel).
LevelDef blank() { return newLevel("test"); }

// The blank level with a grass square (20, 20)–(60, 60) painted on it.
LevelDef withGrassSquare() {
    LevelDef l = blank();
    LevelRegion r;
    r.surface = l.findSurface("grass");
    r.shape.kind = ShapeKind::Polygon;
    r.shape.points = {{20, 20}, {60, 20}, {60, 60}, {20, 60}};
    l.regions.push_back(r);
    return l;
}

// A region of `surface`: a circle, or a rect turned `angle_deg`.
LevelRegion circleRegion(const LevelDef& l, const char* surface, Vec2 center, double radius) {
    LevelRegion r;
    r.surface = l.findSurface(surface);
    r.shape.kind = ShapeKind::Circle;
    r.shape.center = center;
    r.shape.radius = radius;
    return r;
}
LevelRegion rectRegion(const LevelDef& l, const char* surface, Vec2 center, Vec2 size, double angle_deg = 0.0) {
    LevelRegion r;
    r.surface = l.findSurface(surface);
    r.shape.kind = ShapeKind::Rect;
    r.shape.center = center;
    r.shape.size = size;
    r.shape.angle_deg = angle_deg;
    return r;
}

// The blank level with a dirt rect painted on it.
LevelDef withDirtRect(Vec2 center, Vec2 size, double angle_deg) {
    LevelDef l = blank();
    l.regions.push_back(rectRegion(l, "dirt", center, size, angle_deg));
    return l;
}

// The grass square with a mud patch (a circle of 4 m at (40, 40)) on it and
// the driving line over both (issue 23: the line hid the mud from clicks).
LevelDef mudUnderTheLine() {
    LevelDef l = withGrassSquare();
    LevelRegion mud;
    mud.surface = l.findSurface("mud");
    mud.shape.kind = ShapeKind::Circle;
    mud.shape.center = {40, 40};
    mud.shape.radius = 4;
    l.regions.push_back(mud);
    l.driving_line.points = {{25, 40}, {55, 40}, {55, 55}, {25, 55}};
    return l;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(EditorTools, DrawAPolygonARectAndACircleInTheChosenSurface) {
    Session s(blank());
    s.run(R"(press Surfaces
press paint mud
tool polygon
click 20 20
click 40 20
click 40 40
click 20 40
click 20 20
tool rect
drag 50 20 70 30
press Surfaces
press paint ice
tool circle
drag 100 40 105 40)");
    ASSERT_EQ(s.level().regions.size(), 3u);
    const std::string json = s.saved();
    EXPECT_TRUE(contains(json, R"({"surface": "mud", "polygon": [[20, 20], [40, 20], [40, 40], [20, 40]]})")) << json;
    EXPECT_TRUE(contains(json, R"({"surface": "mud", "rect": {"center": [60, 25], "size": [20, 10]}})")) << json;
    EXPECT_TRUE(contains(json, R"({"surface": "ice", "circle": {"center": [100, 40], "radius": 5}})")) << json;
    EXPECT_TRUE(s.editor().document().modified());
}

TEST(EditorTools, PolygonEndsWithEnterAndBackspaceTakesBackACorner) {
    Session s(blank());
    s.run(R"(tool polygon
click 20 20
click 40 20
click 33 33
key BackSpace
click 30 40
key Return)");
    ASSERT_EQ(s.level().regions.size(), 1u);
    EXPECT_EQ(s.level().regions[0].shape.points, (std::vector<Vec2>{{20, 20}, {40, 20}, {30, 40}}));
}

TEST(EditorTools, ChangeSurfaceMoveRotateAndResize) {
    Session s(withDirtRect({60, 25}, {20, 10}, 0));
    s.run(R"(tool select
click 60 25
press Surfaces
press paint gravel
drag 60 25 70 30
key ]
key [
key [)");
    const LevelShape& sh = s.level().regions[0].shape;
    EXPECT_EQ(s.level().regions[0].surface, s.level().findSurface("gravel"));
    EXPECT_EQ(sh.center, (Vec2{70, 30}));
    EXPECT_EQ(sh.angle_deg, 15.0);  // −15, +15, +15
    // Resize: back to square, then drag the corner (80, 35) out to (84, 37);
    // the opposite corner (60, 25) stays.
    s.run("key ]\ndrag 80 35 84 37");
    EXPECT_EQ(s.level().regions[0].shape.center, (Vec2{72, 31}));
    EXPECT_EQ(s.level().regions[0].shape.size, (Vec2{24, 12}));
    // Rotate with the knob: drag it round to the left of the centre (90° more).
    const double knob = 6.0 + 24.0 / 4.0;  // half the height, then 24 px at 4 px/m
    std::ostringstream turn;
    turn << "drag 72 " << 31 + knob << " " << 72 - 20 << " 31";
    s.run(turn.str());
    EXPECT_EQ(s.level().regions[0].shape.angle_deg, 90.0);
    // A circle's rim sets its radius.
    s.run("tool circle\ndrag 150 60 153 60\ntool select\ndrag 153 60 158 60");
    ASSERT_EQ(s.level().regions.size(), 2u);
    EXPECT_EQ(s.level().regions[1].shape.radius, 8.0);
}

TEST(EditorTools, DragInsertAndDeleteCorners) {
    Session s(withGrassSquare());
    s.run(R"(tool select
click 40 40
drag 60 60 70 70
drag 40 20 40 10)");
    EXPECT_EQ(s.level().regions[0].shape.points, (std::vector<Vec2>{{20, 20}, {40, 10}, {60, 20}, {70, 70}, {20, 60}}));
    // A right click on a corner deletes it; Delete deletes the selected one.
    s.run("click 40 10 right");
    EXPECT_EQ(s.level().regions[0].shape.points, (std::vector<Vec2>{{20, 20}, {60, 20}, {70, 70}, {20, 60}}));
    s.run("drag 70 70 70 70\nkey Delete");
    EXPECT_EQ(s.level().regions[0].shape.points, (std::vector<Vec2>{{20, 20}, {60, 20}, {20, 60}}));
    // A triangle keeps its three corners.
    s.run("click 60 20 right");
    EXPECT_EQ(s.level().regions[0].shape.points.size(), 3u);
    EXPECT_TRUE(contains(s.editor().messages().back(), "needs the corners it has"));
}

TEST(EditorTools, PlaceEveryKindOfObject) {
    Session s(blank());
    s.run(R"(tool wall
click 30 80
click 60 80
click 60 100
key Return
tool wall
click 120 80
click 140 80
click 140 100
click 120 80
tool obstacle
drag 80 30 80 31
press rect##obstacle
press dynamic##obstacle
drag 90 30 92 34
tool spawn
drag 40 30 40 40
tool checkpoint
drag 100 0 100 20
tool line
click 20 10
click 180 10
click 180 110
click 20 110
key Return)");
    const LevelDef& l = s.level();
    ASSERT_EQ(l.walls.size(), 3u);
    EXPECT_EQ(l.walls[1].points, (std::vector<Vec2>{{30, 80}, {60, 80}, {60, 100}}));
    EXPECT_FALSE(l.walls[1].loop);
    EXPECT_EQ(l.walls[2].points, (std::vector<Vec2>{{120, 80}, {140, 80}, {140, 100}}));
    EXPECT_TRUE(l.walls[2].loop);
    ASSERT_EQ(l.obstacles.size(), 2u);
    EXPECT_EQ(l.obstacles[0].shape.kind, ShapeKind::Circle);
    EXPECT_EQ(l.obstacles[0].shape.radius, 1.0);
    EXPECT_EQ(l.obstacles[0].mass_kg, 0.0);
    EXPECT_EQ(l.obstacles[1].shape.kind, ShapeKind::Rect);
    EXPECT_EQ(l.obstacles[1].shape.center, (Vec2{91, 32}));
    EXPECT_EQ(l.obstacles[1].mass_kg, 30.0);
    ASSERT_EQ(l.spawns.size(), 2u);
    EXPECT_EQ(l.spawns[1].position, (Vec2{40, 30}));
    EXPECT_EQ(l.spawns[1].heading_deg, 90.0);
    ASSERT_EQ(l.checkpoints.size(), 1u);
    EXPECT_EQ(l.checkpoints[0].a, (Vec2{100, 0}));
    EXPECT_EQ(l.checkpoints[0].b, (Vec2{100, 20}));
    EXPECT_EQ(l.driving_line.points, (std::vector<Vec2>{{20, 10}, {180, 10}, {180, 110}, {20, 110}}));
    EXPECT_EQ(l.driving_line.corner_radius, 10.0);
    // What the file says, line by line.
    const std::string json = s.saved();
    EXPECT_TRUE(contains(json, R"({"rect": {"center": [91, 32], "size": [2, 4]}, "mass": 30})")) << json;
    EXPECT_TRUE(contains(json, R"({"position": [40, 30], "heading_deg": 90})")) << json;
    EXPECT_TRUE(contains(json, R"({"a": [100, 0], "b": [100, 20]})")) << json;
    EXPECT_TRUE(contains(json, R"("driving_line": {"points": [[20, 10], [180, 10], [180, 110], [20, 110]], "corner_radius": 10})"))
        << json;
}

TEST(EditorTools, FieldsSetValuesAsTyped) {
    Session s(blank());
    s.run(R"(tool spawn
click 50 50
press Object
field Heading (deg) = 33.5
field Position = 55 44
press Level
field Level name = Test Track)");
    ASSERT_EQ(s.level().spawns.size(), 2u);
    EXPECT_EQ(s.level().spawns[1].heading_deg, 33.5);
    EXPECT_EQ(s.level().spawns[1].position, (Vec2{55, 44}));  // y too (it was never set)
    EXPECT_EQ(s.level().name, "Test Track");
    // One undo step per field.
    s.run("key ctrl+z");
    EXPECT_EQ(s.level().name, "test");
    EXPECT_EQ(s.level().spawns[1].position.x, 55.0);
}

TEST(EditorTools, SurfaceFieldsSetSlidingAdhesion) {
    Session s(blank());
    s.run(R"(press Level
press surface node asphalt
field Sliding adhesion (0: 0.88 x) = 0.7)");
    const LevelDef& l = s.level();
    EXPECT_EQ(l.surfaces[static_cast<std::size_t>(l.findSurface("asphalt"))].sliding_adhesion, 0.7);
    s.run("key ctrl+z");
    EXPECT_EQ(s.level().surfaces[static_cast<std::size_t>(s.level().findSurface("asphalt"))].sliding_adhesion,
              builtinSurface("asphalt").sliding_adhesion);
}

TEST(EditorTools, ReorderLayers) {
    LevelDef l = blank();
    for (const char* name : {"a", "b", "c"}) {
        LevelRegion r;
        r.name = name;
        r.surface = l.findSurface("dirt");
        r.shape.kind = ShapeKind::Circle;
        r.shape.center = {50, 50};
        r.shape.radius = 5;
        l.regions.push_back(r);
    }
    Session s(l);
    auto order = [&] {
        std::string o;
        for (const LevelRegion& r : s.level().regions) o += r.name;
        return o;
    };
    s.run("press Layers\npress layer 0\npress To top");
    EXPECT_EQ(order(), "bca");
    s.run("press Down");
    EXPECT_EQ(order(), "bac");
    s.run("press To bottom");
    EXPECT_EQ(order(), "abc");
    s.run("key PageUp");
    EXPECT_EQ(order(), "bac");
    // The top one is what a click picks.
    s.run("press Object\nclick 50 50");
    EXPECT_EQ(s.editor().document().level().regions.size(), 3u);
    s.run("expect selection 1");
}

TEST(EditorTools, ClickingAgainPicksWhatLiesUnderneath) {
    // Issue 23: a mud patch placed on the driving line (where a designer puts
    // one) could not be clicked: the line is picked before the regions. A
    // click where the last one was picks the next object down, round again.
    Session s(mudUnderTheLine());
    auto last = [&] { return s.editor().messages().back(); };
    s.run("view 40 40 20\ntool select\nclick 38 40");  // 40 px from the edge's middle handle
    EXPECT_EQ(last(), "driving line (/driving_line), 1 of 3 here: click again for the next");
    s.run("click 38 40");
    EXPECT_EQ(last(), "region 2 (/regions/1), 2 of 3 here: click again for the next");
    s.run("click 38 40");
    EXPECT_EQ(last(), "region 1 (/regions/0), 3 of 3 here: click again for the next");
    s.run("click 38 40\nexpect selection 1");
    EXPECT_EQ(last(), "driving line (/driving_line), 1 of 3 here: click again for the next");
    // The mud picked, a drag from there moves it, not the line over it.
    s.run("click 38 40");
    EXPECT_EQ(last(), "region 2 (/regions/1), 2 of 3 here: click again for the next");
    s.run("drag 38 40 42 44");
    EXPECT_EQ(s.level().regions[1].shape.center, (Vec2{44, 44}));
    EXPECT_EQ(s.level().driving_line.points[0], (Vec2{25, 40}));
    // Elsewhere a click picks the top object there, as always.
    s.run("click 30 30\nexpect selection 1\nkey Delete");  // the grass alone there
    ASSERT_EQ(s.level().regions.size(), 1u);
    EXPECT_EQ(s.level().regions[0].surface, s.level().findSurface("mud"));
    EXPECT_EQ(s.level().driving_line.points.size(), 4u);
}

TEST(EditorTools, HiddenAndLockedLayersAreNotPickedAndSurviveSaving) {
    LevelDef l = blank();
    l.regions.push_back(circleRegion(l, "dirt", {50, 50}, 5));
    Session s(l);
    s.run("press Layers\npress locked 0\npress Object\ntool select\nclick 50 50\nexpect selection 0");
    EXPECT_TRUE(regionLocked(s.level().regions[0]));
    const LevelDef back = loadLevelText(s.saved(), "x.json");
    EXPECT_TRUE(regionLocked(back.regions[0]));
}

TEST(EditorTools, SelectMoveDuplicateAndDeleteSeveral) {
    Session s(blank());
    s.run(R"(tool circle
drag 50 50 52 50
tool circle
drag 70 50 72 50
tool select
drag 45 45 75 55
expect selection 2
key ctrl+d)");
    ASSERT_EQ(s.level().regions.size(), 4u);
    EXPECT_EQ(s.level().regions[2].shape.center, (Vec2{52, 48}));
    s.run("key Delete");
    EXPECT_EQ(s.level().regions.size(), 2u);
    s.run("click 50 50\nclick 70 50 shift\nexpect selection 2\nkey Right\nkey shift+Up");
    EXPECT_EQ(s.level().regions[0].shape.center, (Vec2{51, 60}));
    EXPECT_EQ(s.level().regions[1].shape.center, (Vec2{71, 60}));
}

// ---- undo and redo ------------------------------------------------------------------

TEST(EditorUndo, ALongRandomSessionUndoesToTheStartAndRedoesToTheEnd) {
    const LevelDef original = loadLevel("offroad");
    Session s(original);
    std::mt19937 rng(20261215);
    std::uniform_real_distribution<double> x(20.0, 330.0), y(20.0, 200.0);
    const char* tools[] = {"polygon", "rect", "circle", "wall", "obstacle", "spawn", "checkpoint", "select"};
    std::ostringstream script;
    script << "view 180 110 2.5\n";
    for (int i = 0; i < 60; ++i) {
        const int kind = static_cast<int>(rng() % 11);
        const double x0 = std::round(x(rng)), y0 = std::round(y(rng));
        const double x1 = std::round(x0 + (static_cast<int>(rng() % 21) - 10)), y1 = std::round(y0 + (static_cast<int>(rng() % 21) - 10));
        if (kind < 8) {
            script << "tool " << tools[kind] << "\n";
            if (kind == 0 || kind == 3) {
                script << "click " << x0 << " " << y0 << "\nclick " << x1 << " " << y0 << "\nclick " << x1 << " " << y1
                       << "\nkey Return\n";
            } else {
                script << "drag " << x0 << " " << y0 << " " << x1 << " " << y1 << "\n";
            }
        } else if (kind == 8) {
            script << "tool select\nclick " << x0 << " " << y0 << "\nkey Delete\n";
        } else if (kind == 9) {
            script << "tool select\nclick " << x0 << " " << y0 << "\nkey ctrl+d\nkey Left\n";
        } else {
            script << "tool select\nclick " << x0 << " " << y0 << "\nkey [\nkey PageDown\n";
        }
    }
    s.run(script.str());
    const LevelDef edited = s.level();
    const std::size_t steps = s.editor().document().undoDepth();
    ASSERT_GT(steps, 30u) << "the random session should have made many edits";
    EXPECT_FALSE(edited == original);
    std::ostringstream undo, redo;
    for (std::size_t i = 0; i < steps; ++i) undo << "key ctrl+z\n";
    s.run(undo.str());
    EXPECT_TRUE(s.level() == original) << "undone to the start";
    EXPECT_FALSE(s.editor().document().modified());
    for (std::size_t i = 0; i < steps; ++i) redo << (i % 2 ? "key ctrl+y\n" : "key ctrl+shift+z\n");
    s.run(redo.str());
    EXPECT_TRUE(s.level() == edited) << "redone to the end";
}

TEST(EditorUndo, ADragIsOneStepAndAClickIsNone) {
    LevelDef l = blank();
    Session s(l);
    s.run("tool circle\ndrag 50 50 53 50\ntool select\nclick 50 50\nclick 50 50");
    EXPECT_EQ(s.editor().document().undoDepth(), 1u);
    s.run("drag 50 50 60 60");
    EXPECT_EQ(s.editor().document().undoDepth(), 2u);
    EXPECT_EQ(s.editor().document().undoName(), "move region");
    s.run("key ctrl+z");
    EXPECT_EQ(s.level().regions[0].shape.center, (Vec2{50, 50}));
}

// ---- files ----------------------------------------------------------------------------

TEST(EditorFiles, EveryBundledLevelRoundTripsThroughTheEditor) {
    const std::string dir = tempDir("roundtrip");
    for (const std::string& name : bundledLevelNames()) {
        SCOPED_TRACE(name);
        Session s(EditorDocument::open(name));
        s.run("frame 2");
        EXPECT_TRUE(s.editor().document().path().empty()) << "a bundled level opens as a copy";
        std::string error;
        EXPECT_FALSE(s.editor().document().save(error));
        EXPECT_TRUE(contains(error, "use Save As")) << error;
        const std::string out = dir + "/" + name + ".json";
        ASSERT_TRUE(s.editor().document().saveAs(out, error)) << error;
        EXPECT_TRUE(loadLevelFile(out) == loadLevel(name));
        EXPECT_FALSE(s.editor().document().modified());
        // Stable bytes: saving again writes the same file.
        std::ifstream a(out, std::ios::binary);
        std::stringstream first;
        first << a.rdbuf();
        ASSERT_TRUE(s.editor().document().save(error)) << error;
        std::ifstream b(out, std::ios::binary);
        std::stringstream second;
        second << b.rdbuf();
        EXPECT_EQ(first.str(), second.str());
    }
    fs::remove_all(dir);
}

TEST(EditorFiles, SavingIntoAReadOnlyFolderFailsAndLeavesTheOldFile) {
    const std::string dir = tempDir("readonly");
    const std::string file = dir + "/level.json";
    {
        std::ofstream f(file);
        f << "the old file\n";
    }
    ::chmod(dir.c_str(), 0555);
    ::chmod(file.c_str(), 0444);
    // Root ignores permissions: try as nobody, in a child process.
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
        EditorDocument doc(blank(), file, file);
        std::string error;
        const bool saved = doc.save(error);
        const bool said = error.find(file) != std::string::npos && error.find("Permission denied") != std::string::npos &&
                          error.find("the old file is unchanged") != std::string::npos;
        std::fprintf(stderr, "%s\n", error.c_str());
        ::_exit(saved ? 1 : said ? 0 : 2);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: it saved; 2: the message lacks the file or the reason; 3: no nobody";
    std::ifstream f(file);
    std::stringstream text;
    text << f.rdbuf();
    EXPECT_EQ(text.str(), "the old file\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1) << "no temporary left behind";
    ::chmod(dir.c_str(), 0755);
    fs::remove_all(dir);
}

TEST(EditorFiles, AFileThatIsNotJsonNamesTheLineAndColumn) {
    const std::string dir = tempDir("notjson");
    const std::string file = dir + "/broken.json";
    std::ofstream(file) << "{\"format\": \"traction-level\",\n  \"version\": 1,\n  oops\n}\n";
    try {
        EditorDocument::open(file);
        FAIL() << "opened";
    } catch (const LoadError& e) {
        EXPECT_EQ(e.file(), file);
        EXPECT_EQ(e.where(), "3:3");
        EXPECT_TRUE(contains(e.detail(), "not valid JSON")) << e.what();
    }
    fs::remove_all(dir);
}

TEST(EditorFiles, AnInvalidLevelOpensWithItsProblemsListed) {
    const std::string dir = tempDir("invalid");
    const std::string file = dir + "/bad.json";
    std::ofstream(file) << R"({"format": "traction-level", "version": 1,
  "walls": [{"points": [[0, 0], [100, 0], [100, 100], [0, 100]], "loop": true}],
  "regions": [{"surface": "mud", "polygon": [[10, 10], [30, 30], [30, 10], [10, 30]]}],
  "spawns": [{"position": [50, 1]}]})";
    Session s(EditorDocument::open(file));
    const auto& problems = s.editor().document().problems();
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(std::string(problems[0].what()), file + ": /regions/0/polygon: crosses itself: edge 0 (points 0 to 1) meets edge 2 (points 2 to 3)");
    EXPECT_EQ(std::string(problems[1].what()), file + ": /spawns/0/position: is 1 m from wall /walls/0; a spawn needs 2.5 m of clearance");
    // Clicking a problem selects what it names; fixing it empties the list.
    s.run("view 50 50 4\npress problem 1\nexpect selection 1\ndrag 50 1 50 20\nexpect problems 1");
    EXPECT_EQ(s.level().spawns[0].position, (Vec2{50, 20}));
    fs::remove_all(dir);
}

TEST(EditorCheck, AnEditThatBreaksTheLevelIsListedWithItsPath) {
    Session s(withGrassSquare());
    s.run("tool select\nclick 40 40\ndrag 60 60 40 10\nexpect problems 1");
    const LoadError& p = s.editor().document().problems().at(0);
    EXPECT_EQ(p.where(), "/regions/0/polygon");
    EXPECT_EQ(p.detail(), "crosses itself: edge 0 (points 0 to 1) meets edge 2 (points 2 to 3)");
    s.run("key ctrl+z\nexpect problems 0");
}

TEST(EditorCheck, DrivabilityWarningsAreListed) {
    Session s(EditorDocument::open("city"));
    s.run("expect warnings 0\nview 70 8 4\ntool select\nclick 70 8");
    s.run("press Object\nfield Heading (deg) = 180\nexpect warnings 1");
    EXPECT_EQ(s.editor().document().warnings().at(0).where, "/spawns/0/heading_deg");
}

// ---- pictures ---------------------------------------------------------------------------

TEST(EditorPicture, KnownWorldPointsShowTheirSurfaceColours) {
    Session s(EditorDocument::open("city"));
    const std::string dir = tempDir("picture");
    const std::string shot = dir + "/shot.png";
    s.run("key h\nview 164 114 2\nframe\nscreenshot " + shot);
    const LevelDef& l = s.level();
    const render::View& v = s.editor().view();
    // The screenshot file, read back.
    render::Image pic = render::loadPng(shot);
    EXPECT_EQ(pic.width, 1280);
    EXPECT_EQ(pic.height, 720);
    auto colourAt = [&](Vec2 p) {
        const render::PointF q = v.toScreen(p);
        return pic.at(static_cast<int>(q.x), static_cast<int>(q.y));
    };
    auto surface = [&](const char* name) { return l.surfaces[static_cast<std::size_t>(l.findSurface(name))].color; };
    EXPECT_EQ(colourAt({150, 110}), surface("concrete")) << "the cross street";
    EXPECT_EQ(colourAt({8, 90}), surface("cobblestone")) << "the cobbled west street (x 0..24; the racing line runs along x = 12)";
    EXPECT_EQ(colourAt({200, 5}), surface("asphalt")) << "the default surface";
    EXPECT_EQ(colourAt({200, 60}), render::kBlockColor) << "a house block";
    // Panning moves the cached picture; the colours stay where they belong.
    s.run("drag 150 110 170 120 middle\nframe");
    pic = s.editor().picture().image();
    EXPECT_EQ(colourAt({150, 110}), surface("concrete"));
    EXPECT_EQ(colourAt({8, 90}), surface("cobblestone"));
    // Repainting a region shows at once.
    s.run("tool select\nclick 150 110\npress Surfaces\npress paint grass\nframe");
    pic = s.editor().picture().image();
    EXPECT_EQ(colourAt({150, 110}), surface("grass"));
    fs::remove_all(dir);
}

// ---- test drives ------------------------------------------------------------------------

TEST(EditorDrive, F5DrivesTheLevelAsItIsAndEscComesBack) {
    const std::string dir = tempDir("drive");
    Session s(EditorDocument::open("city"));
    // An unsaved edit: the drive is on the level as it is now.
    s.run("tool select\nview 150 114 3\nclick 150 108\npress Surfaces\npress paint ice");
    s.run("key F5\nexpect driving yes\nhold Up\nframe 90\nrelease Up\nhold Left\nframe 30\nrelease Left\nframe 10");
    const render::Canvas& pic = s.editor().picture();
    // The drive's HUD and help line are drawn over the follow camera.
    EXPECT_NE(pic.pixel(10, pic.height() - 8), pic.pixel(pic.width() / 2, pic.height() / 2));
    s.run("key Escape\nexpect driving no\nexpect message test drive over: 2.3 s");
    s.run("press Save test drive...\nfield path = " + dir + "/drive.json\nexpect message test drive saved");
    // The level was edited and not saved: it is written beside the replay.
    const ReplayDef replay = loadReplayFile(dir + "/drive.json");
    EXPECT_EQ(replay.level, "drive.level.json");
    // A tick a frame headless: the 130 frames held and waited, and one for
    // each key event round them.
    EXPECT_GE(replay.ticks, 130u);
    EXPECT_LE(replay.ticks, 140u);
    EXPECT_EQ(replay.level_def->regions[0].surface, replay.level_def->findSurface("ice"));
    const RunSummary run = runReplay(replay);
    EXPECT_TRUE(run.passed()) << "played back, it reaches the same state hash";
    fs::remove_all(dir);
}

TEST(EditorDrive, AnInvalidLevelIsNotDriven) {
    LevelDef l = blank();
    l.spawns[0].position = {1, 1};
    Session s(l);
    s.run("key F5\nexpect driving no\nexpect message cannot drive: the level has 1 problem(s)");
}

TEST(EditorDrive, F6LapsWithTheAIOrSaysWhy) {
    Session city(EditorDocument::open("city"));
    city.run("key F6\nwait\nexpect message AI lap with buggy: 1 lap in ");
    // The lap (from a standing start) near the speed plan's flying lap, both as it says.
    const std::string m = city.editor().messages().back();
    double lap = 0.0, predicted = 0.0;
    ASSERT_EQ(std::sscanf(m.c_str(), "AI lap with buggy: 1 lap in %lf s (predicted flying lap %lf s)", &lap, &predicted), 2)
        << m;
    EXPECT_GT(lap, predicted);
    EXPECT_LT(lap, 1.15 * predicted);
    // No checkpoints: no racing line, said so.
    Session blank_level(blank());
    blank_level.run("key F6\nwait\nexpect message AI lap: the level gives no racing line");
    // A wall across the road: no way round, and which checkpoints it parts.
    LevelDef l = loadLevel("city");
    l.walls.push_back({{{150, 0}, {150, 24}}, false});
    Session blocked(l);
    blocked.run("key F6\nwait\nexpect message AI lap: the level gives no racing line");
    EXPECT_TRUE(contains(blocked.editor().messages().back(), "from checkpoint 9 (/checkpoints/8) to checkpoint 1 (/checkpoints/0)"))
        << blocked.editor().messages().back();
}

TEST(EditorDrive, F7RacesAPackOfAIDriversAndSaysHowItWent) {
    // The default field: six buggies, one lap, from the spawns and a grid behind.
    Session city(EditorDocument::open("city"));
    city.run("key F7\nwait\nexpect message AI race of 6 buggy, 1 lap(s): 6 of 6 finished; winner car ");
    const std::string m = city.editor().messages().back();
    double winner = 0.0, behind = 0.0, stuck = 0.0;
    int car = -1, last = -1, walls = -1, contacts = -1;
    ASSERT_EQ(std::sscanf(m.c_str(),
                          "AI race of 6 buggy, 1 lap(s): 6 of 6 finished; winner car %d in %lf s, last finisher car %d +%lf s; "
                          "%d wall and %d car contact(s); most stuck %lf s",
                          &car, &winner, &last, &behind, &walls, &contacts, &stuck),
              7)
        << m;
    // Cars from 1, as traction race's table numbers them.
    EXPECT_GE(car, 1);
    EXPECT_LE(car, 6);
    EXPECT_GE(last, 1);
    EXPECT_LE(last, 6);
    EXPECT_NE(car, last);
    EXPECT_GT(winner, 45.0);  // city's lap from a standing start: about 53 s
    EXPECT_LT(winner, 65.0);
    EXPECT_GE(behind, 0.0);
    EXPECT_LE(stuck, 5.0);
    // No checkpoints: no racing line, said so, as F6 says it.
    Session blank_level(blank());
    blank_level.run("key F7\nwait\nexpect message AI race: the level gives no racing line");
}

// ---- quitting ---------------------------------------------------------------------------

TEST(EditorQuit, UnsavedChangesAreAskedAbout) {
    Session s(blank());
    s.run("key ctrl+q");
    EXPECT_TRUE(s.editor().finished()) << "nothing to lose: it quits";
    Session t(blank());
    t.run("tool circle\ndrag 50 50 52 50\nkey ctrl+q\nframe 2");
    EXPECT_FALSE(t.editor().finished());
    t.run("press Cancel\nframe\nexpect modified yes");
    EXPECT_FALSE(t.editor().finished());
    const std::string dir = tempDir("quit");
    t.run("key ctrl+q\nframe 2\npress Save\nframe 2\nfield path = " + dir + "/saved.json");
    EXPECT_TRUE(t.editor().finished()) << "saved, then quit";
    EXPECT_EQ(loadLevelFile(dir + "/saved.json").regions.size(), 1u);
    Session u(blank());
    u.run("tool circle\ndrag 50 50 52 50\nkey ctrl+q\nframe 2\npress Discard");
    EXPECT_TRUE(u.editor().finished());
    fs::remove_all(dir);
}

namespace {

// The eight clicks of tests/editor/data/track_tool.txt: a 430 m lap
// counter-clockwise from the finish at (100, 20).
const char* kTrackClicks = R"(tool track
click 100 20
click 170 25
click 180 60
click 160 100
click 100 95
click 40 100
click 20 60
click 35 22
key Return)";

double nearestWall(const LevelWall& w, Vec2 p) {
    double best = 1e300;
    for (std::size_t k = 0; k < w.points.size(); ++k)
        best = std::min(best, distanceToSegment(p, w.points[k], w.points[(k + 1) % w.points.size()]));
    return best;
}

}  // namespace

TEST(EditorTrack, TheTrackToolMakesAWholeCircuitAsOneStep) {
    Session s(blank());
    s.run(std::string("press Surfaces\npress paint concrete\n") + kTrackClicks);
    const LevelDef& l = s.level();
    // The walled square round it went; the track's own two loops stand 9 m
    // (half the 14 m width and the 2 m margin) either side of its points.
    ASSERT_EQ(l.regions.size(), 2u);
    ASSERT_EQ(l.walls.size(), 2u);
    EXPECT_EQ(l.checkpoints.size(), 8u);
    EXPECT_EQ(l.spawns.size(), 4u);
    EXPECT_GT(l.driving_line.points.size(), 30u);
    for (const LevelRegion& r : l.regions) EXPECT_EQ(r.surface, l.findSurface("concrete"));
    for (const LevelWall& w : l.walls) {
        EXPECT_TRUE(w.loop);
        EXPECT_NEAR(nearestWall(w, {180, 60}), 9.0, 0.3);
    }
    // What traction check --strict asks: no problems, no warnings.
    EXPECT_TRUE(levelProblems(l, "t").empty());
    EXPECT_TRUE(drivabilityWarnings(l).empty());
    // The link and the centreline survive saving, as notes the game ignores.
    const std::string json = s.saved();
    EXPECT_TRUE(contains(json, R"("_editor": {"tracks":[{"checkpoints":8,"id":1,"lap":true,"margin":2.0,"points":[[100.0,20.0,14.0],[170.0,25.0,14.0])")) << json;
    EXPECT_TRUE(loadLevelText(json, "t") == l);
    // One undo takes it all back: the square, its spawn, nothing painted.
    s.run("key ctrl+z");
    EXPECT_TRUE(s.level() == blank());
}

TEST(EditorTrack, EditingTheCentrelineMovesItsWallsUntilDetached) {
    Session s(blank());
    s.run(kTrackClicks);
    ASSERT_EQ(findTrack(s.level(), 1).has_value(), true);
    const std::vector<LevelWall> before = s.level().walls;
    // Any part of the track selected shows the track's handles: the point at
    // (170, 25) dragged to (176, 14), one undo step.
    const std::size_t undo = s.editor().document().undoDepth();
    s.run("tool select\nclick 135 24\ndrag 170 25 176 14");
    EXPECT_EQ(s.editor().document().undoDepth(), undo + 1);
    EXPECT_EQ(findTrack(s.level(), 1)->spec.controls[1].point, (Vec2{176, 14}));
    ASSERT_EQ(s.level().walls.size(), 2u);
    for (const LevelWall& w : s.level().walls) {
        EXPECT_NEAR(nearestWall(w, {176, 14}), 9.0, 0.5);
        EXPECT_GT(std::fabs(nearestWall(w, {170, 25}) - 9.0), 2.0);  // the old place: no longer 9 m off either wall
    }
    EXPECT_TRUE(levelProblems(s.level(), "t").empty());
    // The width knob of the first point, 7 m to its left (north, driving
    // east), out to 10 m: the walls there stand 12 m off.
    s.run("drag 100 27 100 30");
    EXPECT_EQ(findTrack(s.level(), 1)->spec.controls[0].width_m, 20.0);
    for (const LevelWall& w : s.level().walls) EXPECT_NEAR(nearestWall(w, {100, 20}), 12.0, 0.3);
    s.run("key ctrl+z\nkey ctrl+z");
    EXPECT_EQ(s.level().walls, before);
    // Detached, the objects stay as they are and a drag there moves a wall
    // corner, not the track.
    s.run("click 135 24\npress Object\npress Detach track");
    EXPECT_TRUE(levelTracks(s.level()).empty());
    EXPECT_EQ(s.level().walls, [&] {
        std::vector<LevelWall> plain = before;
        for (LevelWall& w : plain) w.notes.clear();
        return plain;
    }());
    EXPECT_FALSE(contains(s.saved(), "\"track\""));
}

TEST(EditorTrack, OutlineToWallAndWallToRegion) {
    Session s(withGrassSquare());
    s.run("tool select\nclick 30 30\npress Object\npress Outline to wall");
    ASSERT_EQ(s.level().walls.size(), 2u);
    EXPECT_EQ(s.level().walls[1].points, (std::vector<Vec2>{{20, 20}, {60, 20}, {60, 60}, {20, 60}}));
    EXPECT_TRUE(s.level().walls[1].loop);
    s.run("press Surfaces\npress paint ice\nclick 60 40\npress Object\npress Wall to region");
    ASSERT_EQ(s.level().regions.size(), 2u);
    EXPECT_EQ(s.level().regions[1].surface, s.level().findSurface("ice"));
    EXPECT_EQ(s.level().regions[1].shape.points, s.level().walls[1].points);
}

namespace {
// Pixels of the level view strongly coloured (the lap's blue-green-yellow-red
// speed ramp; the level art of this track is greys and a brown infield).
int saturatedPixels(const render::Image& pic) {
    int n = 0;
    for (int y = 19; y < 720 - 24; ++y)
        for (int x = 196; x < 1280 - 340; ++x) {
            const Rgb c = pic.at(x, y);
            n += std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) > 150;
        }
    return n;
}
}  // namespace

TEST(EditorLap, F6DrawsTheLapOnTheMapAndXClearsIt) {
    Session s(blank());
    s.run(std::string(kTrackClicks) + "\ntool select\nkey Escape\nview 100 60 3.6\nframe");
    const render::Image before = s.editor().picture().image();
    const int plain = saturatedPixels(before);
    s.run("key F6\nwait\nframe");
    ASSERT_TRUE(contains(s.editor().messages().back(), "1 lap in")) << s.editor().messages().back();
    const render::Image lap = s.editor().picture().image();
    // A 430 m route 3 px wide at 3.6 px/m: thousands of coloured pixels.
    EXPECT_GT(saturatedPixels(lap) - plain, 3000);
    // Its fastest stretch is red and the pull away from the grid green:
    // more of both than the level art has.
    auto count = [](const render::Image& pic, auto is) {
        int n = 0;
        for (int y = 19; y < 696; ++y)
            for (int x = 196; x < 940; ++x) n += is(pic.at(x, y));
        return n;
    };
    auto red = [](Rgb c) { return c.r > 240 && c.g < 110 && c.b < 60; };
    auto green = [](Rgb c) { return c.g > 190 && c.r < 120 && c.b < 120; };
    EXPECT_GT(count(lap, red), count(before, red) + 50);
    EXPECT_GT(count(lap, green), count(before, green) + 10);
    s.run("key x\nframe");
    EXPECT_EQ(saturatedPixels(s.editor().picture().image()), plain);
}

TEST(EditorTools, AltClickAndNPickTheNextObjectDownAndTheStatusBarListsThem) {
    // A mud patch under the driving line (issue 23, point 3): Alt+click and
    // N reach it wherever the last click was.
    Session s(mudUnderTheLine());
    auto last = [&] { return s.editor().messages().back(); };
    s.run("view 40 40 20\ntool select\nclick 30 30\nclick 38 40 alt");
    EXPECT_EQ(last(), "driving line (/driving_line), 1 of 3 here: click again for the next");
    s.run("click 38 40 alt");
    EXPECT_EQ(last(), "region 2 (/regions/1), 2 of 3 here: click again for the next");
    s.run("move 38 40\nkey n\nexpect selection 1");
    EXPECT_EQ(last(), "region 1 (/regions/0), 3 of 3 here: click again for the next");
    // An Alt+click moves nothing.
    EXPECT_EQ(s.level().regions[1].shape.center, (Vec2{40, 40}));
    // The status bar names what is under the mouse, top first.
    s.run("move 38 40\nexpect cursor here: driving line, region 2, region 1");
    EXPECT_TRUE(contains(s.fails("move 30 30\nexpect cursor here:"), "expected the status bar's cursor report"));
}

TEST(EditorTools, SnappedValuesAreSavedAsShown) {
    // Issue 23, point 5: the rim knob saved 6.430007776045072, which
    // export-tiled then warned about. A turned rect's corner, its knob and a
    // circle's rim, snap off (centimetres, tenths of a degree): every number
    // in the file has at most two decimals.
    Session s(withDirtRect({60, 30}, {20, 10}, 30));
    s.run("key g\ntool circle\ndrag 120 60 125.3 61.7\ntool select\ndrag 125.3 61.7 127.13 62.9");
    s.run("click 60 30");
    const auto corner = rectCorners({60, 30}, {20, 10}, 30)[2];
    std::ostringstream drag;
    drag << "drag " << corner.x << " " << corner.y << " " << corner.x + 3.37 << " " << corner.y + 1.91;
    s.run(drag.str());
    const LevelShape& rect = s.level().regions[0].shape;
    EXPECT_NE(rect.size, (Vec2{20, 10})) << "the corner was not dragged";
    const double knob = 0.5 * rect.size.y + 24.0 / 4.0;
    const Vec2 at = rect.center + directionFromDegrees(rect.angle_deg + 90.0) * knob;
    std::ostringstream turn;
    turn << "drag " << at.x << " " << at.y << " " << rect.center.x - 17.3 << " " << rect.center.y + 9.1;
    s.run(turn.str());
    EXPECT_NE(s.level().regions[0].shape.angle_deg, 30.0) << "the knob was not turned";
    const std::string json = s.saved();
    std::smatch m;
    EXPECT_FALSE(std::regex_search(json, m, std::regex("[0-9]\\.[0-9]{3,}"))) << m.str() << "\n" << json;
}

TEST(EditorClipboard, CopyInOneLevelAndPasteIntoAnother) {
    // Two editors, as two windows would be: the grass square and a cobbled
    // rect of the city's own surface copied from one, pasted into the other
    // through the system clipboard (level JSON), where they were.
    LevelDef from = withGrassSquare();
    SurfaceDef cobble = from.surfaces[static_cast<std::size_t>(from.findSurface("concrete"))];
    cobble.name = "cobblestone";
    cobble.adhesion = 0.7;
    const int cobble_index = addSurface(from, cobble);
    LevelRegion rect;
    rect.surface = cobble_index;
    rect.shape.kind = ShapeKind::Rect;
    rect.shape.center = {100, 30};
    rect.shape.size = {10, 6};
    from.regions.push_back(rect);
    Session a(from);
    Session b(blank());
    a.run("tool select\nclick 30 30\nclick 100 30 shift\nexpect selection 2\nkey ctrl+c");
    EXPECT_TRUE(contains(a.editor().messages().back(), "copied 2 object(s)"));
    const std::size_t undo = b.editor().document().undoDepth();
    b.run("key ctrl+v");
    ASSERT_TRUE(contains(b.editor().messages().back(), "pasted 2")) << b.editor().messages().back();
    EXPECT_EQ(b.editor().document().undoDepth(), undo + 1);
    const LevelDef& l = b.level();
    ASSERT_EQ(l.regions.size(), 2u);
    EXPECT_EQ(l.regions[0].shape.points, from.regions[0].shape.points);
    EXPECT_EQ(l.regions[0].surface, l.findSurface("grass"));
    ASSERT_GE(l.findSurface("cobblestone"), 0) << "the pasted region's own surface came with it";
    EXPECT_EQ(l.surfaces[static_cast<std::size_t>(l.findSurface("cobblestone"))].adhesion, 0.7);
    EXPECT_EQ(l.regions[1].surface, l.findSurface("cobblestone"));
    EXPECT_EQ(l.regions[1].shape.center, (Vec2{100, 30}));
    // Cut takes them away; pasting back puts them on top where they were.
    a.run("key ctrl+x");
    EXPECT_EQ(a.level().regions.size(), 0u);
    a.run("key ctrl+v");
    EXPECT_EQ(a.level().regions.size(), 2u);
    // What is not a level is refused with the reason, and nothing changes.
    SDL_SetClipboardText("{\"format\": \"traction-level\", \"version\": 1, \"regions\": 3}");
    b.run("key ctrl+v");
    EXPECT_TRUE(contains(b.editor().messages().back(), "nothing pasted: the clipboard: /regions")) << b.editor().messages().back();
    EXPECT_EQ(b.level().regions.size(), 2u);
}

TEST(EditorTools, TheRulerMeasuresAndGivesTheTrackWidthUnderTheMouse) {
    Session s(blank());
    s.run(kTrackClicks);
    const std::size_t undo = s.editor().document().undoDepth();
    s.run("tool ruler\ndrag 40 60 43 64");
    EXPECT_EQ(s.editor().messages().back(), "ruler: 5.00 m at 53.1°");
    EXPECT_EQ(s.editor().document().undoDepth(), undo) << "a measure is no edit";
    // At a control point, wall to wall: the 14 m track and 2 m either side.
    const auto w = trackWidthAt(s.level(), {100, 20});
    ASSERT_TRUE(w.has_value());
    EXPECT_NEAR(*w, 18.0, 0.1);
    s.run("move 100 20\nexpect cursor wide here");
    // The messages, long ones whole, are in the Log tab too.
    s.run("press Log");
}

TEST(EditorFiles, TheOpenDialogListsTheFolderAndRemembersRecentFiles) {
    const std::string dir = tempDir("dialog");
    fs::create_directories(dir + "/tracks");
    {
        std::ofstream(dir + "/tracks/oval.json") << saveLevelText(withGrassSquare());
        std::ofstream(dir + "/notes.txt") << "not a level";
    }
    Session s(blank());
    // Ctrl+O, the folder typed, its subfolder and then the level clicked in the list.
    // (Typed, not entered: Enter would open what the field holds.)
    s.run("key ctrl+o\npress path\nkey ctrl+a\ntype " + dir + "/\nframe 2\npress file tracks/\npress file oval.json\npress OK");
    EXPECT_TRUE(contains(s.editor().messages().back(), "opened " + dir + "/tracks/oval.json")) << s.editor().messages().back();
    EXPECT_EQ(s.level().regions.size(), 1u);
    // A .txt file is not listed; the recent file is, under the list.
    s.run("key ctrl+o\npress path\nkey ctrl+a\ntype " + dir + "/\nframe 2");
    EXPECT_TRUE(contains(s.fails("press file notes.txt"), "no widget"));
    s.run("echo (the last message before the recent file opens)");
    s.run("press recent " + dir + "/tracks/oval.json\npress OK");
    EXPECT_TRUE(contains(s.editor().messages().back(), "opened " + dir + "/tracks/oval.json")) << s.editor().messages().back();
    fs::remove_all(dir);
}

TEST(EditorBackground, APngLaidInMetresShowsOverTheLevelAndIsKeptAsANote) {
    const std::string dir = tempDir("background");
    render::Image img;  // 4 × 2 px: red on the left half, blue on the right
    img.width = 4;
    img.height = 2;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) img.pixels.push_back(x < 2 ? Rgb{255, 0, 0} : Rgb{0, 0, 255});
    render::savePng(img, dir + "/trace.png");
    Session s(blank());
    // 10 m a pixel from (20, 60): the picture covers x 20..60, y 40..60.
    s.run("press Level\nfield File##background = " + dir + "/trace.png\nfield Top left (m)##background = 20 60\n"
          "field m per pixel##background = 10\nfield Opacity##background = 1\nframe");
    const auto bg = levelBackground(s.level());
    ASSERT_TRUE(bg.has_value());
    EXPECT_EQ(bg->origin, (Vec2{20, 60}));
    EXPECT_EQ(bg->metres_per_pixel, 10.0);
    auto at = [&](Vec2 p) {
        const render::PointF q = s.editor().view().toScreen(p);
        return s.editor().picture().pixel(static_cast<int>(q.x), static_cast<int>(q.y));
    };
    // (Off the grid's lines, every 5 m at this zoom.)
    EXPECT_EQ(at({27.3, 53.6}), (Rgb{255, 0, 0}));
    EXPECT_EQ(at({52.7, 46.3}), (Rgb{0, 0, 255}));
    EXPECT_NE(at({62.7, 53.6}), (Rgb{0, 0, 255})) << "beyond the picture: the level";
    EXPECT_TRUE(contains(s.saved(), R"("background":{"file":")")) << s.saved();
    // Half seen: the level's asphalt and the red mixed.
    s.run("field Opacity##background = 0.5\nframe");
    const Rgb half = at({27.3, 53.6});
    EXPECT_GT(half.r, 150);
    EXPECT_GT(half.g, 30);
    s.run("press Remove background\nframe");
    EXPECT_FALSE(levelBackground(s.level()).has_value());
    EXPECT_NE(at({27.3, 53.6}), half);
    fs::remove_all(dir);
}

// ---- issue 35: no edit that silently damages a track ----------------------------------

namespace {
// Cyan selection outline pixels (editor_view.cpp kSelectColor) within `r` px of world point `p`.
int selectPixelsNear(Editor& ed, Vec2 p, int r) {
    const render::PointF q = ed.view().toScreen(p);
    int n = 0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const render::Rgba c = ed.picture().pixel(static_cast<int>(q.x) + dx, static_cast<int>(q.y) + dy);
            n += c.r == 0 && c.g == 210 && c.b == 255;
        }
    return n;
}
}  // namespace

TEST(EditorTrack, APaletteClickOnASelectedTrackPaintsItWholeAsOneNamedStep) {
    Session s(blank());
    s.run(kTrackClicks);
    const LevelDef made = s.level();
    const std::size_t undo = s.editor().document().undoDepth();
    // One half of the ring clicked, then a palette paint: the whole ring and
    // the track's own surface (its next rebuild keeps it), one undo step, said.
    s.run("tool select\nclick 135 24\npress Surfaces\npress paint mud");
    EXPECT_EQ(s.editor().document().undoDepth(), undo + 1);
    ASSERT_EQ(s.level().regions.size(), 2u);
    for (const LevelRegion& r : s.level().regions) EXPECT_EQ(r.surface, s.level().findSurface("mud"));
    EXPECT_EQ(findTrack(s.level(), 1)->surface, "mud");
    s.run("expect message painted track 1 (its 2 surface regions) mud (Ctrl+Z undoes it)");
    EXPECT_EQ(s.editor().document().undoName(), "paint track 1 (its 2 surface regions) mud");
    // A change of the track afterwards keeps the paint (drag a point).
    s.run("drag 170 25 172 25");
    for (const LevelRegion& r : s.level().regions) EXPECT_EQ(r.surface, s.level().findSurface("mud"));
    s.run("key ctrl+z\nkey ctrl+z");
    EXPECT_TRUE(s.level() == made);
    // With a drawing tool the palette is only the next shape's paint, and the
    // status line says so: the selected track is left alone.
    s.run("click 135 24\ntool rect\npress paint ice\nexpect message ice is the paint for new shapes");
    EXPECT_TRUE(s.level() == made);
    // A wall of the track selected: no region to repaint, said so.
    s.run("tool select\nkey Escape\npress paint grass\nexpect message grass is the paint for new shapes");
    EXPECT_TRUE(s.level() == made);
}

TEST(EditorTrack, ADragFromAWallInsideTheSelectedRectMovesTheRectNotTheTrack) {
    Session s(blank());
    s.run(kTrackClicks);
    // A mud rect over the finish stretch, both walls under it, on top.
    s.run("tool rect\npress Surfaces\npress paint mud\ndrag 88 2 112 38\ntool select\nkey Escape");
    ASSERT_EQ(s.level().regions.size(), 3u);
    const LevelTrack track = *findTrack(s.level(), 1);
    const std::vector<LevelWall> walls = s.level().walls;
    // The rect selected where only it is, then a drag from a corner of the
    // track's south wall inside it: the rect moves, the track stays.
    s.run("click 90 4\nexpect selection 1");
    Vec2 on_wall{1e9, 1e9};
    for (const LevelWall& w : walls)
        for (Vec2 p : w.points)
            if (p.x > 92 && p.x < 108 && p.y < 20 && (p - Vec2{100, 11}).length() < (on_wall - Vec2{100, 11}).length())
                on_wall = p;
    ASSERT_LT((on_wall - Vec2{100, 11}).length(), 4.0);
    char drag[96];
    std::snprintf(drag, sizeof drag, "drag %.2f %.2f %.2f %.2f", on_wall.x, on_wall.y, on_wall.x + 5, on_wall.y + 3);
    s.run(drag);
    EXPECT_EQ(s.level().regions[2].shape.center, (Vec2{105, 23}));
    EXPECT_EQ(findTrack(s.level(), 1)->spec, track.spec);
    EXPECT_EQ(s.level().walls, walls);
    // A click there without a drag picks the top object (the finish line's
    // checkpoint, over the wall and the rect), as any click does.
    char click[64];
    std::snprintf(click, sizeof click, "click %.2f %.2f", on_wall.x, on_wall.y);
    s.run(std::string("key ctrl+z\nclick 90 4\nexpect selection 1\n") + click +
          "\nexpect selection 1\nexpect message 1 of 3 here: click again for the next");
    EXPECT_TRUE(contains(s.editor().messages().back(), "checkpoint")) << s.editor().messages().back();
    EXPECT_EQ(findTrack(s.level(), 1)->spec, track.spec);
}

TEST(EditorTrack, ASelectedTrackShowsAllItsPartsAndTheLayersNameThem) {
    Session s(blank());
    s.run(kTrackClicks);
    // The far half of the ring (the region not clicked) and the walls, at
    // their points furthest from the click: not outlined before the click.
    ASSERT_EQ(s.level().regions.size(), 2u);
    auto furthest = [](const std::vector<Vec2>& pts) {
        Vec2 best = pts.front();
        for (Vec2 p : pts)
            if ((p - Vec2{135, 24}).length() > (best - Vec2{135, 24}).length()) best = p;
        return best;
    };
    const Vec2 far_half = furthest(s.level().regions[1].shape.points);
    const Vec2 far_wall = furthest(s.level().walls[0].points);
    ASSERT_GT(far_half.y, 80.0);
    s.run("tool select\nkey Escape\nframe");
    EXPECT_EQ(selectPixelsNear(s.editor(), far_half, 2), 0);
    EXPECT_EQ(selectPixelsNear(s.editor(), far_wall, 2), 0);
    // One half clicked (region 1, near the start): the other half and the walls are outlined too.
    s.run("click 135 24\nexpect selection 1\nframe");
    EXPECT_GT(selectPixelsNear(s.editor(), far_half, 2), 0);
    EXPECT_GT(selectPixelsNear(s.editor(), far_wall, 2), 0);
    // Layers: a row for the track, which selects it.
    s.run("key Escape\npress Layers\npress track 1\nexpect selection 1\nexpect message track 1 selected: ");
    const std::string m = s.editor().messages().back();
    EXPECT_TRUE(contains(m, "17 parts")) << m;  // 2 regions, 2 walls, 8 checkpoints, 4 spawns, the line
}

// ---- issue 35: test runs that never freeze the window ----------------------------------

TEST(EditorRun, F7RunsInTheBackgroundAndSaysWhatTheRaceItselfSays) {
    Session s(blank());
    s.run(kTrackClicks);
    s.run("tool select\nkey Escape\nfield cars##race = 3");
    // The key returns at once: the run goes on its worker while frames are drawn.
    s.run("key F7\nexpect message AI race of 3 buggy, 1 lap(s): running (Esc cancels)\nframe 2");
    // A second run while one goes: said, not started.
    s.run("key F6\nexpect message AI lap: a test run is going (AI race of 3 buggy, 1 lap(s)); Esc cancels it");
    s.run("wait");
    // The summary is the race's own, run here on the same level: the
    // background run changes nothing of the race.
    RaceConfig cfg;
    cfg.cars = 3;
    cfg.laps = 1;
    const auto level = std::make_shared<const LevelDef>(s.level());
    const auto vehicle = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    const RaceResult r = runRace("level.json", level, "buggy", vehicle, cfg);
    EXPECT_EQ(s.editor().messages().back(), raceSummary(r, "buggy", 3, 1));
    EXPECT_TRUE(contains(s.editor().messages().back(), "AI race of 3 buggy, 1 lap(s): 3 of 3 finished; winner car "))
        << s.editor().messages().back();
}

TEST(EditorRun, EscCancelsARunAndF7WorksAfterTypingInAField) {
    Session s(blank());
    s.run(kTrackClicks);
    // Typing in a field leaves it the keyboard's; F7 still starts the race
    // (issue 35: it did nothing).
    s.run("tool select\nkey Escape\nfield laps##race = 12\npress Level\npress Level name\ntype Oval");
    EXPECT_EQ(s.level().name, "testOval");
    s.run("key F7\nexpect message AI race of 6 buggy, 12 lap(s): running (Esc cancels)\nframe 3");
    // Esc stops it within a tick once asked; the map keeps no half race.
    const auto asked = std::chrono::steady_clock::now();
    s.run("key Escape\nwait\nexpect message AI race of 6 buggy, 12 lap(s): cancelled after ");
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count(), 5.0);
    EXPECT_TRUE(contains(s.editor().messages().back(), "done); nothing kept on the map")) << s.editor().messages().back();
    // The field kept what was typed (Esc went to the run, not to the field),
    // and a run can start again.
    EXPECT_EQ(s.level().name, "testOval");
    s.run("key F6\nwait\nexpect message AI lap with buggy: 1 lap in ");
}

TEST(EditorRun, TheRaceSummaryAddsUp) {
    // Three cars: car 3 won, car 1 second, car 2 did not finish.
    RaceResult r;
    r.cars.resize(3);
    for (int k = 0; k < 3; ++k) r.cars[static_cast<std::size_t>(k)].car = k;
    r.cars[2].finished = r.cars[0].finished = true;
    r.cars[2].total_s = 50.25;
    r.cars[0].total_s = 53.5;
    r.cars[1].laps = 1;
    r.cars[1].why_not = "1 of 2 laps after 160 s, stuck";
    r.cars[1].wall_contacts = 2;
    r.cars[0].car_contacts = r.cars[2].car_contacts = 1;
    r.cars[1].stuck_s = 12.0;
    r.order = {2, 0, 1};
    r.ticks = 9600;
    EXPECT_EQ(raceSummary(r, "buggy", 3, 2),
              "AI race of 3 buggy, 2 lap(s): 2 of 3 finished; winner car 3 in 50.25 s, last finisher car 1 +3.25 s; "
              "2 wall and 1 car contact(s); most stuck 12.0 s; car 2 did not finish: 1 of 2 laps after 160 s, stuck");
    // Nobody finished (issue 35: "0 of 64 finished; winner car 5 in 669.47 s, last +0.00 s").
    for (RaceCarResult& c : r.cars) c.finished = false;
    r.cars[0].laps = 1;
    r.cars[0].why_not = "1 of 2 laps after 160 s";
    r.order = {0, 1, 2};
    EXPECT_EQ(raceSummary(r, "buggy", 3, 2),
              "AI race of 3 buggy, 2 lap(s): 0 of 3 finished; no winner after 160.00 s, the leader car 1 with 1 of 2 "
              "laps done; 2 wall and 1 car contact(s); most stuck 12.0 s; car 1 did not finish: 1 of 2 laps after 160 s");
    // One finisher: no "last".
    r.cars[1].finished = true;
    r.cars[1].total_s = 80.0;
    r.order = {1, 0, 2};
    EXPECT_TRUE(contains(raceSummary(r, "buggy", 3, 2), "1 of 3 finished; winner car 2 in 80.00 s; 2 wall"));
    // The progress line.
    TestRunProgress p;
    EXPECT_EQ(runProgressText(p, false, 64, 5), "computing the racing line");
    p.course_ready = true;
    p.fraction = 0.342;
    p.race_s = 120.54;
    p.leader_lap = 2;
    p.finished = 3;
    EXPECT_EQ(runProgressText(p, false, 64, 5), "34 %, 120.5 s, lap 2 of 5, 3 of 64 finished");
    EXPECT_EQ(runProgressText(p, true, 1, 1), "34 % of the lap, 120.5 s");
}

// ---- issue 35: the checks a designer needs -------------------------------------------------

TEST(EditorChecks, AFigureEightTrackIsWarnedAboutAndTheCheckJumpsThere) {
    Session s(blank());
    // A figure-8: the centreline crosses itself near (100, 60).
    s.run("tool track\nclick 40 25\nclick 100 60\nclick 160 95\nclick 180 60\nclick 160 25\nclick 100 60.5\nclick 40 95\n"
          "click 20 60\nkey Return\ntool select\nkey Escape\nframe");
    ASSERT_TRUE(findTrack(s.level(), 1).has_value()) << s.editor().messages().back();
    const std::vector<DesignWarning> w = crossingWarnings(s.level());
    ASSERT_EQ(w.size(), 1u);
    EXPECT_LT((w[0].at - Vec2{100, 60}).length(), 3.0);
    char text[200];
    std::snprintf(text, sizeof text,
                  "track 1's centreline crosses itself at (%.1f, %.1f): the two roads meet flat there (a level has no "
                  "bridges), so cars on one drive across the other",
                  w[0].at.x, w[0].at.y);
    EXPECT_EQ(w[0].detail, text);
    EXPECT_EQ(w[0].where.rfind("/regions/", 0), 0u) << w[0].where;
    // The check list has it; a click on it selects the track and centres the view there.
    s.run("view 0 0 4\npress check 0\nexpect selection 1");
    const render::PointF c = s.editor().view().toScreen(w[0].at);
    EXPECT_NEAR(c.x, 196 + (1280 - 196 - 340) / 2.0, 2.0);
    // A plain loop: no warning.
    Session o(blank());
    o.run(kTrackClicks);
    EXPECT_TRUE(crossingWarnings(o.level()).empty());
}

TEST(EditorChecks, ASpawnOffTheRoadIsWarnedAbout) {
    // The track's spawn 1 moved onto the verge beside the start (the
    // centreline through (100, 20), the road 7 m either side, the wall at 9 m).
    Session t(blank());
    t.run(kTrackClicks);
    t.run("expect warnings 0");
    LevelDef l = t.level();
    l.spawns[0].position = {96, 12.5};
    const Vec2 p = l.spawns[0].position;
    Session s(l);
    char text[160];
    std::snprintf(text, sizeof text, "spawn 1 at (%.1f, %.1f) is off the road: outside the track, on asphalt", p.x, p.y);
    const std::vector<DesignWarning> w = designWarnings(s.level());
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].detail, text);
    EXPECT_EQ(w[0].where, "/spawns/0");
    s.run("expect warnings " + std::to_string(s.editor().document().warnings().size() + 1) +
          "\npress check 0\nexpect selection 1");
    // Without tracks: a spawn on a slower surface than the driving line beside it.
    LevelDef g = withGrassSquare();
    g.driving_line.points = {{10, 10}, {190, 10}, {190, 110}, {10, 110}};
    g.spawns[0].position = {30, 30};
    const std::vector<DesignWarning> v = designWarnings(g);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].detail, "spawn 1 at (30.0, 30.0) is off the road: on grass, slower than the asphalt of the road beside it");
    // The grid places a race adds count from the spawns on.
    const std::vector<DesignWarning> r = gridWarnings(g, {{{100, 10}, 0.0}, {{40, 40}, 0.0}});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].where, "/spawns");
    EXPECT_EQ(r[0].detail, "grid place 2 (a race of 2 cars puts it behind the spawns) at (40.0, 40.0) is off the road: on "
                           "grass, slower than the asphalt of the road beside it");
}

TEST(EditorChecks, TheRacingLineLeavingTheRoadIsWarnedAboutOnceAStretch) {
    Session s(blank());
    s.run(kTrackClicks);
    std::vector<Vec2> line;
    for (const TrackSample& t : sampleCentreline(findTrack(s.level(), 1)->spec.controls, 2.0)) line.push_back(t.p);
    ASSERT_GT(line.size(), 40u);
    EXPECT_TRUE(racingLineWarnings(s.level(), line).empty());
    // Points 10 to 14 pushed 12 m out (the road is 7 m either side): one
    // stretch, its length with half the way to the points either side.
    const std::vector<TrackSample> centre = sampleCentreline(findTrack(s.level(), 1)->spec.controls, 2.0);
    double length = 0.0;
    for (int k = 10; k <= 14; ++k) {
        const Vec2 d = centre[static_cast<std::size_t>(k)].dir;
        line[static_cast<std::size_t>(k)] = centre[static_cast<std::size_t>(k)].p + Vec2{d.y, -d.x} * 12.0;
        if (k > 10) length += (line[static_cast<std::size_t>(k)] - line[static_cast<std::size_t>(k - 1)]).length();
    }
    length += 0.5 * ((line[10] - line[9]).length() + (line[15] - line[14]).length());
    const std::vector<DesignWarning> w = racingLineWarnings(s.level(), line);
    ASSERT_EQ(w.size(), 1u);
    char text[200];
    std::snprintf(text, sizeof text,
                  "the racing line leaves the road at (%.1f, %.1f) for %.0f m: outside the track, on asphalt (the AI "
                  "and laptime drive it there)",
                  line[10].x, line[10].y, length);
    EXPECT_EQ(w[0].detail, text);
    EXPECT_EQ(w[0].at, line[10]);
    // Two stretches apart: two warnings.
    line[30] = centre[30].p + Vec2{centre[30].dir.y, -centre[30].dir.x} * 12.0;
    EXPECT_EQ(racingLineWarnings(s.level(), line).size(), 2u);
}

TEST(EditorRun, F8PlaysTheLastRunOnTheMapAtTheChosenSpeed) {
    Session s(blank());
    s.run(kTrackClicks);
    s.run("tool select\nkey Escape\nkey F8\nexpect message nothing to watch yet: F6 or F7 runs the AI first");
    s.run("key F6\nwait\nkey x\nview 100 60 4\nframe");
    auto yellowInView = [&] {
        int n = 0;
        const render::Canvas& pic = s.editor().picture();
        for (int y = 19; y < 696; ++y)
            for (int x = 196; x < 940; ++x) {
                const render::Rgba c = pic.pixel(x, y);
                n += c.r == 255 && c.g == 200 && c.b == 60;
            }
        return n;
    };
    EXPECT_EQ(yellowInView(), 0);
    s.run("press speed x8\nkey F8\nexpect message watching the run at x8: ");
    // 30 frames headless at x8: 4 s of race. Car 1 (yellow) is drawn where
    // the lap had it then; it had left the grid.
    s.run("frame 29");
    const LevelDef& l = s.level();
    auto yellowNear = [&](Vec2 p) {
        const render::PointF q = s.editor().view().toScreen(p);
        int n = 0;
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
                const render::Rgba c = s.editor().picture().pixel(static_cast<int>(q.x) + dx, static_cast<int>(q.y) + dy);
                n += c.r == 255 && c.g == 200 && c.b == 60;
            }
        return n;
    };
    EXPECT_EQ(yellowNear(l.spawns[0].position), 0);
    // Far from the grid after 4 s (the buggy does over 20 m): somewhere on the
    // road ahead, drawn yellow; found by a scan of the view.
    EXPECT_GT(yellowInView(), 20);
    // Esc stops it; F8 again plays it to the end.
    s.run("key Escape\nexpect message watching stopped\nkey F8\nframe 400\nexpect message watched to the end of the run");
}

// ---- issue 35: the outer wall, and a track the designer built ---------------------------------

namespace {

// kTrackClicks with its east point at (215, 60): out of the new level's
// 200 m square, which then stays (it does not enclose the track) and stands
// across the road.
const char* kTrackOutOfTheSquare = R"(view 100 60 3
tool track
click 100 20
click 170 25
click 215 60
click 160 100
click 100 95
click 40 100
click 20 60
click 35 22
key Return
tool select
key Escape)";

}  // namespace

TEST(EditorChecks, AnOuterWallTheTrackRunsOutThroughIsWarnedAboutAndTheCheckJumpsThere) {
    Session s(blank());
    s.run(kTrackOutOfTheSquare);
    ASSERT_TRUE(findTrack(s.level(), 1).has_value()) << s.editor().messages().back();
    ASSERT_EQ(s.level().walls.size(), 3u);  // the square kept, the track's two loops
    const std::vector<DesignWarning> w = outerWallWarnings(s.level());
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].where, "/walls/0");
    // On the square's east side, where the centreline first runs out (it
    // comes back in further north: one more place).
    EXPECT_NEAR(w[0].at.x, 200.0, 1e-9);
    EXPECT_GT(w[0].at.y, 20.0);
    EXPECT_LT(w[0].at.y, 60.0);
    char text[260];
    std::snprintf(text, sizeof text,
                  "wall 1 (/walls/0), the level's outer wall, does not enclose track 1's centreline: it runs out through "
                  "the wall at (%.1f, %.1f), so the wall stands across the road",
                  w[0].at.x, w[0].at.y);
    EXPECT_EQ(w[0].detail, text);
    // Live: in the check list (the designer's checks after the loader's),
    // and a click selects the wall and centres the view on the place.
    ASSERT_FALSE(designWarnings(s.level()).empty());
    EXPECT_EQ(designWarnings(s.level())[0].detail, text);
    s.run("view 0 0 4\npress check 0\nexpect selection 1");
    const render::PointF c = s.editor().view().toScreen(w[0].at);
    EXPECT_NEAR(c.x, 196 + (1280 - 196 - 340) / 2.0, 2.0);
    // Moving the square's east side out to 240 m mends it: the warning goes.
    LevelDef wider = s.level();
    wider.walls[0].points[1].x = 240;
    wider.walls[0].points[2].x = 240;
    EXPECT_TRUE(outerWallWarnings(wider).empty());
    // The track inside the square: the tool removed it, nothing to say.
    Session inside(blank());
    inside.run(kTrackClicks);
    EXPECT_TRUE(outerWallWarnings(inside.level()).empty());
    // Without tracks, the driving line; a loop wall beside the lap (a
    // building) is no outer wall.
    LevelDef g = blank();
    g.driving_line.points = {{10, 10}, {230, 10}, {230, 110}, {10, 110}};
    g.walls.push_back({{{300, 0}, {320, 0}, {320, 20}}, true});
    const std::vector<DesignWarning> v = outerWallWarnings(g);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].detail,
              "wall 1 (/walls/0), the level's outer wall, does not enclose the driving line: it runs out through the "
              "wall at (200.0, 10.0), so the wall stands across the road");
}

namespace {

// A 1 km circuit as a designer builds it (issue 35): a 400 m × 260 m field
// of grass, 16 clicks of the track tool, a 12 m road with 4 m grass verges
// to its walls, 10 checkpoints and 6 spawns (958 m of centreline).
LevelDef grassField() {
    LevelDef l = blank();
    l.default_surface = l.findSurface("grass");
    l.walls[0].points = {{0, 0}, {400, 0}, {400, 260}, {0, 260}};
    return l;
}
const char* kCircuitClicks = R"(view 200 130 2
tool track
field width m##track = 12
field wall margin m##track = 4
field checkpoints##track = 10
field spawns##track = 6
click 120 30
click 220 30
click 300 35
click 350 60
click 360 110
click 330 150
click 270 160
click 230 130
click 190 120
click 160 150
click 170 200
click 120 225
click 60 210
click 40 160
click 60 100
click 50 50
key Return
tool select
key Escape)";

// The script that paints an ice patch on the circuit over 9 stations (16 m)
// from `from` on, across the road from `near` m on the left of the
// centreline to `far` m on its right (the right edge is at 6 m): clicks of
// the polygon tool at 20 px/m with the snap off (each corner to 5 cm).
std::string icePatch(const LevelDef& level, std::size_t from, double near, double far) {
    const std::vector<TrackSample> c = sampleCentreline(findTrack(level, 1)->spec.controls, 2.0);
    std::vector<Vec2> corners;
    for (std::size_t k = from; k <= from + 8; ++k) corners.push_back(c[k].p + Vec2{-c[k].dir.y, c[k].dir.x} * near);
    for (std::size_t k = from + 8; k + 1 > from; --k) corners.push_back(c[k].p + Vec2{c[k].dir.y, -c[k].dir.x} * far);
    const Vec2 mid = c[from + 4].p;
    char buf[96];
    std::snprintf(buf, sizeof buf, "key g\npress Surfaces\npress paint ice\nview %.0f %.0f 20\ntool polygon\n", mid.x, mid.y);
    std::string script = buf;
    for (Vec2 p : corners) {
        std::snprintf(buf, sizeof buf, "click %.2f %.2f\n", std::round(p.x * 20) / 20, std::round(p.y * 20) / 20);
        script += buf;
    }
    return script + "key Return\nkey g\ntool select\nkey Escape\nview 200 130 2";
}

double predictedLap(const LevelDef& level) {
    const VehicleDef buggy = loadVehicle("buggy");
    const RaceDriver driver(computeCourse(level, buggy));
    return driver.plan().lap_time_s;
}

}  // namespace

TEST(EditorChecks, AnIcePatchSpillingOntoTheGrassCostsUnderFivePercentAndSixCarsStartOnTheRoadAndFinish) {
    Session plain(grassField());
    plain.run(kCircuitClicks);
    ASSERT_TRUE(findTrack(plain.level(), 1).has_value()) << plain.editor().messages().back();
    const double dry = predictedLap(plain.level());
    // The tightest bend's stretch (9 stations of 2 m round (160, 150), a
    // right-hander), the ice over all but the 2 m of asphalt on its outside
    // (too narrow for the buggy's wheels): flush with the inside edge (6 m
    // right of the centreline), or spilling 1 m over it onto the verge.
    const std::vector<TrackSample> c = sampleCentreline(findTrack(plain.level(), 1)->spec.controls, 2.0);
    std::size_t tight = 0;
    for (std::size_t k = 0; k < c.size(); ++k)
        if ((c[k].p - Vec2{160, 150}).length() < (c[tight].p - Vec2{160, 150}).length()) tight = k;
    std::vector<double> laps;
    for (const double far : {5.9, 7.0}) {
        Session s(grassField());
        s.run(kCircuitClicks);
        s.run(icePatch(s.level(), tight - 4, 4.0, far) + "\nexpect problems 0");
        // The JSON the polygon tool wrote: an ice region on top, 18 corners.
        const LevelRegion& ice = s.level().regions.back();
        EXPECT_EQ(ice.surface, s.level().findSurface("ice"));
        ASSERT_EQ(ice.shape.points.size(), 18u);
        const Vec2 edge = c[tight].p + Vec2{c[tight].dir.y, -c[tight].dir.x} * far;
        EXPECT_NEAR(ice.shape.points[13].x, edge.x, 0.05);
        EXPECT_NEAR(ice.shape.points[13].y, edge.y, 0.05);
        EXPECT_TRUE(contains(s.saved(), R"("surface": "ice", "polygon": [)")) << s.saved();
        laps.push_back(predictedLap(s.level()));
        // The racing line stays on the road, and a race of six, from the
        // spawns on the road, has every car round.
        s.run("key F7\nwait\nexpect message AI race of 6 buggy, 1 lap(s): 6 of 6 finished\nexpect warnings 0");
        const VehicleDef buggy = loadVehicle("buggy");
        const auto course = computeCourse(s.level(), buggy);
        EXPECT_TRUE(racingLineWarnings(s.level(), course->line.points).empty());
        EXPECT_TRUE(gridWarnings(s.level(), gridPoses(s.level(), course->line, buggy, 6)).empty());
    }
    // Asphalt beside an ice stretch of the driving line is not slower ground
    // (it was, by its rolling resistance, compared on its own: "on asphalt,
    // slower than the ice of the road beside it").
    LevelDef a = blank();
    a.regions.push_back(rectRegion(a, "ice", {100, 10}, {40, 6}));
    a.driving_line.points = {{10, 10}, {190, 10}, {190, 110}, {10, 110}};
    a.spawns[0].position = {100, 16};
    EXPECT_TRUE(designWarnings(a).empty()) << designWarnings(a)[0].detail;
    std::printf("predicted laps: dry %.2f s, ice inside %.2f s, ice spilling 1 m onto the grass %.2f s\n", dry, laps[0],
                laps[1]);
    EXPECT_GT(laps[0], dry);  // the ice costs time
    EXPECT_LT(std::fabs(laps[1] / laps[0] - 1.0), 0.05);
}

// ---- issue 35 point 6: costs --------------------------------------------------------------

TEST(EditorPace, TheLoopDrawsASettleThenIdles) {
    // After input: kSettleFrames frames at once, then a wait for an event.
    int settle = kSettleFrames;
    for (int k = 0; k < kSettleFrames; ++k) {
        const FramePace p = framePace(false, false, settle);
        EXPECT_EQ(p.wait, FramePace::Wait::None);
        settle = p.settle;
    }
    const FramePace idle = framePace(false, false, settle);
    EXPECT_EQ(idle.wait, FramePace::Wait::Idle);
    EXPECT_EQ(idle.wait_ms, 500);
    // A drive draws every frame; a test run every 30 ms.
    EXPECT_EQ(framePace(true, false, 0).wait, FramePace::Wait::None);
    EXPECT_EQ(framePace(false, true, 0).wait, FramePace::Wait::Run);
    EXPECT_EQ(framePace(false, true, 0).wait_ms, 30);
}

TEST(EditorPace, ADragHeldStillIdlesAsTheIdleWindowDoes) {
    // The grass square picked and its drag begun (button down, moved 5 m),
    // then the window's own loop (Editor::run) while the mouse is held still
    // for 1.5 s: it waits for events as an idle window does. It drew a
    // frame after the other without a wait (44 % of a core in a real
    // window, ~500 frames in 1.5 s headless).
    Session s(withGrassSquare());
    s.run("click 40 40\nexpect selection 1\ndown 40 40\nmove 42 40\nmove 45 40");
    ASSERT_TRUE(s.editor().document().inGesture());
    EXPECT_EQ(s.level().regions[0].shape.points[0], (Vec2{25, 20}));  // moved 5 m east so far
    const render::PointF at = s.editor().view().toScreen({45, 40});
    const std::uint64_t before = s.editor().framesDrawn();
    std::thread hand([at] {
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        SDL_Event e{};
        e.type = SDL_MOUSEBUTTONUP;
        e.button.button = SDL_BUTTON_LEFT;
        e.button.state = SDL_RELEASED;
        e.button.clicks = 1;
        e.button.x = static_cast<int>(std::lround(at.x));
        e.button.y = static_cast<int>(std::lround(at.y));
        SDL_PushEvent(&e);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        // Ctrl+Z takes the move back, so the quit has nothing to ask.
        for (const bool down : {true, false}) {
            SDL_Event k{};
            k.type = down ? SDL_KEYDOWN : SDL_KEYUP;
            k.key.state = down ? SDL_PRESSED : SDL_RELEASED;
            k.key.keysym.sym = SDLK_z;
            k.key.keysym.scancode = SDL_SCANCODE_Z;
            k.key.keysym.mod = KMOD_LCTRL;
            SDL_PushEvent(&k);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        SDL_Event q{};
        q.type = SDL_QUIT;
        SDL_PushEvent(&q);
    });
    const auto t0 = std::chrono::steady_clock::now();
    s.editor().run();
    hand.join();
    const double held_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GE(held_s, 1.5);
    const std::uint64_t drawn = s.editor().framesDrawn() - before;
    // Held still 1.5 s: the settle frames and a frame each 0.5 s of waiting;
    // then the release's and the quit's settle frames.
    EXPECT_LE(drawn, 20u) << drawn << " frames in " << held_s << " s";
    EXPECT_EQ(s.level().regions[0].shape.points[0], (Vec2{20, 20}));  // the release ended the drag, Ctrl+Z undid it
}

// ---- issue 35 point 4: shape tools -------------------------------------------------------------

TEST(EditorShapes, RotateScaleAndMirrorAPolygonWithKeys) {
    Session s(withGrassSquare());
    // `.` scales by 1.1 about the middle (40, 40), Ctrl+M mirrors left-right,
    // `]` turns 15° clockwise: each one named undo step, the JSON to the cm.
    s.run("tool select\nclick 40 40\nkey .");
    EXPECT_EQ(s.level().regions[0].shape.points, (std::vector<Vec2>{{18, 18}, {62, 18}, {62, 62}, {18, 62}}));
    EXPECT_TRUE(contains(s.saved(), R"("polygon": [[18, 18], [62, 18], [62, 62], [18, 62]])")) << s.saved();
    EXPECT_EQ(s.editor().document().undoName(), "scale");
    s.run("key ,");  // 1/1.1: back
    EXPECT_EQ(s.level().regions[0].shape.points, (std::vector<Vec2>{{20, 20}, {60, 20}, {60, 60}, {20, 60}}));
    // A mirror of an off-centre polygon: the triangle's point flips side.
    Session t(blank());
    t.run("tool polygon\nclick 20 20\nclick 40 20\nclick 24 50\nkey Return\ntool select\nclick 28 28\nkey ctrl+m");
    // About the corners' mean, (28, 30).
    EXPECT_EQ(t.level().regions[0].shape.points, (std::vector<Vec2>{{36, 20}, {16, 20}, {32, 50}}));
    EXPECT_EQ(t.editor().document().undoName(), "mirror left-right");
    t.run("key ctrl+shift+m");
    EXPECT_EQ(t.level().regions[0].shape.points, (std::vector<Vec2>{{36, 40}, {16, 40}, {32, 10}}));
    // Six turns of 15° clockwise about the same point: a quarter turn.
    t.run("key ]\nkey ]\nkey ]\nkey ]\nkey ]\nkey ]");
    const std::vector<Vec2> want = {{38, 22}, {38, 42}, {8, 26}};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(t.level().regions[0].shape.points[k].x, want[k].x, 0.03) << k;  // six roundings to the cm
        EXPECT_NEAR(t.level().regions[0].shape.points[k].y, want[k].y, 0.03) << k;
    }
    EXPECT_EQ(t.editor().document().undoName(), "rotate");
    EXPECT_TRUE(levelProblems(t.level(), "t").empty());
}

TEST(EditorShapes, RectsCirclesSpawnsAndASelectionTurnScaleAndMirror) {
    LevelDef l = withDirtRect({60, 30}, {20, 10}, 30);
    l.regions.push_back(circleRegion(l, "mud", {100, 30}, 5));
    Session s(l);
    // The rect alone: about its centre, its angle mirrored, its size scaled.
    s.run("tool select\nclick 60 30\nkey ctrl+m");
    EXPECT_EQ(s.level().regions[0].shape.center, (Vec2{60, 30}));
    EXPECT_EQ(s.level().regions[0].shape.angle_deg, -30.0);
    s.run("key .");
    EXPECT_EQ(s.level().regions[0].shape.size, (Vec2{22, 11}));
    // The rect and the circle together: a quarter turn (six `[`, 15° each,
    // counter-clockwise) about the pair's middle; the rect's own angle turns
    // with it, the circle keeps its radius.
    s.run("click 100 30 shift\nexpect selection 2");
    const Vec2 pivot = selectionPivot(s.level(), {{ObjectKind::Region, 0}, {ObjectKind::Region, 1}});
    s.run("key [\nkey [\nkey [\nkey [\nkey [\nkey [");
    EXPECT_EQ(pivot, (Vec2{80, 30}));  // the two centres' mean
    EXPECT_NEAR(s.level().regions[1].shape.center.x, 80.0, 0.02);
    EXPECT_NEAR(s.level().regions[1].shape.center.y, 50.0, 0.02);
    EXPECT_NEAR(s.level().regions[0].shape.center.x, 80.0, 0.02);
    EXPECT_NEAR(s.level().regions[0].shape.center.y, 10.0, 0.02);
    EXPECT_EQ(s.level().regions[1].shape.radius, 5.0);
    EXPECT_NEAR(s.level().regions[0].shape.angle_deg, 60.0, 0.1);  // -30 + 90
    // A spawn alone turns on the spot.
    Session p(blank());
    p.run("tool select\nclick 20 60\nkey ]\nkey ctrl+m");
    EXPECT_EQ(p.level().spawns[0].position, (Vec2{20, 60}));
    EXPECT_EQ(p.level().spawns[0].heading_deg, -165.0);  // 0 -> -15 -> mirrored left-right
    // Nothing selected: said so, nothing changed.
    p.run("key Escape\nkey .\nexpect message scale: nothing selected");
}

TEST(EditorShapes, ATrackTurnsScalesAndMirrorsWhole) {
    Session s(blank());
    s.run(kTrackClicks);
    const LevelTrack before = *findTrack(s.level(), 1);
    // Its road picked (a part stands for the whole track), scaled by 1/1.1
    // about the middle of all its parts: every control point and width, the
    // walls, checkpoints and spawns made again, still a valid level.
    s.run("tool select\nkey Escape\nclick 100 20\nkey ,");
    ASSERT_TRUE(findTrack(s.level(), 1).has_value()) << s.editor().messages().back();
    const LevelTrack after = *findTrack(s.level(), 1);
    ASSERT_EQ(after.spec.controls.size(), before.spec.controls.size());
    EXPECT_NEAR(after.spec.controls[0].width_m, 14.0 / 1.1, 0.01);
    const Vec2 d0 = before.spec.controls[0].point - before.spec.controls[2].point;
    const Vec2 d1 = after.spec.controls[0].point - after.spec.controls[2].point;
    EXPECT_NEAR(d1.length(), d0.length() / 1.1, 0.02);
    EXPECT_EQ(s.level().walls.size(), 2u);
    EXPECT_TRUE(levelProblems(s.level(), "t").empty());
    // Mirrored up-down: the lap runs clockwise now, and still checks clean.
    s.run("key ctrl+shift+m");
    const LevelTrack m = *findTrack(s.level(), 1);
    EXPECT_NEAR(m.spec.controls[0].point.x, after.spec.controls[0].point.x, 1e-9);
    EXPECT_NE(m.spec.controls[0].point.y, after.spec.controls[0].point.y);
    EXPECT_TRUE(levelProblems(s.level(), "t").empty());
    EXPECT_TRUE(drivabilityWarnings(s.level()).empty());
    // One undo a step.
    s.run("key ctrl+z\nkey ctrl+z");
    EXPECT_EQ(findTrack(s.level(), 1)->spec.controls, before.spec.controls);
}

TEST(EditorShapes, AlignAndDistributeASelection) {
    LevelDef l = blank();
    for (const auto& [centre, radius] : std::vector<std::pair<Vec2, double>>{{{30, 30}, 2}, {{50, 45}, 4}, {{100, 38}, 3}})
        l.regions.push_back(circleRegion(l, "mud", centre, radius));
    Session s(l);
    s.run("tool select\nclick 30 30\nclick 50 45 shift\nclick 100 38 shift\nexpect selection 3");
    auto centres = [&] {
        std::vector<Vec2> out;
        for (const LevelRegion& r : s.level().regions) out.push_back(r.shape.center);
        return out;
    };
    // Left edges on the selection's left (28 m).
    s.run("press Left##align");
    EXPECT_EQ(centres(), (std::vector<Vec2>{{30, 30}, {32, 45}, {31, 38}}));
    EXPECT_EQ(s.editor().document().undoName(), "align Left");
    EXPECT_TRUE(contains(s.saved(), R"("circle": {"center": [32, 45], "radius": 4})")) << s.saved();
    s.run("key ctrl+z\npress Top##align");
    EXPECT_EQ(centres(), (std::vector<Vec2>{{30, 47}, {50, 45}, {100, 46}}));
    s.run("key ctrl+z\npress Middle##align");  // the bounds 28..49 m: 38.5
    EXPECT_EQ(centres(), (std::vector<Vec2>{{30, 38.5}, {50, 38.5}, {100, 38.5}}));
    // Distributed across: the middle one half way between the outer two.
    s.run("key ctrl+z\npress Across##distribute");
    EXPECT_EQ(centres(), (std::vector<Vec2>{{30, 30}, {65, 45}, {100, 38}}));
    EXPECT_EQ(s.editor().document().undoName(), "distribute across");
    // Two objects: nothing to distribute, said so.
    s.run("key Escape\nclick 30 30\nclick 100 38 shift\npress Up##distribute\nexpect message distribute up: select three "
          "objects or more");
}

// ---- target times (issue 35 point 5) ----------------------------------------

// A number as the level writer puts it: the shortest text that reads back exact.
static std::string jsonNumber(double v) {
    char buf[40];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

TEST(EditorTargets, SetTargetTimesWritesTheMedalsFromThePredictedLap) {
    // The city, as `traction laptime city` predicts it for the buggy.
    const LevelDef city = loadLevel("city");
    const double lap = RaceDriver(computeCourse(city, loadVehicle("buggy")), RaceDriverConfig{1.0}).plan().lap_time_s;
    const LevelTargetTimes want = targetTimesFromLap(lap, "buggy");
    Session s(city);
    s.run("press Level\npress Set target times");
    ASSERT_TRUE(s.level().target_times);
    EXPECT_TRUE(*s.level().target_times == want);
    // The file's section, as the editor saves it: the three medals up to the
    // next 0.1 s of 1.06, 1.2 and 1.5 times the lap, the lap and the car.
    const std::string text = s.saved();
    char line[256];
    std::snprintf(line, sizeof line,
                  "\n  \"target_times\": {\"gold_s\": %s, \"silver_s\": %s, \"bronze_s\": %s, \"predicted_lap_s\": %s, "
                  "\"vehicle\": \"buggy\"}\n}\n",
                  jsonNumber(want.gold_s).c_str(), jsonNumber(want.silver_s).c_str(), jsonNumber(want.bronze_s).c_str(),
                  jsonNumber(want.predicted_lap_s).c_str());
    EXPECT_NE(text.find(line), std::string::npos) << text;
    EXPECT_NEAR(want.gold_s, 1.06 * lap, 0.1 + 1e-9);
    EXPECT_GE(want.gold_s, 1.06 * lap);
    EXPECT_GE(want.bronze_s, 1.5 * lap);
    // The saved file loads with them (the loader's own check passes).
    EXPECT_TRUE(loadLevelText(text, "saved.json").target_times == s.level().target_times);
    // One undo step; Remove takes them out again.
    s.run("key ctrl+z");
    EXPECT_FALSE(s.level().target_times);
    s.run("key ctrl+y\npress Remove target times");
    EXPECT_FALSE(s.level().target_times);
    EXPECT_EQ(s.saved().find("target_times"), std::string::npos);
}

TEST(EditorTargets, ATypedTargetOutOfOrderIsAProblemAtItsPath) {
    LevelDef l = loadLevel("city");
    l.target_times = targetTimesFromLap(50.0, "buggy");
    Session s(l);
    s.run("press Level\nfield Silver (s) = 40\nexpect problems 1");
    EXPECT_EQ(s.level().target_times->silver_s, 40.0);
    const std::vector<LoadError> problems = levelProblems(s.level(), "test.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_STREQ(problems[0].what(), "test.json: /target_times/silver_s: must be at least gold_s (53 s), got 40");
}

TEST(EditorTargets, ALevelWithoutARacingLineSetsNone) {
    Session s(blank());  // no checkpoints: no lap to predict
    s.run("press Level\npress Set target times\nexpect message target times: ");
    EXPECT_FALSE(s.level().target_times);
}

// ---- scenery (issue 35 point 5) ---------------------------------------------

TEST(EditorScenery, TheSceneryToolPlacesAPieceAndADragTurnsIt) {
    Session s(blank());
    s.run("tool scenery\npress tyre_stack##scenerykind\nclick 50 50");
    ASSERT_EQ(s.level().scenery.size(), 1u);
    EXPECT_EQ(s.level().scenery[0].kind, SceneryKind::TyreStack);
    EXPECT_EQ(s.level().scenery[0].position, (Vec2{50, 50}));
    s.run("press stand##scenerykind\ndrag 70 40 80 50\nexpect selection 1");
    ASSERT_EQ(s.level().scenery.size(), 2u);
    EXPECT_EQ(s.level().scenery[1].kind, SceneryKind::Stand);
    EXPECT_EQ(s.level().scenery[1].rotation_deg, 45.0);
    // The file: one line a piece, defaults left out.
    EXPECT_NE(s.saved().find("\n  \"scenery\": [\n"
                             "    {\"kind\": \"tyre_stack\", \"position\": [50, 50]},\n"
                             "    {\"kind\": \"stand\", \"position\": [70, 40], \"rotation_deg\": 45}\n"
                             "  ]\n}\n"),
              std::string::npos)
        << s.saved();
    // Each placement one undo step.
    s.run("key ctrl+z");
    EXPECT_EQ(s.level().scenery.size(), 1u);
}

TEST(EditorScenery, APieceMovesTurnsScalesAndMirrorsLikeAnyShape) {
    LevelDef l = blank();
    LevelScenery b;
    b.kind = SceneryKind::Building;  // 14 m × 10 m
    b.position = {60, 40};
    l.scenery.push_back(b);
    Session s(l);
    s.run("tool select\nclick 62 41\nexpect selection 1\ndrag 62 41 72 46");
    EXPECT_EQ(s.level().scenery[0].position, (Vec2{70, 45}));
    s.run("key ]");  // 15° clockwise
    EXPECT_EQ(s.level().scenery[0].rotation_deg, -15.0);
    s.run("key .");
    EXPECT_EQ(s.level().scenery[0].scale, 1.1);
    s.run("key ctrl+shift+m");  // up-down: the building's length now points the other way round
    EXPECT_EQ(s.level().scenery[0].rotation_deg, -165.0);
    EXPECT_EQ(s.level().scenery[0].position, (Vec2{70, 45}));
    // The handles: the square at the end of its length sizes it (7 m half
    // length: 14 m from the centre is scale 2), the knob turns it.
    s.run("key ctrl+shift+m\nkey [");  // back to 0°
    ASSERT_EQ(s.level().scenery[0].rotation_deg, 0.0);
    s.run("drag 77.7 45 84 45");  // the scale handle at 70 + 7 × 1.1
    EXPECT_EQ(s.level().scenery[0].scale, 2.0);
    // Duplicate, copy and paste, delete: as other objects.
    s.run("key ctrl+d");
    ASSERT_EQ(s.level().scenery.size(), 2u);
    EXPECT_EQ(s.level().scenery[1].kind, SceneryKind::Building);
    s.run("key Delete");
    EXPECT_EQ(s.level().scenery.size(), 1u);
}

TEST(EditorScenery, ItIsDrawnInTheEditorAndIsNoProblem) {
    // A tree on the blank level: its crown's colours in the view where it
    // stands; the level's checks and the World see nothing of it.
    Session s(blank());
    const std::string dir = tempDir("scenery");
    s.run("screenshot " + dir + "/before.png\ntool scenery\npress tree##scenerykind\nclick 100 60\ntool select\nkey Escape\nscreenshot " +
          dir + "/after.png");
    const render::Image before = render::loadPng(dir + "/before.png"), after = render::loadPng(dir + "/after.png");
    // At 4 px/m the crown's middle (4 m across, its own green) is ~200 px.
    auto crown = [](const render::Image& img) {
        int n = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) n += img.at(x, y) == Rgb{56, 118, 50};
        return n;
    };
    EXPECT_EQ(crown(before), 0);
    EXPECT_GT(crown(after), 120);
    EXPECT_TRUE(s.editor().document().problems().empty());
}

// ---- snapping to objects (issue 35 point 4) ---------------------------------

TEST(EditorSnap, ARectDrawnNearACornerStartsOnIt) {
    // The grass square (20, 20)–(60, 60); object snap on (Shift+G). A rect
    // dragged from 0.6 m off its corner starts on the corner itself; its far
    // end, near nothing, keeps to the grid.
    Session s(withGrassSquare());
    s.run("key shift+g\nexpect message snap to objects: on\ntool rect\ndrag 60.6 19.5 80.3 40.2");
    ASSERT_EQ(s.level().regions.size(), 2u);
    const LevelShape& r = s.level().regions[1].shape;
    EXPECT_EQ(r.center, (Vec2{70, 30}));
    EXPECT_EQ(r.size, (Vec2{20, 20}));
    EXPECT_NE(s.saved().find(R"("rect": {"center": [70, 30], "size": [20, 20]})"), std::string::npos) << s.saved();
    // Off, the grid has it: the corner 1 m over.
    Session t(withGrassSquare());
    t.run("tool rect\ndrag 60.6 19.5 80.3 40.2");
    EXPECT_EQ(t.level().regions[1].shape.center, (Vec2{70.5, 30}));
}

TEST(EditorSnap, AMovedSelectionPutsItsCornerOnAnotherObjectsCorner) {
    // A 10 m rect at (80, 50) moved by about (−14.6, 14.3): its corner
    // (75, 45) comes 0.7 m from the square's corner (60, 60) and is pulled
    // onto it, so the move is (−15, 15); the grid alone would give (−15, 14).
    LevelDef l = withGrassSquare();
    l.regions.push_back(rectRegion(l, "dirt", {80, 50}, {10, 10}));
    for (bool on : {true, false}) {
        SCOPED_TRACE(on);
        Session s(l);
        s.run(std::string(on ? "key shift+g\n" : "") + "tool select\nclick 80 50\ndrag 80 50 65.4 64.3");
        EXPECT_EQ(s.level().regions[1].shape.center, on ? (Vec2{65, 65}) : (Vec2{65, 64}));
        if (on) s.run("expect message snapped to the corner of region 1 at (60.00, 60.00)");
    }
}

TEST(EditorSnap, ADraggedCornerLandsOnAnotherShapesEdgeOrTheTracksEdge) {
    // A triangle's corner dragged to 0.6 m outside the square's east edge
    // lands on the edge (x = 60), where along it the pointer is.
    LevelDef l = withGrassSquare();
    LevelRegion tri;
    tri.surface = l.findSurface("mud");
    tri.shape.kind = ShapeKind::Polygon;
    tri.shape.points = {{70, 30}, {80, 30}, {75, 38}};
    l.regions.push_back(tri);
    Session s(l);
    // (Script points land on whole pixels: a quarter metre at 4 px/m.)
    s.run("key shift+g\ntool select\nclick 75 32\ndrag 70 30 60.5 40.25");
    EXPECT_EQ(s.level().regions[1].shape.points[0], (Vec2{60, 40.25}));
    s.run("expect message snapped to the edge of region 1");
    // A track's road is two regions: its edge is an edge to snap to. A wall
    // point dragged near a track's edge lands on it, 7 m from its centreline.
    LevelDef big = newLevel("t", {400, 260});
    LevelTrack track;
    for (Vec2 p : {Vec2{100, 60}, Vec2{300, 60}, Vec2{300, 200}, Vec2{100, 200}}) track.spec.controls.push_back({p, 14.0});
    std::string report;
    ASSERT_GT(addTrack(big, track, report), 0) << report;
    LevelWall w;
    w.points = {{200, 20}, {200, 40}};
    big.walls.push_back(w);
    const int wall = static_cast<int>(big.walls.size()) - 1;
    Session t(big);
    // Where the road's outer edge crosses x = 200 on the south side (the
    // spline bulges between its points): the wall's end is dragged to 0.5 m
    // short of it (the track's own wall, 2 m beyond it, is farther).
    double edge_y = 1e9;
    for (const ObjectRef& r : trackObjects(big, 1)) {
        if (r.kind != ObjectKind::Region) continue;
        const std::vector<Vec2>& pts = big.regions[static_cast<std::size_t>(r.index)].shape.points;
        for (std::size_t k = 0; k < pts.size(); ++k) {
            const Vec2 a = pts[k], b = pts[(k + 1) % pts.size()];
            if ((a.x - 200) * (b.x - 200) <= 0 && a.x != b.x) edge_y = std::min(edge_y, a.y + (b.y - a.y) * (200 - a.x) / (b.x - a.x));
        }
    }
    ASSERT_LT(edge_y, 60.0);
    const double to_y = std::floor((edge_y - 0.5) * 4.0) / 4.0;
    char drag[96];
    std::snprintf(drag, sizeof drag, "drag 200 40 200 %.2f", to_y);
    t.run(std::string("view 200 40 4\nkey shift+g\ntool select\nclick 200 30\n") + drag);
    const Vec2 end = t.level().walls[static_cast<std::size_t>(wall)].points[1];
    const std::optional<ObjectSnap> on = snapToObjects(t.level(), end, 0.01, {{ObjectKind::Wall, wall}});
    ASSERT_TRUE(on.has_value()) << end.x << ", " << end.y;
    EXPECT_EQ(on->object.kind, ObjectKind::Region);
    EXPECT_GT(madeBy(t.level(), on->object), 0) << "a track's road";
    EXPECT_NEAR(end.y, edge_y, 0.05);
    EXPECT_NE(end.y, std::round(to_y)) << "not the grid's point";
}

// ---- saved pieces (issue 35 point 5) ----------------------------------------

TEST(EditorPieces, ASelectionSavedAsAPieceIsStampedElsewhere) {
    // A stand with two tyre stacks, saved as a piece; the stamp tool places
    // it with its middle where clicked, in another level too.
    const std::string dir = tempDir("pieces");
    LevelDef l = blank();
    for (auto [kind, at] : {std::pair{SceneryKind::Stand, Vec2{50, 50}}, std::pair{SceneryKind::TyreStack, Vec2{36, 46}},
                            std::pair{SceneryKind::TyreStack, Vec2{64, 46}}}) {
        LevelScenery p;
        p.kind = kind;
        p.position = at;
        l.scenery.push_back(p);
    }
    EditorOptions o = Session::options();
    o.pieces_dir = dir;
    {
        Editor ed(EditorDocument(l, "", "test.json"), o);
        std::string error;
        ASSERT_TRUE(ed.start(error)) << error;
        ASSERT_TRUE(ed.runScript("view 100 60 4\ntool select\ndrag 30 40 70 58\nexpect selection 3\npress Object\n"
                                 "field piece name = stand-corner\npress Save piece\n"
                                 "expect message saved piece stand-corner (3 object(s))",
                                 "script", error))
            << error;
    }
    const std::string file = dir + "/stand-corner.json";
    ASSERT_TRUE(fs::exists(file));
    const LevelDef piece = parseLevelFile(file);
    EXPECT_EQ(piece.scenery.size(), 3u);
    EXPECT_TRUE(piece.spawns.empty()) << "the piece holds what was selected, no more";
    // Stamped on a fresh level at (120, 80): the bounds' middle (50, 49.7:
    // x 35.4..64.6 with the stacks, y 45.4..54) goes there.
    Editor ed(EditorDocument(blank(), "", "other.json"), o);
    std::string error;
    ASSERT_TRUE(ed.start(error)) << error;
    ASSERT_TRUE(ed.runScript("view 100 60 4\ntool stamp\npress piece stand-corner\nclick 120 80\n"
                             "expect message placed piece stand-corner (3 object(s)) at (120.00, 80.00)\nexpect selection 3",
                             "script", error))
        << error;
    const LevelDef& got = ed.document().level();
    ASSERT_EQ(got.scenery.size(), 3u);
    const Vec2 shift = got.scenery[0].position - Vec2{50, 50};
    EXPECT_EQ(got.scenery[1].position, (Vec2{36, 46} + shift));
    EXPECT_EQ(got.scenery[2].position, (Vec2{64, 46} + shift));
    Aabb box;
    for (const LevelScenery& p : got.scenery) box.add(sceneryBounds(p));
    EXPECT_NEAR((box.min.x + box.max.x) / 2, 120.0, 0.006);
    EXPECT_NEAR((box.min.y + box.max.y) / 2, 80.0, 0.006);
    // One undo step takes the whole piece back.
    ASSERT_TRUE(ed.runScript("key ctrl+z", "script", error)) << error;
    EXPECT_TRUE(ed.document().level().scenery.empty());
    // A bad name is refused, and says why.
    ASSERT_TRUE(ed.runScript("key ctrl+y\ntool select\nkey ctrl+a\npress Object\nfield piece name = no/slash\npress Save piece\n"
                             "expect message save piece: a piece's name is 1 to 64 letters",
                             "script", error))
        << error;
}

TEST(EditorSnap, AMoveInCentimetresLeavesCentimetresInTheFile) {
    // -10 + 6.86 is -3.1399999999999997 in doubles: a move (a snap's pull, a
    // drag with the grid off) of a point in centimetres by centimetres gives
    // centimetres, so the file says -3.14.
    LevelDef l = blank();
    LevelScenery p;
    p.position = {-10, 0.25};
    l.scenery.push_back(p);
    l.spawns[0].position = {20.125, 60};  // not in centimetres: moved as it is
    translate(l, {{ObjectKind::Scenery, 0}, {ObjectKind::Spawn, 0}}, {6.86, 0.01});
    EXPECT_EQ(l.scenery[0].position, (Vec2{-3.14, 0.26}));
    EXPECT_NE(saveLevelText(l).find(R"({"kind": "tree", "position": [-3.14, 0.26]})"), std::string::npos);
    EXPECT_EQ(l.spawns[0].position.x, 20.125 + 6.86);
}

TEST(EditorSnap, AKnobThatTurnsDoesNotSnap) {
    // A building's turn knob dragged to 1.5 m from the grass square's corner
    // (60, 60) with object snap on: the building turns to face the pointer
    // (heading 136.4°, to 135 on the 5° steps: rotation 45°), as with snap
    // off, rather than to the corner (140°: rotation 50°).
    LevelDef l = withGrassSquare();
    LevelScenery b;
    b.kind = SceneryKind::Building;  // 14 m × 10 m: the knob across it, 5 m + a few px out
    b.position = {72, 50};
    l.scenery.push_back(b);
    Session on(l), off(l);
    for (Session* s : {&on, &off}) {
        if (s == &on) s->run("key shift+g");
        s->run("tool select\nclick 72 50");
        const auto hs = handlesOf(s->level(), {ObjectKind::Scenery, 0}, 24.0 / 4.0);  // the editor's knob: 24 px out at 4 px/m
        ASSERT_EQ(hs.size(), 2u);
        ASSERT_EQ(hs[1].kind, HandleKind::SceneryTurn);
        char drag[96];
        std::snprintf(drag, sizeof drag, "drag %.2f %.2f 61.5 60", hs[1].position.x, hs[1].position.y);
        s->run(drag);
    }
    EXPECT_EQ(on.level().scenery[0].rotation_deg, off.level().scenery[0].rotation_deg);
    EXPECT_EQ(off.level().scenery[0].rotation_deg, 45.0);
}

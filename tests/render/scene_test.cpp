// Frames of a running world, read back as pictures: each car's centre shows
// its colour, painted regions show their surface's colour in paint order, and
// braking hard on ice leaves skid marks.
#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>

#include "render_test_util.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"
#include "traction/render/level_art.hpp"
#include "traction/render/palette.hpp"
#include "traction/render/scene_renderer.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction::render {
namespace {

// The pixel holding world point p.
Rgb pixelAt(const Image& img, const View& view, Vec2 p) {
    const PointF s = view.toScreen(p);
    return img.at(static_cast<int>(std::floor(s.x)), static_cast<int>(std::floor(s.y)));
}

TEST(SceneRenderer, PixelUnderEachCarsCentreHasTheCarsColour) {
    const auto level = test::icePad();
    World world(level);
    const auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    const VehicleId a = world.addVehicle(buggy, world.spawnPose(0));
    const VehicleId b = world.addVehicle(buggy, Pose{{15.0, 10.0}, 0.3});
    DriverInput in;
    in.throttle = 1.0;
    in.steer = 0.4;  // turn, so the body is not axis-aligned
    world.setInput(a, in);
    world.setInput(b, in);
    for (int i = 0; i < 45; ++i) world.step();

    const std::string dir = test::scratchDir("car_colour");
    for (const CameraMode camera : {CameraMode::Follow, CameraMode::Overview}) {
        SceneOptions o;
        o.width = 320;
        o.height = 180;
        o.hud = false;  // it could cover a car in the corner
        SceneRenderer r(level, o);
        const SceneSnapshot scene = captureScene(world);
        r.draw(scene, camera, 1);
        const std::string path = dir + (camera == CameraMode::Follow ? "/follow.png" : "/overview.png");
        r.frame().savePng(path);
        const Image img = loadPng(path);
        EXPECT_EQ(pixelAt(img, r.view(), world.state(a).position), carColor(0));
        EXPECT_EQ(pixelAt(img, r.view(), world.state(b).position), carColor(1));
        if (camera == CameraMode::Follow) {
            // The followed car is where the camera, kept within the level and
            // its 10 m margin, puts it: the middle, moved as the clamp says.
            const double ppm = r.view().pixels_per_metre;
            Aabb box = levelBounds(*level);
            box.min = box.min - Vec2{10, 10};
            box.max = box.max + Vec2{10, 10};
            const Vec2 car = world.state(b).position;
            const Vec2 c = clampedCentre(box, car, 320 / ppm, 180 / ppm, 0.0);  // no HUD: no band
            const PointF s = r.view().toScreen(car);
            EXPECT_NEAR(s.x, 160.0 + (car.x - c.x) * ppm, 1.0);
            EXPECT_NEAR(s.y, 90.0 - (car.y - c.y) * ppm, 1.0);
        }
    }
}

TEST(SceneRenderer, FollowingCamerasStayWithinTheLevel) {
    // A view smaller than the box: the car at the centre away from the edges,
    // off centre near one, the view never past the box.
    const Aabb box{{0, 0}, {300, 200}};
    EXPECT_EQ(clampedCentre(box, {150, 100}, 160, 90, 0.0), (Vec2{150, 100}));
    EXPECT_EQ(clampedCentre(box, {20, 10}, 160, 90, 0.0), (Vec2{80, 45}));
    EXPECT_EQ(clampedCentre(box, {299, 150}, 160, 90, 0.0), (Vec2{220, 150}));
    // Near the top edge the car stays out of the band asked for (a quarter: 22.5 m).
    EXPECT_EQ(clampedCentre(box, {150, 195}, 160, 90, 0.0), (Vec2{150, 155}));
    EXPECT_EQ(clampedCentre(box, {150, 195}, 160, 90, 0.0, 0.25), (Vec2{150, 172.5}));
    // Larger than the box on an axis: the box's middle on it.
    EXPECT_EQ(clampedCentre(box, {20, 10}, 400, 90, 0.0), (Vec2{150, 45}));
    // Turned a quarter, the view's width lies along y.
    const Vec2 turned = clampedCentre(box, {20, 10}, 160, 90, 0.5 * 3.14159265358979);
    EXPECT_NEAR(turned.x, 45.0, 1e-6);
    EXPECT_NEAR(turned.y, 80.0, 1e-6);
}

// A replay's wall, box and circle events (a barrier dropped in mid-match)
// are not in the level the renderer caches: each frame draws them.
TEST(SceneRenderer, WallsAndObstaclesTheGameAddedAreDrawn) {
    const auto level = test::icePad();
    World world(level);
    const auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    const VehicleId car = world.addVehicle(buggy, world.spawnPose(0));
    const Vec2 at = world.state(car).position;
    world.addStaticBox(at + Vec2{8, 0}, {2, 2}, 0.3);
    world.addStaticCircle(at + Vec2{0, 8}, 1.5);
    world.addWall({at + Vec2{-10, -6}, at + Vec2{10, -6}}, false);
    world.step();
    SceneOptions o;
    o.width = 320;
    o.height = 180;
    o.hud = false;
    SceneRenderer r(level, o);
    const SceneSnapshot scene = captureScene(world);
    ASSERT_EQ(scene.statics.size(), 3u);
    r.draw(scene, CameraMode::Follow, 0);
    const std::string path = test::scratchDir("added_statics") + "/frame.png";
    r.frame().savePng(path);
    const Image img = loadPng(path);
    EXPECT_EQ(pixelAt(img, r.view(), at + Vec2{8, 0}), kObstacleColor);
    EXPECT_EQ(pixelAt(img, r.view(), at + Vec2{0, 8}), kObstacleColor);
    EXPECT_EQ(pixelAt(img, r.view(), at + Vec2{0, -6}), kWallColor);
    // Not drawn where nothing was added.
    EXPECT_NE(pixelAt(img, r.view(), at + Vec2{-8, 0}), kObstacleColor);
}

TEST(SceneRenderer, PaintedRegionsShowTheirSurfaceInPaintOrder) {
    const auto level = test::icePad();
    SceneOptions o;
    o.width = 1280;
    o.height = 720;
    SceneRenderer r(level, o);
    r.draw(SceneSnapshot{}, CameraMode::Overview, 0);  // no cars: the level alone
    const Image img = r.frame().image();
    const auto color = [&](const char* name) { return level->surfaces.at(static_cast<std::size_t>(level->findSurface(name))).color; };
    EXPECT_EQ(pixelAt(img, r.view(), {200, 15}), color("ice"));
    EXPECT_EQ(pixelAt(img, r.view(), {16, 32}), color("grass"));
    EXPECT_EQ(pixelAt(img, r.view(), {25, 32}), color("mud"));       // painted over the grass
    EXPECT_EQ(pixelAt(img, r.view(), {41, 4}), color("gravel"));     // an arm of the concave wedge
    EXPECT_EQ(pixelAt(img, r.view(), {44, 6.5}), color("ice"));      // its notch
    EXPECT_EQ(pixelAt(img, r.view(), {20, 12}), color("asphalt"));   // the default
}

TEST(SceneRenderer, EveryBundledLevelAgreesWithItsGroundAlmostEverywhere) {
    // Sample a grid over the picture: where the level's ground says surface S,
    // the pixel is S's colour, except on walls, obstacles and checkpoints;
    // inside a block (a closed wall without a spawn) it is the block colour;
    // outside the wall round the track, S's colour darkened (out of play).
    for (const std::string& name : bundledLevelNames()) {
        SCOPED_TRACE(name);
        const auto level = std::make_shared<const LevelDef>(loadLevel(name));
        const LevelGround ground(*level);
        SceneOptions o;
        o.width = 640;
        o.height = 360;
        SceneRenderer r(level, o);
        r.draw(SceneSnapshot{}, CameraMode::Overview, 0);
        const Image img = r.frame().image();
        int match = 0, total = 0;
        for (int gy = 0; gy < 45; ++gy)
            for (int gx = 0; gx < 80; ++gx) {
                const int x = 4 + gx * 8, y = 4 + gy * 8;
                const Vec2 p = r.view().toWorld(x + 0.5, y + 0.5);
                ++total;
                bool in_block = false;
                for (std::size_t b : blockWalls(*level))
                    in_block = in_block || pointInPolygon(level->walls[b].points, p);
                const int outer = playLoop(*level);
                const bool out_of_play = outer >= 0 && !pointInPolygon(level->walls[static_cast<std::size_t>(outer)].points, p);
                Rgb want = in_block ? kBlockColor : ground.sample(p).surface->color;
                if (out_of_play) want = outOfPlay(want);
                const Rgb got = img.at(x, y);
                auto near = [](int a, int b) { return std::abs(a - b) <= 2; };
                match += near(got.r, want.r) && near(got.g, want.g) && near(got.b, want.b) ? 1 : 0;
            }
        EXPECT_GT(match, total * 95 / 100) << match << " of " << total;
    }
}

// Pixels on ice, away from the car and the checkpoints, much darker than ice.
int darkIcePixels(const Image& img, const View& view, const LevelDef& level, Vec2 car) {
    const LevelGround ground(level);
    const int ice = level.findSurface("ice");
    const Rgb ice_color = level.surfaces.at(static_cast<std::size_t>(ice)).color;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Vec2 p = view.toWorld(x + 0.5, y + 0.5);
            if (ground.sample(p).surface->name != "ice" || (p - car).length() < 4.0) continue;
            bool near_checkpoint = false;
            for (const LevelCheckpoint& c : level.checkpoints)
                near_checkpoint = near_checkpoint || distanceToSegment(p, c.a, c.b) < 1.5;
            if (near_checkpoint) continue;
            n += test::luminance(img.at(x, y)) < test::luminance(ice_color) - 60.0 ? 1 : 0;
        }
    return n;
}

TEST(SceneRenderer, BrakingOnIceLeavesSkidMarks) {
    const ReplayDef replay = test::iceBrake();
    World world(replay.level_def, WorldConfig{replay.tick_hz});
    const VehicleId id = world.addVehicle(replay.cars[0].def, world.spawnPose(0));
    TapePlayer tape(replay.cars[0].inputs);
    SceneOptions o;
    o.width = 320;
    o.height = 180;
    o.hud = false;  // its dark panel is not a skid mark
    SceneRenderer marked(replay.level_def, o);
    o.skid_marks = false;
    SceneRenderer clean(replay.level_def, o);
    marked.addSkidMarks(captureScene(world));
    bool saturated = false;
    for (std::uint64_t t = 0; t < 720; ++t) {
        world.setInput(id, tape.inputAt(t));
        world.step();
        marked.addSkidMarks(captureScene(world));
        for (const TyreState& ts : world.state(id).tyres)
            saturated = saturated || (ts.saturated && ts.surface && ts.surface->name == "ice");
    }
    ASSERT_TRUE(saturated) << "the replay should lock the wheels on ice";
    EXPECT_GT(marked.skidMarkCount(), 100u);

    const SceneSnapshot scene = captureScene(world);
    const Vec2 car = world.state(id).position;
    marked.draw(scene, CameraMode::Follow, 0);
    clean.draw(scene, CameraMode::Follow, 0);
    const std::string path = test::scratchDir("skid") + "/frame.png";
    marked.frame().savePng(path);
    const Image with = loadPng(path);
    const Image without = clean.frame().image();
    EXPECT_GT(darkIcePixels(with, marked.view(), *replay.level_def, car), 100);
    EXPECT_EQ(darkIcePixels(without, clean.view(), *replay.level_def, car), 0);
    // The marks lie behind the car along its track (y = 20 m, braking began near x = 43 m).
    int behind = 0;
    for (double x = 62.0; x < car.x - 5.0; x += 0.25) {
        if (std::fabs(x - 90.0) < 1.5) continue;  // the finish line's dark squares
        for (double y = 18.5; y <= 21.5; y += 0.25)
            behind += test::luminance(pixelAt(with, marked.view(), {x, y})) < 120.0 ? 1 : 0;
    }
    EXPECT_GT(behind, 20);

    // A restart forgets them.
    marked.clearSkidMarks();
    EXPECT_EQ(marked.skidMarkCount(), 0u);
    marked.draw(scene, CameraMode::Follow, 0);
    EXPECT_EQ(darkIcePixels(marked.frame().image(), marked.view(), *replay.level_def, car), 0);
}

TEST(Scene, InterpolationBlendsPositionsAndAnglesTheShortWay) {
    SceneSnapshot a, b;
    a.cars.resize(1);
    b.cars.resize(1);
    a.cars[0].position = {0, 0};
    b.cars[0].position = {2, 4};
    a.cars[0].heading_rad = 3.0;
    b.cars[0].heading_rad = -3.0;  // 0.28 rad the short way, across ±π
    a.time_s = 1.0;
    b.time_s = 2.0;
    const SceneSnapshot m = interpolateScene(a, b, 0.5);
    EXPECT_DOUBLE_EQ(m.cars[0].position.x, 1.0);
    EXPECT_DOUBLE_EQ(m.cars[0].position.y, 2.0);
    EXPECT_NEAR(std::fabs(m.cars[0].heading_rad), 3.14159, 1e-3);
    EXPECT_DOUBLE_EQ(m.time_s, 1.5);
    b.cars.resize(2);
    EXPECT_EQ(interpolateScene(a, b, 0.5).cars.size(), 2u);  // different cars: the later
}

TEST(SceneRenderer, NorthIsUpAndEastIsRightOnTheScreen) {
    // Four quadrants of different surfaces, checked at fixed pixels of the
    // picture (not through the renderer's own View): a mirrored or rotated
    // picture fails here.
    const auto level = std::make_shared<const LevelDef>(loadLevelText(R"({
      "format": "traction-level", "version": 1, "name": "quadrants", "default_surface": "asphalt",
      "regions": [
        {"surface": "ice",   "rect": {"center": [-25,  25], "size": [50, 50]}},
        {"surface": "snow",  "rect": {"center": [ 25,  25], "size": [50, 50]}},
        {"surface": "mud",   "rect": {"center": [-25, -25], "size": [50, 50]}},
        {"surface": "grass", "rect": {"center": [ 25, -25], "size": [50, 50]}}
      ],
      "spawns": [{"position": [0, 0], "heading_deg": 0}]
    })", "quadrants.json"));
    SceneOptions o;
    o.width = 400;
    o.height = 400;
    SceneRenderer r(level, o);
    r.draw(SceneSnapshot{}, CameraMode::Overview, 0);
    const Image img = r.frame().image();
    const auto color = [&](const char* name) {
        return level->surfaces.at(static_cast<std::size_t>(level->findSurface(name))).color;
    };
    const auto at = [&](int x, int y) { return img.at(x, y); };
    EXPECT_EQ(at(120, 120), color("ice"));    // top left: north-west
    EXPECT_EQ(at(280, 120), color("snow"));   // top right: north-east
    EXPECT_EQ(at(120, 280), color("mud"));    // bottom left: south-west
    EXPECT_EQ(at(280, 280), color("grass"));  // bottom right: south-east
}

// A car in the air (issue 31): its shadow falls on the ground south-east of
// it, and it is drawn a little larger; on the ground neither.
TEST(SceneRenderer, ACarInTheAirCastsAShadow) {
    const auto level = test::icePad();
    World world(level);
    // On the pad's corner (never stepped: only the picture matters).
    world.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")), Pose{{0.0, 0.0}, 0.0}, World::Placement::Overlap);
    SceneOptions o;
    o.width = 320;
    o.height = 180;
    o.hud = false;
    SceneRenderer r(level, o);
    SceneSnapshot scene = captureScene(world);
    const std::string dir = test::scratchDir("shadow");
    auto draw = [&](double height, const char* name) {
        scene.cars[0].height_m = height;
        r.draw(scene, CameraMode::Follow, 0);
        r.frame().savePng(dir + "/" + name);
        return loadPng(dir + "/" + name);
    };
    const Image ground = draw(0.0, "ground.png"), air = draw(3.0, "air.png");
    // 1.8 m south-east of the centre at 3 m up: the shadow's middle, 2.3 m
    // right of the car's middle (clear of its 1.05 m half width, and of the
    // 18 % more it is drawn); on the ground, the ice.
    const Vec2 shadow{3.0 * 0.6 + 0.5, -3.0 * 0.6 - 0.5};
    const Rgb ice = pixelAt(ground, r.view(), shadow), dark = pixelAt(air, r.view(), shadow);
    EXPECT_LT(dark.r + dark.g + dark.b, 0.75 * (ice.r + ice.g + ice.b)) << "a shadow: a third dark";
    // 3 m up the body is 18 % larger: its front edge reaches further ahead.
    const Vec2 past_nose{0.5 * 4.8 + 0.3, 0.0};
    EXPECT_NE(pixelAt(ground, r.view(), past_nose), carColor(0));
    EXPECT_EQ(pixelAt(air, r.view(), past_nose), carColor(0));
}

// Rain (issue 31, item 6): World::setSurface gives the level's asphalt the
// built-in wet asphalt's values; the frame draws it in their darker colour
// and the HUD names it WET ASPHALT; resetSurface brings both back.
TEST(SceneRenderer, RainDarkensTheAsphaltAndTheHudReadsWetAsphalt) {
    const auto level = test::icePad();
    World world(level);
    world.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")), world.spawnPose(0));
    world.step();
    SceneOptions o;
    o.width = 320;
    o.height = 180;
    o.hud = false;
    SceneRenderer r(level, o);
    o.hud = true;
    SceneRenderer with_hud(level, o);
    const Vec2 beside{15.0, 26.0};  // asphalt, 6 m north of the car
    ASSERT_EQ(world.surfaceAt(beside).surface->name, "asphalt");
    auto frame = [&](SceneRenderer& rr) {
        const SceneSnapshot s = captureScene(world);
        rr.draw(s, CameraMode::Follow, 0);
        return std::make_pair(s, rr.frame().image());
    };
    const auto [dry, dry_img] = frame(r);
    EXPECT_EQ(pixelAt(dry_img, r.view(), beside), builtinSurface("asphalt").color);
    EXPECT_EQ(dry.cars[0].tyres[0].surface, "asphalt");
    const Image dry_hud = frame(with_hud).second;

    world.setSurface("asphalt", builtinSurface("wet_asphalt"));
    world.step();
    const auto [wet, wet_img] = frame(r);
    EXPECT_EQ(pixelAt(wet_img, r.view(), beside), builtinSurface("wet_asphalt").color) << "the background redrawn wet";
    for (const TyreSnapshot& t : wet.cars[0].tyres) EXPECT_EQ(t.surface, "wet_asphalt");
    const Image wet_hud = frame(with_hud).second;
    // The HUD's wheel lines changed (ASPHALT to WET ASPHALT), the rest of it not.
    const RectI hud = with_hud.hudBox();
    ASSERT_GT(hud.w, 0);
    int changed = 0;
    for (int y = hud.y; y < hud.y + hud.h; ++y)
        for (int x = hud.x; x < hud.x + hud.w; ++x) changed += dry_hud.at(x, y) != wet_hud.at(x, y) ? 1 : 0;
    EXPECT_GT(changed, 50) << "the wheels' surface names";

    world.resetSurface("asphalt");
    world.step();
    const auto [again, again_img] = frame(r);
    EXPECT_EQ(pixelAt(again_img, r.view(), beside), builtinSurface("asphalt").color) << "the rain gone";
    EXPECT_EQ(again.cars[0].tyres[0].surface, "asphalt");
}

// Skid marks a rollback takes back (issue 31, item 6): braking on ice with
// a rollback of 8 ticks every 5 ticks, each first re-simulated with other
// inputs (a misprediction: full throttle, steering), leaves the marks, and
// the frame, of the run that never rolled back. In both looks: the game
// look bakes no marks but draws them fading by their time each frame.
void rollbackOf8TicksLeavesTheSameSkidMarks(Look look) {
    const ReplayDef replay = test::iceBrake();
    WorldConfig config{replay.tick_hz};
    config.neutral_saves = true;
    SceneOptions o;
    o.width = 320;
    o.height = 180;
    o.hud = false;
    o.look = look;
    struct Run {
        World world;
        VehicleId id;
        SceneRenderer renderer;
        Run(const ReplayDef& r, WorldConfig c, SceneOptions o)
            : world(r.level_def, c), id(world.addVehicle(r.cars[0].def, world.spawnPose(0))), renderer(r.level_def, o) {
            renderer.addSkidMarks(captureScene(world));
        }
        void tick(const DriverInput& in) {
            world.setInput(id, in);
            world.step();
            renderer.addSkidMarks(captureScene(world));
        }
    };
    TapePlayer tape(replay.cars[0].inputs);
    Run plain(replay, config, o), rolled(replay, config, o);
    DriverInput wrong;
    wrong.throttle = 1.0;
    wrong.steer = 0.6;
    std::size_t mispredicted_marks = 0;
    for (std::uint64_t t = 0; t < 600; ++t) {
        plain.tick(tape.inputAt(t));
        rolled.tick(tape.inputAt(t));
        if (t >= 8 && t % 5 == 0) {
            // Back 8 ticks: re-simulated wrongly, then rightly.
            const WorldSnapshot now = rolled.world.saveState();
            const std::size_t before = rolled.renderer.skidMarkCount();
            for (int k = 0; k < 8; ++k) rolled.tick(wrong);
            mispredicted_marks += rolled.renderer.skidMarkCount() - before;
            rolled.world.restoreState(now);
            // The tick restored (t + 1) comes again: the renderer takes back
            // the marks from it on and lays its own again.
            rolled.renderer.addSkidMarks(captureScene(rolled.world));
        }
    }
    EXPECT_GT(mispredicted_marks, 100u) << "the wrong inputs laid marks of their own";
    ASSERT_GT(plain.renderer.skidMarkCount(), 100u);
    ASSERT_EQ(rolled.renderer.skidMarkCount(), plain.renderer.skidMarkCount());
    EXPECT_TRUE(rolled.renderer.skidMarks() == plain.renderer.skidMarks()) << "every mark, bit for bit";
    // And the frames: marks older than kSkidMarkRollbackTicks in the cache, the rest over it.
    const SceneSnapshot scene = captureScene(plain.world);
    plain.renderer.draw(scene, CameraMode::Follow, 0);
    rolled.renderer.draw(scene, CameraMode::Follow, 0);
    const Image a = plain.renderer.frame().image(), b = rolled.renderer.frame().image();
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i] ? 1 : 0;
    EXPECT_EQ(differ, 0u);
}

TEST(SceneRenderer, ARollbackOf8TicksLeavesTheSameSkidMarksAsNoRollback) {
    rollbackOf8TicksLeavesTheSameSkidMarks(Look::Flat);
}

TEST(SceneRenderer, ARollbackOf8TicksLeavesTheSameSkidMarksInTheGameLook) {
    rollbackOf8TicksLeavesTheSameSkidMarks(Look::Game);
}

}  // namespace
}  // namespace traction::render

namespace traction::render {
namespace {

// The spread of one channel over a square of pixels round (x, y).
double spread(const Image& img, int x, int y, int half) {
    double sum = 0, sq = 0;
    int n = 0;
    for (int j = y - half; j <= y + half; ++j)
        for (int i = x - half; i <= x + half; ++i) {
            const double v = img.at(i, j).g;
            sum += v;
            sq += v * v;
            ++n;
        }
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sq / n - mean * mean));
}

// A frame of the bundled city with one buggy on its grid, in a look.
Image cityFrame(Look look, CameraMode camera = CameraMode::Follow) {
    auto level = std::make_shared<const LevelDef>(loadLevel("city"));
    World world(level);
    world.addVehicle(std::make_shared<const VehicleDef>(loadVehicle("buggy")), world.spawnPose(0));
    SceneOptions o;
    o.width = 320;
    o.height = 180;
    o.hud = false;
    o.follow_view_height_m = 40;
    o.look = look;
    SceneRenderer r(level, o);
    r.draw(captureScene(world), camera, 0);
    return r.frame().image();
}

TEST(GameLook, TexturesTheGroundTheFlatLookDoesNot) {
    // The same frame in both looks: asphalt flat is one colour, textured it
    // varies (grain and patches); the game look is drawn the same each time.
    const Image flat = cityFrame(Look::Flat), game = cityFrame(Look::Game);
    // A stretch of bare asphalt below the grid (the car at the view's centre, clamped).
    EXPECT_EQ(spread(flat, 40, 150, 6), 0.0);
    EXPECT_GT(spread(game, 40, 150, 6), 2.0);
    const Image again = cityFrame(Look::Game);
    for (int y = 0; y < 180; y += 7)
        for (int x = 0; x < 320; x += 7) ASSERT_EQ(game.at(x, y), again.at(x, y)) << x << ", " << y;
    // The chase camera in the game look turns the textured ground (no flat hole).
    const Image chase = cityFrame(Look::Game, CameraMode::Chase);
    EXPECT_GT(spread(chase, 40, 150, 6) + spread(chase, 280, 30, 6), 2.0);
}

TEST(GameLook, SkidMarksFadeWithTheirAge) {
    // One mark laid at 0 s: dark at first, fainter at half its life, gone
    // after it; the flat look keeps it as it was.
    const auto level = test::icePad();
    for (const Look look : {Look::Game, Look::Flat}) {
        SCOPED_TRACE(look == Look::Game ? "game" : "flat");
        SceneOptions o;
        o.width = 160;
        o.height = 90;
        o.hud = false;
        o.look = look;
        SceneRenderer r(level, o);
        SceneSnapshot s;
        CarSnapshot car;
        car.position = {260, 8};  // out of the way of the mark
        for (TyreSnapshot& t : car.tyres) t.position = {130, 20};
        s.cars.push_back(car);
        r.addSkidMarks(s);
        // Along the ice sheet, a metre a tick (a longer step is a reset, no
        // mark), every one at 0 s; a tick not after the last would be a rollback.
        for (double x = 131; x <= 200; x += 1.0) {
            ++s.tick;
            for (TyreSnapshot& t : s.cars[0].tyres) {
                t.position = {x, 20};
                t.skidding = true;
            }
            r.addSkidMarks(s);
        }
        const View v = r.cameraView(s, CameraMode::Overview, 0);
        const PointF mid = v.toScreen({165, 20});
        auto darkness = [&](double at_s) {
            s.time_s = at_s;
            r.draw(s, CameraMode::Overview, 0);
            const Rgb under = r.frame().pixel(static_cast<int>(mid.x), static_cast<int>(mid.y));
            const Rgb beside = r.frame().pixel(static_cast<int>(mid.x), static_cast<int>(mid.y) + 5);
            return static_cast<int>(beside.g) - static_cast<int>(under.g);
        };
        const int fresh = darkness(0.0), half = darkness(0.5 * kSkidMarkLifeS), gone = darkness(1.2 * kSkidMarkLifeS);
        EXPECT_GT(fresh, 30);
        if (look == Look::Game) {
            EXPECT_LT(half, fresh - 10);
            EXPECT_GT(half, 5);
            EXPECT_LE(std::abs(gone), 12) << "gone (the ground's texture left)";
        } else {
            EXPECT_EQ(half, fresh);
            EXPECT_EQ(gone, fresh);
        }
    }
}

}  // namespace
}  // namespace traction::render

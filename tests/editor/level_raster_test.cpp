// The editor's cached level picture: after edits that redraw only a part, it
// shows exactly what a whole redraw shows; after pans, the same but for a few
// edge pixels where the float rounding of a shifted view falls the other way.
#include <gtest/gtest.h>

#include "level_raster.hpp"
#include "traction/level_io.hpp"
#include "traction/render/level_art.hpp"

using namespace traction;
using namespace traction::editor;

namespace {

render::LevelArtOptions art() {
    render::LevelArtOptions o;
    o.spawns = o.driving_line = o.labels = o.dynamic_props = o.slopes = true;
    return o;
}

constexpr int kW = 640, kH = 400;
// Edge pixels a pan may flip (of 256,000): a few per pan, never a whole shape.
constexpr std::size_t kPanSlack = 64;

// Pixels that differ from a whole redraw of `level` through `view`.
std::size_t differing(const render::Canvas& got, const LevelDef& level, const render::View& view) {
    render::Canvas want(kW, kH);
    render::drawLevel(want, level, view, art());
    const render::Image a = got.image(), b = want.image();
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) n += a.pixels[i] == b.pixels[i] ? 0 : 1;
    return n;
}

render::View cityView() {
    render::View v;
    v.pixels_per_metre = 2.5;
    v.top_left = {-10.0, 235.0};
    return v;
}

}  // namespace

TEST(LevelRaster, EditsRedrawOnlyTheirPartAndMatchAWholeRedraw) {
    LevelDef level = loadLevel("city");
    const render::View view = cityView();
    LevelRaster r(kW, kH, art());
    std::uint64_t rev = 1;
    EXPECT_EQ(differing(r.update(level, rev, view), level, view), 0u);
    EXPECT_EQ(r.stats().full_redraws, 1u);

    level.regions[2].shape.center = level.regions[2].shape.center + Vec2{15, 20};  // move a puddle
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    level.spawns.push_back({{150, 114}, 45.0});  // a new spawn
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    level.checkpoints.pop_back();  // the finish moves to the one before
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    level.regions.erase(level.regions.begin());  // the cross street goes
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    level.walls.back().points[0] = level.walls.back().points[0] + Vec2{-5, 3};
    level.obstacles[3].shape.center = {200, 100};
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    level.driving_line.corner_radius = 20.0;
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    EXPECT_EQ(r.stats().full_redraws, 1u) << "each edit redrew only its part";
    EXPECT_LT(r.stats().pixels_redrawn, 7ull * kW * kH) << "and less than the whole picture each time";

    // The spawns leave the wall round the town: nothing is out of play any more.
    for (LevelSpawn& sp : level.spawns) sp.position = sp.position + Vec2{0, -400};
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    EXPECT_EQ(r.stats().full_redraws, 2u);
    level.surfaces[static_cast<std::size_t>(level.findSurface("asphalt"))].color = {10, 20, 30};
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    EXPECT_EQ(r.stats().full_redraws, 3u) << "a colour is everywhere: all of it";
}

TEST(LevelRaster, PansScrollAndDrawOnlyTheUncoveredStrips) {
    LevelDef level = loadLevel("snow");
    render::View view = cityView();
    LevelRaster r(kW, kH, art());
    std::uint64_t rev = 1;
    r.update(level, rev, view);
    const std::pair<int, int> pans[] = {{37, -23}, {-120, 0}, {0, 90}, {5, 5}, {-300, 200}};
    for (const auto& [dx, dy] : pans) {
        view.top_left = {view.top_left.x - dx / view.pixels_per_metre, view.top_left.y + dy / view.pixels_per_metre};
        EXPECT_LE(differing(r.update(level, rev, view), level, view), kPanSlack) << dx << "," << dy;
    }
    EXPECT_EQ(r.stats().full_redraws, 1u);
    EXPECT_EQ(r.stats().scrolls, 5u);
    // A pan and an edit in the same update.
    view.top_left = {view.top_left.x - 10 / view.pixels_per_metre, view.top_left.y};
    level.regions[0].surface = level.findSurface("ice");
    EXPECT_LE(differing(r.update(level, ++rev, view), level, view), kPanSlack);
    // A zoom draws it all again.
    view.pixels_per_metre *= 1.25;
    EXPECT_EQ(differing(r.update(level, rev, view), level, view), 0u);
    EXPECT_EQ(r.stats().full_redraws, 2u);
}

TEST(LevelRaster, ACheckpointLabelMovesOffASpawnAndTheCacheFollows) {
    // Issue 23: the grid's numbers covered FINISH. A checkpoint across x = 100
    // from y 0 to 40: its label a fifth of the way along, at (100, 8), unless
    // a spawn (or its number) is under it there.
    LevelDef level = loadLevel("city");
    level.checkpoints = {{{60, 0}, {60, 40}}, {{100, 0}, {100, 40}}};
    const Vec2 usual = render::checkpointLabelPoint(level, 1, 2.5, 1);
    EXPECT_EQ(usual, (Vec2{100, 8}));
    const render::View view = cityView();
    LevelRaster r(kW, kH, art());
    std::uint64_t rev = 1;
    EXPECT_EQ(differing(r.update(level, rev, view), level, view), 0u);
    // A spawn driven onto the label: the label moves along the checkpoint,
    // clear of it, and the cached picture redraws it there.
    level.spawns.push_back({{100, 8}, 0.0});
    const Vec2 moved = render::checkpointLabelPoint(level, 1, 2.5, 1);
    EXPECT_NE(moved, usual);
    EXPECT_GT((moved - Vec2{100, 8}).length(), 10.0);
    EXPECT_EQ(differing(r.update(level, ++rev, view), level, view), 0u);
    EXPECT_EQ(r.stats().full_redraws, 1u);
}

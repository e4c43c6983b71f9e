// The overview, level picture and plots, read back as pictures: the path
// passes through every checkpoint it crossed, braking and sliding are marked,
// the legend shows each surface, plots have their axes. And the render job
// writes every file it names.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>

#include "render_test_util.hpp"
#include "traction/autopilot.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_io.hpp"
#include "traction/race_driver.hpp"
#include "traction/render/level_picture.hpp"
#include "traction/render/racing_line_picture.hpp"
#include "traction/render/overview.hpp"
#include "traction/render/palette.hpp"
#include "traction/render/plots.hpp"
#include "traction/render/render_job.hpp"
#include "traction/render/run_trace.hpp"
#include "traction/replay_runner.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

namespace traction::render {
namespace {

RunTrace play(const ReplayDef& r) {
    ReplayPlayback playback(r);
    RunTrace trace;
    trace.record(playback.world());
    while (!playback.done()) {
        playback.step();
        trace.record(playback.world());
    }
    return trace;
}

// Some pixel along the checkpoint's line has a path colour.
bool pathCrosses(const Image& img, const View& view, const LevelCheckpoint& cp) {
    const double len = (cp.b - cp.a).length();
    for (double d = 0.0; d <= len; d += 0.05) {
        const PointF s = view.toScreen(cp.a + (cp.b - cp.a) * (d / len));
        const int x = static_cast<int>(s.x), y = static_cast<int>(s.y);
        if (x >= 0 && y >= 0 && x < img.width && y < img.height && test::isRampColor(img.at(x, y))) return true;
    }
    return false;
}

int count(const Image& img, Rgb c) {
    int n = 0;
    for (const Rgb& p : img.pixels) n += p == c ? 1 : 0;
    return n;
}

TEST(Overview, PathPassesThroughEveryCheckpointCrossed) {
    const ReplayDef r = test::iceBrake();
    const RunTrace trace = play(r);
    ASSERT_EQ(trace.crossings().size(), 3u);  // checkpoints 0 and 1, then the finish (a lap)
    EXPECT_TRUE(trace.crossings().back().lap);
    Canvas c(480, 270);
    const View view = drawOverview(c, *r.level_def, trace);
    const std::string path = test::scratchDir("overview") + "/overview.png";
    c.savePng(path);
    const Image img = loadPng(path);
    for (std::size_t i = 0; i < r.level_def->checkpoints.size(); ++i)
        EXPECT_TRUE(pathCrosses(img, view, r.level_def->checkpoints[i])) << "checkpoint " << i;
    // It braked (a black band) and its locked wheels slid (magenta).
    EXPECT_GT(count(img, kBrakeMarkColor), 20);
    EXPECT_GT(count(img, kSlideMarkColor), 20);
}

TEST(Overview, ALapOfTheOffroadLevelCrossesAllNineCheckpoints) {
    const auto level = std::make_shared<const LevelDef>(loadLevel("offroad"));
    const auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    const ReplayDef r = autodrive("offroad", level, "buggy", buggy, 0, 1, 60.0, 60 * 150);
    const RunTrace trace = play(r);
    Canvas c(640, 360);
    const View view = drawOverview(c, *level, trace);
    const Image img = c.image();
    ASSERT_EQ(level->checkpoints.size(), 9u);
    for (std::size_t i = 0; i < level->checkpoints.size(); ++i)
        EXPECT_TRUE(pathCrosses(img, view, level->checkpoints[i])) << "checkpoint " << i;
}

// The longest run of `c` along any row and down any column.
std::pair<int, int> longestRuns(const Image& img, Rgb c) {
    int row = 0, col = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0, run = 0; x < img.width; ++x) {
            run = img.at(x, y) == c ? run + 1 : 0;
            row = std::max(row, run);
        }
    for (int x = 0; x < img.width; ++x)
        for (int y = 0, run = 0; y < img.height; ++y) {
            run = img.at(x, y) == c ? run + 1 : 0;
            col = std::max(col, run);
        }
    return {row, col};
}

TEST(Plots, EachHasItsAxesAndSomeData) {
    const RunTrace trace = play(test::iceBrake());
    const std::string dir = test::scratchDir("plots");
    const struct {
        void (*draw)(Canvas&, const RunTrace&, std::size_t);
        const char* name;
        double min_row, min_column;  // the axes' shares of the width and the height
    } plots[] = {{plotSpeed, "speed", 0.6, 0.25},
                 {plotFrictionCircle, "friction", 0.45, 0.6},  // square, legend beside it
                 {plotTyreCurve, "curve", 0.6, 0.6},
                 {plotDynamics, "dynamics", 0.6, 0.25},
                 {plotGG, "gg", 0.45, 0.6}};
    for (const auto& p : plots) {
        SCOPED_TRACE(p.name);
        Canvas c(480, 300);
        p.draw(c, trace, 0);
        const std::string path = dir + "/" + p.name + ".png";
        c.savePng(path);
        const Image img = loadPng(path);
        const auto [row, col] = longestRuns(img, kAxisColor);
        EXPECT_GT(row, static_cast<int>(img.width * p.min_row));
        EXPECT_GT(col, static_cast<int>(img.height * p.min_column));
        int data = 0;  // coloured pixels: neither paper, grid, nor ink
        for (const Rgb& q : img.pixels)
            data += std::max({q.r, q.g, q.b}) - std::min({q.r, q.g, q.b}) > 60 ? 1 : 0;
        EXPECT_GT(data, 50);
    }
    // A car the run does not have: a picture without axes, not a crash.
    Canvas c(200, 100);
    plotSpeed(c, trace, 5);
    EXPECT_LT(longestRuns(c.image(), kAxisColor).first, 100);
}

TEST(LevelPicture, LegendShowsEverySurfaceTheLevelUses) {
    const auto level = test::icePad();
    Canvas c(640, 360);
    const View view = drawLevelPicture(c, *level);
    const Image img = c.image();
    // The map is left of the legend; find where the legend starts.
    const PointF right = view.toScreen({300.0 + 6.0, 0.0});
    const int legend_x = static_cast<int>(right.x) + 1;
    ASSERT_LT(legend_x, img.width - 40);
    for (const char* name : {"asphalt", "ice", "grass", "mud", "gravel"}) {
        const Rgb col = level->surfaces.at(static_cast<std::size_t>(level->findSurface(name))).color;
        int in_legend = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = legend_x; x < img.width; ++x) in_legend += img.at(x, y) == col ? 1 : 0;
        EXPECT_GT(in_legend, 9) << name << " has no swatch";
    }
    const PointF ice = view.toScreen({200, 15});
    EXPECT_EQ(img.at(static_cast<int>(ice.x), static_cast<int>(ice.y)),
              level->surfaces.at(static_cast<std::size_t>(level->findSurface("ice"))).color);
}

TEST(Plots, TheSpeedPlotRunsTheSurfaceAlongItsBottom) {
    const RunTrace trace = play(test::iceBrake());
    std::set<std::string> names;
    for (const auto& sf : trace.surfaces()) names.insert(sf.name);
    EXPECT_EQ(names, (std::set<std::string>{"asphalt", "ice"})) << "the run starts on asphalt and brakes on ice";
    Canvas c(480, 300);
    plotSpeed(c, trace, 0);
    // A band 5 px high along most of the speed panel's width, in those colours.
    const Image img = c.image();
    int band = 0;
    for (const auto& sf : trace.surfaces()) band += count(img, sf.color);
    EXPECT_GT(band, 5 * 300);
    EXPECT_GT(count(img, trace.surfaces()[1].color), 5 * 30) << "the ice shows";
}

TEST(Plots, TheDriftTurnsYawsAndPullsSideways) {
    const RunTrace trace = play(loadReplayFile(std::string(TRACTION_REPLAY_TEST_DIR) + "/offroad_drift.json"));
    const auto& ss = trace.cars().at(0).samples;
    double yaw = 0.0, beta = 0.0, lat = 0.0;
    for (const CarSample& c : ss) {
        yaw = std::max(yaw, std::fabs(c.yaw_rate));
        beta = std::max(beta, std::fabs(c.bodySlip()));
        lat = std::max(lat, std::fabs(c.local_accel.y));
    }
    EXPECT_GT(yaw, 0.5) << "rad/s";
    EXPECT_GT(beta, 0.3) << "rad: a drift";
    EXPECT_GT(lat, 3.0) << "m/s²";
    Canvas dyn(480, 300), gg(480, 300);
    plotDynamics(dyn, trace, 0);
    plotGG(gg, trace, 0);
    EXPECT_GT(count(dyn.image(), Rgb{120, 40, 170}), 100) << "the yaw-rate trace";
    int dots = 0;  // coloured: neither paper, grid, rings nor ink
    for (const Rgb& q : gg.image().pixels) dots += std::max({q.r, q.g, q.b}) - std::min({q.r, q.g, q.b}) > 60 ? 1 : 0;
    EXPECT_GT(dots, 100) << "speed-coloured points";
}

TEST(RenderJob, WritesTheFramesOverviewAndPlotsItNames) {
    const std::string dir = test::scratchDir("job");
    RenderJobOptions o;
    o.width = 160;
    o.height = 90;
    o.plot_width = 320;
    o.plot_height = 200;
    o.every = 240;
    const RenderJobResult r = renderReplay(test::iceBrake(), dir, o);
    ASSERT_EQ(r.frames.size(), 5u);  // ticks 0, 240, 480, 720, 960
    EXPECT_EQ(std::filesystem::path(r.frames[1]).filename(), "frame_000240.png");
    ASSERT_EQ(r.pictures.size(), 6u);
    for (const auto& f : r.frames) EXPECT_EQ(loadPng(f).width, 160);
    for (const char* name : {"overview.png", "plot_speed.png", "plot_friction_circle.png", "plot_tyre_curve.png",
                             "plot_dynamics.png", "plot_gg.png"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + name)) << name;
    EXPECT_EQ(loadPng(dir + "/plot_speed.png").width, 320);
    // The run is the replay's: the same final state as traction run.
    EXPECT_EQ(r.ticks, 960u);
    EXPECT_EQ(r.state_hash, runReplay(test::iceBrake()).state_hash);

    o.car = 1;
    EXPECT_THROW(renderReplay(test::iceBrake(), dir, o), std::invalid_argument);
    const RenderJobResult lv = renderLevel(*test::icePad(), dir, o);
    ASSERT_EQ(lv.pictures.size(), 1u);
    EXPECT_EQ(loadPng(lv.pictures[0]).height, 90);
}

}  // namespace
}  // namespace traction::render

namespace traction::render {
namespace {

bool overlap(RectI a, RectI b) { return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h; }

// CIE76 colour difference (sRGB, D65): about 2.3 is the least an eye sees
// side by side; 10 is clearly another colour.
double deltaE(Rgb a, Rgb b) {
    auto lab = [](Rgb c) {
        auto lin = [](std::uint8_t u) {
            const double v = u / 255.0;
            return v > 0.04045 ? std::pow((v + 0.055) / 1.055, 2.4) : v / 12.92;
        };
        const double r = lin(c.r), g = lin(c.g), bl = lin(c.b);
        const double x = (0.4124 * r + 0.3576 * g + 0.1805 * bl) / 0.95047, y = 0.2126 * r + 0.7152 * g + 0.0722 * bl,
                     z = (0.0193 * r + 0.1192 * g + 0.9505 * bl) / 1.08883;
        auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
        return std::array<double, 3>{116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
    };
    const auto p = lab(a), q = lab(b);
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

TEST(Labels, NoLabelCoversAnotherOrTheLegendOnAnyBundledLevel) {
    // The racing-line picture (the level picture with the line and its two
    // speed labels) of each bundled level at both sizes the main job and a
    // small screen use: every label's plate apart from every other's, on the
    // map and off the legend (issue 38: FINISH under the scale bar, the
    // figures' box over the track, labels under the line; the slopes' grades
    // were drawn under the racing line and left out of the check).
    for (const char* name : {"city", "offroad", "snow"}) {
        const LevelDef level = loadLevel(name);
        const auto course = computeCourse(level, loadVehicle("buggy"));
        const RaceDriver driver(course);
        for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}}) {
            SCOPED_TRACE(::testing::Message() << name << " " << w << "x" << h);
            Canvas c(w, h);
            PictureLayout layout;
            drawRacingLinePicture(c, level, course->line, driver.plan(), "BUGGY", &layout);
            ASSERT_EQ(layout.panels.size(), 1u);
            const RectI legend = layout.panels.front();
            // Checkpoints, spawns, each slope's grade (offroad's two hills:
            // a road and its runoff share one arrow) and the two speeds.
            std::set<std::array<double, 4>> hills;
            for (const LevelRegion& r : level.regions)
                if (r.has_slope && r.slope.grade_deg > 0.0) {
                    const Aabb b = shapeBounds(r.shape);
                    hills.insert({std::round(b.min.x + b.max.x), std::round(b.min.y + b.max.y), r.slope.grade_deg,
                                  r.slope.downhill_deg});
                }
            const std::size_t slopes = hills.size();
            const std::size_t expected = level.checkpoints.size() + level.spawns.size() + slopes + 2;
            EXPECT_EQ(layout.labels.size(), expected);
            for (std::size_t i = 0; i < layout.labels.size(); ++i) {
                const RectI a = layout.labels[i];
                EXPECT_TRUE(a.x >= 0 && a.y >= 0 && a.x + a.w <= legend.x && a.y + a.h <= h) << "label " << i;
                for (std::size_t j = i + 1; j < layout.labels.size(); ++j)
                    EXPECT_FALSE(overlap(a, layout.labels[j])) << "labels " << i << " and " << j;
            }
        }
    }
}

TEST(Labels, TheLegendsSwatchesAreColoursApart) {
    // Each bundled level's legend: every two swatches at least 10 apart
    // (CIE76), so the legend says which is which (issue 38: snow and powder
    // both white, wet dirt and mud one brown).
    for (const char* name : {"city", "offroad", "snow"}) {
        SCOPED_TRACE(name);
        Canvas c(640, 360);
        PictureLayout layout;
        drawLevelPicture(c, loadLevel(name), &layout);
        ASSERT_GE(layout.swatches.size(), 4u);
        for (std::size_t i = 0; i < layout.swatches.size(); ++i)
            for (std::size_t j = i + 1; j < layout.swatches.size(); ++j)
                EXPECT_GE(deltaE(layout.swatches[i], layout.swatches[j]), 10.0) << "swatches " << i << " and " << j;
    }
}

}  // namespace
}  // namespace traction::render

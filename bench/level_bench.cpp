// The surface query (LevelGround::sample) with 10 and 10,000 random regions.
//
// Regions are random polygons (star-shaped, often concave, 3–12 corners),
// circles and rotated rects, 2–30 m across, at the same density whatever
// their number: the map grows with the count (20 m × 20 m of map per region,
// so a point lies under about one region on average and under several in
// places). What grows from 10 to 10,000 is the number of regions, not how
// deep they pile up, which is what the index has to make irrelevant.
//
// Two query patterns:
//   Random  — points spread uniformly over the whole map: every query lands
//             somewhere new (the worst case for caches);
//   Driving — the four wheels of a car crossing the map at 180 km/h sampled
//             at 60 Hz, what the World asks.
// And the same queries without the grid (every region tested, top down) as
// the baseline the grid replaces.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "traction/level_driving_line.hpp"
#include "traction/level_geometry.hpp"
#include "traction/level_ground.hpp"
#include "traction/level_io.hpp"
#include "traction/physics/constants.hpp"

using namespace traction;

namespace {

constexpr double kMapPerRegion = 20.0;  // m: map side grows as 20 m · sqrt(regions)

double mapSide(int regions) { return kMapPerRegion * std::sqrt(static_cast<double>(regions)); }

LevelDef randomLevel(int regions, unsigned seed) {
    std::mt19937 rng(seed);
    const double side = mapSide(regions);
    std::uniform_real_distribution<double> pos(0.0, side), size(1.0, 15.0), angle(-180.0, 180.0),
        unit(0.3, 1.0);
    std::uniform_int_distribution<int> kind(0, 2), corners(3, 12);
    LevelDef level;
    level.surfaces = builtinSurfaces();
    std::uniform_int_distribution<int> surface(0, static_cast<int>(level.surfaces.size()) - 1);
    for (int i = 0; i < regions; ++i) {
        LevelRegion r;
        r.surface = surface(rng);
        const Vec2 c{pos(rng), pos(rng)};
        const double s = size(rng);  // a half-size, m
        switch (kind(rng)) {
            case 0: {
                r.shape.kind = ShapeKind::Polygon;
                const int n = corners(rng);
                for (int k = 0; k < n; ++k) {
                    const double a = 2.0 * physics::kPi * k / n;
                    r.shape.points.push_back(c + Vec2{std::cos(a), std::sin(a)} * (s * unit(rng)));
                }
                break;
            }
            case 1:
                r.shape.kind = ShapeKind::Circle;
                r.shape.center = c;
                r.shape.radius = s;
                break;
            default:
                r.shape.kind = ShapeKind::Rect;
                r.shape.center = c;
                r.shape.size = {2.0 * s, 2.0 * s * unit(rng)};
                r.shape.angle_deg = angle(rng);
                break;
        }
        level.regions.push_back(r);
    }
    return level;
}

std::vector<Vec2> randomPoints(int regions) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> pos(0.0, mapSide(regions));
    std::vector<Vec2> pts(4096);
    for (Vec2& p : pts) p = {pos(rng), pos(rng)};
    return pts;
}

// Four wheels (the buggy's: 1.371 m ahead, 1.486 m behind, 0.815 m to each
// side) of a car driving diagonally across the map at 50 m/s, 60 samples a second.
std::vector<Vec2> drivingPoints(int regions) {
    std::vector<Vec2> pts;
    const double side = mapSide(regions);
    const Vec2 f = directionFromDegrees(37.0), l{-f.y, f.x};
    const double step = 50.0 / 60.0;
    for (double s = 0.0; pts.size() < 4096 * 4; s += step) {
        const double t = std::fmod(s, side);
        const Vec2 c = Vec2{0.05 * side, 0.05 * side} + f * (0.7 * t);
        for (Vec2 w : {f * 1.371 + l * 0.815, f * 1.371 - l * 0.815, f * -1.486 + l * 0.815, f * -1.486 - l * 0.815})
            pts.push_back(c + w);
    }
    return pts;
}

template <bool kIndexed>
void run(benchmark::State& state, const std::vector<Vec2>& pts) {
    const int regions = static_cast<int>(state.range(0));
    const LevelGround ground(randomLevel(regions, 7));
    std::size_t i = 0;
    for (auto _ : state) {
        const GroundSample s = kIndexed ? ground.sample(pts[i]) : ground.sampleWithoutIndex(pts[i]);
        benchmark::DoNotOptimize(s);
        i = (i + 1) & (pts.size() - 1);
    }
    const auto stats = ground.gridStats();
    state.counters["cells"] = static_cast<double>(stats.columns) * stats.rows;
    state.counters["cell_m"] = stats.cell_size;
    state.counters["direct"] =
        static_cast<double>(stats.direct_cells) / (static_cast<double>(stats.columns) * stats.rows);
}

void BM_LevelSampleRandom(benchmark::State& state) {
    run<true>(state, randomPoints(static_cast<int>(state.range(0))));
}
void BM_LevelSampleDriving(benchmark::State& state) {
    run<true>(state, drivingPoints(static_cast<int>(state.range(0))));
}
void BM_LevelSampleRandomWithoutIndex(benchmark::State& state) {
    run<false>(state, randomPoints(static_cast<int>(state.range(0))));
}

// A bundled level, the four wheels of a car following its driving line: the
// real thing, with its 40–110-corner track and wall-side polygons.
void BM_LevelSampleBundled(benchmark::State& state) {
    const std::string name = bundledLevelNames()[static_cast<std::size_t>(state.range(0))];
    const LevelDef level = loadLevel(name);
    const LevelGround ground(level);
    std::vector<Vec2> pts;
    const std::vector<Vec2> line = drivingLinePath(level.driving_line, 50.0 / 60.0);
    for (std::size_t i = 0; i < line.size(); ++i) {
        const Vec2 d = line[(i + 1) % line.size()] - line[i];
        const Vec2 f = d * (1.0 / d.length()), l{-f.y, f.x};
        for (Vec2 w : {f * 1.371 + l * 0.815, f * 1.371 - l * 0.815, f * -1.486 + l * 0.815, f * -1.486 - l * 0.815})
            pts.push_back(line[i] + w);
    }
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(ground.sample(pts[i]));
        if (++i == pts.size()) i = 0;
    }
    state.SetLabel(name);
}

void BM_LevelGroundBuild(benchmark::State& state) {
    const LevelDef level = randomLevel(static_cast<int>(state.range(0)), 7);
    for (auto _ : state) {
        LevelGround g(level);
        benchmark::DoNotOptimize(&g);
    }
}

}  // namespace

BENCHMARK(BM_LevelSampleRandom)->Arg(10)->Arg(10000);
BENCHMARK(BM_LevelSampleDriving)->Arg(10)->Arg(10000);
BENCHMARK(BM_LevelSampleRandomWithoutIndex)->Arg(10)->Arg(10000);
BENCHMARK(BM_LevelSampleBundled)->DenseRange(0, 2);
BENCHMARK(BM_LevelGroundBuild)->Arg(10)->Arg(10000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

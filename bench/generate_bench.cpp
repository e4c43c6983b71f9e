// A new random track, as RaceEnv(level="random") makes one at each reset:
// generateLevel alone (the centreline, its checks, the track geometry, the
// style's surfaces, validateLevel), then that and the World built on it (its
// ground's grid and Box2D's walls) with one car. The target: 20 ms a
// reset. Figures in docs/performance.md, "Generated tracks".
#include <benchmark/benchmark.h>

#include <memory>

#include "traction/level_generate.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {

void BM_GenerateLevel(benchmark::State& state) {
    const auto style = static_cast<TrackStyle>(state.range(0));
    std::uint64_t seed = 0;
    for (auto _ : state) benchmark::DoNotOptimize(generateLevel({seed++, style, 0.0}));
    state.SetLabel(trackStyleName(style));
}
BENCHMARK(BM_GenerateLevel)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_GeneratedLevelAndWorld(benchmark::State& state) {
    const auto style = static_cast<TrackStyle>(state.range(0));
    const auto buggy = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    std::uint64_t seed = 0;
    for (auto _ : state) {
        auto level = std::make_shared<const LevelDef>(generateLevel({seed++, style, 0.0}));
        World world(level, WorldConfig{});
        benchmark::DoNotOptimize(world.addVehicle(buggy, world.spawnPose(0)));
    }
    state.SetLabel(trackStyleName(style));
}
BENCHMARK(BM_GeneratedLevelAndWorld)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

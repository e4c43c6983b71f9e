// The racing AI's cost (docs/ai.md, docs/performance.md): one RaceDriver's
// drive() for one car and tick, with seven rivals to look at, in a city race
// under way (the World is not stepped inside the timing: the step is
// BM_WorldStep's); and the line and speed plan of a level (computeCourse),
// for city (1.1 km) and the 1 km twisty test level.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/race_driver.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {

struct Field {
    std::shared_ptr<const LevelDef> level = std::make_shared<const LevelDef>(loadLevel("city"));
    std::shared_ptr<const VehicleDef> def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    std::unique_ptr<World> world;
    std::vector<VehicleId> ids;
    std::vector<RaceDriver> drivers;

    explicit Field(int cars) {
        world = std::make_unique<World>(level);
        const std::shared_ptr<const RaceCourse> course = computeCourse(*level, *def);
        for (int i = 0; i < cars; ++i) ids.push_back(world->addVehicle(def, world->spawnPose(i % 4)));
        // Cars beyond the spawns start 15 m further back along x (a grid).
        for (int i = 4; i < cars; ++i) {
            Pose p = world->spawnPose(i % 4);
            p.position.x -= 15.0 * (i / 4);
            world->resetVehicle(ids[static_cast<std::size_t>(i)], p);
        }
        for (int i = 0; i < cars; ++i) {
            drivers.emplace_back(course, RaceDriverConfig{1.0, static_cast<std::uint64_t>(i)});
            drivers.back().setRivals(ids);
        }
        // Ten seconds into the race: the field spread out along the south street.
        for (int t = 0; t < 600; ++t) {
            for (std::size_t i = 0; i < ids.size(); ++i) world->setInput(ids[i], drivers[i].drive(*world, ids[i]));
            world->step();
        }
    }
};

void BM_RaceDriverDrive(benchmark::State& state) {
    Field f(static_cast<int>(state.range(0)));
    // The World is not stepped, so the cars stand where they were: a driver
    // left to drive on would find it gets nowhere (its watchdog: 2.5 s) and
    // recover, and since the planned recovery that costs a search every
    // 0.3 s (22.9 µs a call for 8 cars measured, not a race's cost). Each
    // driver goes back to its state of the race's tenth second every 30 of
    // its ticks (0.5 s, outside the timing).
    const std::vector<RaceDriver> saved = f.drivers;
    std::size_t i = 0;
    int rounds = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(f.drivers[i].drive(*f.world, f.ids[i]));
        if (++i == f.ids.size()) {
            i = 0;
            if (++rounds == 30) {
                state.PauseTiming();
                f.drivers = saved;
                rounds = 0;
                state.ResumeTiming();
            }
        }
    }
    state.SetLabel("ns per car per tick");
}
BENCHMARK(BM_RaceDriverDrive)->Arg(1)->Arg(8);

// A whole race tick for the field: every driver, then the World's step
// (beside BM_RaceDriverDrive: what the drivers add to a tick).
void BM_RaceTick(benchmark::State& state) {
    Field f(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        for (std::size_t i = 0; i < f.ids.size(); ++i) f.world->setInput(f.ids[i], f.drivers[i].drive(*f.world, f.ids[i]));
        f.world->step();
    }
}
BENCHMARK(BM_RaceTick)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_ComputeCourse(benchmark::State& state) {
    const std::string name = state.range(0) == 0 ? std::string("city")
                                                 : std::string(TRACTION_BENCH_DRIVER_LEVELS "/twisty.json");
    const LevelDef level = loadLevel(name);
    const VehicleDef def = loadVehicle("buggy");
    double length = 0.0;
    for (auto _ : state) {
        const auto course = computeCourse(level, def);
        length = course->line.length_m;
        benchmark::DoNotOptimize(course);
    }
    state.counters["line_m"] = length;
    state.SetLabel(state.range(0) == 0 ? "city" : "twisty");
}
BENCHMARK(BM_ComputeCourse)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

// The race layer's and issue 31's events' costs: Standings::update for N cars
// racing on the city (AI drivers, 10 s in), and a World step of those cars
// with no trigger and with 16 (the enter/leave tests of every car against
// every trigger each tick), the contact ends and hits always on.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/race/standings.hpp"
#include "traction/race_driver.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {

struct Racing {
    std::shared_ptr<const LevelDef> level = std::make_shared<const LevelDef>(loadLevel("city"));
    std::unique_ptr<World> world;
    std::vector<VehicleId> ids;
    std::vector<RaceDriver> drivers;
    std::shared_ptr<const RaceCourse> course;

    Racing(int cars, int triggers) {
        static const auto def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
        course = computeCourse(*level, *def);
        world = std::make_unique<World>(level);
        for (const Pose& p : gridPoses(*level, course->line, *def, cars)) ids.push_back(world->addVehicle(def, p));
        for (int i = 0; i < cars; ++i) {
            drivers.emplace_back(course, RaceDriverConfig{1.0, static_cast<std::uint64_t>(i)});
            drivers.back().setRivals(ids);
        }
        // Triggers along the racing line, 10 m squares.
        for (int k = 0; k < triggers; ++k) {
            LevelTrigger t;
            t.name = "pad " + std::to_string(k + 1);
            t.shape.kind = ShapeKind::Rect;
            t.shape.center = course->line.points[course->line.size() * static_cast<std::size_t>(k) / 16];
            t.shape.size = {10.0, 10.0};
            world->addTrigger(t);
        }
        for (int t = 0; t < 600; ++t) tick();
    }
    void tick() {
        for (std::size_t i = 0; i < ids.size(); ++i) world->setInput(ids[i], drivers[i].drive(*world, ids[i]));
        world->step();
    }
};

void BM_StandingsUpdate(benchmark::State& state) {
    Racing r(static_cast<int>(state.range(0)), 0);
    race::Standings s(r.level, {3}, r.course->line.points);
    s.update(*r.world);
    for (auto _ : state) {
        s.update(*r.world);  // the same tick again: its marks made again, as a rollback's
        benchmark::DoNotOptimize(s.cars().data());
    }
}
BENCHMARK(BM_StandingsUpdate)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_StepWithTriggers(benchmark::State& state) {
    Racing r(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    const WorldSnapshot start = r.world->saveState();
    int ticks = 0;
    for (auto _ : state) {
        r.tick();
        if (++ticks == 600) {  // the same ten seconds again and again
            state.PauseTiming();
            r.world->restoreState(start);
            ticks = 0;
            state.ResumeTiming();
        }
    }
}
BENCHMARK(BM_StepWithTriggers)->Args({8, 0})->Args({8, 16})->Unit(benchmark::kMicrosecond);

}  // namespace

// A GGPO frame where netplay plays it (docs/netplay.md): AI drivers racing on the city
// (its walls and bollards, which a neutral save's rebuild makes again every
// tick), WorldConfig::neutral_saves. Ten seconds into the race, the frame is
// what a peer does when an input 8 frames old turns out wrong: restore the
// snapshot of that tick, then 8 × (set the inputs, step, save). Beside
// BM_GgpoFrame (world_bench.cpp: cars circling on open asphalt).
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/race.hpp"
#include "traction/race_driver.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"

using namespace traction;

namespace {

struct CityRace {
    std::unique_ptr<World> world;
    std::vector<VehicleId> ids;
    WorldSnapshot snap;                                  ///< 8 ticks back
    std::array<std::vector<DriverInput>, 8> inputs;      ///< the 8 ticks since, per car

    explicit CityRace(int cars) {
        static const auto level = std::make_shared<const LevelDef>(loadLevel("city"));
        static const auto def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
        static const std::shared_ptr<const RaceCourse> course = computeCourse(*level, *def);
        WorldConfig config;
        config.neutral_saves = true;
        world = std::make_unique<World>(level, config);
        for (const Pose& p : gridPoses(*level, course->line, *def, cars)) ids.push_back(world->addVehicle(def, p));
        std::vector<RaceDriver> drivers;
        for (int i = 0; i < cars; ++i) {
            drivers.emplace_back(course, RaceDriverConfig{1.0, static_cast<std::uint64_t>(i)});
            drivers.back().setRivals(ids);
        }
        auto tick = [&](std::vector<DriverInput>* record) {
            for (std::size_t i = 0; i < ids.size(); ++i) {
                const DriverInput in = drivers[i].drive(*world, ids[i]);
                world->setInput(ids[i], in);
                if (record) record->push_back(in);
            }
            world->step();
        };
        for (int t = 0; t < 600; ++t) tick(nullptr);
        snap = world->saveState();
        for (auto& r : inputs) tick(&r);
    }
};

void BM_GgpoFrameCity(benchmark::State& state) {
    CityRace race(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        race.world->restoreState(race.snap);
        for (const auto& tick : race.inputs) {
            for (std::size_t i = 0; i < race.ids.size(); ++i) race.world->setInput(race.ids[i], tick[i]);
            race.world->step();
            benchmark::DoNotOptimize(race.world->saveState());
        }
    }
    state.counters["vehicles"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_GgpoFrameCity)->Arg(2)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace

// World step cost for N buggies, beside a bare Box2D world holding the same
// bodies, joints and fixtures (built by the same VehicleRuntime constructor)
// with the same step settings, whose step does nothing else. The ratio is
// what traction's stages cost on top of Box2D (issue target: ≤ 1.25 at N = 100).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "traction/level_io.hpp"
#include "traction/vehicle_io.hpp"
#include "traction/world.hpp"
#include "world/vehicle_runtime.hpp"

using namespace traction;

namespace {

std::shared_ptr<const VehicleDef> buggy() {
    static auto def = std::make_shared<const VehicleDef>(loadVehicle("buggy"));
    return def;
}

// Spawn poses on a grid 12 m apart, far enough that circling cars never touch.
Pose gridPose(int i) {
    const int side = static_cast<int>(std::ceil(std::sqrt(1000.0)));
    return Pose{{40.0 * (i % side), 40.0 * (i / side)}, 0.3 * i};
}

// N cars of `def` circling on open asphalt at half steer, stepped.
void stepCircling(benchmark::State& state, const std::shared_ptr<const VehicleDef>& def, int n, double throttle) {
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")));
    std::vector<VehicleId> ids;
    for (int i = 0; i < n; ++i) ids.push_back(world.addVehicle(def, gridPose(i)));
    DriverInput in;
    in.throttle = throttle;
    in.steer = 0.5;
    for (VehicleId id : ids) world.setInput(id, in);
    for (int i = 0; i < 120; ++i) world.step();  // get them moving
    for (auto _ : state) world.step();
    state.counters["vehicles"] = n;
}

void BM_WorldStep(benchmark::State& state) { stepCircling(state, buggy(), static_cast<int>(state.range(0)), 0.4); }
BENCHMARK(BM_WorldStep)->Arg(1)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// 100 Boxster S circling on their Magic Formula tyres (argument 1) against
// the same cars on the thesis's curve (argument 0): what the tyre model
// costs a car and tick (docs/performance.md, by callgrind's instruction
// counts of World::step less its b2World::Step).
void BM_WorldStepTyreModel(benchmark::State& state) {
    auto def = std::make_shared<VehicleDef>(loadVehicle("boxster_s"));
    if (state.range(0) == 0) def->tyres.model = TyreModel::Thesis;
    stepCircling(state, def, 100, 0.3);
}
BENCHMARK(BM_WorldStepTyreModel)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_BareBox2DStep(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    b2World world(b2Vec2(0.0f, 0.0f));
    std::vector<std::unique_ptr<detail::VehicleRuntime>> cars;
    for (int i = 0; i < n; ++i)
        cars.push_back(std::make_unique<detail::VehicleRuntime>(static_cast<VehicleId>(i + 1), world,
                                                                buggy(), gridPose(i)));
    // Moving like the full world's cars, so the solver does the same work.
    for (auto& c : cars) {
        const float a = c->chassis->GetAngle();
        const b2Vec2 v(8.0f * std::cos(a), 8.0f * std::sin(a));
        c->chassis->SetLinearVelocity(v);
        c->chassis->SetAngularVelocity(0.5f);
        for (b2Body* t : c->tyres) {
            t->SetLinearVelocity(v);
            t->SetAngularVelocity(0.5f);
        }
    }
    const float dt = 1.0f / 60.0f;
    for (auto _ : state) world.Step(dt, 8, 3);
    state.counters["vehicles"] = n;
    cars.clear();
}
BENCHMARK(BM_BareBox2DStep)->Arg(1)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// What continuous collision between cars costs (issue 20: the chassis are
// bullets, so Box2D sweeps them against each other). A pack of N buggies
// side by side 0.1 m apart, all at 30 m/s along x: their fattened boxes
// overlap, so every neighbour pair is a contact Box2D checks each tick, the
// worst case of a race's start. Arg 1: bullets (as the World makes them),
// 0: not.
void BM_BareBox2DPack(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const bool bullet = state.range(1) != 0;
    b2World world(b2Vec2(0.0f, 0.0f));
    std::vector<std::unique_ptr<detail::VehicleRuntime>> cars;
    for (int i = 0; i < n; ++i)
        cars.push_back(std::make_unique<detail::VehicleRuntime>(static_cast<VehicleId>(i + 1), world, buggy(),
                                                                Pose{{0.0, 2.2 * i}, 0.0}));
    for (auto& c : cars) {
        c->chassis->SetBullet(bullet);
        c->chassis->SetLinearVelocity(b2Vec2(30.0f, 0.0f));
        for (b2Body* t : c->tyres) t->SetLinearVelocity(b2Vec2(30.0f, 0.0f));
    }
    const float dt = 1.0f / 60.0f;
    for (auto _ : state) world.Step(dt, 8, 3);
    state.counters["vehicles"] = n;
    cars.clear();
}
BENCHMARK(BM_BareBox2DPack)->Args({8, 0})->Args({8, 1})->Args({100, 0})->Args({100, 1})->Unit(benchmark::kMicrosecond);

// The same pack in the World (bullets, every stage).
void BM_WorldPack(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")));
    DriverInput in;
    in.throttle = 0.3;
    for (int i = 0; i < n; ++i) {
        const VehicleId id = world.addVehicle(buggy(), Pose{{0.0, 2.2 * i}, 0.0});
        world.resetVehicle(id, Pose{{0.0, 2.2 * i}, 0.0}, Vec2{30.0, 0.0});
        world.setInput(id, in);
    }
    for (auto _ : state) world.step();
    state.counters["vehicles"] = n;
}
BENCHMARK(BM_WorldPack)->Arg(8)->Arg(100)->Unit(benchmark::kMicrosecond);

// Rollback: saveState (snapshot, then the Box2D world rebuilt from it) and
// restoreState for N moving cars (issue 11 goal: both under 50 µs at 100).
void snapshotWorld(benchmark::State& state, bool restore) {
    const int n = static_cast<int>(state.range(0));
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")));
    DriverInput in;
    in.throttle = 0.4;
    in.steer = 0.5;
    for (int i = 0; i < n; ++i) world.setInput(world.addVehicle(buggy(), gridPose(i)), in);
    for (int i = 0; i < 120; ++i) world.step();
    const WorldSnapshot snap = world.saveState();
    for (auto _ : state) {
        if (restore) world.restoreState(snap);
        else benchmark::DoNotOptimize(world.saveState());
    }
    state.counters["vehicles"] = n;
}
void BM_SaveState(benchmark::State& state) { snapshotWorld(state, false); }
void BM_RestoreState(benchmark::State& state) { snapshotWorld(state, true); }
BENCHMARK(BM_SaveState)->Arg(1)->Arg(100)->Unit(benchmark::kMicrosecond);

// The same on the city (its walls, bollards and a car on every spawn): the
// rebuild makes every static fixture again.
void BM_SaveStateCity(benchmark::State& state) {
    World world(std::make_shared<const LevelDef>(loadLevel("city")));
    for (std::size_t i = 0; i < world.level()->spawns.size(); ++i)
        world.addVehicle(buggy(), world.spawnPose(static_cast<int>(i)));
    for (int i = 0; i < 60; ++i) world.step();
    for (auto _ : state) benchmark::DoNotOptimize(world.saveState());
    state.counters["vehicles"] = static_cast<double>(world.vehicles().size());
}
BENCHMARK(BM_SaveStateCity)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RestoreState)->Arg(1)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace
BENCHMARK_MAIN();

// Issue 21: what WorldConfig::neutral_saves costs. N cars circling apart
// (the grid) or a pack 2.2 m apart (contacts), stepped in the default mode
// (arg 1 = 0) or the neutral one (1).
namespace {
WorldConfig mode(bool neutral) {
    WorldConfig c;
    c.neutral_saves = neutral;
    return c;
}
void circling(World& world, int n) {
    DriverInput in;
    in.throttle = 0.4;
    in.steer = 0.5;
    for (int i = 0; i < n; ++i) world.setInput(world.addVehicle(buggy(), gridPose(i)), in);
    for (int i = 0; i < 120; ++i) world.step();
}
}  // namespace

void BM_StepByMode(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")), mode(state.range(1) != 0));
    circling(world, n);
    for (auto _ : state) world.step();
    state.counters["vehicles"] = n;
}
BENCHMARK(BM_StepByMode)->ArgsProduct({{4, 8, 100}, {0, 1}})->Unit(benchmark::kMicrosecond);

void BM_PackByMode(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")), mode(state.range(1) != 0));
    DriverInput in;
    in.throttle = 0.3;
    for (int i = 0; i < n; ++i) {
        const VehicleId id = world.addVehicle(buggy(), Pose{{0.0, 2.2 * i}, 0.0});
        world.resetVehicle(id, Pose{{0.0, 2.2 * i}, 0.0}, Vec2{30.0, 0.0});
        world.setInput(id, in);
    }
    for (auto _ : state) world.step();
    state.counters["vehicles"] = n;
}
BENCHMARK(BM_PackByMode)->ArgsProduct({{8, 100}, {0, 1}})->Unit(benchmark::kMicrosecond);

// A GGPO frame: restore 8 ticks back, then 8 × (step + save).
void BM_GgpoFrame(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")), mode(state.range(1) != 0));
    circling(world, n);
    const WorldSnapshot snap = world.saveState();
    for (auto _ : state) {
        world.restoreState(snap);
        for (int k = 0; k < 8; ++k) {
            world.step();
            benchmark::DoNotOptimize(world.saveState());
        }
    }
    state.counters["vehicles"] = n;
}
BENCHMARK(BM_GgpoFrame)->ArgsProduct({{4, 8, 100}, {0, 1}})->Unit(benchmark::kMicrosecond);

// The step right after a restore (the restore itself is paused out).
void BM_StepAfterRestore(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    World world(std::make_shared<UniformGround>(builtinSurface("asphalt")), mode(state.range(1) != 0));
    circling(world, n);
    const WorldSnapshot snap = world.saveState();
    for (auto _ : state) {
        state.PauseTiming();
        world.restoreState(snap);
        state.ResumeTiming();
        world.step();
    }
    state.counters["vehicles"] = n;
}
BENCHMARK(BM_StepAfterRestore)->ArgsProduct({{4, 8, 100}, {0, 1}})->Unit(benchmark::kMicrosecond);

// State bytes (issue 21): saveStateBytes and restoreStateBytes of N buggies
// circling on the city (its walls, bollards and props too), neutral saves.
namespace {
std::unique_ptr<World> cityCircling(int n) {
    static const auto city = std::make_shared<const LevelDef>(loadLevel("city"));
    auto world = std::make_unique<World>(city, mode(true));
    circling(*world, n);
    return world;
}
}  // namespace

void BM_SaveStateBytes(benchmark::State& state) {
    auto world = cityCircling(static_cast<int>(state.range(0)));
    std::size_t size = 0;
    for (auto _ : state) {
        auto bytes = world->saveStateBytes();
        size = bytes.size();
        benchmark::DoNotOptimize(bytes);
    }
    state.counters["vehicles"] = static_cast<double>(state.range(0));
    state.counters["bytes"] = static_cast<double>(size);
}
BENCHMARK(BM_SaveStateBytes)->Arg(4)->Arg(8)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_RestoreStateBytes(benchmark::State& state) {
    auto world = cityCircling(static_cast<int>(state.range(0)));
    const auto bytes = world->saveStateBytes();
    for (auto _ : state) world->restoreStateBytes(bytes.data(), bytes.size());
    state.counters["vehicles"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_RestoreStateBytes)->Arg(4)->Arg(8)->Arg(100)->Unit(benchmark::kMicrosecond);

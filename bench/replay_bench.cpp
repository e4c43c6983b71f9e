// Replay throughput: one buggy lapping a bundled level (levels/replays/
// offroad_lap.json) played headless, without and with telemetry, beside a
// bare Box2D world holding the same bodies (the level's walls and props, the
// car's chassis, tyres and joints, built by the same internal functions)
// stepped the same number of ticks with the same settings.
#include <benchmark/benchmark.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "traction/data_paths.hpp"
#include "traction/physics/constants.hpp"
#include "traction/replay.hpp"
#include "traction/replay_runner.hpp"
#include "world/level_bodies.hpp"
#include "world/vehicle_runtime.hpp"

using namespace traction;

namespace {

const ReplayDef& lapReplay() {
    static const ReplayDef r = loadReplayFile(bundledPath("replays/offroad_lap.json", "replay"));
    return r;
}

void BM_ReplayNoTelemetry(benchmark::State& state) {
    const ReplayDef& r = lapReplay();
    for (auto _ : state) benchmark::DoNotOptimize(runReplay(r).state_hash);
    state.counters["ticks_per_s"] = benchmark::Counter(
        static_cast<double>(r.ticks), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReplayNoTelemetry)->Unit(benchmark::kMillisecond);

void BM_ReplayTelemetryToFile(benchmark::State& state) {
    const ReplayDef& r = lapReplay();
    for (auto _ : state) {
        std::ofstream out("/tmp/traction_bench_telemetry.csv", std::ios::binary | std::ios::trunc);
        TelemetryWriter tw(out);
        benchmark::DoNotOptimize(runReplay(r, &tw).state_hash);
    }
    state.counters["ticks_per_s"] = benchmark::Counter(
        static_cast<double>(r.ticks), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReplayTelemetryToFile)->Unit(benchmark::kMillisecond);

void BM_BareBox2DSameBodies(benchmark::State& state) {
    const ReplayDef& r = lapReplay();
    for (auto _ : state) {
        b2World world(b2Vec2(0.0f, 0.0f));
        b2BodyDef sd;
        b2Body* statics = world.CreateBody(&sd);
        detail::addLevelBodies(world, statics, *r.level_def);
        const LevelSpawn& s = r.level_def->spawns[static_cast<std::size_t>(r.cars[0].spawn)];
        detail::VehicleRuntime car(1, world, r.cars[0].def,
                                   Pose{s.position, physics::degToRad(s.heading_deg)});
        // Moving, so the solver has the same work as a driven car.
        for (b2Body* b : {car.chassis, car.tyres[0], car.tyres[1], car.tyres[2], car.tyres[3]})
            b->SetLinearVelocity(b2Vec2(15.0f, 0.0f));
        const float dt = static_cast<float>(1.0 / r.tick_hz);
        for (std::uint64_t t = 0; t < r.ticks; ++t) world.Step(dt, 8, 3);
        benchmark::DoNotOptimize(car.chassis->GetPosition());
    }
    state.counters["ticks_per_s"] = benchmark::Counter(
        static_cast<double>(r.ticks), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BareBox2DSameBodies)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// Seeking a replay (issue 21): the offroad lap played with neutral saves,
// keyframes every 300 ticks taken on a first pass; then seeks back and forth
// to ticks spread over the lap. Each seek starts from the keyframe at or
// before its tick: at most 300 steps.
void BM_ReplaySeekWithKeyframes(benchmark::State& state) {
    WorldConfig c;
    c.neutral_saves = true;
    ReplayPlayback p(lapReplay(), c);
    p.seek(p.ticks());  // the keyframes
    const std::uint64_t n = p.ticks();
    std::uint64_t k = 0;
    for (auto _ : state) {
        // A player scrubbing: ticks 37 % of the lap apart, wrapping round.
        k = (k + n * 37 / 100) % n;
        p.seek(k);
        benchmark::DoNotOptimize(p.world().stateHash());
    }
    state.counters["keyframes"] = static_cast<double>(p.keyframes());
}
BENCHMARK(BM_ReplaySeekWithKeyframes)->Unit(benchmark::kMillisecond);

// The same seeks without neutral saves: back means from the start.
void BM_ReplaySeekFromTheStart(benchmark::State& state) {
    ReplayPlayback p(lapReplay());
    const std::uint64_t n = p.ticks();
    std::uint64_t k = 0;
    for (auto _ : state) {
        k = (k + n * 37 / 100) % n;
        p.seek(k);
        benchmark::DoNotOptimize(p.world().stateHash());
    }
}
BENCHMARK(BM_ReplaySeekFromTheStart)->Unit(benchmark::kMillisecond);

}  // namespace

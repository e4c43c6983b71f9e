// The per-tyre model cost: what one tyre's force evaluation takes, without
// Box2D. The world benchmarks (later issues) compare against bare Box2D.
#include <benchmark/benchmark.h>

#include "traction/physics/constants.hpp"
#include "traction/physics/torque_curve.hpp"
#include "traction/physics/traction_budget.hpp"
#include "traction/physics/turning.hpp"
#include "traction/physics/tyre_curve.hpp"
#include "traction/physics/weight_transfer.hpp"

using namespace traction::physics;

static void BM_TyreForce(benchmark::State& state) {
    const double alpha_max = degToRad(5.0);
    double vlat = 0.1;
    for (auto _ : state) {
        const WheelLoads w = wheelLoads(2200, 1.371, 1.486, 0.72, 1.63, 2.0, vlat, 0.0);
        const double alpha = tyreSlipAngle(20.0, vlat);
        const double fy = corneringForce(alpha, 1.2, alpha_max, 0.85, w.front_left_n);
        const BudgetResult r = applyFrictionCircle({3000.0, fy}, adhesion(1.2, 0.85) * w.front_left_n);
        benchmark::DoNotOptimize(r);
        vlat += 1e-6;
    }
}
BENCHMARK(BM_TyreForce);

static void BM_TorqueLookup(benchmark::State& state) {
    const std::vector<TorquePoint> curve = {{1650, 220}, {3200, 268}, {6500, 215}};
    double rpm = 800.0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(engineTorque(curve, rpm, 0.8));
        rpm = rpm > 6500.0 ? 800.0 : rpm + 1.0;
    }
}
BENCHMARK(BM_TorqueLookup);



// Time of one wheel–soil force evaluation (the terrain process does six per step) and of one
// quasi-static sinkage solve (the `wheel` tool and the optimal controller's curve fitting).
#include <benchmark/benchmark.h>

#include "rovercosim/terrain/wong_reece_wheel.hpp"

namespace {
using namespace rovercosim::terrain;

void BM_WheelForceEvaluation(benchmark::State& state) {
  const SoilParams soil = builtinSoil(state.range(1) ? "table8" : "A");
  const WheelParams wheel;
  ContactModelParams model;
  model.quadrature_points = static_cast<int>(state.range(0));
  const auto rule = GaussLegendreRule::make(model.quadrature_points);
  WheelSoilInput in{0.02, 0.5, 0.01, 0.001};
  for (auto _ : state) {
    in.sinkage_m += 1e-12;  // defeat hoisting
    benchmark::DoNotOptimize(evaluateWheelSoil(soil, wheel, model, rule, in));
  }
  state.SetLabel(std::string(state.range(1) ? "soil table8 (n=0.7)" : "soil A (n=1)") +
                 ", points per region " + std::to_string(state.range(0)));
}
BENCHMARK(BM_WheelForceEvaluation)->Args({12, 0})->Args({12, 1})->Args({6, 0})->Args({24, 0});

void BM_QuasiStaticSolve(benchmark::State& state) {
  const SoilParams soil = builtinSoil("B");
  const WheelParams wheel;
  const ContactModelParams model;
  double load = 250.0;
  for (auto _ : state) {
    load = load > 500.0 ? 250.0 : load + 0.1;
    benchmark::DoNotOptimize(solveQuasiStatic(soil, wheel, model, load, 0.5));
  }
}
BENCHMARK(BM_QuasiStaticSolve);
}  // namespace

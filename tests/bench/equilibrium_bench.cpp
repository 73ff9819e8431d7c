// Speed of the static model core against its targets on the development machine (docs/model.md
// 3.7): warm-started solve <= 20 us median, cold solve <= 200 us, 121-input linear fit <= 10 ms.
#include <benchmark/benchmark.h>

#include <cmath>

#include "model/equilibrium_solver.h"
#include "model/exact_inverse.h"
#include "model/linear_map.h"

namespace {

using ballcloth::model::Equilibrium;
using ballcloth::model::EquilibriumSolver;
using ballcloth::model::Params;

// A slider drag: u moves 0.1 mm per solve round a 10 mm circle, each solve warm-started from the
// last.
void BM_EquilibriumWarmSolve(benchmark::State& state) {
  const EquilibriumSolver solver(Params{});
  Equilibrium last = solver.solve({10, 0});
  double angle = 0.0;
  double iterations = 0;
  for (auto _ : state) {
    angle += 0.01;
    last = solver.solve({10 * std::cos(angle), 10 * std::sin(angle)}, last);
    benchmark::DoNotOptimize(last.Xc.data());
    iterations += last.iterations;
  }
  state.counters["newton_iterations"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_EquilibriumWarmSolve)->Unit(benchmark::kMicrosecond);

// Cold solves at bench-grid inputs from the centre to a corner.
void BM_EquilibriumColdSolve(benchmark::State& state) {
  const EquilibriumSolver solver(Params{});
  const Eigen::Vector2d inputs[] = {{0, 0}, {4, -8}, {12, 12}, {-16, 8}, {20, -20}};
  std::size_t k = 0;
  for (auto _ : state) {
    const Equilibrium e = solver.solve(inputs[k++ % 5]);
    benchmark::DoNotOptimize(e.Xc.data());
  }
}
BENCHMARK(BM_EquilibriumColdSolve)->Unit(benchmark::kMicrosecond);

// The whole linear fit: 121 equilibria by continuation plus Levenberg-Marquardt.
void BM_FitLinearMap121(benchmark::State& state) {
  for (auto _ : state) {
    const auto fit = ballcloth::model::fitLinearMap(Params{});
    benchmark::DoNotOptimize(fit.map.k);
  }
}
BENCHMARK(BM_FitLinearMap121)->Unit(benchmark::kMillisecond);

void BM_ExactInverse(benchmark::State& state) {
  const EquilibriumSolver solver(Params{});
  const auto fit = ballcloth::model::fitLinearMap(Params{});
  for (auto _ : state) {
    const auto inv = ballcloth::model::exactInverse(solver, fit.map, {7, -4});
    benchmark::DoNotOptimize(inv.u.data());
  }
}
BENCHMARK(BM_ExactInverse)->Unit(benchmark::kMicrosecond);

}  // namespace

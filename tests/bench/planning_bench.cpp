// Cost of the planning side of the model: what the run controller and the simulated hand pay per
// IMU sample (dead reckoning, estimator, rolling step) and what the GUI pays per edit (plans).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "model/dead_reckoning.h"
#include "model/evaluation.h"
#include "model/input_plan.h"
#include "model/orientation_estimator.h"
#include "model/rolling.h"
#include "model/spin_plan.h"

namespace ballcloth::model {
namespace {

SpinRequest benchSpin() {
  SpinRequest r;
  r.k = 0.72;
  r.omegaDegPerS = 30.0;
  return r;
}

void BM_PlanSpin(benchmark::State& state) {
  const SpinRequest r = benchSpin();
  for (auto _ : state) benchmark::DoNotOptimize(planSpin(r));
}
BENCHMARK(BM_PlanSpin);

// Planning an orbit includes the travel check; Lissajous needs the scan over its period.
void BM_InputPlanLissajous(benchmark::State& state) {
  const Orbit o{OrbitType::kLissajous, 2.0 / 3, 10.0, 0.5};
  const LinearMap map{0.72, idealB()};
  for (auto _ : state) benchmark::DoNotOptimize(InputPlan(o, map));
}
BENCHMARK(BM_InputPlanLissajous)->Unit(benchmark::kMicrosecond);

void BM_InputPlanEvaluate(benchmark::State& state) {
  const InputPlan plan(Orbit{OrbitType::kLissajous, 1.5, 10.0, 0.5}, LinearMap{0.72, idealB()});
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.inputAt(t));
    t += 0.005;
  }
}
BENCHMARK(BM_InputPlanEvaluate);

// One step of the simulated ball: roll the contact point along a segment.
void BM_RollingStep(benchmark::State& state) {
  RollingBall ball(30.0);
  const Orbit circle{OrbitType::kCircle, 0.0, 18.0, 0.5};
  double t = 0.0;
  for (auto _ : state) {
    t += 0.005;
    benchmark::DoNotOptimize(ball.rollTo(circle.at(t)));
  }
}
BENCHMARK(BM_RollingStep);

// One IMU sample through the estimator with tilt correction and the dead reckoning.
void BM_DeadReckonerUpdate(benchmark::State& state) {
  DeadReckoner reckoner(30.0, {1.0, 0.05});
  const Eigen::Vector3d gyro(0.3, -0.2, 0.01), accel(0.02, -0.01, 0.99);
  for (auto _ : state) benchmark::DoNotOptimize(reckoner.update(gyro, accel, 0.005));
}
BENCHMARK(BM_DeadReckonerUpdate);

// The spin summary of a 60 s run at 200 Hz (12001 orientations, 30 cycles).
void BM_EvaluateSpin60s(benchmark::State& state) {
  OrientationSeries s;
  for (int i = 0; i <= 12000; ++i) {
    s.tS.push_back(i * 0.005);
    s.Q.push_back(circleRollingOrientation(30.0, 18.0, 0.5, i * 0.005));
  }
  for (auto _ : state) benchmark::DoNotOptimize(evaluateSpin(s, 0.5, 30));
}
BENCHMARK(BM_EvaluateSpin60s)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ballcloth::model

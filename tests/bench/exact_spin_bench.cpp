// Figures for the exact-inverse spin plan (model/exact_input_plan.h) and the fit's progress
// callback: what planning costs at N = 256, what a progress callback costs the linear fit, and
// what the exact inverse buys on the simulated hand at the large circle (30 deg/s at
// f = 1.1 Hz, C = 11.9 mm with R = 30 mm): spin rate reached and tracking error, linear against
// exact. The run figures are counters of one 10 s headless run each (iterations fixed at 1).
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "device/hand/simulated_hand.h"
#include "device/run/run_evaluator.h"
#include "device/run/run_plan.h"
#include "model/exact_input_plan.h"
#include "model/linear_map.h"
#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

constexpr double kSpinDegPerS = 30.0;
constexpr double kFHz = 1.1;  // C = 11.9 mm for R = 30 mm

RunPlan spinPlan(InverseKind inverse) {
  RunPlan p;
  p.spinDegPerS = kSpinDegPerS;
  p.fHz = kFHz;
  p.inverse = inverse;
  return p;
}

const model::LinearMap& benchMap() {
  static const model::LinearMap map = model::fitLinearMap(model::Params{}).map;
  return map;
}

// Against BM_FitLinearMap121 (equilibrium_bench.cpp, no callback). The GUI's callback: two relaxed
// atomic stores and a load per input.
void BM_FitLinearMap121WithProgress(benchmark::State& state) {
  std::atomic<int> done{0};
  std::atomic<int> total{0};
  std::atomic<bool> cancelled{false};
  const model::FitProgressCallback progress = [&](const model::FitProgress& p) {
    total.store(p.total, std::memory_order_relaxed);
    done.store(p.solved, std::memory_order_relaxed);
    return !cancelled.load(std::memory_order_relaxed);
  };
  for (auto _ : state) {
    benchmark::DoNotOptimize(model::fitLinearMap(model::Params{}, {}, progress).map.k);
  }
}
BENCHMARK(BM_FitLinearMap121WithProgress)->Unit(benchmark::kMillisecond);

// Planning that spin through the exact inverse: N exact inverses, N midpoint checks and N
// linear comparisons.
void BM_PlanExactSpin(benchmark::State& state) {
  const model::Orbit circle =
      resolvePlan(spinPlan(InverseKind::kLinear), benchMap(), model::Params{}, 100.0).reference;
  model::ExactPlanOptions options;
  options.points = static_cast<int>(state.range(0));
  model::ExactPlanReport report;
  for (auto _ : state) {
    const model::ExactPlan plan =
        model::planExactInput(circle, benchMap(), model::Params{}, 100.0, options);
    if (!plan.ok) state.SkipWithError(plan.error.c_str());
    report = plan.report;
  }
  state.counters["C_mm"] = circle.amplitudeMm;
  state.counters["contact_err_mm"] = report.maxContactErrorMm;
  state.counters["linear_err_mm"] = report.linearContactErrorMm;
  state.counters["newton_its"] = report.newtonIterations;
}
BENCHMARK(BM_PlanExactSpin)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond);

// One headless run on the simulated hand, as RunController does it (position, then the plan as
// the target function from the hand's first evaluation), with the run's own evaluator.
struct RunFigures {
  double spinDegPerS = 0.0;
  double trackingErrorMm = 0.0;  // the run summary's (dead-reckoned Xce against Xcr)
  double contactErrorMm = 0.0;   // mean |Xc0 - Xcr| of the simulator's true contact point
  double peakMm = 0.0;
};

RunFigures runOnSimulatedHand(const ResolvedPlan& plan, double seconds, double maxSpeedMmPerS) {
  SimulatedHandOptions o;
  if (maxSpeedMmPerS > 0.0) {
    o.safety.maxSpeedMmPerS = maxSpeedMmPerS;
  } else {
    // Ideal fingers: a command speed limit far beyond the plan and servos that land on every
    // command, so that only the inverse is left to miss the circle.
    o.safety.maxSpeedMmPerS = 1e6;
    o.servo = ServoProfile{0.0, 0.0};
  }
  o.timeScale = 0.0;
  o.imuRateHz = 200.0;
  SimulatedHand hand(o);
  hand.connect().message;
  hand.setTorque(true);
  const Eigen::Vector2d u0 = plan.inputAt(0.0);
  hand.setTargets(u0);
  std::vector<Sample> samples;
  std::vector<std::optional<PlantTruth>> truth;
  for (bool positioned = false; !positioned;) {
    samples.clear();
    hand.takeSamples(samples);
    for (const Sample& s : samples) positioned |= (s.zMm - u0).cwiseAbs().maxCoeff() < 0.05;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  const model::InputPlan input = *plan.input;
  auto start = std::make_shared<std::atomic<double>>(std::nan(""));
  hand.setTargetFunction([input, start](double tS) {
    double t0 = start->load();
    if (std::isnan(t0)) {
      start->store(tS);
      t0 = tS;
    }
    return input.inputAt(tS - t0);
  });
  RunEvaluator evaluator(o.params.R, plan.periodS);
  RunFigures f;
  double contactSum = 0.0;
  long rows = 0;
  for (double t = 0.0; t <= seconds;) {
    samples.clear();
    truth.clear();
    hand.takeSamplesWithTruth(samples, truth);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Sample& s = samples[i];
      const double t0 = start->load();
      if (std::isnan(t0) || s.tS < t0 || !s.hasImu) continue;
      t = s.tS - t0;
      if (t > seconds) break;
      Sample row = s;
      row.tS = t;
      // The dead reckoning starts where the model puts the contact point (what the exact plan
      // aims at, and better than the linear map's guess for either plan).
      const Eigen::Vector2d Xc = truth[i].value().XcMm;
      evaluator.add(row, plan.referenceAt(t), Xc);
      contactSum += (Xc - plan.referenceAt(t)).norm();
      f.peakMm = std::max(f.peakMm, s.zMm.cwiseAbs().maxCoeff());
      ++rows;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  hand.disconnect();
  const RunSummary summary = evaluator.summary();
  f.spinDegPerS = summary.meanSpinDegPerS;
  f.trackingErrorMm = summary.trackingErrorMm;
  f.contactErrorMm = contactSum / static_cast<double>(std::max(1L, rows));
  return f;
}

// Args: exact (0 linear, 1 exact), the hand's command speed limit in mm/s (SafetyConfig's default
// is 100; this spin needs a peak of 2 pi f P = 132 mm/s; 0: ideal fingers, no limit and
// servos without lag).
void BM_SpinOnSimulatedHand(benchmark::State& state) {
  const InverseKind inverse = state.range(0) ? InverseKind::kExact : InverseKind::kLinear;
  // The hand's safety travel clamps anyway; the planner's own check is not the subject here.
  const ResolvedPlan plan = resolvePlan(spinPlan(inverse), benchMap(), model::Params{}, 25.0);
  if (!plan.ok) {
    state.SkipWithError(plan.error.c_str());
    return;
  }
  RunFigures f;
  const double speed = static_cast<double>(state.range(1));
  for (auto _ : state) f = runOnSimulatedHand(plan, 10.0, speed);
  state.counters["target_deg_s"] = kSpinDegPerS;
  state.counters["spin_deg_s"] = f.spinDegPerS;
  state.counters["tracking_mm"] = f.trackingErrorMm;
  state.counters["contact_mm"] = f.contactErrorMm;
  state.counters["peak_z_mm"] = f.peakMm;
}
BENCHMARK(BM_SpinOnSimulatedHand)
    ->ArgNames({"exact", "speed_mm_s"})
    ->ArgsProduct({{0, 1}, {100, 200, 0}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace ballcloth::device

// Figures for the hands layer: the simulated bench's cost per control step, how much faster than
// real time a headless simulated run goes, and the recording's write and parse rates.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "device/hand/simulated_hand.h"
#include "device/recording/session_reader.h"
#include "device/recording/session_writer.h"
#include "device/run/run_controller.h"
#include "device/simulation/ball_simulator.h"
#include "device/simulation/servo_motion.h"
#include "model/linear_map.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

void BM_ServoMotionStep(benchmark::State& state) {
  ServoMotion m(ServoProfile{200.0, 5000.0});
  double t = 0.0;
  for (auto _ : state) {
    t += 0.001;
    m.setGoal(15.0 * std::sin(6.0 * t));
    m.step(0.001);
    benchmark::DoNotOptimize(m.position());
  }
}
BENCHMARK(BM_ServoMotionStep);

// One 1 ms step of the simulated ball along a 1 Hz circle of inputs: warm-started equilibrium,
// rolling, efficiency correction. Arg 1: the "paper" bench, where micro-slip also rolls a
// slip-free twin for the spin the reduced rolling implies.
void BM_BallSimulatorStep(benchmark::State& state) {
  ImuModel imu;
  imu.rollingEfficiency = 0.7;
  if (state.range(0) == 1) applyToImu(*benchPreset("paper"), imu);
  BallSimulator ball(model::Params{}, imu);
  double t = 0.0;
  for (auto _ : state) {
    t += 0.001;
    const double th = 2.0 * 3.141592653589793 * t;
    ball.step(0.001, Eigen::Vector2d(12.0 * std::sin(th + 2.618), 12.0 * std::sin(th + 3.665)));
    benchmark::DoNotOptimize(ball.contactMm());
  }
}
BENCHMARK(BM_BallSimulatorStep)->Arg(0)->Arg(1);

// A whole headless run (--time-scale 0): 10 s of simulated spin at the given IMU rate, 1 kHz
// control, on the ideal bench (range(1) = 0) or the "paper" one (1). The counter is simulated
// seconds per wall second.
void BM_SimulatedSpinRun(benchmark::State& state) {
  const model::LinearMap map = model::fitLinearMap(model::Params{}).map;
  const double simulatedS = 10.0;
  for (auto _ : state) {
    SimulatedHandOptions o;
    if (state.range(1) == 1) applyBenchModel(*benchPreset("paper"), o);
    o.timeScale = 0.0;
    o.imuRateHz = static_cast<double>(state.range(0));
    SimulatedHand hand(o);
    hand.connect().message;
    RunOptions r;
    r.plan.spinDegPerS = 20.0;
    r.plan.fHz = 1.0;
    r.durationS = simulatedS;
    r.map = map;
    RunController controller(hand, r);
    const RunSummary s = controller.runFor();
    benchmark::DoNotOptimize(s.meanSpinDegPerS);
  }
  state.counters["x_real_time"] = benchmark::Counter(
      simulatedS * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatedSpinRun)
    ->Args({50, 0})
    ->Args({200, 0})
    ->Args({50, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

SessionRow benchRow(int i) {
  SessionRow r;
  r.sample.tS = 0.005 * i;
  r.sample.zCmdMm = {12.345678 * std::sin(0.01 * i), -3.21};
  r.sample.zMm = r.sample.zCmdMm;
  r.sample.gyroDps = {1.2345, -23.456, 0.789};
  r.sample.accG = {0.01, -0.02, 0.999};
  r.sample.anglesDeg = {1.5, -2.25, 179.9};
  r.XcrMm = {10.0 * std::cos(0.01 * i), -10.0 * std::sin(0.01 * i)};
  r.XceMm = r.XcrMm;
  return r;
}

void BM_SessionWriterAppend(benchmark::State& state) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-bench-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SessionWriter w;
  w.open(dir, SessionInfo{});
  int i = 0;
  for (auto _ : state) w.append(benchRow(i++));
  w.close();
  fs::remove_all(dir);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SessionWriterAppend);

void BM_ParseSamplesCsv(benchmark::State& state) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-bench-p-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    SessionWriter w;
    w.open(dir, SessionInfo{});
    for (int i = 0; i < 12000; ++i) w.append(benchRow(i));  // 60 s at 200 Hz
    w.close();
  }
  const RecordedSession once = readSession(dir);
  std::string text;
  {
    std::ifstream in(dir / "samples.csv");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  fs::remove_all(dir);
  for (auto _ : state) {
    const SamplesCsv csv = parseSamplesCsv(text);
    benchmark::DoNotOptimize(csv.rows.size());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(once.samples.rows.size()));
  state.SetBytesProcessed(state.iterations() * static_cast<long>(text.size()));
}
BENCHMARK(BM_ParseSamplesCsv)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ballcloth::device

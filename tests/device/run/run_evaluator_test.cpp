#include "device/run/run_evaluator.h"

#include <gtest/gtest.h>
#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cmath>
#include <filesystem>
#include <numbers>

#include "device/hand/simulated_hand.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "model/dead_reckoning.h"
#include "model/evaluation.h"
#include "model/linear_map.h"
#include "model/orientation.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// A spin run on the simulated hand (noisy gyro, 200 Hz, as fast as it computes), recorded under
// parent; returns the session folder.
fs::path recordSpinRun(double seconds, const fs::path& parent) {
  SimulatedHandOptions o;
  o.timeScale = 0.0;
  o.imuRateHz = 200.0;
  o.imu.rollingEfficiency = 0.7;
  o.imu.gyroNoiseDps = 0.5;
  SimulatedHand hand(o);
  EXPECT_EQ(hand.connect().message, "");
  RunOptions r;
  r.plan.kind = PlanKind::kSpin;
  r.plan.spinDegPerS = 20.0;
  r.plan.fHz = 1.0;
  r.durationS = seconds;
  r.map = model::fitLinearMap(model::Params{}).map;
  r.recordParent = parent;
  RunController controller(hand, r);
  EXPECT_EQ(controller.start(), "");
  while (!controller.done()) controller.poll();
  EXPECT_EQ(controller.state(), RunState::kFinished) << controller.error();
  return controller.sessionDir();
}

// The summary as the evaluator computed it before it kept bounded state: every orientation of the
// run in a series, then model::evaluateSpin over the whole cycles it covers.
RunSummary fullHistorySummary(const RecordedSession& session, double R, double periodS) {
  const auto& rows = session.samples.rows;
  const Sample& first = rows.front().sample;
  model::DeadReckoner reckoner(
      R, {}, model::quaternionFromRollPitchYaw(first.anglesDeg * kRadPerDeg), rows.front().XceMm);
  model::OrientationSeries series;
  double errorSum = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Sample& s = rows[i].sample;
    if (i > 0) reckoner.update(s.gyroDps * kRadPerDeg, s.accG, s.tS - rows[i - 1].sample.tS);
    EXPECT_EQ(reckoner.contactEstimate(), rows[i].XceMm) << "row " << i;
    series.tS.push_back(s.tS);
    series.Q.push_back(reckoner.orientation());
    errorSum += (rows[i].XcrMm - reckoner.contactEstimate()).norm();
  }
  RunSummary r;
  r.samples = static_cast<long>(rows.size());
  const double span = series.tS.back() - series.tS.front();
  r.durationS = std::round(span * 1e9) * 1e-9;
  r.trackingErrorMm = errorSum / static_cast<double>(rows.size());
  r.cycles = static_cast<int>(std::floor((span + 1e-9) / periodS));
  if (r.cycles >= 1) {
    const model::SpinEvaluation e =
        model::evaluateSpin(series, 1.0 / periodS, r.cycles, series.tS.front());
    r.netRotationDeg = e.accumulatedAngleRad * kDegPerRad;
    r.netAxis = e.accumulatedAxis;
    r.meanSpinDegPerS = e.meanSpinRateRadPerS * kDegPerRad;
  } else {
    const model::AxisAngle net = model::netRotation(series.Q.front(), series.Q.back());
    const double sign = net.axis.z() >= 0.0 ? 1.0 : -1.0;
    r.netRotationDeg = sign * net.angleRad * kDegPerRad;
    r.netAxis = sign * net.axis;
    r.meanSpinDegPerS = r.netRotationDeg / span;
  }
  // The last five whole cycles of plan time (boundaries at k T; the first starts at the first
  // sample): rotation between the slerped boundary orientations, error averaged per cycle.
  const long completed = static_cast<long>(std::floor((series.tS.back() + 1e-9) / periodS));
  if (completed == 0) {
    r.spinRateFinalDegPerS = r.meanSpinDegPerS;
    r.trackingErrorFinalMm = r.trackingErrorMm;
    return r;
  }
  double rotation = 0.0;
  double time = 0.0;
  double errorOfCycles = 0.0;
  const long from = std::max(0L, completed - 5);
  for (long k = from; k < completed; ++k) {
    const double a = std::max(k * periodS, series.tS.front());
    const double b = (k + 1) * periodS;
    const model::AxisAngle net = model::netRotation(series.at(a), series.at(b));
    rotation += (net.axis.z() >= 0.0 ? 1.0 : -1.0) * net.angleRad * kDegPerRad;
    time += b - a;
    double sum = 0.0;
    long n = 0;
    for (const SessionRow& row : rows) {
      if (row.sample.tS >= k * periodS - 1e-9 && row.sample.tS < b - 1e-9) {
        sum += (row.XcrMm - row.XceMm).norm();
        ++n;
      }
    }
    errorOfCycles += sum / static_cast<double>(n);
  }
  r.spinRateFinalDegPerS = rotation / time;
  r.trackingErrorFinalMm = errorOfCycles / static_cast<double>(completed - from);
  return r;
}

// The bounded evaluator's summary of a recorded run (summarizeSession, which the live run equals:
// run_controller_test.cpp) is the full-history summary to the bit: whole cycles and a part cycle,
// and a run shorter than one cycle. The spin plan is 1 Hz on the default ball.
TEST(RunEvaluator, SummaryEqualsTheFullHistoryComputationOnARecordedRun) {
  const fs::path parent =
      fs::temp_directory_path() / ("ballcloth-evaluator-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  for (double seconds : {3.5, 0.6}) {
    SCOPED_TRACE(seconds);
    const RecordedSession session = readSession(recordSpinRun(seconds, parent));
    ASSERT_TRUE(session.ok) << session.error;
    ASSERT_GT(session.samples.rows.size(), 100u);
    RunSummary full = fullHistorySummary(session, model::Params{}.R, 1.0 / 1.0);
    const RunSummary replayed = summarizeSession(session);
    EXPECT_EQ(full.cycles, seconds > 1.0 ? 3 : 0);
    EXPECT_GT(std::abs(full.netRotationDeg), 1.0) << "the ball turned";
    // Every figure, compared as the JSON the CLI prints (doubles compare exactly there); the
    // session folder and the dropped frames come from the recording, not from the evaluator.
    full.session = replayed.session;
    full.droppedFrames = replayed.droppedFrames;
    // The per-cycle figures agree to rounding (the sums run in a different order).
    EXPECT_NEAR(replayed.spinRateFinalDegPerS, full.spinRateFinalDegPerS, 1e-9);
    EXPECT_NEAR(replayed.trackingErrorFinalMm, full.trackingErrorFinalMm, 1e-12);
    full.spinRateFinalDegPerS = replayed.spinRateFinalDegPerS;
    full.trackingErrorFinalMm = replayed.trackingErrorFinalMm;
    // The simulated plant's truth, from its recorded columns: the same figures of the true ball,
    // by the same full-history computation on the true orientations.
    ASSERT_TRUE(replayed.truth);
    double truthError = 0.0;
    model::OrientationSeries truthSeries;
    for (const SessionRow& row : session.samples.rows) {
      ASSERT_TRUE(row.truth && row.truth->hasPose);
      truthError += (row.XcrMm - row.truth->XcMm).norm();
      truthSeries.tS.push_back(row.sample.tS);
      truthSeries.Q.push_back(row.truth->Q);
    }
    EXPECT_EQ(replayed.truth->trackingErrorMm,
              truthError / static_cast<double>(session.samples.rows.size()));
    if (full.cycles >= 1) {
      const model::SpinEvaluation e =
          model::evaluateSpin(truthSeries, 1.0, full.cycles, truthSeries.tS.front());
      EXPECT_NEAR(replayed.truth->netRotationDeg, e.accumulatedAngleRad * kDegPerRad, 1e-9);
    }
    // The estimate is not the truth: the linear map's start point and the 50 Hz integration.
    EXPECT_GT(std::abs(replayed.truth->trackingErrorMm - replayed.trackingErrorMm), 1e-3);
    full.truth = replayed.truth;
    EXPECT_EQ(toJson(replayed), toJson(full));
  }
  fs::remove_all(parent);
}

// Heap in use by this process as glibc counts it (small blocks and mmapped ones), bytes; -1 where
// glibc's allocator is not the one in use (AddressSanitizer replaces it, and mallinfo2 then reads
// an idle heap).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BALLCLOTH_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define BALLCLOTH_ASAN 1
#endif
long heapInUseBytes() {
#if defined(__GLIBC__) && !defined(BALLCLOTH_ASAN)
  const struct mallinfo2 m = mallinfo2();
  return static_cast<long>(m.uordblks + m.hblkhd);
#else
  return -1;
#endif
}

// An all-day run must not grow: ten minutes at 200 Hz (120,000 samples, a spin with a noisy rate)
// leave the heap exactly where the first minute left it. The same probe sees the growth of what the
// evaluator used to keep (a time and an orientation per sample), so it would see a history.
TEST(RunEvaluator, MemoryStaysFlatOverTenMinutesAt200Hz) {
  if (heapInUseBytes() < 0)
    GTEST_SKIP() << "needs glibc's allocator and mallinfo2 (not under ASan)";
  constexpr double kRateHz = 200.0;
  constexpr int kMinute = 60 * 200;
  RunEvaluator evaluator(30.0, 2.0);
  model::OrientationSeries history;  // the control: what a full history holds
  auto feed = [&](int from, int to, bool keepHistory) {
    for (int i = from; i < to; ++i) {
      Sample s;
      s.tS = i / kRateHz;
      s.hasImu = true;
      s.gyroDps = {5.0 * std::sin(0.7 * s.tS), 5.0 * std::cos(0.7 * s.tS), 20.0 + (i % 7)};
      s.accG = {0, 0, 1};
      evaluator.add(s, {std::cos(s.tS), std::sin(s.tS)}, {1.0, 0.0});
      if (keepHistory) {
        history.tS.push_back(s.tS);
        history.Q.push_back(evaluator.estimate().orientation());
      }
    }
  };
  feed(0, kMinute, false);
  const long afterOneMinute = heapInUseBytes();
  feed(kMinute, 10 * kMinute, false);
  const long afterTenMinutes = heapInUseBytes();
  RecordProperty("evaluator_bytes", static_cast<int>(sizeof(RunEvaluator)));
  RecordProperty("heap_growth_bytes_9_minutes", static_cast<int>(afterTenMinutes - afterOneMinute));
  EXPECT_EQ(afterTenMinutes - afterOneMinute, 0);
  EXPECT_EQ(evaluator.samples(), 10L * kMinute);
  const RunSummary s = evaluator.summary();
  EXPECT_EQ(s.cycles, 299) << "600 s less one sample period, 2 s cycles";
  EXPECT_TRUE(std::isfinite(s.meanSpinDegPerS));

  const long beforeHistory = heapInUseBytes();
  feed(10 * kMinute, 11 * kMinute, true);
  const long historyGrowth = heapInUseBytes() - beforeHistory;
  RecordProperty("full_history_bytes_per_minute", static_cast<int>(historyGrowth));
  EXPECT_GE(historyGrowth,
            static_cast<long>(kMinute * (sizeof(double) + sizeof(Eigen::Quaterniond))));
}

}  // namespace
}  // namespace ballcloth::device

#include "device/run/run_controller.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "device/hand/simulated_hand.h"
#include "model/linear_map.h"
#include "model/orientation.h"
#include "tests/device/recording/dev_full_support.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

const model::LinearMap& benchMap() {
  static const model::LinearMap map = model::fitLinearMap(model::Params{}).map;
  return map;
}

struct SpinRun {
  RunSummary summary;
  std::vector<SessionRow> rows;
};

SpinRun runSimulated(const RunPlan& plan, double seconds, double efficiency,
                     const fs::path& recordParent = {}) {
  SimulatedHandOptions o;
  o.timeScale = 0.0;
  o.imu.rollingEfficiency = efficiency;
  SimulatedHand hand(o);
  EXPECT_EQ(hand.connect().message, "");
  RunOptions r;
  r.plan = plan;
  r.durationS = seconds;
  r.map = benchMap();
  r.recordParent = recordParent;
  RunController controller(hand, r);
  SpinRun out;
  EXPECT_EQ(controller.start(), "");
  while (!controller.done()) {
    auto rows = controller.poll();
    out.rows.insert(out.rows.end(), rows.begin(), rows.end());
  }
  EXPECT_EQ(controller.state(), RunState::kFinished) << controller.error();
  out.summary = controller.summary();
  return out;
}

RunPlan spin(double degPerS, double fHz) {
  RunPlan p;
  p.kind = PlanKind::kSpin;
  p.spinDegPerS = degPerS;
  p.fHz = fHz;
  return p;
}

// Mean distance of the simulated ball's model contact point from the reference, mm.
double meanModelTrackingMm(const SpinRun& run) {
  double sum = 0.0;
  for (const SessionRow& row : run.rows) sum += (row.truth.value().XcMm - row.XcrMm).norm();
  return sum / static_cast<double>(run.rows.size());
}

// An exact-inverse plan runs through the controller: the dead reckoning starts on the reference
// (where the exact input puts the contact point), and the simulated ball follows the reference
// more closely than under the linear inverse (both lag a little: the servos follow the command).
TEST(RunController, AnExactInversePlanRunsAndStartsTheEstimateOnTheReference) {
  RunPlan exact = spin(16.0, 1.0);
  exact.inverse = InverseKind::kExact;
  exact.exactPoints = 64;
  const SpinRun e = runSimulated(exact, 3.0, 1.0);
  const SpinRun l = runSimulated(spin(16.0, 1.0), 3.0, 1.0);
  ASSERT_FALSE(e.rows.empty());
  ASSERT_FALSE(l.rows.empty());
  EXPECT_LT((e.rows.front().XceMm - e.rows.front().XcrMm).norm(), 1e-9);
  EXPECT_LT(meanModelTrackingMm(e), meanModelTrackingMm(l));
}

// With rolling efficiency 1 and no noise the gyro dead reckoning follows the simulated ball's
// contact point: the only error is integrating 50 Hz samples (rectangle rule) plus the linear map's
// error in the start point Xce(0) = k B z(0).
TEST(RunController, DeadReckoningTracksTheModelContactPoint) {
  const SpinRun run = runSimulated(spin(20.0, 1.0), 4.0, 1.0);
  ASSERT_EQ(run.rows.size(), 201u);  // t = 0, 0.02, ..., 4
  ASSERT_TRUE(run.rows.front().truth);
  const Eigen::Vector2d offset0 = run.rows.front().XceMm - run.rows.front().truth->XcMm;
  double worst = 0.0;
  for (const SessionRow& row : run.rows) {
    ASSERT_TRUE(row.truth);
    worst = std::max(worst, (row.XceMm - row.truth->XcMm - offset0).norm());
  }
  EXPECT_LT(offset0.norm(), 0.5) << "start point from the linear map";
  EXPECT_LT(worst, 0.3) << "drift of the dead-reckoned contact point over 4 s, mm";
  EXPECT_EQ(run.summary.samples, 201);
  EXPECT_NEAR(run.summary.durationS, 4.0, 1e-9);
  EXPECT_EQ(run.summary.cycles, 4);
  // The model ball spins at about the planned rate (the linear map is approximate).
  EXPECT_NEAR(run.summary.meanSpinDegPerS, 20.0, 3.0);
}

TEST(RunController, HalfRollingEfficiencyHalvesTheSpin) {
  const SpinRun full = runSimulated(spin(20.0, 1.0), 4.0, 1.0);
  const SpinRun half = runSimulated(spin(20.0, 1.0), 4.0, 0.5);
  EXPECT_NEAR(half.summary.meanSpinDegPerS / full.summary.meanSpinDegPerS, 0.5, 0.03);
  // The orbit itself is kept: tracking is about as good.
  EXPECT_NEAR(half.summary.trackingErrorMm, full.summary.trackingErrorMm, 0.5);
}

TEST(RunController, OrbitTrackingErrorIsSmallOnTheModel) {
  RunPlan p;
  p.kind = PlanKind::kOrbit;
  p.fHz = 0.5;
  p.orbit.type = model::OrbitType::kEllipse;
  p.orbit.param = 2.0 / 3.0;
  p.orbit.amplitudeMm = 10.0;
  const SpinRun run = runSimulated(p, 4.0, 1.0);
  EXPECT_EQ(run.summary.cycles, 2) << toJson(run.summary).dump() << " rows " << run.rows.size()
                                   << " first t " << run.rows.front().sample.tS;
  // Reference vs dead reckoning: the linear map's error (about 0.1..1 mm at 10 mm) dominates.
  EXPECT_LT(run.summary.trackingErrorMm, 1.5);
  EXPECT_GT(run.summary.trackingErrorMm, 0.0);
}

TEST(RunController, ReplaySummaryEqualsTheLiveSummary) {
  const fs::path parent =
      fs::temp_directory_path() / ("ballcloth-run-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  const SpinRun live = runSimulated(spin(20.0, 1.0), 3.0, 0.7, parent);
  ASSERT_FALSE(live.summary.session.empty());
  const RecordedSession recorded = readSession(live.summary.session);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  ASSERT_EQ(recorded.samples.rows.size(), live.rows.size());
  const RunSummary replay = summarizeSession(recorded);
  EXPECT_EQ(replay.samples, live.summary.samples);
  EXPECT_EQ(replay.durationS, live.summary.durationS);
  EXPECT_EQ(replay.trackingErrorMm, live.summary.trackingErrorMm);
  EXPECT_EQ(replay.meanSpinDegPerS, live.summary.meanSpinDegPerS);
  EXPECT_EQ(replay.netRotationDeg, live.summary.netRotationDeg);
  EXPECT_EQ(replay.cycles, live.summary.cycles);
  EXPECT_EQ(replay.droppedFrames, live.summary.droppedFrames);
  EXPECT_EQ(replay.session, live.summary.session);
  EXPECT_EQ(toJson(replay), toJson(live.summary));
  ASSERT_TRUE(recorded.manifest.summary);
  EXPECT_EQ(toJson(*recorded.manifest.summary), toJson(live.summary));
  fs::remove_all(parent);
}

TEST(RunController, APlanBeyondTheTravelIsRefusedWithTheFrequencyThatFits) {
  SimulatedHand hand([] {
    SimulatedHandOptions o;
    o.timeScale = 0.0;
    return o;
  }());
  ASSERT_EQ(hand.connect().message, "");
  RunOptions r;
  r.plan = spin(60.0, 0.5);
  r.map = benchMap();
  RunController controller(hand, r);
  const std::string error = controller.start();
  EXPECT_NE(error.find("f >= "), std::string::npos) << error;
  EXPECT_EQ(controller.state(), RunState::kFailed);
}

// A 20 deg/s spin at 1 Hz for seconds on the bench map, recorded under recordParent if given.
RunOptions spinRun(double seconds, const fs::path& recordParent = {}) {
  RunOptions r;
  r.plan = spin(20.0, 1.0);
  r.durationS = seconds;
  r.map = benchMap();
  r.recordParent = recordParent;
  return r;
}

SimulatedHandOptions asFastAsItComputes() {
  SimulatedHandOptions o;
  o.timeScale = 0.0;
  return o;
}

// Polls until at least n rows came (or the run ended); returns how many.
std::size_t pollRows(RunController& controller, std::size_t n) {
  std::size_t rows = 0;
  while (rows < n && !controller.done()) rows += controller.poll().size();
  return rows;
}

TEST(RunController, EmergencyStopEndsTheRun) {
  SimulatedHand hand(asFastAsItComputes());
  ASSERT_EQ(hand.connect().message, "");
  RunController controller(hand, spinRun(5.0));
  ASSERT_EQ(controller.start(), "");
  pollRows(controller, 50);
  hand.emergencyStop();
  while (!controller.done()) controller.poll();
  EXPECT_EQ(controller.state(), RunState::kFailed);
  EXPECT_NE(controller.error().find("emergency stop"), std::string::npos) << controller.error();
}

// The disk fills mid-run (the session's CSV now writes to /dev/full): the recorder's thread finds
// out, the next poll fails the run with the cause, the hand holds, and the rows already on the
// disk stay readable with session.json saying what happened.
TEST(RunController, AFullDiskFailsTheRunCleanly) {
  const fs::path parent =
      fs::temp_directory_path() / ("ballcloth-run-full-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  SimulatedHand hand(asFastAsItComputes());
  ASSERT_EQ(hand.connect().message, "");
  RunController controller(hand, spinRun(60.0, parent));
  ASSERT_EQ(controller.start(), "");
  std::size_t rows = pollRows(controller, 50);
  ASSERT_EQ(controller.state(), RunState::kRunning);
  const fs::path session = controller.sessionDir();
  ASSERT_EQ(redirectOpenFileToDevFull(session / "samples.csv"), "");
  // Poll as the GUI does, every 20 ms; the recorder writes every 0.5 s.
  while (!controller.done()) {
    rows += controller.poll().size();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(controller.state(), RunState::kFailed);
  const std::string error = controller.error();
  EXPECT_EQ(error.rfind("recording: ", 0), 0u) << error;
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  EXPECT_LT(controller.summary().durationS, 50.0) << "the run stopped at the error";

  const RecordedSession recorded = readSession(session);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  EXPECT_LE(recorded.samples.rows.size(), rows);
  ASSERT_TRUE(recorded.manifest.rows && recorded.manifest.summary);
  EXPECT_EQ(*recorded.manifest.rows, static_cast<long>(recorded.samples.rows.size()));
  EXPECT_EQ(recorded.manifest.summary->error, error);
  fs::remove_all(parent);
}

// The disk fails between the last poll and the end of the run (the operator presses Stop): the
// run still ends failed, and session.json says why, whichever of poll() and stop() saw it first.
TEST(RunController, AWriteErrorBeforeStopFailsTheRun) {
  const fs::path parent =
      fs::temp_directory_path() / ("ballcloth-run-stop-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  SimulatedHand hand(asFastAsItComputes());
  ASSERT_EQ(hand.connect().message, "");
  RunController controller(hand, spinRun(60.0, parent));
  ASSERT_EQ(controller.start(), "");
  pollRows(controller, 50);
  ASSERT_EQ(redirectOpenFileToDevFull(controller.sessionDir() / "samples.csv"), "");
  ASSERT_GT(pollRows(controller, 1), 0u) << "rows queued for the full disk";
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // the recorder writes and fails
  controller.stop();
  EXPECT_EQ(controller.state(), RunState::kFailed);
  EXPECT_NE(controller.error().find("No space left on device"), std::string::npos)
      << controller.error();
  const RecordedSession recorded = readSession(controller.sessionDir());
  ASSERT_TRUE(recorded.ok) << recorded.error;
  ASSERT_TRUE(recorded.manifest.summary);
  EXPECT_EQ(recorded.manifest.summary->error, controller.error());
  fs::remove_all(parent);
}

// The identified gyro bias is taken off every sample of the run, judged against the plant's truth:
// over a spin, each axis of the rows' gyro averages to the ball's true body rate (log of the
// truth's turn between rows over their interval; the simulated gyro's rounding is at most 0.03
// deg/s), where without the model each axis stays off by its bias. The session records the
// correction the run made and the readings as the hand gave them.
TEST(RunController, TheIdentifiedGyroBiasIsTakenOffEverySample) {
  const Eigen::Vector3d bias(0.3, -0.2, 0.5);
  IdentifiedModel identified;
  identified.map = benchMap();
  identified.gyroBiasDps = bias;
  const fs::path parent =
      fs::temp_directory_path() / ("ballcloth-run-bias-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  for (const bool withModel : {false, true}) {
    SCOPED_TRACE(withModel);
    SimulatedHandOptions o = asFastAsItComputes();
    o.imu.gyroBiasDps = bias;
    SimulatedHand hand(o);
    ASSERT_EQ(hand.connect().message, "");
    RunOptions r = spinRun(3.0, withModel ? parent : fs::path());
    if (withModel) r.identified = identified;
    RunController controller(hand, r);
    ASSERT_EQ(controller.start(), "");
    std::vector<SessionRow> rows;
    while (!controller.done()) {
      auto more = controller.poll();
      rows.insert(rows.end(), more.begin(), more.end());
    }
    ASSERT_EQ(controller.state(), RunState::kFinished) << controller.error();
    ASSERT_GT(rows.size(), 100u);
    Eigen::Vector3d meanError = Eigen::Vector3d::Zero();
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double dt = rows[i].sample.tS - rows[i - 1].sample.tS;
      const Eigen::Vector3d trueRateDps =
          model::rotationVectorFromQuaternion(rows[i - 1].truth.value().Q.conjugate() *
                                              rows[i].truth.value().Q) /
          dt * (180.0 / M_PI);
      meanError += rows[i].sample.gyroDps - trueRateDps;
    }
    meanError /= static_cast<double>(rows.size() - 1);
    const Eigen::Vector3d expected = withModel ? Eigen::Vector3d::Zero() : bias;
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(meanError[axis], expected[axis], 0.02) << axis;
    if (!withModel) continue;
    const RecordedSession recorded = readSession(controller.sessionDir());
    ASSERT_TRUE(recorded.ok) << recorded.error;
    ASSERT_TRUE(recorded.manifest.imuCorrection);
    EXPECT_EQ(recorded.manifest.imuCorrection->gyroBiasDps, bias);
    ASSERT_TRUE(recorded.samples.hasRawImu);
    const Sample& first = recorded.samples.rows.front().sample;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(first.gyroRawDps[axis] - first.gyroDps[axis], bias[axis], 1e-4) << axis;
    }
  }
  fs::remove_all(parent);
}

}  // namespace
}  // namespace ballcloth::device

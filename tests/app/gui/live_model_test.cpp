#include "app/gui/live_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>

#include "device/hand/simulated_hand.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"
#include "model/linear_map.h"
#include "model/orientation.h"
#include "tests/app/gui/recorded_session_support.h"

namespace ballcloth::gui {
namespace {

device::SessionRow imuRow(double tS, const Eigen::Vector3d& gyroDps) {
  device::SessionRow r;
  r.sample.tS = tS;
  r.sample.hasImu = true;
  r.sample.gyroDps = gyroDps;
  r.sample.accG = {0, 0, 1};
  return r;
}

// Rolling about the base y axis at a constant rate moves the contact point along +x at R w
// (docs/model.md section 5): the closed form the live model's dead reckoning must reproduce.
TEST(LiveModel, DeadReckonsTheContactPointOfAConstantRoll) {
  model::Params p;
  LiveModel live(p);
  const double wDps = 10.0, dt = 0.005;
  std::vector<device::SessionRow> rows;
  for (int i = 0; i <= 200; ++i) rows.push_back(imuRow(i * dt, {0, wDps, 0}));
  const auto out = live.add(rows, false);
  ASSERT_EQ(out.size(), rows.size());
  const double expectedX = p.R * (wDps * std::numbers::pi / 180.0) * 200 * dt;
  EXPECT_NEAR(out.back().XceMm.x(), expectedX, 1e-6 * expectedX);
  EXPECT_NEAR(out.back().XceMm.y(), 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(out.back().XcrMm.x()));  // no reference outside a run
  EXPECT_NEAR(out.back().spinDegPerS, 0.0, 1e-9);
}

// Spin is the rate of the ball's twist about the vertical over the window: with the ball upright
// and a constant gyro z it is that gyro rate, past a full turn as well (the twist is unwrapped).
TEST(LiveModel, SpinAboutTheVerticalIsTheGyroZWhileUpright) {
  LiveModel live;
  live.setSpinTarget(30.0);
  std::vector<device::SessionRow> rows;
  for (int i = 0; i <= 100; ++i) rows.push_back(imuRow(i * 0.02, {0, 0, 30.0}));
  const auto out = live.add(rows, false);
  EXPECT_NEAR(out.back().spinDegPerS, 30.0, 1e-6);
  LiveModel fast;
  std::vector<device::SessionRow> turns;
  for (int i = 0; i <= 500; ++i) turns.push_back(imuRow(i * 0.01, {0, 0, 400.0}));
  EXPECT_NEAR(fast.add(turns, false).back().spinDegPerS, 400.0, 1e-6);
  EXPECT_TRUE(std::isnan(out[10].spinDegPerS));  // 0.2 s: less than half the 1 s window yet
  EXPECT_DOUBLE_EQ(out.back().spinTargetDegPerS, 30.0);
  // Yaw after 2 s at 30 deg/s: 60 deg, the other angles untouched.
  EXPECT_NEAR(out.back().eulerDeg[2], 60.0, 1e-6);
  EXPECT_NEAR(out.back().eulerDeg[0], 0.0, 1e-6);
}

TEST(LiveModel, RunRowsKeepTheirOwnReferenceAndEstimateAndFeedTheTails) {
  LiveModel live;
  live.setTailSeconds(1.0);
  std::vector<device::SessionRow> rows;
  for (int i = 0; i < 300; ++i) {
    device::SessionRow r = imuRow(i * 0.01, {0, 0, 0});
    r.XcrMm = {std::cos(i * 0.01), std::sin(i * 0.01)};
    r.XceMm = {0.5, -0.5};
    rows.push_back(r);
  }
  const auto out = live.add(rows, true);
  EXPECT_EQ(out[10].XcrMm, rows[10].XcrMm);
  EXPECT_EQ(out[10].XceMm, rows[10].XceMm);
  // One second of tail at 100 Hz: 101 points (both ends inside).
  EXPECT_NEAR(static_cast<double>(live.referenceTail().size()), 101.0, 1.0);
  EXPECT_EQ(live.referenceTail().back(), rows.back().XcrMm);
}

TEST(LiveModel, EquilibriumFollowsTheMeasuredHeights) {
  model::Params p;
  LiveModel live(p);
  device::SessionRow r = imuRow(0.0, {0, 0, 0});
  r.sample.zMm = {8.0, -4.0};
  live.add(std::vector<device::SessionRow>{r}, false);
  const model::Equilibrium cold = model::EquilibriumSolver(p).solve(r.sample.zMm);
  ASSERT_TRUE(cold.ok());
  ASSERT_TRUE(live.equilibrium().ok());
  EXPECT_NEAR((live.equilibrium().Xc - cold.Xc).norm(), 0.0, 1e-6);
}

// Manual mode (no run): the estimate starts where the IMU says the ball is, and the plot shows the
// angles as the IMU reports them, a small negative yaw included (it used to read as roll 180,
// pitch 180, yaw 177).
TEST(LiveModel, StartsFromTheImuAnglesAndPlotsThemAsTheImuDoes) {
  LiveModel live;
  device::SessionRow first = imuRow(0.0, {0, 0, 0});
  first.sample.anglesDeg = {2.0, -1.0, -3.0};
  std::vector<device::SessionRow> rows{first};
  for (int i = 1; i <= 100; ++i) rows.push_back(imuRow(i * 0.005, {0, 0, -10.0}));
  const auto out = live.add(rows, false);
  EXPECT_LT((out.front().eulerDeg - Eigen::Vector3d(2.0, -1.0, -3.0)).norm(), 1e-12);
  // Half a second at -10 deg/s about the body's z, which is tilted by only a few degrees.
  EXPECT_NEAR(out.back().eulerDeg[2], -8.0, 0.1);
  EXPECT_NEAR(out.back().eulerDeg[0], 2.0, 0.5);
  EXPECT_NEAR(out.back().eulerDeg[1], -1.0, 0.5);
}

// Rows of a run start the estimate again on their first row, with the run's Xce there, even when
// live rows came before without a reset: the views follow the run's estimate.
TEST(LiveModel, ARunsRowsStartTheirOwnEstimate) {
  LiveModel live;
  std::vector<device::SessionRow> manual;
  for (int i = 0; i < 50; ++i) manual.push_back(imuRow(i * 0.01, {0, 40.0, 0}));
  live.add(manual, false);
  std::vector<device::SessionRow> run;
  for (int i = 0; i < 50; ++i) {
    device::SessionRow r = imuRow(0.6 + i * 0.01, {0, 0, 0});
    r.sample.anglesDeg = {0, 0, 45.0};
    r.XceMm = {3.0, 4.0};
    run.push_back(r);
  }
  live.add(run, true);
  EXPECT_EQ(live.estimate().contactEstimate(), Eigen::Vector2d(3.0, 4.0));
  EXPECT_LT(live.orientation().angularDistance(model::quaternionFromRollPitchYaw(
                Eigen::Vector3d(0, 0, 45.0 * std::numbers::pi / 180.0))),
            1e-12);
}

// One estimator: record a one-cycle spin with the simulated hand through the RunController, read
// the session back and feed its rows to the view side as a replay does. The 3-D ball ends turned
// from where it started by exactly the summary's net rotation, and the view side's Xce is the
// recorded one at every row.
TEST(LiveModel, AReplayedSessionEndsTurnedByTheSummarysNetRotation) {
  namespace fs = std::filesystem;
  const fs::path parent =
      fs::temp_directory_path() / ("ballcloth-live-replay-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  device::SimulatedHandOptions o;
  o.timeScale = 0.0;
  o.imuRateHz = 200.0;
  o.imu.rollingEfficiency = 0.8;
  o.imu.gyroNoiseDps = 0.5;
  device::SimulatedHand hand(o);
  ASSERT_EQ(hand.connect().message, "");
  device::RunOptions r;
  r.plan.kind = device::PlanKind::kSpin;
  r.plan.spinDegPerS = 20.0;
  r.plan.fHz = 1.0;
  r.durationS = 1.0;  // one period
  r.map = model::fitLinearMap(r.params).map;
  r.recordParent = parent;
  fs::path dir;
  {
    device::RunController controller(hand, r);
    ASSERT_EQ(controller.start(), "");
    while (!controller.done()) controller.poll();
    ASSERT_EQ(controller.state(), device::RunState::kFinished) << controller.error();
    dir = controller.sessionDir();
  }
  const device::RecordedSession session = device::readSession(dir);
  ASSERT_TRUE(session.ok) << session.error;
  const device::RunSummary summary = device::summarizeSession(session);
  ASSERT_EQ(summary.cycles, 1);
  ASSERT_GT(std::abs(summary.netRotationDeg), 5.0);

  LiveModel live(r.params);
  const auto& rows = session.samples.rows;
  live.add(std::span(rows).first(1), true);
  const Eigen::Quaterniond start = live.orientation();
  for (std::size_t i = 1; i < rows.size(); i += 4) {
    const std::size_t end = std::min(i + 4, rows.size());
    live.add(std::span(rows).subspan(i, end - i), true);
    ASSERT_EQ(live.estimate().contactEstimate(), rows[end - 1].XceMm) << "row " << end - 1;
  }
  const Eigen::Quaterniond net(
      Eigen::AngleAxisd(summary.netRotationDeg * std::numbers::pi / 180.0, summary.netAxis));
  EXPECT_LT(live.orientation().angularDistance(net * start), 1e-9);
  fs::remove_all(parent);
}

}  // namespace
}  // namespace ballcloth::gui

namespace ballcloth::gui {
namespace {

// A learning run's XY plot samples, live and replayed: the replayed rows (samples.csv's command
// columns) give the plot the same commanded point as the live rows at every sample, bit for bit
// (-0 is written 0), beside the same reference and estimate.
TEST(LiveModel, AReplayedLearningRunPlotsTheLiveRunsCommandedPath) {
  namespace fs = std::filesystem;
  const fs::path parent =
      fs::temp_directory_path() / ("ballcloth-live-command-" + std::to_string(::getpid()));
  fs::remove_all(parent);
  std::vector<device::SessionRow> liveRows;
  const fs::path dir = recordLearningOrbitSession(parent, &liveRows);
  ASSERT_FALSE(dir.empty());
  const device::RecordedSession session = device::readSession(dir);
  ASSERT_TRUE(session.ok) << session.error;
  const auto& replayed = session.samples.rows;
  ASSERT_EQ(replayed.size(), liveRows.size());
  ASSERT_GT(replayed.size(), 100u);

  LiveModel live;
  LiveModel replay;
  const auto shownLive = live.add(liveRows, true);
  const auto shownReplay = replay.add(replayed, true);
  ASSERT_EQ(shownReplay.size(), shownLive.size());
  for (std::size_t i = 0; i < shownLive.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_TRUE(shownLive[i].XccMm.allFinite()) << "the live run's sample has no command";
    const Eigen::Vector2d want = shownLive[i].XccMm + Eigen::Vector2d::Zero();  // -0 is 0
    EXPECT_EQ(std::memcmp(shownReplay[i].XccMm.data(), want.data(), sizeof(double) * 2), 0)
        << "replay " << shownReplay[i].XccMm.transpose() << ", live " << want.transpose();
    EXPECT_EQ(shownReplay[i].XcrMm, shownLive[i].XcrMm);
    EXPECT_EQ(shownReplay[i].XceMm, shownLive[i].XceMm);
  }
  fs::remove_all(parent);
}

// One estimator during a live run: the rows RunController::poll() returns carry its evaluator's
// Q, and the view side shows that Q and Xce as they are, with its own estimator idle. At every
// poll the view's orientation is the run's to the bit, and at the end the ball is turned from the
// first row by exactly the run summary's net rotation.
TEST(LiveModel, ALiveRunShowsTheRunsOwnEstimate) {
  device::SimulatedHandOptions o;
  o.timeScale = 0.0;
  o.imuRateHz = 200.0;
  o.imu.rollingEfficiency = 0.8;
  o.imu.gyroNoiseDps = 0.5;
  device::SimulatedHand hand(o);
  ASSERT_EQ(hand.connect().message, "");
  device::RunOptions r;
  r.plan.kind = device::PlanKind::kSpin;
  r.plan.spinDegPerS = 20.0;
  r.plan.fHz = 1.0;
  r.durationS = 1.0;  // one period
  r.map = model::fitLinearMap(r.params).map;
  device::RunController controller(hand, r);
  ASSERT_EQ(controller.start(), "");
  LiveModel live(r.params);
  std::optional<Eigen::Quaterniond> first;
  long rows = 0;
  while (!controller.done()) {
    const std::vector<device::SessionRow> polled = controller.poll();
    if (polled.empty()) continue;
    ASSERT_TRUE(polled.back().orientation.has_value());
    if (!first) first = *polled.front().orientation;
    const auto out = live.add(polled, true);
    ASSERT_EQ(out.size(), polled.size());
    rows += static_cast<long>(polled.size());
    EXPECT_TRUE(live.followsRun());
    EXPECT_FALSE(live.estimate().started()) << "the view side runs no estimator of its own";
    EXPECT_EQ(live.orientation().coeffs(), polled.back().orientation->coeffs());
    EXPECT_EQ(out.back().XceMm, polled.back().XceMm);
  }
  ASSERT_EQ(controller.state(), device::RunState::kFinished) << controller.error();
  ASSERT_GT(rows, 100);
  const device::RunSummary summary = controller.summary();
  ASSERT_EQ(summary.cycles, 1);
  const Eigen::Quaterniond net(
      Eigen::AngleAxisd(summary.netRotationDeg * std::numbers::pi / 180.0, summary.netAxis));
  EXPECT_LT(live.orientation().angularDistance(net * *first), 1e-9);

  // After the run, rows without the run's estimate start the view side's own again.
  live.add(std::vector<device::SessionRow>{imuRow(5.0, {0, 0, 0})}, false);
  EXPECT_FALSE(live.followsRun());
  EXPECT_TRUE(live.estimate().started());
}

}  // namespace
}  // namespace ballcloth::gui

namespace ballcloth::gui {
namespace {

// A live orbit on a ball that rolls 85 % of its contact path: the plot samples carry the run's
// kinematic and fused estimates as the rows have them, and the slip indicator (the shown gyro
// path over the kinematic one) reads the plant's roll efficiency once half a window is covered.
// A replay of rows without the two estimates (a session recorded before them) gets this class's
// own, and the same slip.
TEST(LiveModel, TheSlipIndicatorReadsTheBallsRollEfficiency) {
  device::SimulatedHandOptions o;
  o.timeScale = 0.0;
  o.imuRateHz = 200.0;
  o.imu.rollEfficiency = 0.85;
  device::SimulatedHand hand(o);
  ASSERT_EQ(hand.connect().message, "");
  device::RunOptions r;
  r.plan.kind = device::PlanKind::kOrbit;
  r.plan.fHz = 0.5;
  r.plan.orbit.type = model::OrbitType::kEllipse;
  r.plan.orbit.param = 1.0;
  r.plan.orbit.amplitudeMm = 10.0;
  r.plan.orbit.fHz = 0.5;
  r.durationS = 4.0;
  r.map = model::fitLinearMap(r.params).map;
  device::RunController controller(hand, r);
  ASSERT_EQ(controller.start(), "");
  std::vector<device::SessionRow> rows;
  LiveModel live(r.params);
  std::vector<widgets::PlotSample> shown;
  while (!controller.done()) {
    const std::vector<device::SessionRow> polled = controller.poll();
    if (polled.empty()) continue;
    const auto out = live.add(polled, true);
    shown.insert(shown.end(), out.begin(), out.end());
    rows.insert(rows.end(), polled.begin(), polled.end());
  }
  ASSERT_EQ(controller.state(), device::RunState::kFinished) << controller.error();
  ASSERT_EQ(shown.size(), rows.size());
  ASSERT_GT(rows.size(), 400u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_TRUE(rows[i].XckMm && rows[i].XcfMm) << i;
    EXPECT_EQ(shown[i].XckMm, *rows[i].XckMm) << i;
    EXPECT_EQ(shown[i].XcfMm, *rows[i].XcfMm) << i;
  }
  EXPECT_TRUE(std::isnan(shown.front().slipIndicator)) << "nothing covered yet";
  ASSERT_FALSE(std::isnan(shown.back().slipIndicator));
  EXPECT_NEAR(shown.back().slipIndicator, 0.85, 0.03);

  std::vector<device::SessionRow> older = rows;
  for (device::SessionRow& row : older) {
    row.XckMm.reset();
    row.XcfMm.reset();
    row.orientation.reset();
  }
  LiveModel replay(r.params);
  const auto replayed = replay.add(older, true);
  ASSERT_EQ(replayed.size(), older.size());
  EXPECT_TRUE(replayed.back().XckMm.allFinite());
  EXPECT_TRUE(replayed.back().XcfMm.allFinite());
  ASSERT_FALSE(std::isnan(replayed.back().slipIndicator));
  EXPECT_NEAR(replayed.back().slipIndicator, 0.85, 0.03);
}

}  // namespace
}  // namespace ballcloth::gui

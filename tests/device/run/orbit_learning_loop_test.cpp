#include "device/run/orbit_learning_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "device/hand/replay_hand.h"
#include "device/recording/session_reader.h"
#include "model/linear_map.h"
#include "tests/device/recording/session_rows_support.h"
#include "tests/device/run/feedback_run_support.h"
#include "tests/support/manual_clock.h"

namespace ballcloth::device {
namespace {

FeedbackOptions learning() {
  FeedbackOptions o;
  o.learn = true;
  return o;
}

struct Case {
  const char* name;
  model::OrbitType type;
  double param;
  double amplitudeMm;
};

// On the simulated ball (the equilibrium model, servos that lag their commands a little) the
// linear inverse leaves a tracking error that the learning at least halves within 20 cycles, by
// the plant's own contact point (the *_true columns), not by the estimate it learns from.
TEST(OrbitLearningLoop, HalvesTheTrueTrackingErrorOfEveryOrbitType) {
  const Case cases[] = {{"ellipse eta 1", model::OrbitType::kEllipse, 1.0, 10.0},
                        {"ellipse eta 0.5", model::OrbitType::kEllipse, 0.5, 10.0},
                        {"line phi 0.3", model::OrbitType::kLine, 0.3, 10.0},
                        {"lissajous kappa 2", model::OrbitType::kLissajous, 2.0, 8.0},
                        {"circle", model::OrbitType::kCircle, 0.0, 10.0}};
  for (const Case& c : cases) {
    const RunPlan plan = orbitPlan(c.type, c.param, c.amplitudeMm, 0.5);
    const FeedbackRun open = runWithFeedback(fastHand(1.0), plan, 40.0, {});
    const FeedbackRun learned = runWithFeedback(fastHand(1.0), plan, 40.0, learning());
    ASSERT_EQ(open.state, RunState::kFinished) << c.name << ": " << open.error;
    ASSERT_EQ(learned.state, RunState::kFinished) << c.name << ": " << learned.error;
    std::printf(
        "[figure] %s: true final tracking error open %.3f mm, learned %.3f mm (%d cycles)\n",
        c.name, trueFinalErrorMm(open), trueFinalErrorMm(learned), learned.summary.cycles);
    EXPECT_LE(trueFinalErrorMm(learned), 0.5 * trueFinalErrorMm(open)) << c.name;
    EXPECT_LE(learned.maxCommandMm, 20.0 + 1e-9) << c.name;
    ASSERT_TRUE(learned.summary.controller) << c.name;
    EXPECT_EQ(learned.summary.controller->kind, "orbit_learning");
    EXPECT_EQ(learned.summary.controller->learnFrom, ContactEstimate::kFused);
    EXPECT_GE(learned.summary.controller->updates, 15) << c.name;
  }
}

// A ball that rolls 85 % of its contact path: learning from the gyro's estimate drives that
// estimate's orbit to the reference's size and the real contact point's past it (about 1 / 0.85
// too large; the gyro's mean, where it started, is not learned), while learning from the fused
// estimate brings the real contact point onto the reference. Judged by the plant's truth.
TEST(OrbitLearningLoop, OnASlippingBallOnlyTheFusedEstimateLeadsTheTruthToTheReference) {
  SimulatedHandOptions hand = fastHand(1.0);
  hand.imu.rollEfficiency = 0.85;
  const RunPlan plan = orbitPlan(model::OrbitType::kEllipse, 1.0, 10.0, 0.5);
  FeedbackOptions fromGyro = learning();
  fromGyro.learnFrom = ContactEstimate::kGyro;
  const FeedbackRun gyro = runWithFeedback(
      hand, plan, 40.0, fromGyro, {}, [](RunOptions& r) { r.trackBy = ContactEstimate::kGyro; });
  const FeedbackRun fused = runWithFeedback(hand, plan, 40.0, learning());
  ASSERT_EQ(gyro.state, RunState::kFinished) << gyro.error;
  ASSERT_EQ(fused.state, RunState::kFinished) << fused.error;
  std::printf(
      "[figure] slip 0.85, learning from the gyro: its own error %.3f mm, the truth's "
      "%.3f mm; from the fused estimate: its own %.3f mm, the truth's %.3f mm\n",
      gyro.summary.trackingErrorFinalMm, trueFinalErrorMm(gyro), fused.summary.trackingErrorFinalMm,
      trueFinalErrorMm(fused));
  // The radius of the last cycle's orbit about its own centre: the gyro's estimate's and the
  // ball's.
  const auto lastCycleRadius = [](const FeedbackRun& run, auto point) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    long n = 0;
    for (const SessionRow& row : run.rows) {
      if (row.sample.tS >= 38.0) {
        centre += point(row);
        ++n;
      }
    }
    centre /= static_cast<double>(n);
    double radius = 0.0;
    for (const SessionRow& row : run.rows) {
      if (row.sample.tS >= 38.0) radius += (point(row) - centre).norm();
    }
    return radius / static_cast<double>(n);
  };
  const auto estimate = [](const SessionRow& row) { return row.XceMm; };
  const auto truth = [](const SessionRow& row) { return row.truth->XcMm; };
  EXPECT_NEAR(lastCycleRadius(gyro, estimate), 10.0, 0.2);
  EXPECT_NEAR(lastCycleRadius(gyro, truth), 10.0 / 0.85, 0.3);
  EXPECT_NEAR(lastCycleRadius(fused, truth), 10.0, 0.2);
  EXPECT_GT(trueFinalErrorMm(gyro), 1.0);
  EXPECT_LT(trueFinalErrorMm(fused), 0.3);
  ASSERT_TRUE(fused.summary.slipIndicator.has_value());
  EXPECT_NEAR(*fused.summary.slipIndicator, 0.85, 0.03);
}

// A plant whose servos lag three times as long as the learning filter assumes and whose cloth is
// larger than the planner's (another gain from heights to contact point): the learning still
// halves the true error, and says what it led by.
TEST(OrbitLearningLoop, ConvergesOnAPlantWhoseLagAndGainDifferFromTheAssumed) {
  SimulatedHandOptions hand = fastHand(1.0);
  hand.bench.servoLagS = 0.12;
  hand.bench.A = model::Params{}.A + 6.0;
  const RunPlan plan = orbitPlan(model::OrbitType::kEllipse, 1.0, 10.0, 0.5);
  FeedbackOptions options = learning();
  options.learnLagS = 0.04;
  const FeedbackRun open = runWithFeedback(hand, plan, 40.0, {});
  const FeedbackRun learned = runWithFeedback(hand, plan, 40.0, options);
  ASSERT_EQ(open.state, RunState::kFinished) << open.error;
  ASSERT_EQ(learned.state, RunState::kFinished) << learned.error;
  std::printf(
      "[figure] lag 0.12 s (assumed 0.04 s), cloth 6 mm larger: true final error open "
      "%.3f mm, learned %.3f mm\n",
      trueFinalErrorMm(open), trueFinalErrorMm(learned));
  EXPECT_LE(trueFinalErrorMm(learned), 0.5 * trueFinalErrorMm(open));
  ASSERT_TRUE(learned.summary.controller);
  EXPECT_DOUBLE_EQ(learned.summary.controller->leadS, 0.04);
  EXPECT_LT(learned.summary.controller->convergence, 1.0);
}

// With an identified model the input leads by the servo lag's phase, and a learning run keeps that
// lead: over the first cycle, before anything is learned, the true contact point is as close to
// the reference as in the open-loop run with the same model, and much closer than in a learning
// run without it.
TEST(OrbitLearningLoop, TheIdentifiedLagCompensationStaysInForce) {
  SimulatedHandOptions hand = fastHand(1.0);
  hand.bench.servoLagS = 0.1;
  const RunPlan plan = orbitPlan(model::OrbitType::kEllipse, 1.0, 10.0, 0.5);
  IdentifiedModel id;
  id.map = model::fitLinearMap(model::Params{}).map;
  id.kModel = id.map.k;
  id.lagS = 0.1;
  const auto withModel = [&id](RunOptions& r) { r.identified = id; };
  const FeedbackRun compensatedOpen = runWithFeedback(hand, plan, 4.0, {}, {}, withModel);
  const FeedbackRun compensated = runWithFeedback(hand, plan, 4.0, learning(), {}, withModel);
  const FeedbackRun plain = runWithFeedback(hand, plan, 4.0, learning());
  const auto firstCycleTrueError = [](const FeedbackRun& run) {
    double sum = 0.0;
    long n = 0;
    for (const SessionRow& row : run.rows) {
      if (row.sample.tS < 0.5 || row.sample.tS >= 2.0) continue;
      EXPECT_TRUE(row.truth.has_value());
      if (!row.truth) continue;
      sum += (row.XcrMm - row.truth->XcMm).norm();
      ++n;
    }
    return n > 0 ? sum / n : std::nan("");
  };
  const double open = firstCycleTrueError(compensatedOpen);
  const double kept = firstCycleTrueError(compensated);
  const double dropped = firstCycleTrueError(plain);
  std::printf(
      "[figure] lag 0.1 s, first cycle's true error: open loop with the model %.3f mm, "
      "learning with it %.3f mm, learning without it %.3f mm\n",
      open, kept, dropped);
  EXPECT_NEAR(kept, open, 0.02);
  EXPECT_LT(kept, 0.5 * dropped);
}

// Every row of a learning run carries the contact path the loop commanded at its time (what the
// GUI's XY plot draws beside the reference and the measured orbit): the reference itself until
// the first cycle has been learned from, then the reference plus a correction within the limit.
// An open-loop run's rows carry none.
TEST(OrbitLearningLoop, RowsCarryTheCommandedPath) {
  const RunPlan plan = orbitPlan(model::OrbitType::kEllipse, 1.0, 10.0, 0.5);
  const FeedbackRun open = runWithFeedback(fastHand(1.0), plan, 6.0, {});
  ASSERT_FALSE(open.rows.empty());
  for (const SessionRow& row : open.rows) EXPECT_FALSE(row.commandMm.has_value());
  const FeedbackRun learned = runWithFeedback(fastHand(1.0), plan, 10.0, learning());
  ASSERT_EQ(learned.state, RunState::kFinished) << learned.error;
  ASSERT_FALSE(learned.rows.empty());
  double firstCycleMm = 0.0;
  double lastCycleMm = 0.0;
  for (const SessionRow& row : learned.rows) {
    ASSERT_TRUE(row.commandMm.has_value());
    const double departureMm = (*row.commandMm - row.XcrMm).norm();
    EXPECT_LE(departureMm, kDefaultLearnLimitMm + 1e-9);
    if (row.sample.tS < 2.0) firstCycleMm = std::max(firstCycleMm, departureMm);
    if (row.sample.tS > 8.0) lastCycleMm = std::max(lastCycleMm, departureMm);
  }
  EXPECT_LT(firstCycleMm, 1e-9);
  EXPECT_GT(lastCycleMm, 0.1);
}

// A learning run recorded and played back: the replay's rows carry the commands of the live rows
// bit for bit (samples.csv's Xcc_mm, Ycc_mm; -0 is written 0, as in every column), and the rest of
// each row as before, so the replay's XY plot draws the dashed path the live run drew.
TEST(OrbitLearningLoop, AReplayCarriesTheLiveRunsCommandedPathBitForBit) {
  const std::filesystem::path parent = freshTestDir("learning-replay");
  const RunPlan plan = orbitPlan(model::OrbitType::kEllipse, 1.0, 10.0, 0.5);
  const FeedbackRun live = runWithFeedback(fastHand(1.0), plan, 10.0, learning(), parent);
  ASSERT_EQ(live.state, RunState::kFinished) << live.error;
  ASSERT_FALSE(live.session.empty());
  RecordedSession recorded = readSession(live.session);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  EXPECT_TRUE(recorded.samples.hasCommand);
  const std::vector<std::string>& columns = recorded.manifest.columns;
  const auto command = std::find(columns.begin(), columns.end(), "Xcc_mm");
  ASSERT_NE(command, columns.end());
  ASSERT_NE(command + 1, columns.end());
  EXPECT_EQ(*(command + 1), "Ycc_mm");

  const auto clock = std::make_shared<ManualClock>();
  ReplayHand replay(std::move(recorded), clock);
  ASSERT_EQ(replay.connect().message, "");
  replay.play();
  clock->advance(replay.durationS() + 1.0);
  std::vector<SessionRow> rows;
  replay.takeRows(rows);
  ASSERT_EQ(rows.size(), live.rows.size());
  double largestCorrectionMm = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_TRUE(live.rows[i].commandMm.has_value());
    ASSERT_TRUE(rows[i].commandMm.has_value());
    const Eigen::Vector2d want = *live.rows[i].commandMm + Eigen::Vector2d::Zero();  // -0 is 0
    EXPECT_EQ(std::memcmp(rows[i].commandMm->data(), want.data(), sizeof(double) * 2), 0)
        << "replayed " << rows[i].commandMm->transpose() << ", live " << want.transpose();
    expectSameRow(rows[i], live.rows[i]);
    largestCorrectionMm = std::max(largestCorrectionMm, (want - rows[i].XcrMm).norm());
  }
  // The learned correction is in the file, not only the reference the first cycle commands.
  EXPECT_GT(largestCorrectionMm, 0.1);
  std::filesystem::remove_all(parent);
}

// Gyro noise does not build up in the correction: the Q-filter and the limit keep it bounded and
// the true error still falls.
TEST(OrbitLearningLoop, StaysBoundedUnderGyroNoise) {
  const RunPlan plan = orbitPlan(model::OrbitType::kEllipse, 1.0, 10.0, 0.5);
  const FeedbackRun open = runWithFeedback(fastHand(1.0, 1.0), plan, 40.0, {});
  const FeedbackRun learned = runWithFeedback(fastHand(1.0, 1.0), plan, 40.0, learning());
  ASSERT_EQ(learned.state, RunState::kFinished) << learned.error;
  std::printf("[figure] ellipse, 1 deg/s noise: true final error open %.3f mm, learned %.3f mm\n",
              trueFinalErrorMm(open), trueFinalErrorMm(learned));
  EXPECT_LT(trueFinalErrorMm(learned), 0.5 * trueFinalErrorMm(open));
  ASSERT_TRUE(learned.summary.controller);
  EXPECT_LE(learned.summary.controller->correctionMm, kDefaultLearnLimitMm + 1e-9);
}

// The "paper" bench (a calibrated model, not data: roll efficiency 0.9, 40 ms of servo lag,
// backlash, gyro noise), every orbit type at 0.5 Hz: by the plant's truth the learned final error
// is at most half the open loop's and at most 1 mm within 20 cycles. The slip indicator reads the
// bench's roll efficiency.
TEST(OrbitLearningLoop, OnThePaperBenchHalvesTheTrueErrorOfEveryOrbitType) {
  const Case cases[] = {{"ellipse eta 1", model::OrbitType::kEllipse, 1.0, 10.0},
                        {"line phi 0.3", model::OrbitType::kLine, 0.3, 10.0},
                        {"lissajous kappa 2", model::OrbitType::kLissajous, 2.0, 7.0},
                        {"circle", model::OrbitType::kCircle, 0.0, 10.0}};
  for (const Case& c : cases) {
    const RunPlan plan = orbitPlan(c.type, c.param, c.amplitudeMm, 0.5);
    const FeedbackRun open = runWithFeedback(paperHand(), plan, 40.0, {});
    const FeedbackRun learned = runWithFeedback(paperHand(), plan, 40.0, learning());
    ASSERT_EQ(open.state, RunState::kFinished) << c.name << ": " << open.error;
    ASSERT_EQ(learned.state, RunState::kFinished) << c.name << ": " << learned.error;
    std::printf(
        "[figure] paper bench, %s: true final tracking error open %.3f mm, learned %.3f mm "
        "(the fused estimate's own %.3f mm)\n",
        c.name, trueFinalErrorMm(open), trueFinalErrorMm(learned),
        learned.summary.trackingErrorFinalMm);
    EXPECT_LE(trueFinalErrorMm(learned), 0.5 * trueFinalErrorMm(open)) << c.name;
    EXPECT_LE(trueFinalErrorMm(learned), 1.0) << c.name;
    ASSERT_TRUE(learned.summary.slipIndicator.has_value()) << c.name;
    EXPECT_NEAR(*learned.summary.slipIndicator, 0.9, 0.03) << c.name;
  }
}

}  // namespace
}  // namespace ballcloth::device

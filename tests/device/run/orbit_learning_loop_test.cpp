#include "device/run/orbit_learning_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "device/hand/replay_hand.h"
#include "device/recording/session_reader.h"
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
// linear inverse leaves a tracking error that the learning at least halves within 20 cycles.
TEST(OrbitLearningLoop, HalvesTheTrackingErrorOfEveryOrbitType) {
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
    std::printf("[figure] %s: final tracking error open %.3f mm, learned %.3f mm (%d cycles)\n",
                c.name, open.summary.trackingErrorFinalMm, learned.summary.trackingErrorFinalMm,
                learned.summary.cycles);
    EXPECT_LE(learned.summary.trackingErrorFinalMm, 0.5 * open.summary.trackingErrorFinalMm)
        << c.name;
    EXPECT_LE(learned.maxCommandMm, 20.0 + 1e-9) << c.name;
    ASSERT_TRUE(learned.summary.controller) << c.name;
    EXPECT_EQ(learned.summary.controller->kind, "orbit_learning");
    EXPECT_GE(learned.summary.controller->updates, 15) << c.name;
  }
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
  ASSERT_GE(columns.size(), 2u);
  EXPECT_EQ(columns[columns.size() - 2], "Xcc_mm");
  EXPECT_EQ(columns.back(), "Ycc_mm");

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
// the error still falls.
TEST(OrbitLearningLoop, StaysBoundedUnderGyroNoise) {
  const RunPlan plan = orbitPlan(model::OrbitType::kEllipse, 1.0, 10.0, 0.5);
  const FeedbackRun open = runWithFeedback(fastHand(1.0, 1.0), plan, 40.0, {});
  const FeedbackRun learned = runWithFeedback(fastHand(1.0, 1.0), plan, 40.0, learning());
  ASSERT_EQ(learned.state, RunState::kFinished) << learned.error;
  std::printf("[figure] ellipse, 1 deg/s noise: open %.3f mm, learned %.3f mm\n",
              open.summary.trackingErrorFinalMm, learned.summary.trackingErrorFinalMm);
  EXPECT_LT(learned.summary.trackingErrorFinalMm, open.summary.trackingErrorFinalMm);
  ASSERT_TRUE(learned.summary.controller);
  EXPECT_LE(learned.summary.controller->correctionMm, kDefaultLearnLimitMm + 1e-9);
}

// The "paper" bench (a calibrated model, not data), ellipse eta = 1 at 0.5 Hz: the learned final
// error at least halves the open loop's and is at most 1 mm within 20 cycles; the other orbit
// types halve too.
TEST(OrbitLearningLoop, OnThePaperBenchHalvesTheErrorOfEveryOrbitType) {
  const Case cases[] = {{"ellipse eta 1", model::OrbitType::kEllipse, 1.0, 10.0},
                        {"line phi 0.3", model::OrbitType::kLine, 0.3, 10.0},
                        {"lissajous kappa 2", model::OrbitType::kLissajous, 2.0, 8.0},
                        {"circle", model::OrbitType::kCircle, 0.0, 10.0}};
  for (const Case& c : cases) {
    const RunPlan plan = orbitPlan(c.type, c.param, c.amplitudeMm, 0.5);
    const FeedbackRun open = runWithFeedback(paperHand(), plan, 40.0, {});
    const FeedbackRun learned = runWithFeedback(paperHand(), plan, 40.0, learning());
    ASSERT_EQ(open.state, RunState::kFinished) << c.name << ": " << open.error;
    ASSERT_EQ(learned.state, RunState::kFinished) << c.name << ": " << learned.error;
    std::printf("[figure] paper bench, %s: final tracking error open %.3f mm, learned %.3f mm\n",
                c.name, open.summary.trackingErrorFinalMm, learned.summary.trackingErrorFinalMm);
    EXPECT_LE(learned.summary.trackingErrorFinalMm, 0.5 * open.summary.trackingErrorFinalMm)
        << c.name;
    if (c.type == model::OrbitType::kEllipse) {
      EXPECT_LE(learned.summary.trackingErrorFinalMm, 1.0);
    }
  }
}

}  // namespace
}  // namespace ballcloth::device

#include "device/run/spin_rate_loop.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "device/hand/simulated_hand.h"
#include "device/recording/session_reader.h"
#include "tests/device/recording/session_rows_support.h"
#include "tests/device/run/feedback_run_support.h"

namespace ballcloth::device {
namespace {

FeedbackOptions closedLoop() {
  FeedbackOptions o;
  o.closedLoop = true;
  return o;
}

void print(const char* what, const FeedbackRun& run, double target) {
  std::printf("[figure] %s: final spin %.3f deg/s (target %.3f), settled within 10 %% from cycle "
              "%ld, %d cycles\n",
              what, run.summary.spinRateFinalDegPerS, target, settledFrom(run.cycles, target, 0.1),
              run.summary.cycles);
}

// The acceptance case: a spin efficiency of 0.7 leaves the open loop near 70 % of 10 deg/s at
// 0.5 Hz; the closed loop is within 10 % of the target by cycle 20 and stays there.
TEST(SpinRateLoop, ReachesTenDegPerSecondWithSpinEfficiency07) {
  const FeedbackRun open = runWithFeedback(fastHand(0.7), spinPlan(10.0, 0.5), 40.0, {});
  const FeedbackRun closed = runWithFeedback(fastHand(0.7), spinPlan(10.0, 0.5), 40.0, closedLoop());
  ASSERT_EQ(open.state, RunState::kFinished) << open.error;
  ASSERT_EQ(closed.state, RunState::kFinished) << closed.error;
  print("open loop, eta 0.7, 10 deg/s", open, 10.0);
  print("closed loop, eta 0.7, 10 deg/s", closed, 10.0);
  EXPECT_NEAR(open.summary.spinRateFinalDegPerS, 7.0, 0.7);
  const long settled = settledFrom(closed.cycles, 10.0, 0.1);
  EXPECT_GE(settled, 0);
  EXPECT_LE(settled, 19);
  EXPECT_NEAR(closed.summary.spinRateFinalDegPerS, 10.0, 1.0);
  ASSERT_TRUE(closed.summary.controller);
  EXPECT_EQ(closed.summary.controller->kind, "spin_rate");
  EXPECT_NEAR(closed.summary.controller->efficiency, 0.7, 0.1);
  EXPECT_FALSE(closed.summary.controller->saturated) << closed.summary.controller->message;
  EXPECT_FALSE(open.summary.controller);
}

// The spin-rate loop's commanded circle is recorded too: the session read back has the command
// columns and every row the command the live row carried (the loop changes C from the first
// update on, so the file holds more than the plan's circle).
TEST(SpinRateLoop, TheRecordingKeepsTheCommandedCircle) {
  const std::filesystem::path parent = freshTestDir("spin-rate-record");
  const FeedbackRun live =
      runWithFeedback(fastHand(0.7), spinPlan(10.0, 0.5), 8.0, closedLoop(), parent);
  ASSERT_EQ(live.state, RunState::kFinished) << live.error;
  const RecordedSession recorded = readSession(live.session);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  EXPECT_TRUE(recorded.samples.hasCommand);
  const std::vector<SessionRow>& rows = recorded.samples.rows;
  ASSERT_EQ(rows.size(), live.rows.size());
  double firstRadiusMm = 0.0;
  double lastRadiusMm = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_TRUE(rows[i].commandMm.has_value());
    expectSameRow(rows[i], live.rows[i]);
    if (i == 0) firstRadiusMm = rows[i].commandMm->norm();
    lastRadiusMm = rows[i].commandMm->norm();
  }
  EXPECT_GT(lastRadiusMm, firstRadiusMm + 0.1);  // eta 0.7: the loop widened the circle
  std::filesystem::remove_all(parent);
}

TEST(SpinRateLoop, ReachesThreeDegPerSecondWithSpinEfficiency07) {
  const FeedbackRun closed = runWithFeedback(fastHand(0.7), spinPlan(3.0, 0.5), 40.0, closedLoop());
  ASSERT_EQ(closed.state, RunState::kFinished) << closed.error;
  print("closed loop, eta 0.7, 3 deg/s", closed, 3.0);
  const long settled = settledFrom(closed.cycles, 3.0, 0.1);
  EXPECT_GE(settled, 0);
  EXPECT_LE(settled, 19);
  EXPECT_NEAR(closed.summary.spinRateFinalDegPerS, 3.0, 0.3);
}

// 1 deg/s of gyro noise: the efficiency estimate stays put and the spin on target.
TEST(SpinRateLoop, StaysOnTargetWithOneDegPerSecondOfGyroNoise) {
  const FeedbackRun closed =
      runWithFeedback(fastHand(0.7, 1.0), spinPlan(10.0, 0.5), 40.0, closedLoop());
  ASSERT_EQ(closed.state, RunState::kFinished) << closed.error;
  print("closed loop, eta 0.7, 1 deg/s noise", closed, 10.0);
  const long settled = settledFrom(closed.cycles, 10.0, 0.1);
  EXPECT_GE(settled, 0);
  EXPECT_LE(settled, 19);
  ASSERT_GE(closed.statuses.size(), 10u);
  // After settling, C moves little from cycle to cycle.
  for (std::size_t i = 10; i < closed.statuses.size(); ++i) {
    EXPECT_NEAR(closed.statuses[i].CMm, closed.statuses[i - 1].CMm, 0.5) << "cycle " << i;
  }
}

// The changes come at cycle boundaries with a continuous input: no command jumps by more than the
// circle moves in one IMU period, and the travel holds.
TEST(SpinRateLoop, TheInputNeverStepsWhenTheCircleChanges) {
  const FeedbackRun closed = runWithFeedback(fastHand(0.7), spinPlan(10.0, 0.5), 16.0, closedLoop());
  ASSERT_EQ(closed.state, RunState::kFinished) << closed.error;
  ASSERT_GE(closed.statuses.size(), 3u);
  // The circle did change: from the open-loop plan's 10.1 mm towards the 12.1 mm that a spin
  // efficiency of 0.7 needs (C grows as 1 / sqrt(efficiency)); it may settle from either side.
  EXPECT_GT(closed.statuses.front().CMm, 11.0);
  EXPECT_GT(closed.statuses.back().CMm, 11.0);
  // Peak finger speed under 100 mm/s over a 20 ms IMU period: at most 2 mm between rows.
  EXPECT_LT(closed.maxCommandStepMm, 2.0);
  EXPECT_LE(closed.maxCommandMm, 20.0 + 1e-9);
}

// A target the travel cannot reach at any f up to f max: the loop raises f, then holds the best
// feasible circle within the travel and says so.
TEST(SpinRateLoop, SaturatesWithinTheTravelAndSaysSo) {
  FeedbackOptions o = closedLoop();
  o.fMaxHz = 0.8;
  const FeedbackRun run = runWithFeedback(fastHand(0.3), spinPlan(10.0, 0.5), 20.0, o);
  ASSERT_EQ(run.state, RunState::kFinished) << run.error;
  ASSERT_TRUE(run.summary.controller);
  EXPECT_TRUE(run.summary.controller->saturated);
  EXPECT_NE(run.summary.controller->message.find("saturated"), std::string::npos)
      << run.summary.controller->message;
  EXPECT_LE(run.summary.controller->fHz, 0.8 + 1e-9);
  EXPECT_LE(run.maxCommandMm, 20.0 + 1e-9);
}

// The e-stop wins over the loop: the run fails with the cause and the torque stays off.
TEST(SpinRateLoop, EmergencyStopEndsAClosedLoopRun) {
  SimulatedHand hand(fastHand(0.7));
  ASSERT_EQ(hand.connect().message, "");
  RunOptions r;
  r.plan = spinPlan(10.0, 0.5);
  r.durationS = 20.0;
  r.feedback = closedLoop();
  RunController controller(hand, r);
  ASSERT_EQ(controller.start(), "");
  while (!controller.done() && (!controller.cycles() || controller.cycles()->completed() < 3)) {
    controller.poll();
  }
  hand.emergencyStop();
  while (!controller.done()) controller.poll();
  EXPECT_EQ(controller.state(), RunState::kFailed);
  EXPECT_NE(controller.error().find("emergency stop"), std::string::npos) << controller.error();
  EXPECT_FALSE(hand.status().torqueOn);
}

// The "paper" bench (a calibrated model, not data): the open loop falls well short of 10 deg/s;
// the closed loop trades P against f and reaches it within 10 %.
TEST(SpinRateLoop, ReachesTenDegPerSecondOnThePaperBench) {
  const FeedbackRun open = runWithFeedback(paperHand(), spinPlan(10.0, 0.5), 40.0, {});
  const FeedbackRun closed = runWithFeedback(paperHand(), spinPlan(10.0, 0.5), 40.0, closedLoop());
  ASSERT_EQ(open.state, RunState::kFinished) << open.error;
  ASSERT_EQ(closed.state, RunState::kFinished) << closed.error;
  print("open loop, paper bench, 10 deg/s", open, 10.0);
  print("closed loop, paper bench, 10 deg/s", closed, 10.0);
  ASSERT_TRUE(closed.summary.controller);
  std::printf("[figure] paper bench: C = %.2f mm, f = %.2f Hz, efficiency %.3f, %s\n",
              closed.summary.controller->CMm, closed.summary.controller->fHz,
              closed.summary.controller->efficiency, closed.summary.controller->message.c_str());
  EXPECT_LT(open.summary.spinRateFinalDegPerS, 9.0);
  EXPECT_NEAR(closed.summary.spinRateFinalDegPerS, 10.0, 1.0);
  const long settled = settledFrom(closed.cycles, 10.0, 0.1);
  EXPECT_GE(settled, 0);
  EXPECT_LE(settled, 19);
  EXPECT_LE(closed.maxCommandMm, 20.0 + 1e-9);
}

}  // namespace
}  // namespace ballcloth::device

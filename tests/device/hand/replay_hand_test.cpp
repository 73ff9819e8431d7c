#include "device/hand/replay_hand.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "device/hand/hand_factory.h"
#include "device/hand/safety_limits.h"
#include "tests/support/manual_clock.h"

namespace ballcloth::device {
namespace {

// A recording of n samples at 50 Hz (t = 0, 0.02, ...), no files needed.
RecordedSession recording(int n) {
  RecordedSession s;
  s.ok = true;
  s.dir = "/sessions/test";
  s.samples.ok = true;
  for (int i = 0; i < n; ++i) {
    SessionRow row;
    row.sample.tS = 0.02 * i;
    row.sample.zMm = {0.1 * i, 0.0};
    row.sample.hasImu = true;
    row.XcrMm = {1.0 * i, -2.0};
    row.XceMm = {0.5 * i, 3.0};
    s.samples.rows.push_back(row);
  }
  return s;
}

std::vector<Sample> take(ReplayHand& hand) {
  std::vector<Sample> out;
  hand.takeSamples(out);
  return out;
}

TEST(ReplayHand, PlaysAtRecordedPaceAndSpeed) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand hand(recording(101), clock);  // 0 .. 2 s
  ASSERT_EQ(hand.connect().message, "");
  EXPECT_FALSE(hand.playing());
  EXPECT_EQ(take(hand).size(), 1u) << "paused at the first sample, which is due at once";
  hand.play();
  clock->advance(0.5);
  auto s = take(hand);
  ASSERT_EQ(s.size(), 25u);  // t = 0.02 .. 0.5
  EXPECT_DOUBLE_EQ(s.back().tS, 0.5);
  hand.setSpeed(2.0);
  clock->advance(0.25);
  s = take(hand);
  EXPECT_EQ(s.size(), 25u);  // 0.5 s of recording in 0.25 s
  EXPECT_NEAR(hand.positionS(), 1.0, 1e-12);
  hand.setSpeed(0.1);
  clock->advance(1.0);
  s = take(hand);
  EXPECT_EQ(s.size(), 5u);  // 0.1 s of recording
  clock->advance(100.0);
  take(hand);
  EXPECT_FALSE(hand.playing()) << "stops at the end";
  EXPECT_DOUBLE_EQ(hand.positionS(), 2.0);
  EXPECT_DOUBLE_EQ(hand.durationS(), 2.0);
}

TEST(ReplayHand, SamplesComeOutInOrderOnce) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand hand(recording(200), clock);
  hand.connect().message;
  hand.play();
  std::vector<Sample> all;
  for (int i = 0; i < 120; ++i) {  // 4.44 s of wall time for 3.98 s of recording
    clock->advance(0.037);
    hand.takeSamples(all);
  }
  ASSERT_EQ(all.size(), 200u);
  for (std::size_t i = 1; i < all.size(); ++i) ASSERT_GT(all[i].tS, all[i - 1].tS);
}

TEST(ReplayHand, PauseAndStep) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand hand(recording(50), clock);
  hand.connect().message;
  take(hand);  // the sample at 0
  hand.play();
  clock->advance(0.1);
  EXPECT_EQ(take(hand).size(), 5u);
  hand.pause();
  clock->advance(10.0);
  EXPECT_TRUE(take(hand).empty());
  hand.step();
  auto s = take(hand);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].tS, 0.12);
  hand.step();
  hand.step();
  s = take(hand);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[1].tS, 0.16);
  EXPECT_FALSE(hand.playing());
  EXPECT_DOUBLE_EQ(hand.positionS(), 0.16);
}

TEST(ReplayHand, SeekStartsANewRunOfSamples) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand hand(recording(100), clock);
  hand.connect().message;
  const long g0 = hand.generation();
  hand.seek(1.0);
  EXPECT_EQ(hand.generation(), g0 + 1);
  auto s = take(hand);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].tS, 1.0);
  hand.seek(0.031);  // between samples: the next one is at 0.04
  EXPECT_TRUE(take(hand).empty());
  hand.play();
  clock->advance(0.01);
  s = take(hand);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].tS, 0.04);
  hand.seek(-5.0);
  EXPECT_DOUBLE_EQ(hand.positionS(), 0.0);
  hand.seek(99.0);
  EXPECT_DOUBLE_EQ(hand.positionS(), 1.98);
  EXPECT_EQ(hand.rowIndexAt(1.005), 50u);
  EXPECT_EQ(hand.rowIndexAt(-1.0), 0u);
}

TEST(ReplayHand, SpeedIsClampedAndEmergencyStopPauses) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand hand(recording(10), clock);
  hand.connect().message;
  hand.setSpeed(50.0);
  EXPECT_DOUBLE_EQ(hand.speed(), ReplayHand::kMaxSpeed);
  hand.setSpeed(0.0);
  EXPECT_DOUBLE_EQ(hand.speed(), ReplayHand::kMinSpeed);
  hand.play();
  hand.emergencyStop();
  EXPECT_FALSE(hand.playing());
  EXPECT_TRUE(hand.status().emergencyStopped);
  EXPECT_FALSE(hand.status().torqueOn);
  hand.play();
  EXPECT_FALSE(hand.playing()) << "latched until cleared";
  hand.setTorque(true);
  EXPECT_FALSE(hand.status().torqueOn);
  EXPECT_EQ(hand.status().message, kTorqueRefusedMessage) << "the words every hand uses";
  hand.clearEmergencyStop();
  EXPECT_NE(hand.status().message, kTorqueRefusedMessage);
  hand.play();
  EXPECT_TRUE(hand.playing());
}

// The GUI reaches the timeline through Hand::playback(), never by a cast; live hands have none.
TEST(ReplayHand, IsThePlaybackOfItsHandAndLiveHandsHaveNone) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand replay(recording(5), clock);
  Hand& hand = replay;
  EXPECT_EQ(hand.playback(), static_cast<Playback*>(&replay));
  HandOptions simulated;
  simulated.kind = HandKind::kSimulated;
  HandCreation live = createHand(simulated);
  ASSERT_NE(live.hand, nullptr) << live.failure.message;
  EXPECT_EQ(live.hand->playback(), nullptr);
}

// takeRows() hands out the recorded rows (reference and estimate included) on the same head as
// takeSamples(): each row once, in order, whichever of the two takes it.
TEST(ReplayHand, TakeRowsGivesTheRecordedRowsOnTheSameHead) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand hand(recording(50), clock);
  hand.connect().message;
  Playback& playback = *hand.playback();
  std::vector<SessionRow> rows;
  EXPECT_EQ(playback.takeRows(rows), 1u);  // the first sample, due at once
  playback.play();
  clock->advance(0.1);
  EXPECT_EQ(playback.takeRows(rows), 5u);
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(rows[i].sample.tS, 0.02 * static_cast<double>(i));
    EXPECT_EQ(rows[i].XcrMm, Eigen::Vector2d(1.0 * static_cast<double>(i), -2.0));
    EXPECT_EQ(rows[i].XceMm, Eigen::Vector2d(0.5 * static_cast<double>(i), 3.0));
  }
  clock->advance(0.04);
  const std::vector<Sample> samples = take(hand);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_DOUBLE_EQ(samples[0].tS, 0.12);
  EXPECT_TRUE(take(hand).empty());
}

// One sample back from the one shown: pauses, starts a new run and emits the sample before it; at
// the first sample it stays there.
TEST(ReplayHand, StepBackShowsTheSampleBeforeTheShownOne) {
  const auto clock = std::make_shared<ManualClock>(100.0);
  ReplayHand hand(recording(50), clock);
  hand.connect().message;
  hand.play();
  clock->advance(0.2);
  take(hand);  // up to t = 0.2
  const long g0 = hand.generation();
  hand.stepBack(0.2);
  EXPECT_FALSE(hand.playing());
  EXPECT_EQ(hand.generation(), g0 + 1);
  clock->advance(5.0);
  auto s = take(hand);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].tS, 0.18);
  hand.stepBack(0.185);  // between samples: the one shown is at 0.18, the one before at 0.16
  s = take(hand);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].tS, 0.16);
  hand.stepBack(0.0);
  s = take(hand);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].tS, 0.0);
}

TEST(ReplayHand, RefusesASessionThatDidNotLoad) {
  RecordedSession bad;
  bad.error = "samples.csv is damaged at line 7";
  EXPECT_THROW(ReplayHand{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device

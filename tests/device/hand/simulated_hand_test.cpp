#include "device/hand/simulated_hand.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace ballcloth::device {
namespace {

// Drains the hand until a sample at or after simulated time tS has arrived (bounded wait).
std::vector<Sample> collectUntil(Hand& hand, double tS) {
  std::vector<Sample> all;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((all.empty() || all.back().tS < tS) && std::chrono::steady_clock::now() < deadline) {
    if (hand.takeSamples(all) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return all;
}

SimulatedHandOptions fast(double imuRateHz = 50.0) {
  SimulatedHandOptions o;
  o.timeScale = 0.0;
  o.imuRateHz = imuRateHz;
  o.maxQueuedSamples = 256;
  return o;
}

TEST(SimulatedHand, EmitsOneSamplePerImuPeriodInSimulatedTime) {
  SimulatedHandOptions o = fast(200.0);
  o.fastModeLeadSamples = 256;  // lets the hand run ahead: still nothing is dropped
  SimulatedHand hand(o);
  ASSERT_EQ(hand.connect(), "");
  const auto samples = collectUntil(hand, 2.0);
  ASSERT_GE(samples.size(), 400u);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_NEAR(samples[i].tS, 0.005 * static_cast<double>(i + 1), 1e-9) << i;
    ASSERT_TRUE(samples[i].hasImu);
    ASSERT_TRUE(samples[i].hasModelXc);
  }
  const HandStatus s = hand.status();
  EXPECT_EQ(s.droppedFrames, 0) << "fast mode waits for the consumer instead of dropping";
  EXPECT_NEAR(s.sampleRateHz, 200.0, 1.0);
  EXPECT_TRUE(s.torqueOn);
}

TEST(SimulatedHand, FollowsTargetsWithinTheSafetyLimits) {
  SimulatedHand hand(fast());
  ASSERT_EQ(hand.connect(), "");
  hand.setTargets(Eigen::Vector2d(35.0, -8.0));  // z1 beyond the 20 mm travel
  const auto samples = collectUntil(hand, 1.5);
  double fastest = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double dz = (samples[i].zCmdMm - samples[i - 1].zCmdMm).cwiseAbs().maxCoeff();
    fastest = std::max(fastest, dz / (samples[i].tS - samples[i - 1].tS));
  }
  EXPECT_LE(fastest, 100.0 + 1e-6) << "commands respect the 100 mm/s speed limit";
  EXPECT_GT(fastest, 90.0);
  EXPECT_NEAR(samples.back().zCmdMm.x(), 20.0, 1e-9);
  EXPECT_NEAR(samples.back().zMm.x(), 20.0, 1e-6);
  EXPECT_NEAR(samples.back().zMm.y(), -8.0, 1e-6);
  // The ball moved away from finger 1 (docs/model.md section 3.7: towards +x, +y for z1 up).
  EXPECT_GT(samples.back().XcModelMm.y(), 0.5);
}

TEST(SimulatedHand, EmergencyStopHoldsTheFingersUntilClearedAndReenabled) {
  SimulatedHandOptions o = fast();
  o.safety.maxSpeedMmPerS = 20.0;  // 0.75 s to get to 15 mm: the stop comes well before
  SimulatedHand hand(o);
  ASSERT_EQ(hand.connect(), "");
  hand.setTargets(Eigen::Vector2d(15.0, 15.0));
  collectUntil(hand, 0.06);
  hand.emergencyStop();
  const double stoppedAt = hand.timeS();
  auto samples = collectUntil(hand, stoppedAt + 0.5);
  EXPECT_FALSE(hand.status().torqueOn);
  EXPECT_TRUE(hand.status().emergencyStopped);
  const Eigen::Vector2d held = samples.back().zMm;
  EXPECT_LT(held.x(), 14.0);
  samples = collectUntil(hand, hand.timeS() + 0.5);
  EXPECT_EQ(samples.back().zMm, held) << "torque off: the fingertips do not move";
  hand.setTorque(true);
  EXPECT_FALSE(hand.status().torqueOn) << "refused while the stop is latched";
  EXPECT_EQ(hand.status().message, kTorqueRefusedMessage);
  hand.clearEmergencyStop();
  hand.setTorque(true);
  samples = collectUntil(hand, hand.timeS() + 2.0);
  EXPECT_TRUE(hand.status().torqueOn);
  EXPECT_NEAR(samples.back().zMm.x(), 15.0, 1e-6);
}

TEST(SimulatedHand, LostImuTurnsTorqueOffWithin200ms) {
  SimulatedHand hand(fast(100.0));
  ASSERT_EQ(hand.connect(), "");
  collectUntil(hand, 0.5);
  hand.setImuSilent(true);
  const double silentFrom = hand.timeS();
  // Real time from here, so the test's polling adds wall-clock slack only.
  hand.setTimeScale(1.0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (hand.status().torqueOn && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const HandStatus s = hand.status();
  EXPECT_FALSE(s.torqueOn);
  EXPECT_EQ(s.imuLink, LinkState::kLost);
  EXPECT_NE(s.message.find("IMU"), std::string::npos) << s.message;
  // The trip happened within 200 ms of simulated time (plus polling slack on a loaded machine).
  const double detectedAfterS = hand.timeS() - silentFrom;
  EXPECT_GE(detectedAfterS, 0.2);
  EXPECT_LE(detectedAfterS, 0.3);
}

TEST(SimulatedHand, ThrowingTargetFunctionTripsTheCommandWatchdog) {
  SimulatedHand hand(fast());
  ASSERT_EQ(hand.connect(), "");
  hand.setTargetFunction([](double t) -> Eigen::Vector2d {
    if (t > 0.5) throw std::runtime_error("plan ran out");
    return {5.0, 0.0};
  });
  collectUntil(hand, 1.0);
  const HandStatus s = hand.status();
  EXPECT_FALSE(s.torqueOn);
  EXPECT_NE(s.message.find("no fingertip command"), std::string::npos) << s.message;
}

TEST(SimulatedHand, RealTimeScaleKeepsPace) {
  SimulatedHandOptions o;
  o.timeScale = 4.0;
  SimulatedHand hand(o);
  ASSERT_EQ(hand.connect(), "");
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  const double t = hand.timeS();
  hand.disconnect();
  // 0.25 s of wall time at 4x is 1 s of simulated time; generous bounds for a loaded machine.
  EXPECT_GT(t, 0.7);
  EXPECT_LT(t, 1.3);
  std::vector<Sample> samples;
  hand.takeSamples(samples);
  EXPECT_NEAR(static_cast<double>(samples.size()), t * 50.0, 1.5);
}

TEST(SimulatedHand, BadOptionsAreRefused) {
  SimulatedHandOptions o;
  o.imuRateHz = 0.0;
  EXPECT_NE(validate(o)->find("IMU rate"), std::string::npos);
  o = {};
  o.timeScale = -1.0;
  EXPECT_THROW(SimulatedHand{o}, std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device

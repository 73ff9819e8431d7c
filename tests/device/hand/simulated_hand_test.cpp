#include "device/hand/simulated_hand.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

#include "model/equilibrium_solver.h"
#include "tests/support/manual_hand_clock.h"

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

// The same, with each sample's plant truth beside it.
struct WithTruth {
  std::vector<Sample> samples;
  std::vector<std::optional<PlantTruth>> truth;
};
WithTruth collectWithTruthUntil(Hand& hand, double tS) {
  WithTruth all;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((all.samples.empty() || all.samples.back().tS < tS) &&
         std::chrono::steady_clock::now() < deadline) {
    if (hand.takeSamplesWithTruth(all.samples, all.truth) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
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
  ASSERT_EQ(hand.connect().message, "");
  const auto [samples, truth] = collectWithTruthUntil(hand, 2.0);
  ASSERT_GE(samples.size(), 400u);
  ASSERT_EQ(truth.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_NEAR(samples[i].tS, 0.005 * static_cast<double>(i + 1), 1e-9) << i;
    ASSERT_TRUE(samples[i].hasImu);
    ASSERT_TRUE(truth[i].has_value()) << "every sample of a simulated plant has its truth";
  }
  const HandStatus s = hand.status();
  EXPECT_EQ(s.droppedFrames, 0) << "fast mode waits for the consumer instead of dropping";
  EXPECT_NEAR(s.sampleRateHz, 200.0, 1.0);
  EXPECT_TRUE(s.torqueOn);
}

TEST(SimulatedHand, FollowsTargetsWithinTheSafetyLimits) {
  SimulatedHand hand(fast());
  ASSERT_EQ(hand.connect().message, "");
  hand.setTargets(Eigen::Vector2d(35.0, -8.0));  // z1 beyond the 20 mm travel
  const auto [samples, truth] = collectWithTruthUntil(hand, 1.5);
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
  ASSERT_TRUE(truth.back().has_value());
  EXPECT_GT(truth.back()->XcMm.y(), 0.5);
}

TEST(SimulatedHand, EmergencyStopHoldsTheFingersUntilClearedAndReenabled) {
  SimulatedHandOptions o = fast();
  o.safety.maxSpeedMmPerS = 20.0;  // 0.75 s to get to 15 mm: the stop comes well before
  SimulatedHand hand(o);
  ASSERT_EQ(hand.connect().message, "");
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

// Paced by a clock the test moves, so the hand sees exactly the time the test gives it.
class ManualClockHand {
 public:
  explicit ManualClockHand(SimulatedHandOptions o)
      : clock_(std::make_shared<ManualHandClock>()), hand_(o, clock_) {}
  SimulatedHand& hand() { return hand_; }
  // Moves the clock on by wallS, then waits (on the hand, not on the clock) until the hand has
  // simulated up to simS, where that should take it (within half a 1 ms control step).
  void advance(double wallS, double simS) {
    clock_->advance(wallS);
    waitUntil([&] { return hand_.timeS() >= simS - 0.5e-3 - 1e-9; });
  }
  template <typename Pred>
  static void waitUntil(Pred pred) {
    // Only a bound for a broken hand: the checks below never depend on how long this takes.
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!pred() && std::chrono::steady_clock::now() < giveUp) std::this_thread::yield();
  }

 private:
  std::shared_ptr<ManualHandClock> clock_;
  SimulatedHand hand_;
};

SimulatedHandOptions paced(double imuRateHz, double timeScale) {
  SimulatedHandOptions o;
  o.imuRateHz = imuRateHz;
  o.timeScale = timeScale;
  return o;
}

TEST(SimulatedHand, LostImuTurnsTorqueOffWithin200ms) {
  ManualClockHand m(paced(100.0, 1.0));
  SimulatedHand& hand = m.hand();
  ASSERT_EQ(hand.connect().message, "");
  m.advance(0.5, 0.5);
  ASSERT_TRUE(hand.status().torqueOn);
  hand.setImuSilent(true);
  const double silentFrom = hand.timeS();
  m.advance(0.19, 0.69);
  EXPECT_TRUE(hand.status().torqueOn) << "190 ms of silence is within the watchdog's 200 ms";
  m.advance(0.02, 0.71);
  const HandStatus s = hand.status();
  EXPECT_NEAR(hand.timeS() - silentFrom, 0.21, 1e-9);
  EXPECT_FALSE(s.torqueOn) << "past 200 ms of silence the torque is off";
  EXPECT_EQ(s.imuLink, LinkState::kLost);
  EXPECT_NE(s.message.find("IMU"), std::string::npos) << s.message;
  // The cause names the watchdog and the silence it measured: the last sample came at silentFrom,
  // the trip at the first control tick (1 ms) past 200 ms after it.
  EXPECT_TRUE(s.torqueOffCause == "safety watchdog: no IMU sample for 200 ms (limit 200 ms)" ||
              s.torqueOffCause == "safety watchdog: no IMU sample for 201 ms (limit 200 ms)")
      << s.torqueOffCause;
}

TEST(SimulatedHand, ThrowingTargetFunctionTripsTheCommandWatchdog) {
  SimulatedHand hand(fast());
  ASSERT_EQ(hand.connect().message, "");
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
  ManualClockHand m(paced(50.0, 4.0));
  SimulatedHand& hand = m.hand();
  ASSERT_EQ(hand.connect().message, "");
  m.advance(0.25, 1.0);
  // 0.25 s of clock time at 4x is 1 s of simulated time: 50 samples, and not one more, since the
  // clock stands still.
  EXPECT_NEAR(hand.timeS(), 1.0, 1e-9);
  std::vector<Sample> samples;
  hand.takeSamples(samples);
  ASSERT_EQ(samples.size(), 50u);
  EXPECT_NEAR(samples.back().tS, 1.0, 1e-9);
  hand.setTimeScale(1.0);
  m.advance(0.5, 1.5);
  EXPECT_NEAR(hand.timeS(), 1.5, 1e-9) << "a new scale runs from where the old one stopped";
  hand.takeSamples(samples);
  EXPECT_EQ(samples.size(), 75u);
  EXPECT_DOUBLE_EQ(hand.status().sampleRateHz, 50.0);
  hand.disconnect();
}

TEST(SimulatedHand, ConsumerThatStopsDrainingLosesTheOldestSamplesCounted) {
  SimulatedHandOptions o = paced(100.0, 1.0);
  o.maxQueuedSamples = 30;
  ManualClockHand m(o);
  SimulatedHand& hand = m.hand();
  ASSERT_EQ(hand.connect().message, "");
  m.advance(0.5, 0.5);  // 50 samples into a queue of 30
  std::vector<Sample> samples;
  hand.takeSamples(samples);
  ASSERT_EQ(samples.size(), 30u);
  EXPECT_NEAR(samples.front().tS, 0.21, 1e-9) << "the newest 30 survive";
  EXPECT_NEAR(samples.back().tS, 0.5, 1e-9);
  EXPECT_EQ(hand.status().droppedFrames, 20);
}

TEST(SimulatedHand, BadOptionsAreRefused) {
  SimulatedHandOptions o;
  o.imuRateHz = 0.0;
  EXPECT_NE(validate(o)->find("IMU rate"), std::string::npos);
  o = {};
  o.timeScale = -1.0;
  EXPECT_THROW(SimulatedHand{o}, std::invalid_argument);
}

// The bench model reaches the ball: its own geometry sets the equilibrium, and the ball lies on the
// fingertips, behind the servos' reported horns by the backlash.
TEST(SimulatedHand, TheBallLiesOnTheBenchsGeometryBehindTheBacklash) {
  SimulatedHandOptions o = fast();
  BenchModel bench;
  bench.a = 78.0;
  bench.backlashMm = 1.0;
  bench.preset = "ideal+overrides";
  applyBenchModel(bench, o);
  EXPECT_EQ(benchModelOf(o), bench);
  SimulatedHand hand(o);
  EXPECT_NE(hand.describe().find("bench model ideal+overrides"), std::string::npos)
      << hand.describe();
  ASSERT_EQ(hand.connect().message, "");
  hand.setTargets(Eigen::Vector2d(5.0, 0.0));
  const auto [samples, truth] = collectWithTruthUntil(hand, 1.0);
  ASSERT_FALSE(samples.empty());
  ASSERT_TRUE(truth.back().has_value());
  EXPECT_NEAR(samples.back().zMm.x(), 5.0, 1e-9);  // the horn reaches the command
  model::EquilibriumSolver benchBall(benchParams(o.params, bench));
  model::EquilibriumSolver plannerBall(o.params);
  const Eigen::Vector2d want = benchBall.solve(Eigen::Vector2d(4.5, 0.0)).Xc;
  EXPECT_NEAR((truth.back()->XcMm - want).norm(), 0.0, 1e-5);
  EXPECT_GT((plannerBall.solve(Eigen::Vector2d(4.5, 0.0)).Xc - want).norm(), 1e-3);
}

TEST(SimulatedHand, ABadBenchModelIsRefusedByName) {
  SimulatedHandOptions o = fast();
  o.bench.servoLagS = -1.0;
  EXPECT_NE(validate(o).value_or("").find("servo lag"), std::string::npos);
  o = fast();
  o.bench.R = -3.0;
  EXPECT_NE(validate(o).value_or("").find("R must be"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::device

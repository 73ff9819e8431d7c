#include "device/hand/serial_hand.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "device/dynamixel/control_table.h"
#include "device/dynamixel/packet.h"
#include "tests/support/emulated_imu.h"
#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fault_injecting_transport.h"
#include "tests/support/forwarding_transport.h"
#include "tests/support/wait_for.h"

// The serial hand on in-memory links: ballcloth-sim's servo bus and IMU emulators, each behind a
// fault injector, in place of the pseudo-terminals of the integration tests. The hand runs its own
// servo and IMU threads on the steady clock and has no clock to inject, so every wait here is for
// an event with a bound ten times its nominal time (e.g. 2 s for the 0.2 s watchdog); where a test
// must show that something does NOT happen it waits for the servo loop to make progress (a count
// of bus exchanges), never for a stretch of wall-clock time.
namespace ballcloth::device {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr char kServoPort[] = "/dev/ttyUSB0";
constexpr char kImuPort[] = "/dev/rfcomm0";
// The link names as the hand's messages write them. Whole literals rather than a std::string
// concatenated in the test: GCC 12 at -O2 warns (-Warray-bounds, a false positive) on the latter.
constexpr char kServoBusOn[] = "servo bus on /dev/ttyUSB0";
constexpr char kImuOn[] = "IMU on /dev/rfcomm0";
constexpr int kImuBaud = 115200;

double steadyS() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

using ballcloth::testing::waitFor;

class SerialHandTest : public ::testing::Test {
 protected:
  SerialHandTest() {
    bus_.attach(static_cast<FakeTransport&>(servoLine_.inner()));
    options_.ports.servoPort = kServoPort;
    options_.ports.imuPort = kImuPort;
    options_.ports.imuBaud = kImuBaud;
    options_.transportFactory = [this](const std::string& path) -> std::unique_ptr<Transport> {
      return std::make_unique<ForwardingTransport>(path == kServoPort ? servoLine_ : imuLine_);
    };
  }
  ~SerialHandTest() override {
    if (hand_) hand_->disconnect();
  }

  // Builds the hand from options_ and connects it; returns connect()'s error.
  std::string connect() {
    hand_ = std::make_unique<SerialHand>(options_);
    return hand_->connect();
  }

  bool servosTorqueOn() {
    return bus_.with([](DynamixelBusSim& b) { return b.servo(1)->torqueOn() && b.servo(2)->torqueOn(); });
  }
  bool servosTorqueOff() {
    return bus_.with(
        [](DynamixelBusSim& b) { return !b.servo(1)->torqueOn() && !b.servo(2)->torqueOn(); });
  }
  std::uint64_t exchanges() {
    return bus_.with([](DynamixelBusSim& b) { return b.stats().instructions; });
  }
  // Waits until the servo loop has talked to the servos count more times.
  bool waitForExchanges(std::uint64_t count) {
    const std::uint64_t target = exchanges() + count;
    return waitFor([&] { return exchanges() >= target; }, 2000ms);
  }
  std::array<std::int32_t, 2> goals() {
    return bus_.with([](DynamixelBusSim& b) {
      return std::array<std::int32_t, 2>{b.servo(1)->goalPositionTicks(),
                                         b.servo(2)->goalPositionTicks()};
    });
  }
  std::int32_t ticks(int finger, double zMm) const {
    return options_.calibration.fingers[finger].toTicks(zMm);
  }
  // The hand's samples once there are at least count (2 s ceiling; fewer when they do not come).
  std::vector<Sample> samplesAtLeast(std::size_t count) {
    std::vector<Sample> samples;
    waitFor(
        [&] {
          hand_->takeSamples(samples);
          return samples.size() >= count;
        },
        2000ms);
    return samples;
  }
  bool connectedAndHolding() {
    return waitFor(
        [&] {
          const HandStatus s = hand_->status();
          return s.imuLink == LinkState::kUp && s.torqueOn && servosTorqueOn();
        },
        2000ms);
  }

  EmulatedServoBus bus_{{1, 2}, steadyS};
  FaultInjectingTransport servoLine_{std::make_unique<FakeTransport>(kServoPort)};
  FaultInjectingTransport imuLine_{std::make_unique<EmulatedImu>(
      kImuPort, WitmotionImuSim(model::Params{}, ImuModel{}, 50.0), kImuBaud,
      [this] { return bus_.presentTicks(); })};
  SerialHandOptions options_;
  std::unique_ptr<SerialHand> hand_;
};

TEST_F(SerialHandTest, ConnectProgramsTheTravelAndTurnsTorqueOn) {
  ASSERT_EQ(connect(), "");
  EXPECT_EQ(hand_->status().servoLink, LinkState::kUp);
  EXPECT_TRUE(servosTorqueOn());
  for (std::uint8_t id : {1, 2}) {
    const auto limits = bus_.with([id](DynamixelBusSim& b) {
      return std::array<std::uint32_t, 2>{
          dxl::readLe(b.servo(id)->read(dxl::reg::kMinPositionLimit.address, 4).params),
          dxl::readLe(b.servo(id)->read(dxl::reg::kMaxPositionLimit.address, 4).params)};
    });
    EXPECT_EQ(limits[0], static_cast<std::uint32_t>(ticks(id - 1, -20.0))) << "servo " << int(id);
    EXPECT_EQ(limits[1], static_cast<std::uint32_t>(ticks(id - 1, 20.0))) << "servo " << int(id);
  }
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  const std::vector<Sample> samples = samplesAtLeast(3);
  ASSERT_GE(samples.size(), 3u);
  EXPECT_TRUE(samples.back().hasImu);
  EXPECT_NEAR(samples.back().accG.norm(), 1.0, 0.01) << "at rest the IMU reads 1 g";
}

// The profile's gyro bias and mounting tilt are taken off every sample and the raw readings kept:
// the emulated IMU at rest reads no rate and 1 g up, so the corrected sample must read the closed
// form mount * (0 - bias) and mount * (0, 0, 1).
TEST_F(SerialHandTest, CorrectsEverySampleAndKeepsTheRawReadings) {
  options_.imuCorrection.gyroBiasDps = {0.5, -0.3, 0.2};
  options_.imuCorrection.mountRollDeg = 3.0;
  options_.imuCorrection.mountPitchDeg = -2.0;
  ASSERT_EQ(connect(), "");
  const std::vector<Sample> samples = samplesAtLeast(3);
  ASSERT_GE(samples.size(), 3u);
  const Eigen::Quaterniond mount = options_.imuCorrection.mounting();
  const Sample& s = samples.back();
  ASSERT_TRUE(s.hasRawImu);
  EXPECT_NEAR(s.gyroRawDps.norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.accRawG - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1.0 / 2048);
  EXPECT_NEAR((s.gyroDps + mount * options_.imuCorrection.gyroBiasDps).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.accG - mount * Eigen::Vector3d::UnitZ()).norm(), 0.0, 1.0 / 2048);
}

TEST_F(SerialHandTest, ConnectFailsAndSaysSoWhenTheServosDoNotAnswer) {
  servoLine_.setSilent(true);
  const std::string error = connect();
  EXPECT_NE(error.find(kServoBusOn), std::string::npos) << error;
  EXPECT_NE(error.find("do not answer"), std::string::npos) << error;
  EXPECT_EQ(hand_->status().servoLink, LinkState::kDisconnected);
}

TEST_F(SerialHandTest, TorqueOffAndOnReachTheServos) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  hand_->setTorque(false);
  EXPECT_TRUE(waitFor([&] { return servosTorqueOff(); }, 2000ms));
  EXPECT_FALSE(hand_->status().torqueOn);
  hand_->setTorque(true);
  EXPECT_TRUE(waitFor([&] { return servosTorqueOn() && hand_->status().torqueOn; }, 2000ms));
}

TEST_F(SerialHandTest, EmergencyStopLatchesUntilCleared) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  hand_->emergencyStop();
  EXPECT_TRUE(waitFor([&] { return servosTorqueOff(); }, 2000ms));
  EXPECT_TRUE(hand_->status().emergencyStopped);
  hand_->setTorque(true);
  EXPECT_EQ(hand_->status().message, kTorqueRefusedMessage);
  ASSERT_TRUE(waitForExchanges(10));
  EXPECT_TRUE(servosTorqueOff()) << "the latch holds while the loop runs";
  hand_->clearEmergencyStop();
  hand_->setTorque(true);
  EXPECT_TRUE(waitFor([&] { return servosTorqueOn(); }, 2000ms));
  EXPECT_FALSE(hand_->status().emergencyStopped);
}

TEST_F(SerialHandTest, CommandWatchdogTurnsTorqueOffWhenCommandsStop) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  // A target function that yields NaN stops the commands (SafetyLimits holds the last one).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  hand_->setTargetFunction([nan](double) { return Eigen::Vector2d(nan, nan); });
  EXPECT_TRUE(waitFor([&] { return servosTorqueOff(); }, 2000ms));  // nominal 0.2 s
  EXPECT_NE(hand_->status().message.find("no fingertip command"), std::string::npos)
      << hand_->status().message;
  hand_->setTargets({0.0, 0.0});
  hand_->setTorque(true);
  EXPECT_TRUE(waitFor([&] { return servosTorqueOn(); }, 2000ms));
}

TEST_F(SerialHandTest, SilentImuTurnsTorqueOffAndComesBackLimp) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  imuLine_.setSilent(true);
  EXPECT_TRUE(waitFor([&] { return hand_->status().imuLink == LinkState::kLost; }, 1500ms));
  EXPECT_TRUE(waitFor([&] { return servosTorqueOff(); }, 2000ms));
  const HandStatus lost = hand_->status();
  EXPECT_FALSE(lost.torqueOn);
  EXPECT_NE(lost.message.find(kImuOn), std::string::npos) << lost.message;
  EXPECT_EQ(lost.servoLink, LinkState::kUp) << "the servo link is not to blame";

  imuLine_.setSilent(false);
  EXPECT_TRUE(waitFor([&] { return hand_->status().imuLink == LinkState::kUp; }, 2000ms));
  ASSERT_TRUE(waitForExchanges(10));
  EXPECT_TRUE(servosTorqueOff()) << "a loss latches the torque off";
  hand_->setTorque(true);
  EXPECT_TRUE(waitFor([&] { return servosTorqueOn(); }, 2000ms));
}

TEST_F(SerialHandTest, UnpluggedServoBusIsLostThenReconnectsLimp) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  servoLine_.unplug();
  EXPECT_TRUE(waitFor([&] { return hand_->status().servoLink == LinkState::kLost; }, 1000ms));
  const HandStatus lost = hand_->status();
  EXPECT_FALSE(lost.torqueOn);
  EXPECT_NE(lost.message.find(kServoBusOn), std::string::npos)
      << lost.message;

  servoLine_.replug();
  EXPECT_TRUE(waitFor([&] { return hand_->status().servoLink == LinkState::kUp; }, 2000ms));
  EXPECT_NE(hand_->status().message.find("is back"), std::string::npos) << hand_->status().message;
  ASSERT_TRUE(waitForExchanges(10));
  EXPECT_TRUE(servosTorqueOff()) << "reconnecting reprograms the limits with torque off";
  EXPECT_FALSE(hand_->status().torqueOn);
  hand_->setTorque(true);
  EXPECT_TRUE(waitFor([&] { return servosTorqueOn() && hand_->status().torqueOn; }, 2000ms));
}

TEST_F(SerialHandTest, SilentServoBusIsLostAndRecovers) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  servoLine_.setSilent(true);
  // A late reply is not a dead link: at first the link is only in doubt, with the torque on.
  EXPECT_TRUE(waitFor([&] { return hand_->status().servoLink == LinkState::kConnecting; }, 2000ms));
  EXPECT_TRUE(hand_->status().torqueOn) << hand_->status().message;
  // Lost after servoTimeoutS (1.5 s) of silence; the bound is ten times that.
  EXPECT_TRUE(waitFor([&] { return hand_->status().servoLink == LinkState::kLost; }, 15000ms));
  EXPECT_NE(hand_->status().message.find("no reply"), std::string::npos) << hand_->status().message;
  servoLine_.setSilent(false);
  EXPECT_TRUE(waitFor([&] { return hand_->status().servoLink == LinkState::kUp; }, 2000ms));
  hand_->setTorque(true);
  EXPECT_TRUE(waitFor([&] { return servosTorqueOn(); }, 2000ms));
}

TEST_F(SerialHandTest, TargetsReachTheServosClampedToTheTravel) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  hand_->setTargets({5.0, -30.0});  // -30 is beyond the 20 mm travel
  const std::array<std::int32_t, 2> wanted{ticks(0, 5.0), ticks(1, -20.0)};
  EXPECT_TRUE(waitFor([&] { return goals() == wanted; }, 3000ms));  // nominal 0.2 s at 100 mm/s
  for (const auto& change : bus_.goalLog()) {
    EXPECT_GE(change.ticks[1], ticks(1, -20.0));
    EXPECT_LE(change.ticks[0], ticks(0, 5.0));
  }
}

TEST_F(SerialHandTest, SpeedLimitPacesTheGoalsAtTheServos) {
  options_.safety.maxSpeedMmPerS = 10.0;
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  const std::size_t before = bus_.goalLog().size();
  const std::int32_t start = goals()[0];
  const std::int32_t target = ticks(0, 4.0);
  hand_->setTargets({4.0, 0.0});  // 0.4 s at 10 mm/s
  ASSERT_TRUE(waitFor([&] { return goals()[0] == target; }, 4000ms));
  const auto log = bus_.goalLog();
  double firstS = -1.0;
  double reachedS = -1.0;
  int steps = 0;
  std::int32_t previous = start;
  for (std::size_t i = before; i < log.size(); ++i) {
    const std::int32_t g = log[i].ticks[0];
    if (g == previous) continue;
    EXPECT_GT(g, previous) << "the goal only rises toward the target";
    EXPECT_LE(g, target);
    if (firstS < 0) firstS = log[i].tS;
    ++steps;
    previous = g;
    if (g == target) {
      reachedS = log[i].tS;
      break;
    }
  }
  // Without the limit the goal would jump there in one write. With it, about 40 writes of 0.1 mm
  // over 0.4 s; the bounds leave room for a loaded machine's stalls.
  EXPECT_GE(steps, 5);
  EXPECT_GE(reachedS - firstS, 0.2) << steps << " steps";
}

}  // namespace
}  // namespace ballcloth::device

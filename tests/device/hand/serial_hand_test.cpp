#include "device/hand/serial_hand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "device/dynamixel/control_table.h"
#include "device/dynamixel/packet.h"
#include "tests/support/emulated_imu.h"
#include "tests/support/emulated_servo_bus.h"
#include "tests/support/fault_injecting_transport.h"
#include "tests/support/forwarding_transport.h"
#include "tests/support/manual_clock.h"

// The serial hand on in-memory links: ballcloth-sim's servo bus and IMU emulators, each behind a
// fault injector, in place of the pseudo-terminals of the integration tests. The hand, the
// emulators and the fault injectors all run on one ManualClock: time moves only in run(),
// which lets the hand's two threads run through exactly that much time, event by event, so every
// watchdog, timeout and late reply is decided by the test's time and a check that something has
// NOT happened yet is as exact as one that it has. Nothing here sleeps; the wall clock only bounds
// a thread that hangs.
namespace ballcloth::device {
namespace {

constexpr char kServoPort[] = "/dev/ttyUSB0";
constexpr char kImuPort[] = "/dev/rfcomm0";
// The link names as the hand's messages write them. Whole literals rather than a std::string
// concatenated in the test: GCC 12 at -O2 warns (-Warray-bounds, a false positive) on the latter.
constexpr char kServoBusOn[] = "servo bus on /dev/ttyUSB0";
constexpr char kImuOn[] = "IMU on /dev/rfcomm0";
constexpr int kImuBaud = 115200;
constexpr double kImuRateHz = 50.0;
// The serial hand's servo and IMU threads: every one of their waits is on the clock.
constexpr std::size_t kHandThreads = 2;

class SerialHandTest : public ::testing::Test {
 protected:
  SerialHandTest() {
    bus_.attach(static_cast<FakeTransport&>(servoLine_.inner()));
    options_.ports.servoPort = kServoPort;
    options_.ports.imuPort = kImuPort;
    options_.ports.imuBaud = kImuBaud;
    options_.clock = clock_;
    options_.transportFactory = [this](const std::string& path) -> std::unique_ptr<Transport> {
      return std::make_unique<ForwardingTransport>(path == kServoPort ? servoLine_ : imuLine_);
    };
  }
  ~SerialHandTest() override {
    // The threads may wait for a reply or a frame in the test's time: let it run to their stop.
    clock_->autoAdvance(true);
    if (hand_) hand_->disconnect();
  }

  // Builds the hand from options_ and connects it; returns connect()'s error.
  std::string connect() {
    hand_ = std::make_unique<SerialHand>(options_);
    return hand_->connect().message;
  }
  // Lets dtS of hand time pass for the hand's threads.
  [[nodiscard]] bool run(double dtS) { return clock_->runFor(dtS, kHandThreads); }

  bool servosTorqueOn() {
    return bus_.with([](DynamixelBusSim& b) { return b.servo(1)->torqueOn() && b.servo(2)->torqueOn(); });
  }
  bool servosTorqueOff() {
    return bus_.with(
        [](DynamixelBusSim& b) { return !b.servo(1)->torqueOn() && !b.servo(2)->torqueOn(); });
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
  // The hand's samples once there are at least count, running hand time a tenth of a second at a
  // time (2 s of hand time at most; fewer when they do not come).
  std::vector<Sample> samplesAtLeast(std::size_t count) {
    std::vector<Sample> samples;
    for (int i = 0; i < 20 && samples.size() < count; ++i) {
      if (!run(0.1)) break;
      hand_->takeSamples(samples);
    }
    return samples;
  }
  // After connect(): a tenth of a second brings the first IMU frame sets (50 Hz) in.
  bool connectedAndHolding() {
    if (!run(0.1)) return false;
    const HandStatus s = hand_->status();
    return s.imuLink == LinkState::kUp && s.torqueOn && servosTorqueOn();
  }

  std::shared_ptr<ManualClock> clock_ = std::make_shared<ManualClock>(100.0);
  EmulatedServoBus bus_{{1, 2}, [clock = clock_] { return clock->nowS(); }};
  FaultInjectingTransport servoLine_{std::make_unique<FakeTransport>(kServoPort, clock_), clock_};
  FaultInjectingTransport imuLine_{
      std::make_unique<EmulatedImu>(kImuPort,
                                    WitmotionImuSim(model::Params{}, ImuModel{}, kImuRateHz),
                                    kImuBaud, [this] { return bus_.presentTicks(); }, clock_),
      clock_};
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
  ASSERT_TRUE(run(0.1));
  std::vector<Sample> samples;
  hand_->takeSamples(samples);
  // 0.2 s at 50 Hz, each set dated on arrival in hand time: ten samples a period apart.
  ASSERT_EQ(samples.size(), 10u);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_NEAR(samples[i].tS - samples[i - 1].tS, 1.0 / kImuRateHz, 1e-9) << i;
  }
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
  clock_->autoAdvance(true);  // connect() waits out the reply timeouts on this thread
  const double before = clock_->nowS();
  const std::string error = connect();
  EXPECT_NE(error.find(kServoBusOn), std::string::npos) << error;
  EXPECT_NE(error.find("do not answer"), std::string::npos) << error;
  EXPECT_EQ(hand_->status().servoLink, LinkState::kDisconnected);
  // Each servo's PING: two attempts of 60 ms (serial_servo_link.cpp) before it gives up.
  EXPECT_NEAR(clock_->nowS() - before, 0.12, 1e-9);
}

TEST_F(SerialHandTest, TorqueOffAndOnReachTheServos) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  hand_->setTorque(false);  // waits for the servos' confirmation
  EXPECT_TRUE(servosTorqueOff());
  EXPECT_FALSE(hand_->status().torqueOn);
  ASSERT_TRUE(run(0.05));
  EXPECT_TRUE(servosTorqueOff());
  hand_->setTorque(true);
  EXPECT_TRUE(servosTorqueOn());
  EXPECT_TRUE(hand_->status().torqueOn);
}

TEST_F(SerialHandTest, EmergencyStopLatchesUntilCleared) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  hand_->emergencyStop();
  EXPECT_TRUE(servosTorqueOff());
  EXPECT_TRUE(hand_->status().emergencyStopped);
  hand_->setTorque(true);
  EXPECT_EQ(hand_->status().message, kTorqueRefusedMessage);
  ASSERT_TRUE(run(0.5));
  EXPECT_TRUE(servosTorqueOff()) << "the latch holds while the loop runs";
  hand_->clearEmergencyStop();
  hand_->setTorque(true);
  EXPECT_TRUE(servosTorqueOn());
  EXPECT_FALSE(hand_->status().emergencyStopped);
}

TEST_F(SerialHandTest, CommandWatchdogTurnsTorqueOffWhenCommandsStop) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  // A target function that yields NaN stops the commands (SafetyLimits holds the last one).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  hand_->setTargetFunction([nan](double) { return Eigen::Vector2d(nan, nan); });
  // The command watchdog is 0.2 s (SafetyConfig::watchdogS); the servo loop looks every 10 ms.
  ASSERT_TRUE(run(0.18));
  EXPECT_TRUE(servosTorqueOn()) << "not before the watchdog's 0.2 s";
  ASSERT_TRUE(run(0.04));
  EXPECT_TRUE(servosTorqueOff());
  EXPECT_NE(hand_->status().message.find("no fingertip command"), std::string::npos)
      << hand_->status().message;
  hand_->setTargets({0.0, 0.0});
  hand_->setTorque(true);
  EXPECT_TRUE(servosTorqueOn());
}

TEST_F(SerialHandTest, SilentImuIsInDoubtThenLostAndComesBackLimp) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  imuLine_.setSilent(true);
  // The last frame came at most one period (20 ms) before the silence. In doubt after 0.15 s of
  // silence, with the torque on; lost after imuTimeoutS (1 s).
  ASSERT_TRUE(run(0.12));
  EXPECT_EQ(hand_->status().imuLink, LinkState::kUp);
  ASSERT_TRUE(run(0.08));
  EXPECT_EQ(hand_->status().imuLink, LinkState::kConnecting);
  EXPECT_TRUE(hand_->status().torqueOn);
  ASSERT_TRUE(run(0.7));
  EXPECT_EQ(hand_->status().imuLink, LinkState::kConnecting) << "not lost before 1 s";
  EXPECT_TRUE(servosTorqueOn());
  ASSERT_TRUE(run(0.2));
  const HandStatus lost = hand_->status();
  EXPECT_EQ(lost.imuLink, LinkState::kLost);
  EXPECT_TRUE(servosTorqueOff());
  EXPECT_FALSE(lost.torqueOn);
  EXPECT_NE(lost.message.find(kImuOn), std::string::npos) << lost.message;
  EXPECT_NE(lost.message.find("limit 1000 ms"), std::string::npos) << lost.message;
  EXPECT_EQ(lost.servoLink, LinkState::kUp) << "the servo link is not to blame";

  imuLine_.setSilent(false);
  // Reopened after reconnectIntervalS (0.1 s); up with the first whole frame set after that.
  ASSERT_TRUE(run(0.2));
  EXPECT_EQ(hand_->status().imuLink, LinkState::kUp);
  ASSERT_TRUE(run(0.5));
  EXPECT_TRUE(servosTorqueOff()) << "a loss latches the torque off";
  hand_->setTorque(true);
  EXPECT_TRUE(servosTorqueOn());
}

TEST_F(SerialHandTest, UnpluggedServoBusIsLostThenReconnectsLimp) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  servoLine_.unplug();
  // A transport error is a lost link at once, at the next exchange (10 ms).
  ASSERT_TRUE(run(0.02));
  const HandStatus lost = hand_->status();
  EXPECT_EQ(lost.servoLink, LinkState::kLost);
  EXPECT_FALSE(lost.torqueOn);
  EXPECT_NE(lost.message.find(kServoBusOn), std::string::npos) << lost.message;

  servoLine_.replug();
  // The next attempt, within reconnectIntervalS (0.1 s), finds it.
  ASSERT_TRUE(run(0.12));
  EXPECT_EQ(hand_->status().servoLink, LinkState::kUp);
  EXPECT_NE(hand_->status().message.find("is back"), std::string::npos) << hand_->status().message;
  ASSERT_TRUE(run(0.5));
  EXPECT_TRUE(servosTorqueOff()) << "reconnecting reprograms the limits with torque off";
  EXPECT_FALSE(hand_->status().torqueOn);
  hand_->setTorque(true);
  EXPECT_TRUE(servosTorqueOn());
  EXPECT_TRUE(hand_->status().torqueOn);
}

TEST_F(SerialHandTest, SilentServoBusIsInDoubtThenLostAndRecovers) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  servoLine_.setSilent(true);
  // A late reply is not a dead link: the first failed exchange (two attempts of 60 ms) puts the
  // link in doubt, with the torque on.
  ASSERT_TRUE(run(0.2));
  EXPECT_EQ(hand_->status().servoLink, LinkState::kConnecting);
  EXPECT_TRUE(hand_->status().torqueOn) << hand_->status().message;
  // Lost once no reply came for servoTimeoutS (1.5 s), judged after each failed exchange (at most
  // 0.13 s apart): still in doubt at 1.4 s, lost by 1.8 s.
  ASSERT_TRUE(run(1.2));
  EXPECT_EQ(hand_->status().servoLink, LinkState::kConnecting) << hand_->status().message;
  EXPECT_TRUE(hand_->status().torqueOn);
  ASSERT_TRUE(run(0.4));
  EXPECT_EQ(hand_->status().servoLink, LinkState::kLost);
  EXPECT_NE(hand_->status().message.find("no reply"), std::string::npos) << hand_->status().message;
  EXPECT_NE(hand_->status().message.find("limit 1500 ms"), std::string::npos)
      << hand_->status().message;
  servoLine_.setSilent(false);
  ASSERT_TRUE(run(0.3));
  EXPECT_EQ(hand_->status().servoLink, LinkState::kUp);
  hand_->setTorque(true);
  EXPECT_TRUE(servosTorqueOn());
}

TEST_F(SerialHandTest, TargetsReachTheServosClampedToTheTravel) {
  ASSERT_EQ(connect(), "");
  ASSERT_TRUE(connectedAndHolding()) << hand_->status().message;
  hand_->setTargets({5.0, -30.0});  // -30 is beyond the 20 mm travel
  const std::array<std::int32_t, 2> wanted{ticks(0, 5.0), ticks(1, -20.0)};
  // 20 mm at 100 mm/s: 0.2 s.
  ASSERT_TRUE(run(0.25));
  EXPECT_EQ(goals(), wanted);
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
  ASSERT_TRUE(run(0.39));
  EXPECT_NE(goals()[0], target) << "not before 0.4 s";
  ASSERT_TRUE(run(0.02));
  ASSERT_EQ(goals()[0], target);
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
  // Without the limit the goal would jump there in one write. With it, 0.1 mm per 10 ms step:
  // the first step and the last are 39 periods apart, give or take one for the rounding to ticks.
  EXPECT_GE(steps, 20);
  EXPECT_NEAR(reachedS - firstS, 0.39, 0.0101) << steps << " steps";
}

}  // namespace
}  // namespace ballcloth::device

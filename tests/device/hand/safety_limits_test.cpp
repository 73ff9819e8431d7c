#include "device/hand/safety_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ballcloth::device {
namespace {

// An armed safety layer at t = 0 with fingertips at zero; the test's "clock" is the time it passes.
SafetyLimits armed(SafetyConfig c = {}) {
  SafetyLimits s(c);
  s.reset(0.0, Eigen::Vector2d::Zero());
  EXPECT_TRUE(s.setTorque(true, 0.0));
  return s;
}

TEST(SafetyLimits, TravelIsClampedPerFinger) {
  SafetyConfig c;
  c.maxSpeedMmPerS = 1e6;  // isolate the travel limit
  SafetyLimits s = armed(c);
  const Eigen::Vector2d z = s.limitCommand(1.0, Eigen::Vector2d(35.0, -25.0));
  EXPECT_DOUBLE_EQ(z.x(), 20.0);
  EXPECT_DOUBLE_EQ(z.y(), -20.0);
  EXPECT_EQ(s.limitCommand(2.0, Eigen::Vector2d(5.0, -19.5)), Eigen::Vector2d(5.0, -19.5));
}

TEST(SafetyLimits, SpeedIsLimitedFromThePreviousCommand) {
  SafetyLimits s = armed();  // 100 mm/s
  Eigen::Vector2d z = s.limitCommand(0.01, Eigen::Vector2d(10.0, -10.0));
  EXPECT_NEAR(z.x(), 1.0, 1e-12);
  EXPECT_NEAR(z.y(), -1.0, 1e-12);
  z = s.limitCommand(0.03, Eigen::Vector2d(10.0, -1.5));
  EXPECT_NEAR(z.x(), 3.0, 1e-12);   // 2 mm more in 20 ms
  EXPECT_NEAR(z.y(), -1.5, 1e-12);  // within reach: exact
  // Speed is limited per finger, so one fast finger does not slow the other.
  z = s.limitCommand(0.04, Eigen::Vector2d(3.5, 15.0));
  EXPECT_NEAR(z.x(), 3.5, 1e-12);
  EXPECT_NEAR(z.y(), -0.5, 1e-12);
}

TEST(SafetyLimits, EmergencyStopLatchesUntilClearedAndReenabled) {
  SafetyLimits s = armed();
  s.emergencyStop();
  EXPECT_FALSE(s.torqueOn());
  EXPECT_TRUE(s.emergencyStopped());
  EXPECT_EQ(s.trip(), SafetyTrip::kEmergencyStop);
  EXPECT_NE(s.message(), kTorqueRefusedMessage) << "nothing was refused yet";
  EXPECT_FALSE(s.setTorque(true, 1.0)) << "torque must be refused while the stop is latched";
  EXPECT_EQ(s.message(), kTorqueRefusedMessage);
  EXPECT_FALSE(s.update(1.0));
  s.clearEmergencyStop();
  EXPECT_NE(s.message(), kTorqueRefusedMessage) << "the refusal ends with the stop";
  EXPECT_FALSE(s.torqueOn()) << "clearing the stop does not turn the torque back on by itself";
  EXPECT_FALSE(s.message().empty());
  EXPECT_TRUE(s.setTorque(true, 1.0));
  s.limitCommand(1.1, Eigen::Vector2d::Zero());
  s.noteImuSample(1.1);
  EXPECT_TRUE(s.update(1.1));
  EXPECT_TRUE(s.message().empty());
}

TEST(SafetyLimits, CommandSilenceTurnsTorqueOffWithin200ms) {
  SafetyLimits s = armed();
  for (int i = 1; i <= 10; ++i) {
    const double t = i * 0.02;
    s.limitCommand(t, Eigen::Vector2d(1.0, 1.0));
    s.noteImuSample(t);
    ASSERT_TRUE(s.update(t));
  }
  // Commands stop at t = 0.2; the IMU keeps coming.
  double tripped = -1.0;
  for (int i = 11; i <= 40 && tripped < 0.0; ++i) {
    const double t = i * 0.02;
    s.noteImuSample(t);
    if (!s.update(t)) tripped = t;
  }
  ASSERT_GT(tripped, 0.0);
  EXPECT_LE(tripped - 0.2, 0.2 + 0.02 + 1e-9);  // within 200 ms (+ one check period)
  EXPECT_EQ(s.trip(), SafetyTrip::kCommandSilence);
  EXPECT_NE(s.message().find("no fingertip command"), std::string::npos);
  // Latched: commands coming back do not turn the torque on again.
  s.limitCommand(tripped + 0.02, Eigen::Vector2d(1.0, 1.0));
  EXPECT_FALSE(s.update(tripped + 0.02));
}

TEST(SafetyLimits, NonFiniteCommandsHoldAndCountAsSilence) {
  SafetyLimits s = armed();
  s.limitCommand(0.01, Eigen::Vector2d(0.5, 0.5));
  const Eigen::Vector2d nan(std::nan(""), 0.0);
  for (int i = 2; i <= 30; ++i) {
    const double t = i * 0.01;
    EXPECT_EQ(s.limitCommand(t, nan), Eigen::Vector2d(0.5, 0.5));
    s.noteImuSample(t);
    s.update(t);
  }
  EXPECT_FALSE(s.torqueOn());
  EXPECT_EQ(s.trip(), SafetyTrip::kCommandSilence);
}

TEST(SafetyLimits, ImuSilenceTurnsTorqueOffWithin200ms) {
  SafetyLimits s = armed();
  s.noteImuSample(0.5);
  double tripped = -1.0;
  for (int i = 0; i < 100 && tripped < 0.0; ++i) {
    const double t = 0.5 + i * 0.005;
    s.limitCommand(t, Eigen::Vector2d::Zero());  // commands keep coming
    if (!s.update(t)) tripped = t;
  }
  ASSERT_GT(tripped, 0.0);
  EXPECT_GT(tripped - 0.5, 0.2);
  EXPECT_LE(tripped - 0.5, 0.2 + 0.005 + 1e-9);
  EXPECT_EQ(s.trip(), SafetyTrip::kImuSilence);
  EXPECT_NE(s.message().find("IMU"), std::string::npos);
}

TEST(SafetyLimits, ImuWatchdogCanBeOffForServoOnlyHands) {
  SafetyConfig c;
  c.requireImu = false;
  SafetyLimits s = armed(c);
  for (int i = 1; i <= 100; ++i) {
    s.limitCommand(i * 0.01, Eigen::Vector2d::Zero());
    ASSERT_TRUE(s.update(i * 0.01));
  }
}

TEST(SafetyLimits, ReenablingRearmsTheWatchdogFromNow) {
  SafetyLimits s = armed();
  EXPECT_FALSE(s.update(5.0));  // silent since 0
  EXPECT_TRUE(s.setTorque(true, 5.0));
  EXPECT_TRUE(s.update(5.1));
  EXPECT_FALSE(s.update(5.3));
}

TEST(SafetyLimits, BadConfigIsRefusedByName) {
  SafetyConfig c;
  c.travelMm = 0.0;
  EXPECT_NE(validate(c)->find("travelMm"), std::string::npos);
  c = {};
  c.maxSpeedMmPerS = -1.0;
  EXPECT_NE(validate(c)->find("maxSpeedMmPerS"), std::string::npos);
  c = {};
  c.watchdogS = std::nan("");
  EXPECT_THROW(SafetyLimits{c}, std::invalid_argument);
}

TEST(SafetyLimits, TorqueOffCauseNamesTheWatchdogAndTheSilence) {
  SafetyLimits s = armed();
  EXPECT_EQ(s.torqueOffCause(), "") << "torque on: no cause";
  s.limitCommand(0.1, Eigen::Vector2d::Zero());
  s.noteImuSample(0.1);
  EXPECT_TRUE(s.update(0.3));  // 200 ms of IMU silence is still within the limit
  s.limitCommand(0.35, Eigen::Vector2d::Zero());  // commands keep coming; only the IMU is silent
  EXPECT_FALSE(s.update(0.35));
  EXPECT_EQ(s.torqueOffCause(), "safety watchdog: no IMU sample for 250 ms (limit 200 ms)");
  EXPECT_EQ(s.torqueOffCause(), s.torqueOffCause()) << "it stays until the torque is back";

  SafetyLimits c = armed();
  c.noteImuSample(0.5);
  EXPECT_FALSE(c.update(0.5));  // commands stopped at 0 (the arming)
  EXPECT_EQ(c.torqueOffCause(), "safety watchdog: no fingertip command for 500 ms (limit 200 ms)");
  c.setTorque(true, 1.0);
  EXPECT_EQ(c.torqueOffCause(), "");
  c.setTorque(false, 1.1);
  EXPECT_EQ(c.torqueOffCause(), "turned off on request");
  EXPECT_EQ(SafetyLimits().torqueOffCause(), "not turned on yet");
}

TEST(SafetyLimits, AHandFaultLatchesTheTorqueOffWithItsCause) {
  SafetyLimits s = armed();
  s.fault("servo bus on /dev/ttyUSB0: no reply for 1520 ms (limit 1500 ms)");
  EXPECT_FALSE(s.torqueOn());
  EXPECT_FALSE(s.update(0.01)) << "latched";
  EXPECT_EQ(s.trip(), SafetyTrip::kHandFault);
  EXPECT_EQ(s.torqueOffCause(), "servo bus on /dev/ttyUSB0: no reply for 1520 ms (limit 1500 ms)");
  EXPECT_NE(s.message().find("no reply for 1520 ms"), std::string::npos) << s.message();
  EXPECT_TRUE(s.setTorque(true, 1.0));
  EXPECT_EQ(s.trip(), SafetyTrip::kNone);

  // An emergency stop stays what the operator sees.
  s.emergencyStop();
  s.fault("IMU on /dev/rfcomm0: no frames for 1010 ms (limit 1000 ms)");
  EXPECT_EQ(s.torqueOffCause(), "emergency stop");
}

}  // namespace
}  // namespace ballcloth::device

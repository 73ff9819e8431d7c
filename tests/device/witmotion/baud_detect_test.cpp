#include "device/witmotion/baud_detect.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/emulated_imu.h"
#include "tests/support/fake_transport.h"
#include "tests/support/manual_clock.h"

namespace ballcloth::device::wit {
namespace {

// The IMU of ballcloth-sim (WitmotionImuSim) on an in-memory port, talking at deviceBaud: at that
// rate the port sees its frame sets, at any other it sees as much noise. It streams at 200 Hz, so
// a 60 ms listen at the right rate hears about 36 frames where 3 are needed. The sensor and the
// listening windows share one manual clock that jumps to each read's deadline, so what a window
// hears does not depend on how busy the machine is.
struct JumpingImu {
  std::shared_ptr<ManualClock> clock = [] {
    auto c = std::make_shared<ManualClock>();
    c->autoAdvance(true);
    return c;
  }();
  EmulatedImu imu;

  explicit JumpingImu(int deviceBaud)
      : imu("/dev/rfcomm0", WitmotionImuSim(model::Params{}, ImuModel{}, 200.0), deviceBaud, {},
            clock) {}
  BaudDetectOptions listening(int ms) const {
    return {std::chrono::milliseconds(ms), 3, clock.get()};
  }
};

TEST(WitBaudDetect, FindsTheRateTheImuTalksAt) {
  JumpingImu sensor(115200);
  EmulatedImu& imu = sensor.imu;
  ASSERT_TRUE(imu.open(9600).ok());
  const int rates[] = {9600, 57600, 115200, 230400};
  const BaudDetectResult r = detectBaud(imu, rates, sensor.listening(60));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.baud, 115200);
  EXPECT_GE(r.framesSeen, 3);
  EXPECT_EQ(imu.baud(), 115200);
}

TEST(WitBaudDetect, ReportsEveryRateTriedWhenNothingMatches) {
  JumpingImu sensor(4800);
  EmulatedImu& imu = sensor.imu;
  ASSERT_TRUE(imu.open(9600).ok());
  const int rates[] = {9600, 115200};
  const BaudDetectResult r = detectBaud(imu, rates, sensor.listening(40));
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("9600, 115200"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("/dev/rfcomm0"), std::string::npos);
  EXPECT_EQ(imu.baud(), 9600);
  EXPECT_GT(imu.frameSetsSent(), 0u) << "the sensor talked all along, at its own rate";
}

TEST(WitBaudDetect, ClosedTransportAndReadFailureAreErrors) {
  FakeTransport fake;
  EXPECT_NE(detectBaud(fake).error.find("not open"), std::string::npos);
  ASSERT_TRUE(fake.open(9600).ok());
  fake.failNextRead(TransportError::kDisconnected);
  const BaudDetectResult r = detectBaud(fake);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("disconnected"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace ballcloth::device::wit

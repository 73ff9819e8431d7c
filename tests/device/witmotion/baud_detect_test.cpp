#include "device/witmotion/baud_detect.h"

#include <gtest/gtest.h>

#include "tests/support/emulated_imu.h"
#include "tests/support/fake_transport.h"

namespace ballcloth::device::wit {
namespace {

// The IMU of ballcloth-sim (WitmotionImuSim) on an in-memory port, talking at deviceBaud: at that
// rate the port sees its frame sets, at any other it sees as much noise. It streams at 200 Hz, so
// a 60 ms listen at the right rate hears about 36 frames where 3 are needed.
EmulatedImu imuAt(int deviceBaud) {
  return EmulatedImu("/dev/rfcomm0", WitmotionImuSim(model::Params{}, ImuModel{}, 200.0),
                     deviceBaud);
}

TEST(WitBaudDetect, FindsTheRateTheImuTalksAt) {
  EmulatedImu imu = imuAt(115200);
  ASSERT_TRUE(imu.open(9600).ok());
  const int rates[] = {9600, 57600, 115200, 230400};
  const BaudDetectResult r = detectBaud(imu, rates, {std::chrono::milliseconds(60), 3});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.baud, 115200);
  EXPECT_GE(r.framesSeen, 3);
  EXPECT_EQ(imu.baud(), 115200);
}

TEST(WitBaudDetect, ReportsEveryRateTriedWhenNothingMatches) {
  EmulatedImu imu = imuAt(4800);
  ASSERT_TRUE(imu.open(9600).ok());
  const int rates[] = {9600, 115200};
  const BaudDetectResult r = detectBaud(imu, rates, {std::chrono::milliseconds(40), 3});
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

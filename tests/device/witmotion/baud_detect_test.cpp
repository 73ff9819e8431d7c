#include "device/witmotion/baud_detect.h"

#include <gtest/gtest.h>

#include <mutex>
#include <random>
#include <thread>

#include "tests/support/fake_transport.h"
#include "device/witmotion/frame_encoder.h"

namespace ballcloth::device::wit {
namespace {

// An IMU that talks at deviceBaud: at the right rate the port sees frames, at any other rate it
// sees noise (as a UART sampling at the wrong rate does). The bytes arrive shortly after each baud
// change, i.e. after the detector's flush, as a live stream would. Declare it after the fake: it
// joins its threads before the fake goes away.
class FakeImu {
 public:
  FakeImu(FakeTransport& fake, int deviceBaud) {
    fake.setBaudListener([this, deviceBaud](FakeTransport& t, int baud) {
      std::vector<std::uint8_t> bytes;
      if (baud == deviceBaud) {
        for (int i = 0; i < 6; ++i) {
          const FrameBytes f = encodeAngularVelocity(Eigen::Vector3d(i, 2.0 * i, -i));
          bytes.insert(bytes.end(), f.begin(), f.end());
        }
      } else {
        std::mt19937 rng(static_cast<unsigned>(baud));
        bytes.resize(66);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
      }
      std::lock_guard lock(mutex_);
      threads_.emplace_back([&t, bytes] {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        t.pushInput(bytes);
      });
    });
  }
  ~FakeImu() {
    std::lock_guard lock(mutex_);
    for (auto& th : threads_) th.join();
  }

 private:
  std::mutex mutex_;
  std::vector<std::thread> threads_;
};

TEST(WitBaudDetect, FindsTheRateTheImuTalksAt) {
  FakeTransport fake("/dev/rfcomm0");
  ASSERT_TRUE(fake.open(9600).ok());
  FakeImu imu(fake, 115200);
  const int rates[] = {9600, 57600, 115200, 230400};
  const BaudDetectResult r = detectBaud(fake, rates, {std::chrono::milliseconds(60), 3});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.baud, 115200);
  EXPECT_GE(r.framesSeen, 3);
  EXPECT_EQ(fake.baud(), 115200);
}

TEST(WitBaudDetect, ReportsEveryRateTriedWhenNothingMatches) {
  FakeTransport fake("/dev/rfcomm0");
  ASSERT_TRUE(fake.open(9600).ok());
  FakeImu imu(fake, 4800);
  const int rates[] = {9600, 115200};
  const BaudDetectResult r = detectBaud(fake, rates, {std::chrono::milliseconds(40), 3});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("9600, 115200"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("/dev/rfcomm0"), std::string::npos);
  EXPECT_EQ(fake.baud(), 9600);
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

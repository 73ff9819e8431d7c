// ballcloth-sim takes the bench model's flags: one of them reaches the emulated IMU's output.
#include <gtest/gtest.h>

#include <chrono>

#include "device/transport/open_transport.h"
#include "device/witmotion/frame.h"
#include "device/witmotion/frame_parser.h"
#include "sim_process_support.h"

namespace ballcloth::device {
namespace {

using namespace std::chrono_literals;

// The mean angular velocity the IMU port reports over about 0.5 s, and how many frames gave it.
Eigen::Vector3d meanGyroDps(Transport& imu, int* count) {
  wit::FrameParser parser;
  std::array<std::uint8_t, 512> buf{};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  *count = 0;
  const auto until = std::chrono::steady_clock::now() + 500ms;
  while (std::chrono::steady_clock::now() < until) {
    const IoResult r = imu.read(buf, 20ms);
    if (!r.ok()) break;
    for (const wit::Frame& f : parser.feed(std::span<const std::uint8_t>(buf.data(), r.bytes))) {
      if (f.type != wit::frame_type::kAngularVelocity) continue;
      sum += f.vector();
      ++*count;
    }
  }
  return *count > 0 ? Eigen::Vector3d(sum / *count) : sum;
}

TEST(BallclothSim, AGyroBiasFlagReachesTheEmulatedImu) {
  ballcloth::testing::SimProcess sim({"--gyro-bias-dps", "0,0,25", "--imu-rate-hz", "100"});
  ASSERT_TRUE(sim.start()) << sim.error();
  auto imu = makeTransport(sim.imuLink());
  ASSERT_TRUE(imu->open(115200).ok());
  int frames = 0;
  const Eigen::Vector3d gyro = meanGyroDps(*imu, &frames);
  ASSERT_GT(frames, 10) << sim.output();
  // The ball rests (nobody drives the servos): the gyro reads its bias, to the sensor's resolution.
  EXPECT_NEAR(gyro.z(), 25.0, 0.1);
  EXPECT_NEAR(gyro.x(), 0.0, 0.1);
  EXPECT_EQ(sim.stop(), 0) << sim.output();
}

TEST(BallclothSim, ThePaperPresetIsSaidToBeACalibratedModel) {
  ballcloth::testing::SimProcess sim({"--bench-preset", "paper"});
  ASSERT_TRUE(sim.start()) << sim.error();
  EXPECT_EQ(sim.stop(), 0) << sim.output();
  EXPECT_NE(sim.output().find("bench model paper (a calibrated model, not data)"),
            std::string::npos)
      << sim.output();
}

TEST(BallclothSim, ThePhysicsPresetRunsTheImuOnThePhysicsBallAndSaysItIsAModel) {
  ballcloth::testing::SimProcess sim({"--bench-preset", "physics", "--gyro-bias-dps", "0,0,25"});
  ASSERT_TRUE(sim.start()) << sim.error();
  auto imu = makeTransport(sim.imuLink());
  ASSERT_TRUE(imu->open(115200).ok());
  int frames = 0;
  const Eigen::Vector3d gyro = meanGyroDps(*imu, &frames);
  ASSERT_GT(frames, 5) << sim.output();
  // The physics ball at rest on the cloth: the bias, and whatever the cloth's tremble turns it.
  EXPECT_NEAR(gyro.z(), 25.0, 1.0);
  EXPECT_EQ(sim.stop(), 0) << sim.output();
  EXPECT_NE(sim.output().find("(a physics bench: a model, not data)"), std::string::npos)
      << sim.output();
}

TEST(BallclothSim, RefusesABadBenchFlagNamingIt) {
  ballcloth::testing::SimProcess sim({"--servo-lag-s", "-1"});
  EXPECT_FALSE(sim.start());
  EXPECT_NE(sim.output().find("--servo-lag-s"), std::string::npos) << sim.output();
  ballcloth::testing::SimProcess physics({"--bench-preset", "physics", "--roll-efficiency", "0.9"});
  EXPECT_FALSE(physics.start());
  EXPECT_NE(physics.output().find("physics bench takes no roll efficiency"), std::string::npos)
      << physics.output();
}

}  // namespace
}  // namespace ballcloth::device

// The emulated WitMotion IMU: frame sets at the configured rate, in the sensor's order, carrying
// what an independently stepped BallSimulator reads at the servos' heights; rate commands honoured
// only while unlocked; garbage on its input ignored.
#include "device/emulators/witmotion_imu_sim.h"

#include <gtest/gtest.h>

#include <cmath>

#include "device/simulation/physics_plant.h"
#include "device/witmotion/commands.h"
#include "device/witmotion/frame_parser.h"

namespace ballcloth::device {
namespace {

std::vector<wit::Frame> parse(const std::vector<std::uint8_t>& bytes) {
  wit::FrameParser parser;
  auto frames = parser.feed(bytes);
  EXPECT_EQ(parser.stats().discardedBytes, 0u);
  return frames;
}

void feed(WitmotionImuSim& imu, const wit::Command& c) { imu.feed(c); }

TEST(WitmotionImuSim, EmitsOrderedFrameSetsAtTheRate) {
  WitmotionImuSim imu(model::Params{}, ImuModel{}, 50.0);
  std::vector<std::uint8_t> out;
  for (int i = 0; i < 1000; ++i) imu.advance(0.001, {2048, 2048}, out);  // 1 s in 1 ms steps
  const auto frames = parse(out);
  ASSERT_EQ(frames.size(), 150u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].type, wit::frame_type::kAcceleration + i % 3) << i;
  }
  // Level and at rest: 1 g up in the body frame, no rotation, 25 degC.
  EXPECT_NEAR(frames[0].vector().z(), 1.0, 1.0 / 2048);
  EXPECT_NEAR(frames[1].vector().norm(), 0.0, 1e-9);
  EXPECT_NEAR(frames[0].temperatureC(), 25.0, 0.01);
  EXPECT_NEAR(imu.timeToNextFrameS(), 0.02, 1e-9);
}

// The same heights through the servo calibration into a BallSimulator stepped by hand must give the
// same readings: the simulator already reports on the frames' resolution (2000/32768 deg/s,
// 16/32768 g, 180/32768 deg), so the frames carry its values unchanged.
TEST(WitmotionImuSim, ReadsTheBallModelAtTheServoHeights) {
  const double rate = 100.0;
  WitmotionImuSim imu(model::Params{}, ImuModel{}, rate);
  BallSimulator reference(model::Params{});
  const dxl::FingerCalibration f1{1}, f2{2};
  std::vector<std::uint8_t> out;
  std::vector<ImuReading> expected;
  for (int k = 1; k <= 200; ++k) {
    const double t = k / rate;
    const std::array<std::int32_t, 2> ticks{f1.toTicks(8.0 * std::sin(2 * M_PI * 0.5 * t)),
                                            f2.toTicks(8.0 * std::cos(2 * M_PI * 0.5 * t) - 8.0)};
    imu.advance(1.0 / rate, ticks, out);
    ASSERT_TRUE(reference.step(1.0 / rate, {f1.toMm(ticks[0]), f2.toMm(ticks[1])}));
    expected.push_back(reference.readImu());
  }
  const auto frames = parse(out);
  ASSERT_EQ(frames.size(), 3 * expected.size());
  double maxGyro = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Eigen::Vector3d acc = frames[3 * i].vector();
    const Eigen::Vector3d gyro = frames[3 * i + 1].vector();
    const Eigen::Vector3d angles = frames[3 * i + 2].vector();
    EXPECT_LE((acc - expected[i].accG).cwiseAbs().maxCoeff(), 1e-12) << i;
    EXPECT_LE((gyro - expected[i].gyroDps).cwiseAbs().maxCoeff(), 1e-12) << i;
    EXPECT_LE((angles - expected[i].anglesDeg).cwiseAbs().maxCoeff(), 1e-12) << i;
    maxGyro = std::max(maxGyro, expected[i].gyroDps.norm());
  }
  EXPECT_GT(maxGyro, 10.0);  // the ball really rolled
  EXPECT_EQ(imu.stats().modelFailures, 0u);
}

TEST(WitmotionImuSim, OnThePhysicsBenchItReadsThePhysicsBall) {
  const double rate = 50.0;
  const BenchModel physics = *benchPreset("physics");
  WitmotionImuSim imu(model::Params{}, ImuModel{}, rate, {}, physics);
  BallSimulator reference(std::make_unique<PhysicsPlant>(model::Params{}, physics.physics),
                          ImuModel{});
  const dxl::FingerCalibration f1{1}, f2{2};
  std::vector<std::uint8_t> out;
  std::vector<ImuReading> expected;
  for (int k = 1; k <= 50; ++k) {
    const double t = k / rate;
    const std::array<std::int32_t, 2> ticks{f1.toTicks(6.0 * std::sin(2 * M_PI * 0.5 * t)),
                                            f2.toTicks(0.0)};
    imu.advance(1.0 / rate, ticks, out);
    ASSERT_TRUE(reference.step(1.0 / rate, {f1.toMm(ticks[0]), f2.toMm(ticks[1])}));
    expected.push_back(reference.readImu());
  }
  ASSERT_TRUE(imu.ball().truth().cloth) << "the physics plant";
  const auto frames = parse(out);
  ASSERT_EQ(frames.size(), 3 * expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    // The same plant stepped the same way: the same readings, up to the wire's quantisation.
    const Eigen::Vector3d gyro = frames[3 * i + 1].vector();
    EXPECT_LE((gyro - expected[i].gyroDps).cwiseAbs().maxCoeff(), 0.5 * 2000.0 / 32768 + 1e-12)
        << i;
  }
  EXPECT_GT(expected.back().gyroDps.norm() + expected[25].gyroDps.norm(), 1.0);  // it rolled
  EXPECT_EQ(imu.stats().modelFailures, 0u);
}

TEST(WitmotionImuSim, ChangesRateOnlyWhileUnlocked) {
  WitmotionImuSim imu(model::Params{}, ImuModel{}, 50.0);
  std::vector<std::uint8_t> out;
  feed(imu, wit::outputRateCommand(wit::OutputRate::k200Hz));
  EXPECT_EQ(imu.rateHz(), 50.0);
  // Garbage, then a command split over two chunks.
  const std::vector<std::uint8_t> garbage{0x00, 0xFF, 0x13, 0xAA, 0xFF};
  imu.feed(garbage);
  const auto unlock = wit::unlockCommand();
  imu.feed(std::span<const std::uint8_t>(unlock).first(2));
  imu.feed(std::span<const std::uint8_t>(unlock).subspan(2));
  feed(imu, wit::outputRateCommand(wit::OutputRate::k200Hz));
  EXPECT_EQ(imu.rateHz(), 200.0);
  for (int i = 0; i < 1000; ++i) imu.advance(0.001, {2048, 2048}, out);
  EXPECT_NEAR(static_cast<double>(parse(out).size()) / 3.0, 200.0, 1.0);
  // The unlock lasts 10 s.
  out.clear();
  for (int i = 0; i < 11; ++i) imu.advance(1.0, {2048, 2048}, out);
  feed(imu, wit::outputRateCommand(wit::OutputRate::k10Hz));
  EXPECT_EQ(imu.rateHz(), 200.0);
}

TEST(WitmotionImuSim, SkipsAheadAfterAStallInsteadOfBursting) {
  WitmotionImuSim imu(model::Params{}, ImuModel{}, 50.0);
  std::vector<std::uint8_t> out;
  imu.advance(5.0, {2048, 2048}, out);
  EXPECT_LE(out.size(), 2 * 3 * wit::kFrameSize);
}

TEST(WitmotionImuSim, RefusesBadOptions) {
  EXPECT_THROW(WitmotionImuSim(model::Params{}, ImuModel{}, 0.0), std::invalid_argument);
  EXPECT_THROW(WitmotionImuSim(model::Params{}, ImuModel{}, 5000.0), std::invalid_argument);
  ImuModel bad;
  bad.rollingEfficiency = 0.0;
  EXPECT_THROW(WitmotionImuSim(model::Params{}, bad, 50.0), std::invalid_argument);
  dxl::FingertipCalibration sameIds;
  sameIds.fingers[1].servoId = 1;
  EXPECT_THROW(WitmotionImuSim(model::Params{}, ImuModel{}, 50.0, sameIds), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device

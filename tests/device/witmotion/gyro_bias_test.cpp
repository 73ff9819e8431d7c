// The rest measurement against readings made up with a known mean and spread: the bias and the
// standard deviation come back to rounding, the tilt matches the closed form of gravity in a tilted
// frame, and a moved ball or a silent IMU is refused with a message that says which.
#include "device/witmotion/gyro_bias.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

namespace ballcloth::device::wit {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// 100 readings at 50 Hz from t = 0.02 s, gyro = bias +- spread alternating on every axis (mean
// exactly bias, sample std spread * sqrt(n / (n - 1))), gravity up.
std::vector<RestReading> restReadings(const Eigen::Vector3d& bias, double spread) {
  std::vector<RestReading> r;
  for (int k = 0; k < 100; ++k) {
    const double s = (k % 2 == 0) ? spread : -spread;
    r.push_back({0.02 * (k + 1), bias + Eigen::Vector3d::Constant(s), {0, 0, 1}});
  }
  return r;
}

TEST(RestMeasurement, GivesTheMeanAndTheSpreadOfTheGyro) {
  const Eigen::Vector3d bias(0.5, -0.3, 0.2);
  const auto readings = restReadings(bias, 0.05);
  const RestResult r = analyseRest(readings, 0.0, 2.0);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.samples, 100);
  EXPECT_NEAR((r.biasDps - bias).norm(), 0.0, 1e-12);
  const double expectedStd = 0.05 * std::sqrt(100.0 / 99.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.stdDps[i], expectedStd, 1e-12);
  EXPECT_NEAR(r.tilt.rollDeg, 0.0, 1e-12);
  EXPECT_NEAR(r.tilt.pitchDeg, 0.0, 1e-12);
}

TEST(RestMeasurement, TiltIsTheRollAndPitchThatTurnGravityIntoTheReading) {
  for (const auto& [roll, pitch] :
       {std::pair{3.0, -2.0}, std::pair{-10.0, 25.0}, std::pair{0.0, 0.5}}) {
    // Sensor -> base = Ry(pitch) Rx(roll); gravity's reaction "up" seen in the sensor frame.
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(pitch * kDeg, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll * kDeg, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const Tilt t = tiltFromGravity(R.transpose() * Eigen::Vector3d::UnitZ());
    EXPECT_NEAR(t.rollDeg, roll, 1e-9);
    EXPECT_NEAR(t.pitchDeg, pitch, 1e-9);
  }
}

TEST(RestMeasurement, RefusesWhenTheBallTurned) {
  auto readings = restReadings({0.5, -0.3, 0.2}, 0.05);
  for (int k = 40; k < 50; ++k) readings[k].gyroDps.z() += 30.0;  // a finger moved for 0.2 s
  const RestResult r = analyseRest(readings, 0.0, 2.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("the ball moved"), std::string::npos) << r.error;
}

TEST(RestMeasurement, RefusesWhenGravityTurnedInTheSensor) {
  auto readings = restReadings({0, 0, 0}, 0.01);
  for (int k = 50; k < 100; ++k) readings[k].accG = {std::sin(3 * kDeg), 0, std::cos(3 * kDeg)};
  const RestResult r = analyseRest(readings, 0.0, 2.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("gravity turned"), std::string::npos) << r.error;
}

TEST(RestMeasurement, RefusesWhenTheImuStoppedMidway) {
  auto readings = restReadings({0, 0, 0}, 0.01);
  readings.erase(readings.begin() + 30, readings.begin() + 70);  // 0.8 s of silence from 0.6 s
  const RestResult r = analyseRest(readings, 0.0, 2.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("stopped sending for 0.82 s at 0.60 s"), std::string::npos) << r.error;
}

TEST(RestMeasurement, RefusesWhenTheImuStoppedBeforeTheEnd) {
  auto readings = restReadings({0, 0, 0}, 0.01);
  readings.resize(50);  // silent for the second half
  const RestResult r = analyseRest(readings, 0.0, 2.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("stopped sending 1.00 s into the measurement"), std::string::npos)
      << r.error;
}

TEST(RestMeasurement, RefusesTooFewReadings) {
  auto readings = restReadings({0, 0, 0}, 0.01);
  readings.resize(5);
  const RestResult r = analyseRest(readings, 0.0, 0.1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("only 5 IMU readings"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace ballcloth::device::wit

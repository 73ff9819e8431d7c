#include "device/run/ball_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/orientation.h"

namespace ballcloth::device {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

Sample imuSample(double tS, const Eigen::Vector3d& gyroDps,
                 const Eigen::Vector3d& anglesDeg = Eigen::Vector3d::Zero()) {
  Sample s;
  s.tS = tS;
  s.hasImu = true;
  s.gyroDps = gyroDps;
  s.accG = {0, 0, 1};
  s.anglesDeg = anglesDeg;
  return s;
}

// The first sample starts the estimate where the IMU's own angles and the caller's Xce0 put it;
// from there a constant body rate turns the ball as exp(omega t) does in closed form, whatever the
// angles of the later samples say.
TEST(BallEstimator, StartsFromTheImuAnglesAndIntegratesTheGyroExactly) {
  BallEstimator e(30.0);
  EXPECT_FALSE(e.started());
  EXPECT_EQ(e.orientation().coeffs(), Eigen::Quaterniond::Identity().coeffs());
  const Eigen::Vector3d anglesDeg(4.0, -7.0, 120.0);
  const Eigen::Vector2d Xce0(1.5, -2.0);
  ASSERT_TRUE(e.add(imuSample(0.25, {0, 0, 0}, anglesDeg), Xce0));
  const Eigen::Quaterniond Q0 = model::quaternionFromRollPitchYaw(anglesDeg * kRadPerDeg);
  EXPECT_LT(e.orientation().angularDistance(Q0), 1e-15);
  EXPECT_EQ(e.contactEstimate(), Xce0);
  const Eigen::Vector3d gyroDps(3.0, -20.0, 9.0);
  for (int i = 1; i <= 400; ++i) {
    ASSERT_TRUE(e.add(imuSample(0.25 + i * 0.005, gyroDps, {90, 0, 0}), {7, 7}));
  }
  const Eigen::Vector3d w = gyroDps * kRadPerDeg;
  const Eigen::Quaterniond expected =
      Q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * 2.0, w.normalized()));
  EXPECT_LT(e.orientation().angularDistance(expected), 1e-12);
  EXPECT_DOUBLE_EQ(e.lastTS(), 0.25 + 400 * 0.005);
}

// Level start, rolling about the base y axis: the contact point moves along +x at R w
// (docs/model.md section 5).
TEST(BallEstimator, DeadReckonsTheContactPoint) {
  const double R = 30.0, wDps = 12.0;
  BallEstimator e(R);
  for (int i = 0; i <= 200; ++i) e.add(imuSample(i * 0.01, {0, wDps, 0}), {0.5, 0.0});
  EXPECT_NEAR(e.contactEstimate().x(), 0.5 + R * wDps * kRadPerDeg * 2.0, 1e-12);
  EXPECT_NEAR(e.contactEstimate().y(), 0.0, 1e-12);
}

// A pause in the stream longer than kMaxStepS, or a step back in time, is not integrated; the
// next regular step is.
TEST(BallEstimator, GapsAndStepsBackHoldTheEstimate) {
  BallEstimator e(30.0);
  e.add(imuSample(0.0, {0, 0, 0}), {0, 0});
  e.add(imuSample(0.01, {0, 0, 100.0}), {0, 0});
  const Eigen::Quaterniond before = e.orientation();
  EXPECT_FALSE(e.add(imuSample(0.01 + BallEstimator::kMaxStepS + 0.01, {0, 0, 100.0}), {0, 0}));
  EXPECT_EQ(e.orientation().coeffs(), before.coeffs());
  EXPECT_FALSE(e.add(imuSample(0.2, {0, 0, 100.0}), {0, 0}));
  EXPECT_EQ(e.orientation().coeffs(), before.coeffs());
  EXPECT_DOUBLE_EQ(e.lastTS(), 0.2);
  // 0.2 -> 0.2 + kMaxStepS: the longest step that is still integrated.
  EXPECT_TRUE(e.add(imuSample(0.2 + BallEstimator::kMaxStepS, {0, 0, 100.0}), {0, 0}));
  EXPECT_NEAR(e.orientation().angularDistance(before), 100.0 * kRadPerDeg * 0.5, 1e-12);
}

TEST(BallEstimator, IgnoresSamplesWithoutImuAndRestartsAfterReset) {
  BallEstimator e(30.0);
  Sample servoOnly = imuSample(0.0, {0, 0, 50.0}, {10, 0, 0});
  servoOnly.hasImu = false;
  EXPECT_FALSE(e.add(servoOnly, {3, 3}));
  EXPECT_FALSE(e.started());
  e.add(imuSample(1.0, {0, 0, 0}, {0, 0, 30.0}), {1, 1});
  e.add(imuSample(1.01, {0, 0, 50.0}), {1, 1});
  e.reset();
  EXPECT_FALSE(e.started());
  EXPECT_EQ(e.contactEstimate(), Eigen::Vector2d::Zero());
  e.add(imuSample(0.5, {0, 0, 0}, {0, 0, -30.0}), {2, 2});
  EXPECT_NEAR(model::rollPitchYawFromQuaternion(e.orientation()).z(), -30.0 * kRadPerDeg, 1e-15);
  EXPECT_EQ(e.contactEstimate(), Eigen::Vector2d(2, 2));
}

// Angles the IMU did not give (NaN) start the estimate level rather than poisoning it.
TEST(BallEstimator, StartsLevelWithoutAngles) {
  BallEstimator e(30.0);
  e.add(imuSample(0.0, {0, 0, 0}, {std::nan(""), 0, 0}), {0, 0});
  EXPECT_EQ(e.orientation().coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

TEST(BallEstimator, RefusesABadRadius) {
  EXPECT_THROW(BallEstimator(0.0), std::invalid_argument);
  EXPECT_THROW(BallEstimator(-30.0), std::invalid_argument);
  EXPECT_THROW(BallEstimator(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace ballcloth::device

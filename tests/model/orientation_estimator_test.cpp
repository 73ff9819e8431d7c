#include "model/orientation_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace ballcloth::model {
namespace {

// The accelerometer of a ball at rest in orientation Q: "up" seen from the body.
Eigen::Vector3d restingAccel(const Eigen::Quaterniond& Q) {
  return Q.conjugate() * Eigen::Vector3d::UnitZ();
}

double tiltRad(const Eigen::Quaterniond& Q, const Eigen::Quaterniond& truth) {
  const Eigen::Vector3d a = Q.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d b = truth.conjugate() * Eigen::Vector3d::UnitZ();
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Gain 0 is pure gyro integration: a constant body rate gives exactly the rotation
// exp(omega T) of Eigen's AngleAxis, whatever the accelerometer says.
TEST(OrientationEstimator, ConstantRateGivesExactRotation) {
  const Eigen::Vector3d omega(0.4, -0.9, 0.25);
  const Eigen::Quaterniond Q0(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  OrientationEstimator gyroOnly({}, Q0);
  OrientationEstimator ignoringAccel({}, Q0);
  const double dt = 0.005;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(gyroOnly.update(omega, dt));
    ASSERT_TRUE(ignoringAccel.update(omega, Eigen::Vector3d(0.3, 0.2, 0.9), dt));
  }
  const Eigen::Quaterniond expected =
      Q0 * Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * n * dt, omega.normalized()));
  EXPECT_LT(gyroOnly.orientation().angularDistance(expected), 1e-12);
  EXPECT_LT(ignoringAccel.orientation().angularDistance(expected), 1e-12);
  EXPECT_LT((gyroOnly.lastOmegaBase() - gyroOnly.orientation() * omega).norm(), 1e-12);
}

// A wrong initial tilt decays to the accelerometer's gravity, about exp(-kP t), and the heading,
// which gravity cannot see, is left alone.
TEST(OrientationEstimator, TiltCorrectionPullsAWrongTiltBack) {
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));  // heading only
  const Eigen::Quaterniond wrong =
      truth * Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 0.3, 0).normalized()));
  const double kP = 2.0, dt = 0.01;
  OrientationEstimator filter({kP}, wrong);
  EXPECT_NEAR(tiltRad(filter.orientation(), truth), 0.5, 1e-12);
  double tiltAt1s = 0.0;
  for (int i = 1; i <= 500; ++i) {
    ASSERT_TRUE(filter.update(Eigen::Vector3d::Zero(), restingAccel(truth), dt));
    if (i == 100) tiltAt1s = tiltRad(filter.orientation(), truth);
  }
  // The error rate is kP sin(tilt): from 0.5 rad, tan(tilt/2) decays exactly as exp(-kP t).
  EXPECT_NEAR(std::tan(tiltAt1s / 2), std::tan(0.25) * std::exp(-kP * 1.0), 2e-3);
  EXPECT_LT(tiltRad(filter.orientation(), truth), 1e-4);
  EXPECT_NEAR(filter.lastTiltErrorRad(), tiltRad(filter.orientation(), truth), 1e-3);
  // The correction turns about horizontal axes only, so the estimate keeps the heading it had.
  const Eigen::Vector3d bodyXEstimate = filter.orientation() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d bodyXWrong = wrong * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(bodyXEstimate.y(), bodyXEstimate.x()),
              std::atan2(bodyXWrong.y(), bodyXWrong.x()), 0.15);
}

// Rolling while corrected: the estimate follows the truth through motion and the tilt stays small
// with a noisy gyro that pure integration would let drift.
TEST(OrientationEstimator, KeepsTiltBoundedWithABiasedGyro) {
  const Eigen::Vector3d bias(0.02, -0.015, 0.0);  // rad/s, about 1 deg/s
  const Eigen::Vector3d omega(0.3, 0.0, 0.0);
  const double dt = 0.02;
  OrientationEstimator pure;
  OrientationEstimator corrected({1.0, 0.05});
  Eigen::Quaterniond truth = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 6000; ++i) {  // 120 s
    const Eigen::Vector3d gyro = omega + bias;
    pure.update(gyro, restingAccel(truth), dt);
    corrected.update(gyro, restingAccel(truth), dt);
    truth = (truth * Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * dt, omega.normalized())))
                .normalized();
  }
  EXPECT_GT(tiltRad(pure.orientation(), truth), 0.3);  // 0.025 rad/s of bias for 120 s
  EXPECT_LT(tiltRad(corrected.orientation(), truth), 0.01);
  // The integral term has learned most of the horizontal bias seen in the rolling body.
  EXPECT_GT(corrected.gyroBiasEstimate().dot(bias) / bias.squaredNorm(), 0.5);
}

TEST(OrientationEstimator, IgnoresAccelerationOutsideTheWindow) {
  const Eigen::Quaterniond wrong(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  OrientationEstimator filter({5.0}, wrong);
  for (int i = 0; i < 100; ++i) {
    filter.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 3.0), 0.01);  // a shock
    filter.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01);     // free fall
  }
  EXPECT_LT(filter.orientation().angularDistance(wrong), 1e-15);
}

TEST(OrientationEstimator, RefusesBadGainsAndSamples) {
  EXPECT_THROW(OrientationEstimator({-1.0}), std::invalid_argument);
  EXPECT_THROW(OrientationEstimator({1.0, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(OrientationEstimator({1.0, 0.0, 1.2, 1.1}), std::invalid_argument);
  OrientationEstimator filter({1.0});
  EXPECT_FALSE(filter.update(Eigen::Vector3d(1, 0, 0), -0.01));
  EXPECT_FALSE(filter.update(Eigen::Vector3d(1, 0, 0), std::nan("")));
  EXPECT_FALSE(filter.update(Eigen::Vector3d(INFINITY, 0, 0), Eigen::Vector3d(0, 0, 1), 0.01));
  EXPECT_LT(filter.orientation().angularDistance(Eigen::Quaterniond::Identity()), 1e-300);
  filter.update(Eigen::Vector3d(1, 0, 0), 0.1);
  filter.reset();
  EXPECT_LT(filter.orientation().angularDistance(Eigen::Quaterniond::Identity()), 1e-300);
}

}  // namespace
}  // namespace ballcloth::model

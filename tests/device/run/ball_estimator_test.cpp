#include "device/run/ball_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "device/simulation/ball_simulator.h"
#include "model/orientation.h"

namespace ballcloth::device {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

model::Params withRadius(double R) {
  model::Params p;
  p.R = R;
  return p;
}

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
  BallEstimator e(withRadius(30.0));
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
  BallEstimator e(withRadius(R));
  for (int i = 0; i <= 200; ++i) e.add(imuSample(i * 0.01, {0, wDps, 0}), {0.5, 0.0});
  EXPECT_NEAR(e.contactEstimate().x(), 0.5 + R * wDps * kRadPerDeg * 2.0, 1e-12);
  EXPECT_NEAR(e.contactEstimate().y(), 0.0, 1e-12);
}

// A pause in the stream longer than kMaxStepS, or a step back in time, is not integrated; the
// next regular step is.
TEST(BallEstimator, GapsAndStepsBackHoldTheEstimate) {
  BallEstimator e(withRadius(30.0));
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
  BallEstimator e(withRadius(30.0));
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
  BallEstimator e(withRadius(30.0));
  e.add(imuSample(0.0, {0, 0, 0}, {std::nan(""), 0, 0}), {0, 0});
  EXPECT_EQ(e.orientation().coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

TEST(BallEstimator, RefusesABadRadius) {
  EXPECT_THROW(BallEstimator(withRadius(0.0)), std::invalid_argument);
  EXPECT_THROW(BallEstimator(withRadius(-30.0)), std::invalid_argument);
  EXPECT_THROW(BallEstimator(withRadius(std::nan(""))), std::invalid_argument);
  EXPECT_THROW(BallEstimator(model::Params{}, 0.0), std::invalid_argument);
}

// The three contact estimates against the simulated ball's own contact point (its truth), on a
// ball that rolls 90 % of its contact path and a bench whose cloth triangle is 4 mm larger than
// the planner believes: the gyro's estimate comes out short by the slip, the kinematic one off by
// what the geometry gets wrong, and the fused one within both of them; the slip indicator (gyro
// path over kinematic path) reads the roll efficiency.
TEST(BallEstimator, ThreeEstimatesOfASlippingBallAgainstItsTruth) {
  const model::Params planner;
  model::Params bench = planner;
  bench.A += 4.0;
  ImuModel imu;
  imu.rollEfficiency = 0.9;
  imu.gyroNoiseDps = 0.3;
  const auto heights = [](double t) {
    return Eigen::Vector2d(12.0 * std::cos(std::numbers::pi * t),
                           12.0 * std::sin(std::numbers::pi * t + 0.5));
  };
  BallSimulator ball(bench, imu, heights(0.0));
  BallEstimator e(planner);
  const double dt = 0.02;
  double gyroPath = 0.0, kinematicPath = 0.0;
  double errorGyro = 0.0, errorKinematic = 0.0, errorFused = 0.0;
  long n = 0;
  for (int i = 0; i <= 1000; ++i) {  // 20 s, ten cycles of the contact point
    const double t = i * dt;
    if (i > 0) {
      for (int k = 1; k <= 20; ++k) ASSERT_TRUE(ball.step(dt / 20, heights(t - dt + k * dt / 20)));
    }
    const ImuReading r = ball.readImu();
    Sample s;
    s.tS = t;
    s.zMm = heights(t);
    s.hasImu = true;
    s.gyroDps = r.gyroDps;
    s.accG = r.accG;
    s.anglesDeg = r.anglesDeg;
    e.add(s, ball.contactMm());
    gyroPath += e.lastSteps().gyroMm;
    kinematicPath += e.lastSteps().kinematicMm;
    EXPECT_TRUE(e.kinematicMeasured());
    if (t >= 10.0) {
      const Eigen::Vector2d truth = ball.contactMm();
      errorGyro += (e.contact(ContactEstimate::kGyro) - truth).norm();
      errorKinematic += (e.contact(ContactEstimate::kKinematic) - truth).norm();
      errorFused += (e.contact(ContactEstimate::kFused) - truth).norm();
      ++n;
    }
  }
  errorGyro /= n;
  errorKinematic /= n;
  errorFused /= n;
  std::printf(
      "[figure] mean error from the truth: gyro %.3f, kinematic %.3f, fused %.3f mm; "
      "slip indicator %.4f\n",
      errorGyro, errorKinematic, errorFused, gyroPath / kinematicPath);
  EXPECT_EQ(e.contactEstimate(), e.contact(ContactEstimate::kGyro));
  EXPECT_EQ(e.kinematicContact(), e.contact(ContactEstimate::kKinematic));
  EXPECT_EQ(e.fusedContact(), e.contact(ContactEstimate::kFused));
  EXPECT_GT(errorGyro, 0.5);  // a tenth of the path goes missing, and the start error stays
  EXPECT_LT(errorKinematic, 0.5 * errorGyro);
  EXPECT_LT(errorFused, 0.5 * errorGyro);
  EXPECT_LT(errorFused, errorKinematic + 0.1);
  // The bench's larger cloth changes the path a little, which the slip indicator carries.
  EXPECT_NEAR(gyroPath / kinematicPath, 0.9, 0.03);
}

// A sample whose heights have no equilibrium holds the kinematic contact, runs the fused one on
// the gyro and moves neither path of the slip indicator.
TEST(BallEstimator, HeightsWithoutAnEquilibriumHoldTheKinematicContact) {
  BallEstimator e(model::Params{});
  Sample s = imuSample(0.0, {0, 0, 0});
  s.zMm = {2, 1};
  e.add(s, {0, 0});
  ASSERT_TRUE(e.kinematicMeasured());
  const Eigen::Vector2d Xck = e.kinematicContact();
  EXPECT_EQ(e.fusedContact(), Xck);
  s = imuSample(0.02, {0, 20.0, 0});
  s.zMm = {60, 0};  // slack
  e.add(s, {0, 0});
  EXPECT_FALSE(e.kinematicMeasured());
  EXPECT_EQ(e.kinematicMisses(), 1);
  EXPECT_EQ(e.kinematicContact(), Xck);
  const Eigen::Vector2d gyroStep(30.0 * 20.0 * kRadPerDeg * 0.02, 0.0);
  EXPECT_LT((e.fusedContact() - (Xck + gyroStep)).norm(), 1e-12);
  EXPECT_EQ(e.lastSteps().gyroMm, 0.0);
  EXPECT_EQ(e.lastSteps().kinematicMm, 0.0);
}

}  // namespace
}  // namespace ballcloth::device

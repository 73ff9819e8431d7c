#include "model/dead_reckoning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/orbit.h"
#include "model/rolling.h"

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;

Orbit lissajous() {
  Orbit o;
  o.type = OrbitType::kLissajous;
  o.param = 1.5;
  o.amplitudeMm = 10.0;
  o.fHz = 0.5;
  return o;
}

// Round trip: planned Xc -> rolling ball (orientation) -> body-frame gyro of each IMU period ->
// dead-reckoned Xce. With the gyro reporting the period's mean rate (what an IMU that integrates
// internally reports) the chain is exact, so Xce reproduces Xc to rounding.
TEST(DeadReckoning, RoundTripReproducesThePlannedContact) {
  const double R = 30.0, dt = 0.02;
  for (const Orbit& o : {lissajous(), Orbit{OrbitType::kCircle, 0.0, 18.0, 0.5}}) {
    RollingBall ball(R, o.at(0.0));
    DeadReckoner reckoner(R, {}, Eigen::Quaterniond::Identity(), o.at(0.0));
    double worst = 0.0;
    for (int i = 1; i <= 3000; ++i) {  // 60 s, 30 revolutions
      const Eigen::Quaterniond before = ball.orientation();
      const Eigen::Vector3d rotation = ball.rollTo(o.at(i * dt));
      const Eigen::Vector3d gyroBody = before.conjugate() * (rotation / dt);
      ASSERT_TRUE(reckoner.update(gyroBody, dt));
      worst = std::max(worst, (reckoner.contactEstimate() - o.at(i * dt)).norm());
    }
    EXPECT_LT(worst, 1e-9) << toString(o.type);
    EXPECT_LT(reckoner.orientation().angularDistance(ball.orientation()), 1e-10);
  }
}

// With a gyro sampled at the start of each period instead (the simulated hand's point samples), the
// dead reckoning is first order in dt: halving dt halves the error.
TEST(DeadReckoning, PointSampledGyroConvergesFirstOrder) {
  // End mid-revolution: over a whole period the periodic velocity would cancel the leading error.
  const double R = 30.0, C = 18.0, f = 0.5, T = 1.3;
  const Orbit o{OrbitType::kCircle, 0.0, C, f};
  double previous = 0.0;
  for (int steps : {200, 400, 800, 1600}) {
    const double dt = T / steps;
    DeadReckoner reckoner(R, {}, Eigen::Quaterniond::Identity(), o.at(0.0));
    for (int i = 0; i < steps; ++i) {
      const double t = i * dt;
      const Eigen::Vector3d omegaBase = omegaFromContactVelocity(o.velocityAt(t), R);
      const Eigen::Vector3d gyroBody = circleRollingOrientation(R, C, f, t).conjugate() * omegaBase;
      reckoner.update(gyroBody, dt);
    }
    const double error = (reckoner.contactEstimate() - o.at(T)).norm();
    if (previous > 0.0) {
      EXPECT_NEAR(std::log2(previous / error), 1.0, 0.1) << "steps=" << steps;
    }
    previous = error;
  }
  EXPECT_LT(previous, 0.1);  // mm after 1.3 s at 1230 Hz
}

// The gyro reads the body frame. With the ball turned a quarter about +y, body x points down and
// body z along base +x: a rate about body x is a spin about the vertical and must leave Xce alone.
TEST(DeadReckoning, RotatesTheGyroIntoTheBaseFrame) {
  const double R = 30.0, dt = 0.01;
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()));
  DeadReckoner reckoner(R, {}, tilted);
  for (int i = 0; i < 100; ++i) reckoner.update(Eigen::Vector3d(1.0, 0.0, 0.0), dt);
  EXPECT_NEAR(reckoner.contactEstimate().norm(), 0.0, 1e-12);
  // Body z is base +x: turning about it rolls the ball towards -y (dYc = -R omega_x dt).
  DeadReckoner second(R, {}, tilted);
  second.update(Eigen::Vector3d(0.0, 0.0, 0.5), dt);
  EXPECT_NEAR(second.contactEstimate().x(), 0.0, 1e-12);
  EXPECT_NEAR(second.contactEstimate().y(), -R * 0.5 * dt, 1e-12);
}

TEST(DeadReckoning, RejectsBadSamplesAndRadius) {
  EXPECT_THROW(DeadReckoner(0.0), std::invalid_argument);
  EXPECT_THROW(DeadReckoner(30.0, {-1.0}), std::invalid_argument);
  DeadReckoner reckoner(30.0);
  EXPECT_FALSE(reckoner.update(Eigen::Vector3d(std::nan(""), 0, 0), 0.02));
  EXPECT_FALSE(reckoner.update(Eigen::Vector3d(1, 0, 0), 0.0));
  EXPECT_FALSE(reckoner.update(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, INFINITY), 0.02));
  EXPECT_EQ(reckoner.contactEstimate(), Eigen::Vector2d::Zero());
  EXPECT_TRUE(reckoner.update(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), 0.02));
  EXPECT_NEAR(reckoner.contactEstimate().y(), -30.0 * 0.02, 1e-12);
}

}  // namespace
}  // namespace ballcloth::model

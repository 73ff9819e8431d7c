#include "model/rolling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/orientation.h"

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector2d circle(double C, double f, double t) {
  return {C * std::cos(2 * kPi * f * t), -C * std::sin(2 * kPi * f * t)};
}

// docs/model.md section 6, per revolution: angle 2 pi (sqrt(C^2 + R^2)/R - 1) about
// (C, 0, R)/sqrt(C^2 + R^2) for a revolution that starts at t = 0.
Eigen::Quaterniond modelRevolution(double R, double C, int revolutions) {
  const double dtheta = 2 * kPi * (std::hypot(C, R) / R - 1.0);
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(revolutions * dtheta, Eigen::Vector3d(C, 0.0, R).normalized()));
}

// A second, independent integrator: classical RK4 on dQ/dt = 1/2 (0, omega(t)) * Q in quaternion
// components, omega from the closed-form velocity of the circle.
Eigen::Quaterniond rk4Circle(double R, double C, double f, double t1, int steps) {
  const auto omega = [&](double t) {
    const Eigen::Vector2d v(-2 * kPi * f * C * std::sin(2 * kPi * f * t),
                            -2 * kPi * f * C * std::cos(2 * kPi * f * t));
    return omegaFromContactVelocity(v, R);
  };
  const auto rhs = [&](double t, const Eigen::Vector4d& q) {
    const Eigen::Quaterniond Q(q(0), q(1), q(2), q(3));
    const Eigen::Vector3d w = omega(t);
    const Eigen::Quaterniond d = Eigen::Quaterniond(0.0, w.x(), w.y(), w.z()) * Q;
    return Eigen::Vector4d(0.5 * d.w(), 0.5 * d.x(), 0.5 * d.y(), 0.5 * d.z());
  };
  Eigen::Vector4d q(1, 0, 0, 0);
  const double h = t1 / steps;
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    const Eigen::Vector4d k1 = rhs(t, q), k2 = rhs(t + h / 2, q + h / 2 * k1),
                          k3 = rhs(t + h / 2, q + h / 2 * k2), k4 = rhs(t + h, q + h * k3);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
}

TEST(Rolling, ConstraintBothWaysIsConsistent) {
  const double R = 30.0;
  const Eigen::Vector2d v(12.0, -7.0);
  const Eigen::Vector3d omega = omegaFromContactVelocity(v, R);
  EXPECT_DOUBLE_EQ(omega.z(), 0.0);
  EXPECT_NEAR((contactVelocityFromOmega(omega, R) - v).norm(), 0.0, 1e-14);
  // The definition itself: (dXc/dt, 0) = -omega x (0, 0, -R).
  const Eigen::Vector3d lhs = -omega.cross(Eigen::Vector3d(0, 0, -R));
  EXPECT_NEAR((lhs - Eigen::Vector3d(v.x(), v.y(), 0.0)).norm(), 0.0, 1e-14);
  // Spin about the vertical does not move the contact point.
  EXPECT_NEAR(contactVelocityFromOmega(Eigen::Vector3d(0, 0, 5.0), R).norm(), 0.0, 0.0);
  // Rolling towards +x turns the ball about +y.
  EXPECT_GT(rollingRotationVector(Eigen::Vector2d(1.0, 0.0), R).y(), 0.0);
}

// The closed form of the circle is checked against RK4 at many times, not only at whole turns.
TEST(Rolling, CircleClosedFormMatchesRk4) {
  for (double C : {2.0, 18.0, 45.0}) {
    for (double t : {0.3, 1.0, 2.0, 3.7}) {
      const Eigen::Quaterniond closed = circleRollingOrientation(30.0, C, 0.5, t);
      const Eigen::Quaterniond rk4 = rk4Circle(30.0, C, 0.5, t, 4000);
      EXPECT_LT(closed.angularDistance(rk4), 1e-10) << "C=" << C << " t=" << t;
    }
  }
}

struct CircleCase {
  double R;
  double C;
};

class RollingCircle : public ::testing::TestWithParam<CircleCase> {};

// Integrating the rolling constraint along the planned circle for one and several revolutions gives
// the closed-form axis and angle of docs/model.md section 6.
TEST_P(RollingCircle, IntegrationMatchesClosedFormAxisAndAngle) {
  const auto [R, C] = GetParam();
  const double f = 0.5;
  const auto path = [&](double t) { return circle(C, f, t); };
  for (int revolutions : {1, 3, 10}) {
    const double T = revolutions / f;
    const int steps = 20000 * revolutions;
    const Eigen::Quaterniond Q = integrateRolling(path, R, 0.0, T, steps);
    const Eigen::Quaterniond expected = modelRevolution(R, C, revolutions);
    // Measured error: 0.5 (C/R)^2 (2 pi / steps per turn)^2 rad per turn, 5e-8 (C/R)^2 here for
    // every C/R from 0.017 to 2.5; the bound allows twice that.
    EXPECT_LT(Q.angularDistance(expected), 1e-12 + 1e-7 * (C / R) * (C / R) * revolutions)
        << "R=" << R << " C=" << C << " revolutions=" << revolutions;
    EXPECT_NEAR(Q.norm(), 1.0, 1e-14);
  }
  // One revolution, as axis and angle, when the angle is below pi (so the log is unambiguous).
  const double dtheta = 2 * kPi * (std::hypot(C, R) / R - 1.0);
  if (dtheta < kPi) {
    const AxisAngle a = axisAngleFromQuaternion(integrateRolling(path, R, 0.0, 1.0 / f, 20000));
    EXPECT_NEAR(a.angleRad, dtheta, 1e-7);
    EXPECT_LT((a.axis - Eigen::Vector3d(C, 0.0, R).normalized()).norm(), 1e-6);
    EXPECT_NEAR(std::atan2(std::hypot(a.axis.x(), a.axis.y()), a.axis.z()), std::atan(C / R), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(SeveralRatios, RollingCircle,
                         ::testing::Values(CircleCase{30.0, 0.5}, CircleCase{30.0, 3.0},
                                           CircleCase{30.0, 10.0}, CircleCase{30.0, 18.0},
                                           CircleCase{30.0, 30.0}, CircleCase{10.0, 25.0}));

// Straight-segment rolling is second order: halving the step quarters the error.
TEST(Rolling, IntegrationIsSecondOrder) {
  const double R = 30.0, C = 18.0, f = 0.5;
  const auto path = [&](double t) { return circle(C, f, t); };
  const Eigen::Quaterniond exact = circleRollingOrientation(R, C, f, 1.3);
  double previous = 0.0;
  for (int steps : {100, 200, 400, 800}) {
    const double error = integrateRolling(path, R, 0.0, 1.3, steps).angularDistance(exact);
    if (previous > 0.0) {
      const double order = std::log2(previous / error);
      EXPECT_NEAR(order, 2.0, 0.05) << "steps=" << steps;
    }
    previous = error;
  }
}

// A straight path is rolled exactly in one step, and the ball comes back when the path does.
TEST(Rolling, StraightLineAndReturn) {
  const double R = 20.0;
  RollingBall ball(R);
  ball.rollTo(Eigen::Vector2d(R * kPi / 2, 0.0));  // a quarter turn about +y
  const Eigen::Quaterniond quarter(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()));
  EXPECT_LT(ball.orientation().angularDistance(quarter), 1e-14);
  // The body point that touched the cloth (body -z) now faces -x: the ball rolled towards +x.
  EXPECT_LT((ball.orientation() * Eigen::Vector3d(0, 0, -1) - Eigen::Vector3d(-1, 0, 0)).norm(),
            1e-14);
  ball.rollTo(Eigen::Vector2d::Zero());
  EXPECT_LT(ball.orientation().angularDistance(Eigen::Quaterniond::Identity()), 1e-14);
  EXPECT_EQ(ball.contact(), Eigen::Vector2d::Zero());
}

TEST(Rolling, BadInputIsRefused) {
  EXPECT_THROW(RollingBall(0.0), std::invalid_argument);
  EXPECT_THROW(RollingBall(-3.0), std::invalid_argument);
  EXPECT_THROW(RollingBall(std::nan("")), std::invalid_argument);
  const auto path = [](double) { return Eigen::Vector2d::Zero(); };
  EXPECT_THROW(integrateRolling(path, 30.0, 0.0, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(integrateRolling(path, 30.0, 0.0, INFINITY, 10), std::invalid_argument);
  EXPECT_THROW(circleRollingOrientation(0.0, 1.0, 1.0, 1.0), std::invalid_argument);
  try {
    RollingBall ball(-1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos);
  }
}

}  // namespace
}  // namespace ballcloth::model

#include "model/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace ballcloth::model {
namespace {

constexpr double kPi = std::numbers::pi;

// Distance between two rotations that ignores the quaternion sign: the angle of Q1 Q2^-1.
double rotationDistanceRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

// Eigen's AngleAxis is the independent reference for the exponential map.
TEST(Orientation, ExpMatchesAngleAxis) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double angle = 3.0 * (u(rng) + 1.0);  // 0 .. 6 rad, past pi too
    const Eigen::Quaterniond q = quaternionFromRotationVector(angle * axis);
    const Eigen::Quaterniond ref(Eigen::AngleAxisd(angle, axis));
    EXPECT_LT(rotationDistanceRad(q, ref), 1e-12);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  }
}

TEST(Orientation, ExpIsAccurateForTinyAngles) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  for (double angle : {0.0, 1e-300, 1e-12, 1e-8, 9.9e-5, 1e-4, 1.01e-4, 1e-3}) {
    const Eigen::Quaterniond q = quaternionFromRotationVector(angle * axis);
    // Reference: the series sin(x)/x to x^6 evaluated in long double.
    const long double h = 0.5L * angle;
    const long double s =
        0.5L * (1 - h * h / 6 + h * h * h * h / 120 - h * h * h * h * h * h / 5040);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(q.vec()(k), static_cast<double>(s * angle * axis(k)), 1e-18 + 1e-15 * angle);
    }
    EXPECT_NEAR(q.w(), std::cos(0.5 * angle), 1e-16);
  }
}

TEST(Orientation, LogInvertsExpUpToPi) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double angle = kPi * 0.5 * (u(rng) + 1.0) * 0.999999;
    const Eigen::Vector3d v = angle * axis;
    const Eigen::Quaterniond q = quaternionFromRotationVector(v);
    EXPECT_LT((rotationVectorFromQuaternion(q) - v).norm(), 1e-12);
    // -q is the same rotation.
    EXPECT_LT((rotationVectorFromQuaternion(Eigen::Quaterniond(-q.coeffs())) - v).norm(), 1e-12);
  }
  // Past pi the log returns the equivalent rotation the other way round.
  const Eigen::Vector3d v = (kPi + 0.5) * Eigen::Vector3d::UnitZ();
  EXPECT_LT((rotationVectorFromQuaternion(quaternionFromRotationVector(v)) -
             (-(kPi - 0.5)) * Eigen::Vector3d::UnitZ())
                .norm(),
            1e-12);
  EXPECT_LT(rotationVectorFromQuaternion(Eigen::Quaterniond::Identity()).norm(), 1e-300);
  const Eigen::Vector3d tiny(1e-14, -2e-14, 3e-15);
  EXPECT_LT((rotationVectorFromQuaternion(quaternionFromRotationVector(tiny)) - tiny).norm(),
            1e-28);
}

TEST(Orientation, AxisAngleOfIdentityIsZeroAboutZ) {
  const AxisAngle a = axisAngleFromQuaternion(Eigen::Quaterniond::Identity());
  EXPECT_EQ(a.angleRad, 0.0);
  EXPECT_EQ(a.axis, Eigen::Vector3d::UnitZ());
  const AxisAngle b = axisAngleFromQuaternion(
      Eigen::Quaterniond(Eigen::AngleAxisd(1.2, -Eigen::Vector3d::UnitX())));
  EXPECT_NEAR(b.angleRad, 1.2, 1e-14);
  EXPECT_LT((b.axis + Eigen::Vector3d::UnitX()).norm(), 1e-14);
}

// Body and base steps describe the same motion when omegaBase = Q omegaBody.
TEST(Orientation, BaseAndBodyStepsAgree) {
  const Eigen::Quaterniond Q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d omegaBody(0.3, -1.1, 0.4);
  const Eigen::Quaterniond viaBody = stepWithBodyOmega(Q, omegaBody, 0.02);
  const Eigen::Quaterniond viaBase = stepWithBaseOmega(Q, Q * omegaBody, 0.02);
  EXPECT_LT(rotationDistanceRad(viaBody, viaBase), 1e-14);
}

// A constant rate is integrated exactly whatever the step, and the quaternion stays unit over a
// million steps.
TEST(Orientation, ConstantRateIsExactAndStaysUnit) {
  const Eigen::Vector3d omega(0.2, -0.5, 1.3);  // rad/s
  const double dt = 1e-4;
  const int steps = 1000000;
  Eigen::Quaterniond Q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < steps; ++i) Q = stepWithBaseOmega(Q, omega, dt);
  EXPECT_NEAR(Q.norm(), 1.0, 1e-14);
  const double T = steps * dt;
  const Eigen::Quaterniond ref(Eigen::AngleAxisd(omega.norm() * T, omega.normalized()));
  // 10^6 roundings of ~1e-16 each accumulate like a random walk: 1e-10 rad is generous.
  EXPECT_LT(rotationDistanceRad(Q, ref), 1e-10);
}

}  // namespace
}  // namespace ballcloth::model

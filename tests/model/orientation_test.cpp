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

// Roll, pitch, yaw the way the IMU reports them. A small rotation of either sign about one base
// axis reads as that angle alone: x is roll, y pitch, z yaw. (Eigen's eulerAngles(2, 1, 0) reads a
// small negative yaw as yaw + 180 with roll and pitch near 180: the flip the plots showed.)
TEST(RollPitchYaw, SmallRotationsOfEitherSignAboutEachAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double angle : {1e-9, 0.01, 0.45, 2.5, -1e-9, -0.01, -0.45, -2.5}) {
      if (axis == 1 && std::abs(angle) > kPi / 2) continue;  // pitch stops at 90 deg
      SCOPED_TRACE(testing::Message() << "axis " << axis << " angle " << angle);
      const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)));
      Eigen::Vector3d expected = Eigen::Vector3d::Zero();
      expected[axis] = angle;
      EXPECT_LT((rollPitchYawFromQuaternion(q) - expected).norm(), 1e-15);
      EXPECT_LT((rollPitchYawFromQuaternion(Eigen::Quaterniond(-q.coeffs())) - expected).norm(),
                1e-15)
          << "q and -q are the same rotation";
    }
  }
  const Eigen::Quaterniond smallNegativeYaw(Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d eigenYpr = smallNegativeYaw.toRotationMatrix().eulerAngles(2, 1, 0);
  EXPECT_NEAR(std::abs(eigenYpr[0]), kPi - 0.05, 1e-12) << "Eigen's range, which we do not use";
}

// Rz(yaw) Ry(pitch) Rx(roll) composed from separate rotations gives back its three angles, and
// any rotation survives the round trip to the angles and back; the angles stay in the IMU's range.
TEST(RollPitchYaw, RoundTripOfCompositions) {
  auto compose = [](double roll, double pitch, double yaw) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  };
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(-0.3, 0.2, -0.1), Eigen::Vector3d(0.3, -0.2, 0.1),
        Eigen::Vector3d(3.0, -1.4, -3.1), Eigen::Vector3d(-2.0, 1.5, 2.9)}) {
    const Eigen::Quaterniond q = compose(rpy.x(), rpy.y(), rpy.z());
    EXPECT_LT((rollPitchYawFromQuaternion(q) - rpy).norm(), 1e-13) << rpy.transpose();
    EXPECT_LT(quaternionFromRollPitchYaw(rpy).angularDistance(q), 1e-15);
  }
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    // Random rotations, and products of small ones about different axes in either order.
    const Eigen::Quaterniond q =
        i % 2 == 0
            ? Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng))).normalized()
            : Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * u(rng), Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(0.1 * u(rng), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.1 * u(rng), Eigen::Vector3d::UnitY()));
    const Eigen::Vector3d rpy = rollPitchYawFromQuaternion(q);
    ASSERT_GT(rpy.x(), -kPi);
    ASSERT_LE(rpy.x(), kPi);
    ASSERT_GE(rpy.y(), -kPi / 2);
    ASSERT_LE(rpy.y(), kPi / 2);
    ASSERT_GT(rpy.z(), -kPi);
    ASSERT_LE(rpy.z(), kPi);
    EXPECT_LT(quaternionFromRollPitchYaw(rpy).angularDistance(q), 1e-12) << i;
    if (i % 2 == 1) {
      EXPECT_LT(rpy.cwiseAbs().maxCoeff(), 0.2) << "small stays small";
    }
  }
}

// Pitched straight up or down only one combination of roll and yaw is defined: roll reads 0 and
// yaw carries it, and the angles still give the same rotation back.
TEST(RollPitchYaw, GimbalLock) {
  for (double pitch : {kPi / 2, -kPi / 2}) {
    const Eigen::Quaterniond q = quaternionFromRollPitchYaw({0.3, pitch, 1.0});
    const Eigen::Vector3d rpy = rollPitchYawFromQuaternion(q);
    EXPECT_EQ(rpy.x(), 0.0);
    EXPECT_NEAR(rpy.y(), pitch, 1e-12);
    EXPECT_NEAR(rpy.z(), pitch > 0 ? 1.0 - 0.3 : 1.0 + 0.3, 1e-12);
    EXPECT_LT(quaternionFromRollPitchYaw(rpy).angularDistance(q), 1e-12);
  }
}

}  // namespace
}  // namespace ballcloth::model

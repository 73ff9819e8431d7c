#include "model/orientation.h"

#include <cmath>
#include <numbers>

namespace ballcloth::model {

Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& rotationVectorRad) {
  const double angle = rotationVectorRad.norm();
  const double half = 0.5 * angle;
  // sin(half)/angle loses digits as angle -> 0; below 1e-4 the series to half^4 is exact in double.
  const double sinHalfOverAngle =
      angle < 1e-4 ? 0.5 * (1.0 - half * half / 6.0 + half * half * half * half / 120.0)
                   : std::sin(half) / angle;
  const Eigen::Vector3d v = sinHalfOverAngle * rotationVectorRad;
  return Eigen::Quaterniond(std::cos(half), v.x(), v.y(), v.z()).normalized();
}

Eigen::Vector3d rotationVectorFromQuaternion(const Eigen::Quaterniond& q) {
  // Pick the hemisphere w >= 0 so that the angle is in [0, pi]; atan2 stays accurate at both ends.
  Eigen::Quaterniond h = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  const double s = h.vec().norm();
  const double angle = 2.0 * std::atan2(s, h.w());
  if (s < 1e-12) {
    return (2.0 / h.w()) * h.vec();  // angle ~ 2 s / w
  }
  return (angle / s) * h.vec();
}

AxisAngle axisAngleFromQuaternion(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d v = rotationVectorFromQuaternion(q);
  AxisAngle r;
  r.angleRad = v.norm();
  if (r.angleRad > 0.0) {
    r.axis = v / r.angleRad;
  }
  return r;
}

namespace {

// atan2 gives -pi for a negative zero; the IMU's range is (-pi, pi].
double halfOpenAngle(double a) { return a <= -std::numbers::pi ? std::numbers::pi : a; }

}  // namespace

Eigen::Vector3d rollPitchYawFromQuaternion(const Eigen::Quaterniond& Q) {
  const Eigen::Matrix3d m = Q.normalized().toRotationMatrix();
  // m(2, 0) = -sin(pitch); the other entries of that column and row carry cos(pitch) times the
  // sines and cosines of roll and yaw. atan2 of the pair keeps pitch accurate near +-pi/2, where
  // asin loses half the digits.
  const double cosPitch = std::hypot(m(0, 0), m(1, 0));
  const double pitch = std::atan2(-m(2, 0), cosPitch);
  // Below this cos(pitch) the roll and yaw columns are rounding noise: gimbal lock.
  constexpr double kLockedCos = 1e-12;
  if (cosPitch < kLockedCos) {
    // With roll 0: m(0, 1) = -sin(yaw), m(1, 1) = cos(yaw) whatever the sign of the pitch.
    return {0.0, pitch, halfOpenAngle(std::atan2(-m(0, 1), m(1, 1)))};
  }
  return {halfOpenAngle(std::atan2(m(2, 1), m(2, 2))), pitch,
          halfOpenAngle(std::atan2(m(1, 0), m(0, 0)))};
}

Eigen::Quaterniond quaternionFromRollPitchYaw(const Eigen::Vector3d& rollPitchYawRad) {
  const Eigen::Vector3d& a = rollPitchYawRad;
  return Eigen::Quaterniond(Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .normalized();
}

Eigen::Quaterniond stepWithBaseOmega(const Eigen::Quaterniond& Q, const Eigen::Vector3d& omegaBase,
                                     double dtS) {
  return (quaternionFromRotationVector(omegaBase * dtS) * Q).normalized();
}

Eigen::Quaterniond stepWithBodyOmega(const Eigen::Quaterniond& Q, const Eigen::Vector3d& omegaBody,
                                     double dtS) {
  return (Q * quaternionFromRotationVector(omegaBody * dtS)).normalized();
}

}  // namespace ballcloth::model

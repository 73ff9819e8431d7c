#include "model/orientation.h"

#include <cmath>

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

Eigen::Quaterniond stepWithBaseOmega(const Eigen::Quaterniond& Q, const Eigen::Vector3d& omegaBase,
                                     double dtS) {
  return (quaternionFromRotationVector(omegaBase * dtS) * Q).normalized();
}

Eigen::Quaterniond stepWithBodyOmega(const Eigen::Quaterniond& Q, const Eigen::Vector3d& omegaBody,
                                     double dtS) {
  return (Q * quaternionFromRotationVector(omegaBody * dtS)).normalized();
}

}  // namespace ballcloth::model

#include "model/rolling.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/orientation.h"

namespace ballcloth::model {
namespace {

void requireRadius(double R) {
  if (!std::isfinite(R) || R <= 0.0) {
    throw std::invalid_argument("ball radius R must be positive and finite, got " +
                                std::to_string(R) + " mm");
  }
}

}  // namespace

Eigen::Vector3d omegaFromContactVelocity(const Eigen::Vector2d& XcDotMmPerS, double R) {
  return Eigen::Vector3d(-XcDotMmPerS.y() / R, XcDotMmPerS.x() / R, 0.0);
}

Eigen::Vector2d contactVelocityFromOmega(const Eigen::Vector3d& omegaBase, double R) {
  return R * Eigen::Vector2d(omegaBase.y(), -omegaBase.x());
}

Eigen::Vector3d rollingRotationVector(const Eigen::Vector2d& dXcMm, double R) {
  return omegaFromContactVelocity(dXcMm, R);
}

RollingBall::RollingBall(double R, const Eigen::Vector2d& XcMm, const Eigen::Quaterniond& Q)
    : R_(R), Xc_(XcMm), Q_(Q.normalized()) {
  requireRadius(R);
}

Eigen::Vector3d RollingBall::rollTo(const Eigen::Vector2d& XcMm) {
  const Eigen::Vector3d rotation = rollingRotationVector(XcMm - Xc_, R_);
  Q_ = (quaternionFromRotationVector(rotation) * Q_).normalized();
  Xc_ = XcMm;
  return rotation;
}

Eigen::Quaterniond integrateRolling(const std::function<Eigen::Vector2d(double tS)>& XcMm, double R,
                                    double t0S, double t1S, int steps,
                                    const Eigen::Quaterniond& Q0) {
  if (steps < 1) {
    throw std::invalid_argument("integrateRolling needs at least one step");
  }
  if (!std::isfinite(t0S) || !std::isfinite(t1S)) {
    throw std::invalid_argument("integrateRolling needs a finite time span");
  }
  RollingBall ball(R, XcMm(t0S), Q0);
  const double dt = (t1S - t0S) / steps;
  // t from the index, not by accumulation, so that long runs do not drift in time.
  for (int i = 1; i <= steps; ++i) {
    ball.rollTo(XcMm(t0S + i * dt));
  }
  return ball.orientation();
}

Eigen::Quaterniond circleRollingOrientation(double R, double CMm, double fHz, double tS) {
  requireRadius(R);
  const double w = 2.0 * std::numbers::pi * fHz;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(-w * tS, Eigen::Vector3d::UnitZ()));
  return (turn * quaternionFromRotationVector(tS * Eigen::Vector3d(w * CMm / R, 0.0, w)))
      .normalized();
}

}  // namespace ballcloth::model

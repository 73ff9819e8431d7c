#include "model/orientation_estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/orientation.h"

namespace ballcloth::model {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void requireGain(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("orientation estimator gain ") + name +
                                " must be >= 0 and finite, got " + std::to_string(value));
  }
}

}  // namespace

OrientationEstimator::OrientationEstimator(const OrientationEstimatorGains& gains,
                                           const Eigen::Quaterniond& Q0)
    : gains_(gains), Q_(Q0.normalized()) {
  requireGain(gains.kP, "kP");
  requireGain(gains.kI, "kI");
  if (!std::isfinite(gains.minAccelG) || !std::isfinite(gains.maxAccelG) || gains.minAccelG < 0.0 ||
      gains.maxAccelG <= gains.minAccelG) {
    throw std::invalid_argument("orientation estimator accelerometer window [" +
                                std::to_string(gains.minAccelG) + ", " +
                                std::to_string(gains.maxAccelG) + "] g is empty or not finite");
  }
}

void OrientationEstimator::reset(const Eigen::Quaterniond& Q0) {
  Q_ = Q0.normalized();
  integral_.setZero();
  omegaBase_.setZero();
  tiltErrorRad_ = 0.0;
}

bool OrientationEstimator::update(const Eigen::Vector3d& gyroBodyRadPerS, double dtS) {
  if (!finite(gyroBodyRadPerS) || !std::isfinite(dtS) || dtS <= 0.0) {
    return false;
  }
  const Eigen::Vector3d omegaBody = gyroBodyRadPerS + integral_;
  omegaBase_ = Q_ * omegaBody;
  Q_ = stepWithBodyOmega(Q_, omegaBody, dtS);
  return true;
}

bool OrientationEstimator::update(const Eigen::Vector3d& gyroBodyRadPerS,
                                  const Eigen::Vector3d& accelBodyG, double dtS) {
  if (!finite(gyroBodyRadPerS) || !finite(accelBodyG) || !std::isfinite(dtS) || dtS <= 0.0) {
    return false;
  }
  const double norm = accelBodyG.norm();
  if (norm < gains_.minAccelG || norm > gains_.maxAccelG ||
      (gains_.kP == 0.0 && gains_.kI == 0.0)) {
    return update(gyroBodyRadPerS, dtS);
  }
  const Eigen::Vector3d measuredUp = accelBodyG / norm;
  const Eigen::Vector3d estimatedUp = Q_.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d error = measuredUp.cross(estimatedUp);
  tiltErrorRad_ = std::atan2(error.norm(), measuredUp.dot(estimatedUp));

  integral_ += gains_.kI * dtS * error;
  const Eigen::Vector3d omegaBody = gyroBodyRadPerS + integral_;
  omegaBase_ = Q_ * omegaBody;
  Q_ = stepWithBodyOmega(Q_, omegaBody + gains_.kP * error, dtS);
  return true;
}

}  // namespace ballcloth::model

#include "model/dead_reckoning.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/rolling.h"

namespace ballcloth::model {

DeadReckoner::DeadReckoner(double R, const OrientationEstimatorGains& gains,
                           const Eigen::Quaterniond& Q0, const Eigen::Vector2d& Xce0Mm)
    : R_(R), estimator_(gains, Q0), Xce_(Xce0Mm) {
  if (!std::isfinite(R) || R <= 0.0) {
    throw std::invalid_argument("ball radius R must be positive and finite, got " +
                                std::to_string(R) + " mm");
  }
}

bool DeadReckoner::update(const Eigen::Vector3d& gyroBodyRadPerS, const Eigen::Vector3d& accelBodyG,
                          double dtS) {
  if (!estimator_.update(gyroBodyRadPerS, accelBodyG, dtS)) {
    return false;
  }
  Xce_ += dtS * contactVelocityFromOmega(estimator_.lastOmegaBase(), R_);
  return true;
}

bool DeadReckoner::update(const Eigen::Vector3d& gyroBodyRadPerS, double dtS) {
  if (!estimator_.update(gyroBodyRadPerS, dtS)) {
    return false;
  }
  Xce_ += dtS * contactVelocityFromOmega(estimator_.lastOmegaBase(), R_);
  return true;
}

}  // namespace ballcloth::model

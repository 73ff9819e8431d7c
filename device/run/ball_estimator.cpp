#include "device/run/ball_estimator.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/orientation.h"

namespace ballcloth::device {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();
const Eigen::Vector2d kZero = Eigen::Vector2d::Zero();

}  // namespace

BallEstimator::BallEstimator(double R) : R_(R) {
  if (!std::isfinite(R) || R <= 0.0) {
    throw std::invalid_argument("ball estimator: R must be positive and finite, got " +
                                std::to_string(R) + " mm");
  }
}

bool BallEstimator::add(const Sample& s, const Eigen::Vector2d& Xce0Mm) {
  if (!s.hasImu) return false;
  if (!reckoner_) {
    // Angles the IMU could not give (a NaN in a hand-edited recording) start from level.
    const Eigen::Quaterniond Q0 = s.anglesDeg.allFinite()
                                      ? model::quaternionFromRollPitchYaw(s.anglesDeg * kRadPerDeg)
                                      : kIdentity;
    reckoner_.emplace(R_, model::OrientationEstimatorGains{}, Q0, Xce0Mm);
    lastTS_ = s.tS;
    return true;
  }
  const double dtS = s.tS - lastTS_;
  lastTS_ = s.tS;
  if (!(dtS <= kMaxStepS)) return false;  // also NaN; dt <= 0 the reckoner refuses
  return reckoner_->update(s.gyroDps * kRadPerDeg, s.accG, dtS);
}

const Eigen::Quaterniond& BallEstimator::orientation() const {
  return reckoner_ ? reckoner_->orientation() : kIdentity;
}

const Eigen::Vector2d& BallEstimator::contactEstimate() const {
  return reckoner_ ? reckoner_->contactEstimate() : kZero;
}

}  // namespace ballcloth::device

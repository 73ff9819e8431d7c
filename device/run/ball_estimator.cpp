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

BallEstimator::BallEstimator(const model::Params& p, double fusionTimeConstantS)
    : R_(p.R), kinematic_(p), fused_(fusionTimeConstantS) {}

void BallEstimator::reset() {
  reckoner_.reset();
  kinematic_.reset();
  fused_.start(kZero);
  steps_ = {};
}

bool BallEstimator::add(const Sample& s, const Eigen::Vector2d& Xce0Mm) {
  if (!s.hasImu) return false;
  steps_ = {};
  if (!reckoner_) {
    // Angles the IMU could not give (a NaN in a hand-edited recording) start from level.
    const Eigen::Quaterniond Q0 = s.anglesDeg.allFinite()
                                      ? model::quaternionFromRollPitchYaw(s.anglesDeg * kRadPerDeg)
                                      : kIdentity;
    reckoner_.emplace(R_, model::OrientationEstimatorGains{}, Q0, Xce0Mm);
    kinematic_.start(s.zMm, Xce0Mm);
    fused_.start(kinematic_.contact());
    lastTS_ = s.tS;
    return true;
  }
  const double dtS = s.tS - lastTS_;
  lastTS_ = s.tS;
  const Eigen::Vector2d XceBefore = reckoner_->contactEstimate();
  const Eigen::Vector2d XckBefore = kinematic_.contact();
  const bool wasMeasured = kinematic_.measured();
  // A step longer than kMaxStepS (also NaN) is a gap; dt <= 0 the reckoner refuses.
  const bool integrated =
      dtS <= kMaxStepS && reckoner_->update(s.gyroDps * kRadPerDeg, s.accG, dtS);
  const Eigen::Vector2d gyroStep = reckoner_->contactEstimate() - XceBefore;
  const bool measured = kinematic_.add(s.zMm);
  fused_.add(dtS, gyroStep,
             measured ? std::optional<Eigen::Vector2d>(kinematic_.contact()) : std::nullopt);
  if (integrated && measured && wasMeasured) {
    steps_.gyroMm = gyroStep.norm();
    steps_.kinematicMm = (kinematic_.contact() - XckBefore).norm();
  }
  return integrated;
}

const Eigen::Quaterniond& BallEstimator::orientation() const {
  return reckoner_ ? reckoner_->orientation() : kIdentity;
}

const Eigen::Vector2d& BallEstimator::contactEstimate() const {
  return reckoner_ ? reckoner_->contactEstimate() : kZero;
}

const Eigen::Vector2d& BallEstimator::contact(ContactEstimate e) const {
  if (!reckoner_) return kZero;
  switch (e) {
    case ContactEstimate::kGyro:
      return reckoner_->contactEstimate();
    case ContactEstimate::kKinematic:
      return kinematic_.contact();
    case ContactEstimate::kFused:
      break;
  }
  return fused_.contact();
}

}  // namespace ballcloth::device

#include "device/hand/safety_limits.h"

#include <cmath>
#include <stdexcept>

namespace ballcloth::device {

namespace {
bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

std::optional<std::string> validate(const SafetyConfig& c) {
  if (!positiveFinite(c.travelMm)) {
    return "safety: travelMm must be positive and finite, got " + std::to_string(c.travelMm);
  }
  if (!positiveFinite(c.maxSpeedMmPerS)) {
    return "safety: maxSpeedMmPerS must be positive and finite, got " +
           std::to_string(c.maxSpeedMmPerS);
  }
  if (!positiveFinite(c.watchdogS)) {
    return "safety: watchdogS must be positive and finite, got " + std::to_string(c.watchdogS);
  }
  return std::nullopt;
}

SafetyLimits::SafetyLimits(const SafetyConfig& config) : config_(config) {
  if (auto error = validate(config)) throw std::invalid_argument(*error);
}

void SafetyLimits::reset(double nowS, const Eigen::Vector2d& zMm) {
  lastCommandMm_ = zMm.cwiseMax(-config_.travelMm).cwiseMin(config_.travelMm);
  lastCommandS_ = nowS;
  lastFedS_ = nowS;
  lastImuS_ = nowS;
}

Eigen::Vector2d SafetyLimits::limitCommand(double nowS, const Eigen::Vector2d& desiredMm) {
  if (!desiredMm.allFinite()) return lastCommandMm_;
  const Eigen::Vector2d clamped = desiredMm.cwiseMax(-config_.travelMm).cwiseMin(config_.travelMm);
  const double maxStep = config_.maxSpeedMmPerS * std::max(0.0, nowS - lastCommandS_);
  const Eigen::Vector2d step = (clamped - lastCommandMm_).cwiseMax(-maxStep).cwiseMin(maxStep);
  lastCommandMm_ += step;
  lastCommandS_ = nowS;
  lastFedS_ = nowS;
  return lastCommandMm_;
}

void SafetyLimits::noteImuSample(double nowS) { lastImuS_ = nowS; }

bool SafetyLimits::update(double nowS) {
  if (!torqueOn_) return false;
  SafetyTrip trip = SafetyTrip::kNone;
  if (nowS - lastFedS_ > config_.watchdogS) {
    trip = SafetyTrip::kCommandSilence;
    tripSilenceS_ = nowS - lastFedS_;
  } else if (config_.requireImu && nowS - lastImuS_ > config_.watchdogS) {
    trip = SafetyTrip::kImuSilence;
    tripSilenceS_ = nowS - lastImuS_;
  }
  if (trip != SafetyTrip::kNone) {
    trip_ = trip;
    torqueOn_ = false;
  }
  return torqueOn_;
}

bool SafetyLimits::setTorque(bool on, double nowS) {
  if (!on) {
    torqueOn_ = false;
    return true;
  }
  if (emergencyStopped_) {
    torqueRefused_ = true;
    return false;
  }
  trip_ = SafetyTrip::kNone;
  faultCause_.clear();
  lastFedS_ = nowS;
  lastImuS_ = nowS;
  lastCommandS_ = nowS;
  torqueOn_ = true;
  everOn_ = true;
  return true;
}

void SafetyLimits::emergencyStop() {
  emergencyStopped_ = true;
  torqueOn_ = false;
  trip_ = SafetyTrip::kEmergencyStop;
}

void SafetyLimits::fault(const std::string& cause) {
  torqueOn_ = false;
  // An emergency stop stays what the operator sees until it is cleared.
  if (trip_ == SafetyTrip::kEmergencyStop && emergencyStopped_) return;
  trip_ = SafetyTrip::kHandFault;
  faultCause_ = cause;
}

void SafetyLimits::clearEmergencyStop() {
  // The trip stays recorded (message() says to turn the torque on) until setTorque(true).
  emergencyStopped_ = false;
  torqueRefused_ = false;
}

std::string SafetyLimits::message() const {
  switch (trip_) {
    case SafetyTrip::kNone:
      return {};
    case SafetyTrip::kEmergencyStop:
      if (!emergencyStopped_) return "emergency stop cleared: turn the torque on to continue";
      return torqueRefused_ ? std::string(kTorqueRefusedMessage)
                            : "emergency stop: torque off until the stop is cleared";
    case SafetyTrip::kCommandSilence:
      return "watchdog: no fingertip command for more than " +
             std::to_string(static_cast<int>(std::lround(config_.watchdogS * 1000))) +
             " ms, torque turned off";
    case SafetyTrip::kImuSilence:
      return "watchdog: IMU link silent for more than " +
             std::to_string(static_cast<int>(std::lround(config_.watchdogS * 1000))) +
             " ms, torque turned off";
    case SafetyTrip::kHandFault:
      return faultCause_ + "; torque turned off";
  }
  return {};
}

std::string SafetyLimits::torqueOffCause() const {
  if (torqueOn_) return {};
  const std::string limit =
      " (limit " + std::to_string(static_cast<int>(std::lround(config_.watchdogS * 1000))) + " ms)";
  const std::string silence =
      std::to_string(static_cast<int>(std::lround(tripSilenceS_ * 1000))) + " ms";
  switch (trip_) {
    case SafetyTrip::kNone:
      return everOn_ ? "turned off on request" : "not turned on yet";
    case SafetyTrip::kEmergencyStop:
      return "emergency stop";
    case SafetyTrip::kCommandSilence:
      return "safety watchdog: no fingertip command for " + silence + limit;
    case SafetyTrip::kImuSilence:
      return "safety watchdog: no IMU sample for " + silence + limit;
    case SafetyTrip::kHandFault:
      return faultCause_;
  }
  return {};
}

}  // namespace ballcloth::device

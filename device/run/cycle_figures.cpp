#include "device/run/cycle_figures.h"

#include <cmath>
#include <numbers>

#include "model/evaluation.h"

namespace ballcloth::device {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}  // namespace

CyclePosition fixedCyclePosition(double tS, double periodS) {
  if (!std::isfinite(periodS) || periodS <= 0.0) return {};
  // 1 ns of slack, as the sample times are rounded to the nanosecond.
  const long index = static_cast<long>(std::floor((tS + 1e-9) / periodS));
  return {std::max(0L, index), std::max(0L, index) * periodS};
}

std::optional<double> slipIndicator(double gyroPathMm, double kinematicPathMm) {
  if (!(kinematicPathMm > 0.0) || !std::isfinite(gyroPathMm)) return std::nullopt;
  return gyroPathMm / kinematicPathMm;
}

double verticalRotationDeg(const Eigen::Quaterniond& Qa, const Eigen::Quaterniond& Qb) {
  const model::AxisAngle net = model::netRotation(Qa, Qb);
  return (net.axis.z() >= 0.0 ? 1.0 : -1.0) * net.angleRad * kDegPerRad;
}

bool CycleFigures::add(double tS, const CyclePosition& at, const Eigen::Quaterniond& Q,
                       double errorMm, const ContactSteps& steps) {
  if (!std::isfinite(tS) || !std::isfinite(errorMm)) return false;
  if (!started_) {
    started_ = true;
    current_ = at;
    lastTS_ = firstTS_ = tS;
    lastQ_ = firstQ_ = cycleStartQ_ = Q;
    errorSumMm_ = errorMm;
    errorSamples_ = 1;
    allErrorSumMm_ = errorMm;
    allSamples_ = 1;
    return false;
  }
  if (tS < lastTS_ || at.index < current_.index) return false;
  bool completedOne = false;
  if (at.index > current_.index) {
    // The boundary at at.startS lies between the previous sample and this one: slerp to it.
    const double span = tS - lastTS_;
    const double u = span > 0.0 ? std::clamp((at.startS - lastTS_) / span, 0.0, 1.0) : 1.0;
    const Eigen::Quaterniond Qb = lastQ_.slerp(u, Q).normalized();
    // A cycle counts only when the samples covered it from its start (the first cycle of a run
    // whose first sample came late still counts: it starts at that sample).
    CycleFigure c;
    c.index = current_.index;
    c.startS = std::max(current_.startS, firstTS_);
    c.durationS = at.startS - c.startS;
    c.rotationDeg = verticalRotationDeg(cycleStartQ_, Qb);
    c.spinDegPerS = c.durationS > 0.0 ? c.rotationDeg / c.durationS : 0.0;
    c.trackingErrorMm = errorSamples_ > 0 ? errorSumMm_ / static_cast<double>(errorSamples_) : 0.0;
    c.gyroPathMm = gyroMm_;
    c.kinematicPathMm = kinematicMm_;
    recent_.push_back(c);
    while (recent_.size() > static_cast<std::size_t>(kFinalCycles)) recent_.pop_front();
    ++completed_;
    completedOne = true;
    cycleStartQ_ = Qb;
    current_ = at;
    errorSumMm_ = 0.0;
    errorSamples_ = 0;
    gyroMm_ = 0.0;
    kinematicMm_ = 0.0;
  }
  if (std::isfinite(steps.gyroMm) && std::isfinite(steps.kinematicMm)) {
    gyroMm_ += steps.gyroMm;
    kinematicMm_ += steps.kinematicMm;
    allGyroMm_ += steps.gyroMm;
    allKinematicMm_ += steps.kinematicMm;
  }
  errorSumMm_ += errorMm;
  ++errorSamples_;
  allErrorSumMm_ += errorMm;
  ++allSamples_;
  lastTS_ = tS;
  lastQ_ = Q;
  return completedOne;
}

double CycleFigures::finalSpinDegPerS() const {
  if (recent_.empty()) {
    const double span = lastTS_ - firstTS_;
    return span > 0.0 ? verticalRotationDeg(firstQ_, lastQ_) / span : 0.0;
  }
  double rotation = 0.0;
  double time = 0.0;
  for (const CycleFigure& c : recent_) {
    rotation += c.rotationDeg;
    time += c.durationS;
  }
  return time > 0.0 ? rotation / time : 0.0;
}

double CycleFigures::finalTrackingErrorMm() const {
  if (recent_.empty()) {
    return allSamples_ > 0 ? allErrorSumMm_ / static_cast<double>(allSamples_) : 0.0;
  }
  double sum = 0.0;
  for (const CycleFigure& c : recent_) sum += c.trackingErrorMm;
  return sum / static_cast<double>(recent_.size());
}

std::optional<double> CycleFigures::finalSlip() const {
  if (recent_.empty()) return overallSlip();
  double gyro = 0.0;
  double kinematic = 0.0;
  for (const CycleFigure& c : recent_) {
    gyro += c.gyroPathMm;
    kinematic += c.kinematicPathMm;
  }
  return slipIndicator(gyro, kinematic);
}

}  // namespace ballcloth::device

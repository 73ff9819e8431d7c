#include "device/run/run_evaluator.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "device/run/run_summary_record.h"

namespace ballcloth::device {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}  // namespace

Eigen::Quaterniond orientationFromDeviceAngles(const Eigen::Vector3d& rollPitchYawDeg) {
  if (!rollPitchYawDeg.allFinite()) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d a = rollPitchYawDeg * kRadPerDeg;
  return Eigen::Quaterniond(Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
      .normalized();
}

nlohmann::json toJson(const RunSummary& s) { return toJson(toSessionSummary(s)); }

RunEvaluator::RunEvaluator(double R, double periodS) : R_(R), periodS_(periodS) {
  if (!std::isfinite(R) || R <= 0.0) throw std::invalid_argument("run evaluator: R must be > 0");
  if (!std::isfinite(periodS) || periodS <= 0.0) {
    throw std::invalid_argument("run evaluator: the reference period must be > 0 s");
  }
}

SessionRow RunEvaluator::add(const Sample& s, const Eigen::Vector2d& XcrMm,
                             const Eigen::Vector2d& Xce0Mm) {
  if (!reckoner_) {
    reckoner_.emplace(R_, model::OrientationEstimatorGains{},
                      orientationFromDeviceAngles(s.anglesDeg), Xce0Mm);
  } else {
    // The sample's rate holds over the period that ends at it (the IMU integrates up to its time
    // stamp), so it turns the ball from the previous sample's orientation to this one's.
    reckoner_->update(s.gyroDps * kRadPerDeg, s.accG, s.tS - lastTS_);
  }
  lastTS_ = s.tS;
  SessionRow row{s, XcrMm, reckoner_->contactEstimate()};
  series_.tS.push_back(s.tS);
  series_.Q.push_back(reckoner_->orientation());
  errorSumMm_ += (row.XcrMm - row.XceMm).norm();
  return row;
}

RunSummary RunEvaluator::summary() const {
  RunSummary r;
  r.samples = samples();
  if (r.samples == 0) return r;
  // Rounded to the nanosecond, like the sample times.
  r.durationS = std::round((series_.tS.back() - series_.tS.front()) * 1e9) * 1e-9;
  r.trackingErrorMm = errorSumMm_ / static_cast<double>(r.samples);
  const double t0 = series_.tS.front();
  const double span = series_.tS.back() - t0;
  // Whole cycles, allowing for the rounding of sample times (model::evaluateSpin allows 1 ns too).
  constexpr double kSlackS = 1e-9;
  const int cycles = static_cast<int>(std::floor((span + kSlackS) / periodS_));
  if (cycles >= 1) {
    const model::SpinEvaluation e = model::evaluateSpin(series_, 1.0 / periodS_, cycles, t0);
    r.cycles = cycles;
    r.netRotationDeg = e.accumulatedAngleRad * kDegPerRad;
    r.netAxis = e.accumulatedAxis;
    r.meanSpinDegPerS = e.meanSpinRateRadPerS * kDegPerRad;
  } else if (span > 0.0) {
    const model::AxisAngle net = model::netRotation(series_.Q.front(), series_.Q.back());
    const double sign = net.axis.z() >= 0.0 ? 1.0 : -1.0;
    r.netRotationDeg = sign * net.angleRad * kDegPerRad;
    r.netAxis = sign * net.axis;
    r.meanSpinDegPerS = r.netRotationDeg / span;
  }
  return r;
}

}  // namespace ballcloth::device

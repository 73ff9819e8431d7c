#include "model/evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballcloth::model {
namespace {

void requireCycles(double fHz, int cycles) {
  if (!std::isfinite(fHz) || fHz <= 0.0) {
    throw std::invalid_argument("spin evaluation needs f > 0, got " + std::to_string(fHz) + " Hz");
  }
  if (cycles < 1) {
    throw std::invalid_argument("spin evaluation needs at least one cycle, got " +
                                std::to_string(cycles));
  }
}

}  // namespace

double trackingErrorMm(const std::vector<Eigen::Vector2d>& XcrMm,
                       const std::vector<Eigen::Vector2d>& XceMm) {
  if (XcrMm.size() != XceMm.size()) {
    throw std::invalid_argument("tracking error needs as many reference as estimated points (" +
                                std::to_string(XcrMm.size()) + " vs " +
                                std::to_string(XceMm.size()) + ")");
  }
  if (XcrMm.empty()) {
    throw std::invalid_argument("tracking error of an empty run is undefined");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < XcrMm.size(); ++i) {
    sum += (XcrMm[i] - XceMm[i]).norm();
  }
  return sum / static_cast<double>(XcrMm.size());
}

AxisAngle netRotation(const Eigen::Quaterniond& QStart, const Eigen::Quaterniond& QEnd) {
  return axisAngleFromQuaternion(QEnd * QStart.conjugate());
}

double meanSpinRateRadPerS(double dthetaRad, double fHz, int cycles) {
  requireCycles(fHz, cycles);
  return dthetaRad * fHz / cycles;
}

Eigen::Quaterniond OrientationSeries::at(double t) const {
  if (tS.empty() || tS.size() != Q.size()) {
    throw std::invalid_argument(
        "orientation series is empty or its times and orientations differ "
        "in length");
  }
  if (!(t >= tS.front() - kSampleTimeSlackS && t <= tS.back() + kSampleTimeSlackS)) {
    throw std::out_of_range("time " + std::to_string(t) + " s is outside the orientation series [" +
                            std::to_string(tS.front()) + ", " + std::to_string(tS.back()) + "] s");
  }
  if (t <= tS.front()) {
    return Q.front().normalized();
  }
  if (t >= tS.back()) {
    return Q.back().normalized();
  }
  const auto hi = std::upper_bound(tS.begin(), tS.end(), t);
  const std::size_t j = static_cast<std::size_t>(hi - tS.begin());
  const double span = tS[j] - tS[j - 1];
  if (!(span > 0.0)) {
    throw std::invalid_argument("orientation series times must increase strictly");
  }
  return Q[j - 1].normalized().slerp((t - tS[j - 1]) / span, Q[j].normalized());
}

SpinEvaluation evaluateSpin(const OrientationSeries& series, double fHz, int cycles, double t0S) {
  requireCycles(fHz, cycles);
  if (!std::isfinite(t0S)) {
    throw std::invalid_argument("spin evaluation start time is not finite");
  }
  const double t1S = t0S + cycles / fHz;
  if (series.tS.empty() || t0S < series.tS.front() - kSampleTimeSlackS ||
      t1S > series.tS.back() + kSampleTimeSlackS) {
    throw std::invalid_argument("the orientation series does not cover the " +
                                std::to_string(cycles) + " cycles from t = " + std::to_string(t0S) +
                                " s to " + std::to_string(t1S) + " s");
  }
  SpinEvaluation e;
  const AxisAngle net = netRotation(series.at(t0S), series.at(t1S));
  e.netAxis = net.axis;
  e.netAngleRad = net.angleRad;

  Eigen::Vector3d axisSum = Eigen::Vector3d::Zero();
  Eigen::Quaterniond start = series.at(t0S);
  for (int i = 0; i < cycles; ++i) {
    const Eigen::Quaterniond end = series.at(t0S + (i + 1) / fHz);
    addSpinCycle(e, axisSum, start, end);
    start = end;
  }
  finishSpin(e, axisSum, fHz, cycles);
  return e;
}

void addSpinCycle(SpinEvaluation& e, Eigen::Vector3d& axisSum, const Eigen::Quaterniond& start,
                  const Eigen::Quaterniond& end) {
  AxisAngle cycle = netRotation(start, end);
  if (cycle.axis.z() < 0.0) {
    cycle.axis = -cycle.axis;
    cycle.angleRad = -cycle.angleRad;
  }
  e.accumulatedAngleRad += cycle.angleRad;
  e.maxCycleAngleRad = std::max(e.maxCycleAngleRad, std::abs(cycle.angleRad));
  axisSum += cycle.axis;
}

void finishSpin(SpinEvaluation& e, const Eigen::Vector3d& axisSum, double fHz, int cycles) {
  if (axisSum.norm() > 0.0) {
    e.accumulatedAxis = axisSum.normalized();
  }
  e.meanSpinRateRadPerS = meanSpinRateRadPerS(e.accumulatedAngleRad, fHz, cycles);
}

}  // namespace ballcloth::model

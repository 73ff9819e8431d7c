#include "device/run/orbit_learning_law.h"

#include <cmath>
#include <stdexcept>

#include "model/number_text.h"

namespace ballcloth::device {

OrbitLearningLaw::OrbitLearningLaw(double gain, double limitMm, PathLimits limits)
    : gain_(gain), limitMm_(limitMm), limits_(std::move(limits)) {
  if (!std::isfinite(gain) || gain <= 0.0 || gain > 1.0) {
    throw std::invalid_argument("orbit learning: the gain must be in (0, 1], got " +
                                model::numberText(gain));
  }
  if (!std::isfinite(limitMm) || limitMm <= 0.0) {
    throw std::invalid_argument("orbit learning: the correction limit must be positive, got " +
                                model::numberText(limitMm) + " mm");
  }
  if (limits_.reference.rows() < 4 || !(limits_.periodS > 0.0)) {
    throw std::invalid_argument("orbit learning: needs at least 4 bins over a positive period");
  }
}

bool OrbitLearningLaw::feasible(const PathCorrection& c) const {
  const long n = c.rows();
  const double dt = limits_.periodS / static_cast<double>(n);
  const double travel = kTravelMargin * limits_.zLimitMm;
  const double speed = kSpeedMargin * limits_.maxSpeedMmPerS;
  Eigen::Vector2d previous =
      limits_.inverse * (limits_.reference.row(n - 1) + c.row(n - 1)).transpose();
  for (long j = 0; j < n; ++j) {
    const Eigen::Vector2d u = limits_.inverse * (limits_.reference.row(j) + c.row(j)).transpose();
    if (u.cwiseAbs().maxCoeff() > travel) return false;
    if ((u - previous).cwiseAbs().maxCoeff() / dt > speed) return false;
    previous = u;
  }
  return true;
}

LearningDecision OrbitLearningLaw::update(const PathCorrection& applied,
                                          const PathCorrection& error) {
  using model::mmText;
  LearningDecision d;
  PathCorrection learned = smoothPeriodic(applied + gain_ * error, kQSigmaBins);
  bool limited = false;
  for (long j = 0; j < learned.rows(); ++j) {
    const double norm = learned.row(j).norm();
    if (norm > limitMm_) {
      learned.row(j) *= limitMm_ / norm;
      limited = true;
    }
  }
  ++updates_;
  if (!feasible(learned)) {
    // The feasible scales form an interval from 0 (the travel and speed bounds are convex in c).
    double lo = 0.0;
    double hi = 1.0;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (feasible(mid * learned) ? lo : hi) = mid;
    }
    d.scale = lo;
    learned *= lo;
  }
  d.next = learned;
  d.peakMm = learned.rowwise().norm().maxCoeff();
  d.saturated = limited || d.scale < 1.0;
  if (d.scale < 1.0) {
    d.message = "saturated: the learned correction would drive the fingers past the travel of " +
                mmText(limits_.zLimitMm) + " mm or the speed of " +
                model::numberText(limits_.maxSpeedMmPerS) + " mm/s; holding " +
                model::numberText(std::round(d.scale * 100.0)) + " % of it (largest correction " +
                mmText(d.peakMm) + " mm)";
  } else if (limited) {
    d.message = "saturated: the correction is held at its limit of " + mmText(limitMm_) + " mm";
  } else {
    d.message = "learning: largest correction " + mmText(d.peakMm) + " mm after " +
                std::to_string(updates_) + " cycles";
  }
  return d;
}

}  // namespace ballcloth::device

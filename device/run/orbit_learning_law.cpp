#include "device/run/orbit_learning_law.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "model/number_text.h"

namespace ballcloth::device {

namespace {

void requireLag(double v, const char* what) {
  if (!std::isfinite(v) || v < 0.0 || v > 1.0) {
    throw std::invalid_argument(std::string("orbit learning: ") + what +
                                " must be in [0, 1] s, got " + model::numberText(v));
  }
}

}  // namespace

double convergenceBound(const LearningSettings& s, double gain, int bins, double periodS) {
  using Complex = std::complex<double>;
  const double w0 = 2.0 * std::numbers::pi / periodS;
  const double leadS = s.filterLagS - s.plant.advanceS;
  double bound = 0.0;
  for (long m = 0; 2 * m <= bins; ++m) {
    const double q =
        m == 0 && !s.learnMean ? 0.0 : smoothingResponse(bins, OrbitLearningLaw::kQSigmaBins, m);
    const double phase = static_cast<double>(m) * w0 * leadS;
    // shiftPeriodic() keeps only the cosine part of an even count's last harmonic.
    const Complex lead = 2 * m == bins ? Complex(std::cos(phase), 0.0) : std::polar(1.0, phase);
    const Complex plant = std::polar(1.0, static_cast<double>(m) * w0 * s.plant.advanceS) /
                          Complex(1.0, static_cast<double>(m) * w0 * s.plant.lagS);
    bound = std::max(bound, std::abs(q * (1.0 - gain * lead * plant)));
  }
  return bound;
}

ConvergenceCheck checkConvergence(const LearningSettings& s, int bins, double periodS) {
  using model::numberText;
  ConvergenceCheck c;
  c.gain = s.gain;
  c.bound = convergenceBound(s, s.gain, bins, periodS);
  if (c.bound < 1.0) {
    c.ok = true;
    return c;
  }
  // The bound is convex in the gain and below 1 just above 0 (Q is below 1 at every harmonic but
  // the mean, where 1 - gain is), so the gains that converge are an interval from 0.
  double lo = 0.0;
  double hi = s.gain;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (convergenceBound(s, mid, bins, periodS) < 1.0 ? lo : hi) = mid;
  }
  const std::string plant = "the servo lag the planner believes (" + numberText(s.plant.lagS) +
                            " s) and the one the learning filter leads by (" +
                            numberText(s.filterLagS) + " s)";
  if (0.9 * lo < OrbitLearningLaw::kMinGain) {
    c.ok = false;
    c.gain = 0.0;
    c.message = "orbit learning would not converge: |Q(1 - L P)| reaches " + numberText(c.bound) +
                " with --learn-gain " + numberText(s.gain) + " and stays below 1 only under " +
                numberText(lo) + " for " + plant + "; set --learn-lag-s to the bench's lag";
    return c;
  }
  c.ok = true;
  c.gain = 0.9 * lo;
  const double asked = c.bound;
  c.bound = convergenceBound(s, c.gain, bins, periodS);
  c.message = "orbit learning: --learn-gain " + numberText(s.gain) + " lowered to " +
              numberText(c.gain) + ": |Q(1 - L P)| would reach " + numberText(asked) + " for " +
              plant + "; " + numberText(c.bound) + " now";
  return c;
}

OrbitLearningLaw::OrbitLearningLaw(const LearningSettings& settings, PathLimits limits)
    : settings_(settings), limits_(std::move(limits)) {
  if (!std::isfinite(settings.gain) || settings.gain <= 0.0 || settings.gain > 1.0) {
    throw std::invalid_argument("orbit learning: the gain must be in (0, 1], got " +
                                model::numberText(settings.gain));
  }
  if (!std::isfinite(settings.limitMm) || settings.limitMm <= 0.0) {
    throw std::invalid_argument("orbit learning: the correction limit must be positive, got " +
                                model::numberText(settings.limitMm) + " mm");
  }
  requireLag(settings.filterLagS, "the learning filter's lag");
  requireLag(settings.plant.lagS, "the believed servo lag");
  requireLag(settings.plant.advanceS, "the input's advance");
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

PathCorrection OrbitLearningLaw::lowPass(const PathCorrection& c) const {
  PathCorrection out = smoothPeriodic(c, kQSigmaBins);
  if (!settings_.learnMean) out.rowwise() -= out.colwise().mean();
  return out;
}

LearningDecision OrbitLearningLaw::update(const PathCorrection& applied,
                                          const PathCorrection& error) {
  using model::mmText;
  LearningDecision d;
  const PathCorrection led = shiftPeriodic(error, leadS() / limits_.periodS);
  PathCorrection learned = lowPass(applied + settings_.gain * led);
  bool limited = false;
  for (long j = 0; j < learned.rows(); ++j) {
    const double norm = learned.row(j).norm();
    if (norm > settings_.limitMm) {
      learned.row(j) *= settings_.limitMm / norm;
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
    d.message =
        "saturated: the correction is held at its limit of " + mmText(settings_.limitMm) + " mm";
  } else {
    d.message = "learning: largest correction " + mmText(d.peakMm) + " mm after " +
                std::to_string(updates_) + " cycles";
  }
  return d;
}

}  // namespace ballcloth::device

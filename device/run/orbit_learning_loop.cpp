#include "device/run/orbit_learning_loop.h"

#include <Eigen/LU>
#include <cmath>

namespace ballcloth::device {

namespace {

int binsFor(double periodS, double fHz) {
  const long cyclesOfF = std::lround(periodS * fHz);
  return static_cast<int>(std::max(1L, cyclesOfF) * OrbitLearningLoop::kBinsPerCycleOfF);
}

PathLimits pathLimits(const model::Orbit& reference, double periodS, const model::LinearMap& map,
                      int bins, const FeedbackOptions& options, double zLimitMm) {
  PathLimits l;
  l.inverse = map.B.inverse() / map.k;
  l.reference.resize(bins, 2);
  for (int j = 0; j < bins; ++j) {
    l.reference.row(j) = reference.at((j + 0.5) / bins * periodS).transpose();
  }
  l.periodS = periodS;
  l.zLimitMm = zLimitMm;
  l.maxSpeedMmPerS = options.maxSpeedMmPerS;
  return l;
}

// Bins without a sample take the periodic linear interpolation of their nearest filled
// neighbours. Returns false when fewer than half the bins have samples.
bool fillEmpty(PathCorrection& mean, const Eigen::VectorXi& counts) {
  const long n = mean.rows();
  long filled = 0;
  for (long j = 0; j < n; ++j) filled += counts[j] > 0 ? 1 : 0;
  if (2 * filled < n) return false;
  for (long j = 0; j < n; ++j) {
    if (counts[j] > 0) continue;
    long back = 1;
    while (counts[((j - back) % n + n) % n] == 0) ++back;
    long ahead = 1;
    while (counts[(j + ahead) % n] == 0) ++ahead;
    const double u = static_cast<double>(back) / static_cast<double>(back + ahead);
    mean.row(j) = (1.0 - u) * mean.row(((j - back) % n + n) % n) + u * mean.row((j + ahead) % n);
  }
  return true;
}

}  // namespace

OrbitLearningLoop::OrbitLearningLoop(const model::Orbit& reference, double periodS,
                                     const model::LinearMap& map, const FeedbackOptions& options,
                                     double zLimitMm)
    : schedule_(std::make_shared<LearnedPathSchedule>(reference, periodS, map,
                                                      binsFor(periodS, reference.fHz))),
      law_(options.learnGain, options.learnLimitMm,
           pathLimits(reference, periodS, map, schedule_->bins(), options, zLimitMm)),
      fHz_(reference.fHz) {
  errorSum_ = PathCorrection::Zero(schedule_->bins(), 2);
  counts_ = Eigen::VectorXi::Zero(schedule_->bins());
  decision_.next = PathCorrection::Zero(schedule_->bins(), 2);
  decision_.message = "learning: no cycle completed yet";
}

PlanInput OrbitLearningLoop::input() const {
  return [schedule = schedule_](double tS) { return schedule->inputAt(tS); };
}

void OrbitLearningLoop::add(const BenchRow& row) {
  const double t = row.sample.tS;
  const CyclePosition p = schedule_->positionAt(t);
  if (p.index != binnedCycle_) {
    binnedCycle_ = p.index;
    errorSum_.setZero();
    counts_.setZero();
  }
  const int n = schedule_->bins();
  const double phase = (t - p.startS) / schedule_->periodS();
  const int j = std::clamp(static_cast<int>(std::floor(phase * n)), 0, n - 1);
  errorSum_.row(j) += (row.XcrMm - row.XceMm).transpose();
  ++counts_[j];
}

void OrbitLearningLoop::cycleCompleted(const CycleFigure& cycle) {
  if (cycle.index != binnedCycle_) return;  // rows of that cycle went unseen
  PathCorrection error = errorSum_;
  for (long j = 0; j < error.rows(); ++j) {
    if (counts_[j] > 0) error.row(j) /= counts_[j];
  }
  if (!fillEmpty(error, counts_)) {
    decision_.message = "learning: cycle " + std::to_string(cycle.index) +
                        " had too few samples to learn from; the correction holds";
    return;
  }
  decision_ = law_.update(schedule_->appliedInCycle(cycle.index), error);
  schedule_->request(decision_.next);
}

SessionController OrbitLearningLoop::status() const {
  SessionController c;
  c.kind = "orbit_learning";
  c.fHz = fHz_;
  c.gain = law_.gain();
  c.correctionMm = decision_.peakMm;
  c.updates = law_.updates();
  c.saturated = decision_.saturated;
  c.message = decision_.message;
  return c;
}

}  // namespace ballcloth::device

#include "device/run/learned_path_schedule.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace ballcloth::device {

namespace {

constexpr long kKeptCycles = 8;

}  // namespace

LearnedPathSchedule::LearnedPathSchedule(const model::Orbit& reference, double periodS,
                                         const model::LinearMap& map, int bins)
    : reference_(reference), periodS_(periodS), inverse_(map.B.inverse() / map.k), bins_(bins) {
  const PathCorrection zero = PathCorrection::Zero(bins, 2);
  segments_.push_back({0, zero, zero});
}

Eigen::Vector2d LearnedPathSchedule::correctionIn(long index, double phase) const {
  const Segment* owner = &segments_.front();
  for (const Segment& s : segments_) {
    if (s.index <= index) owner = &s;
  }
  if (owner->index != index) return correctionAt(owner->c1, phase);
  const double s = cycleBlend(std::clamp(phase, 0.0, 1.0));
  return (1.0 - s) * correctionAt(owner->c0, phase) + s * correctionAt(owner->c1, phase);
}

Eigen::Vector2d LearnedPathSchedule::correction(double tS) const {
  const CyclePosition p = positionAt(tS);
  return correctionIn(p.index, (tS - p.startS) / periodS_);
}

Eigen::Vector2d LearnedPathSchedule::inputAt(double tS) {
  std::lock_guard lock(mutex_);
  lastEvaluatedS_ = std::max(lastEvaluatedS_, tS);
  return inverse_ * (reference_.at(tS) + correction(tS));
}

Eigen::Vector2d LearnedPathSchedule::commandAt(double tS) const {
  std::lock_guard lock(mutex_);
  return reference_.at(tS) + correction(tS);
}

PathCorrection LearnedPathSchedule::appliedInCycle(long index) const {
  std::lock_guard lock(mutex_);
  PathCorrection c(bins_, 2);
  for (int j = 0; j < bins_; ++j) {
    c.row(j) = correctionIn(index, (j + 0.5) / bins_).transpose();
  }
  return c;
}

long LearnedPathSchedule::request(const PathCorrection& next) {
  std::lock_guard lock(mutex_);
  Segment& last = segments_.back();
  const long evaluatedCycle = positionAt(std::max(lastEvaluatedS_, 0.0)).index;
  if (segments_.size() > 1 && last.index > evaluatedCycle) {
    last.c1 = next;
    return last.index;
  }
  Segment s;
  s.index = evaluatedCycle + 1;
  s.c0 = last.c1;
  s.c1 = next;
  segments_.push_back(std::move(s));
  // Rows and cycle figures come at most a few cycles behind the hand: older changes go, so a long
  // run keeps a handful.
  while (segments_.size() > 2 && segments_[1].index + kKeptCycles <= evaluatedCycle) {
    segments_.erase(segments_.begin());
  }
  return segments_.back().index;
}

PathCorrection LearnedPathSchedule::latest() const {
  std::lock_guard lock(mutex_);
  return segments_.back().c1;
}

}  // namespace ballcloth::device

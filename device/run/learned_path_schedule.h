// The orbit learning's commanded contact path over plan time (docs/model.md section 12.3),
// shared between the hand's thread, which evaluates the input, and the run control's thread,
// which changes it. Thread-safe.
//
// Cycle n of the reference (period T) is commanded as Xcr(t) + c(t), the input
// u = (1/k) B^-1 (Xcr + c). A new correction takes effect at a cycle boundary the hand has not
// evaluated yet: over that cycle c blends from the old correction to the new one along a
// smoothstep in the cycle's phase, so the input never steps; after the last change it stays.
#pragma once

#include <Eigen/Core>
#include <mutex>
#include <vector>

#include "device/run/cycle_figures.h"
#include "device/run/path_correction.h"
#include "model/linear_map.h"
#include "model/orbit.h"

namespace ballcloth::device {

class LearnedPathSchedule {
 public:
  // reference: the orbit with its f; periodS its period (finite); bins per period.
  LearnedPathSchedule(const model::Orbit& reference, double periodS, const model::LinearMap& map,
                      int bins);

  Eigen::Vector2d inputAt(double tS);  // the hand's side; remembers t as evaluated
  Eigen::Vector2d referenceAt(double tS) const { return reference_.at(tS); }
  Eigen::Vector2d commandAt(double tS) const;  // Xcr + c
  CyclePosition positionAt(double tS) const { return fixedCyclePosition(tS, periodS_); }
  // The correction in effect during cycle `index` at each bin's phase (its blend included).
  PathCorrection appliedInCycle(long index) const;
  // Change to `next` from the first cycle the hand has not started (a change not yet started is
  // replaced). Returns that cycle's index.
  long request(const PathCorrection& next);
  PathCorrection latest() const;

  int bins() const { return bins_; }
  double periodS() const { return periodS_; }

 private:
  struct Segment {
    long index = 0;
    PathCorrection c0;
    PathCorrection c1;
  };
  Eigen::Vector2d correction(double tS) const;  // under the lock
  Eigen::Vector2d correctionIn(long index, double phase) const;

  mutable std::mutex mutex_;
  model::Orbit reference_;
  double periodS_;
  Eigen::Matrix2d inverse_;
  int bins_;
  std::vector<Segment> segments_;
  double lastEvaluatedS_ = -1.0;
};

}  // namespace ballcloth::device

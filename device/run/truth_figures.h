// How a run went for the ball itself, by a simulated plant's truth (device/hand/plant_truth.h):
// the tracking error of the true contact point against the reference, and the true ball's net
// rotation and spin rate, overall and over the last cycles, in the same shape as the run's own
// figures from its estimate (run_evaluator.h, cycle_figures.h) so the two read side by side.
//
// It judges; it never feeds back. RunController gives it the truth that travels beside the bench's
// samples, and nothing that controls or estimates reads what it computes. A run on a real bench
// has no truth and no such figures.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "device/hand/plant_truth.h"
#include "device/recording/session_manifest.h"
#include "device/run/cycle_figures.h"
#include "model/spin_accumulator.h"

namespace ballcloth::device {

class TruthFigures {
 public:
  // periodS: the reference's period (> 0), as the run's own figures count it.
  explicit TruthFigures(double periodS);

  // One sample at plan time tS in cycle `at`, with the reference and the plant's truth there.
  void add(double tS, const CyclePosition& at, const Eigen::Vector2d& XcrMm,
           const PlantTruth& truth);

  long samples() const { return samples_; }
  // None before the first truth.
  std::optional<SessionTruthSummary> summary() const;

 private:
  model::SpinAccumulator spin_;
  CycleFigures cycles_;
  long samples_ = 0;
  bool hasPose_ = true;
  double errorSumMm_ = 0.0;
};

}  // namespace ballcloth::device

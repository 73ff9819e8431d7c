// The run's figures (docs/model.md section 7), computed one sample at a time from what a recording
// holds, so that a live run and the replay of its recording give the same summary:
//
//   orientation, Xce the one estimate of the ball (BallEstimator: Q seeded at the first sample from
//                    the IMU's own roll/pitch/yaw, Xce from the caller's Xce0, then exact gyro
//                    integration)
//   tracking error   mean over samples of |Xcr - Xce|, mm
//   net rotation     the accumulated signed rotation over the N = floor(duration f) whole cycles
//                    from the first sample (model::SpinAccumulator, the streaming form of
//                    model::evaluateSpin), deg; mean spin = that * f / N. With less than one whole
//                    cycle: the rotation between first and last sample.
//
// Memory stays the same however long the run: running sums and the orientations at the first and
// latest sample and the last cycle boundary, never the history.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "device/recording/bench_row.h"
#include "device/recording/session_manifest.h"
#include "device/run/ball_estimator.h"
#include "device/run/cycle_figures.h"
#include "model/spin_accumulator.h"

namespace ballcloth::device {

struct RunSummary {
  long samples = 0;
  double durationS = 0.0;  // from the first to the last sample
  double trackingErrorMm = 0.0;
  double meanSpinDegPerS = 0.0;
  double netRotationDeg = 0.0;  // signed: positive = counter-clockwise about the vertical
  Eigen::Vector3d netAxis{0, 0, 1};
  int cycles = 0;  // whole reference periods evaluated (cycles completed, for a feedback run)
  // Means over the last 5 completed cycles, or all when fewer (cycle_figures.h).
  double spinRateFinalDegPerS = 0.0;
  double trackingErrorFinalMm = 0.0;
  std::optional<SessionController> controller;  // where a feedback loop ended (feedback_loop.h)
  // How the run went by the simulated plant's truth (truth_figures.h); none on a real bench.
  std::optional<SessionTruthSummary> truth;
  long droppedFrames = 0;
  std::string session;  // the session folder, empty when not recorded
};

// The CLI's contract: samples, duration_s, tracking_error_mm, mean_spin_deg_s, net_rotation_deg,
// dropped_frames, session (plus cycles, net_axis, spin_rate_final_deg_s, tracking_error_final_mm,
// for a feedback run controller, and on a simulated plant truth).
nlohmann::json toJson(const RunSummary& s);

class RunEvaluator {
 public:
  // R: ball radius (mm); periodS: the reference's period (> 0).
  RunEvaluator(double R, double periodS);

  // Takes the IMU sample into the estimate (the first sample sets Xce to Xce0Mm) and accumulates
  // the figures. Live runs and replays call this with the same numbers, so they agree exactly.
  // Returns the complete row, with the estimate's orientation after the sample.
  // The cycle figures count cycles of the fixed period.
  BenchRow add(const Sample& s, const Eigen::Vector2d& XcrMm, const Eigen::Vector2d& Xce0Mm);
  // The same, with the cycle the sample falls in given by the caller (a feedback loop's schedule).
  BenchRow add(const Sample& s, const Eigen::Vector2d& XcrMm, const Eigen::Vector2d& Xce0Mm,
               const CyclePosition& cycle);

  const BallEstimator& estimate() const { return estimate_; }
  const CycleFigures& cycles() const { return cycles_; }
  long samples() const { return samples_; }
  RunSummary summary() const;

 private:
  BallEstimator estimate_;
  model::SpinAccumulator spin_;
  CycleFigures cycles_;
  double periodS_;
  long samples_ = 0;
  double errorSumMm_ = 0.0;
};

}  // namespace ballcloth::device

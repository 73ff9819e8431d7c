// The run's figures (docs/model.md section 7), computed one sample at a time from what a recording
// holds, so that a live run and the replay of its recording give the same summary:
//
//   orientation      Q from the gyro (model::DeadReckoner, exact per-sample integration), seeded at
//                    the first sample from the IMU's own roll/pitch/yaw (the ball has usually
//                    rolled while the fingertips moved to the start of the plan)
//   tracking error   mean over samples of |Xcr - Xce|, mm
//   net rotation     the accumulated signed rotation over the N = floor(duration f) whole cycles
//                    from the first sample (model::evaluateSpin), deg; mean spin = that * f / N.
//                    With less than one whole cycle: the rotation between first and last sample.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "device/recording/session_row.h"
#include "model/dead_reckoning.h"
#include "model/evaluation.h"

namespace ballcloth::device {

struct RunSummary {
  long samples = 0;
  double durationS = 0.0;  // from the first to the last sample
  double trackingErrorMm = 0.0;
  double meanSpinDegPerS = 0.0;
  double netRotationDeg = 0.0;  // signed: positive = counter-clockwise about the vertical
  Eigen::Vector3d netAxis{0, 0, 1};
  int cycles = 0;  // whole reference periods evaluated
  long droppedFrames = 0;
  std::string session;  // the session folder, empty when not recorded
};

// The CLI's contract: samples, duration_s, tracking_error_mm, mean_spin_deg_s, net_rotation_deg,
// dropped_frames, session (plus cycles and net_axis).
nlohmann::json toJson(const RunSummary& s);

// Body -> base from the IMU's roll, pitch, yaw (Z-Y-X Euler, deg): Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond orientationFromDeviceAngles(const Eigen::Vector3d& rollPitchYawDeg);

class RunEvaluator {
 public:
  // R: ball radius (mm); periodS: the reference's period (> 0).
  RunEvaluator(double R, double periodS);

  // Integrates the orientation from the sample's gyro over the time since the previous sample,
  // dead-reckons Xce (the first sample sets it to Xce0Mm) and accumulates the figures. Live runs
  // and replays call this with the same numbers, so they agree exactly. Returns the complete row.
  SessionRow add(const Sample& s, const Eigen::Vector2d& XcrMm, const Eigen::Vector2d& Xce0Mm);

  const Eigen::Quaterniond& orientation() const { return reckoner_->orientation(); }
  long samples() const { return static_cast<long>(series_.tS.size()); }
  RunSummary summary() const;

 private:
  double R_;
  double periodS_;
  std::optional<model::DeadReckoner> reckoner_;
  double lastTS_ = 0.0;
  model::OrientationSeries series_;
  double errorSumMm_ = 0.0;
};

}  // namespace ballcloth::device

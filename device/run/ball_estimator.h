// The one estimate of the ball's orientation Q and contact point Xce from the IMU stream
// (docs/model.md section 5). The run's rows and summary (RunEvaluator) and the views (the GUI's
// LiveModel, in runs, in manual mode and in replays) all take it from this class with one rule:
//
//   first IMU sample  Q from the IMU's own roll, pitch, yaw (the ball has usually rolled before the
//                     stream or the run starts, and the IMU's fusion knows where it is); Xce =
//                     Xce0, the model's contact point there, which the caller knows
//   later samples     the sample's gyro held over the time since the previous sample (the IMU
//                     integrates up to its time stamp): Q <- Q exp(omega dt), Xce += R dt
//                     (omega_y, -omega_x) with omega in the base frame (model::DeadReckoner, no
//                     tilt gain: exact gyro integration)
//   a gap             a step longer than kMaxStepS, or one that does not go forward in time, is not
//                     integrated: Q and Xce hold (a pause in the stream, not 0.5 s of the last
//                     rate)
//
// Two estimators fed the same samples agree to the bit, which is what lets a replay of a recording
// show what the live run showed and summarised.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "device/recording/sample.h"
#include "model/dead_reckoning.h"

namespace ballcloth::device {

class BallEstimator {
 public:
  static constexpr double kMaxStepS = 0.5;

  // R: ball radius, mm. Throws std::invalid_argument when it is not positive and finite.
  explicit BallEstimator(double R);

  // One sample. A sample without IMU data changes nothing. The first IMU sample starts the estimate
  // (Xce0Mm is used there only); a later one integrates the gyro per the rule above. Returns
  // whether the estimate started or moved.
  bool add(const Sample& s, const Eigen::Vector2d& Xce0Mm);
  // Forget everything: the next IMU sample starts again.
  void reset() { reckoner_.reset(); }

  bool started() const { return reckoner_.has_value(); }
  // Body -> base; identity before the first IMU sample.
  const Eigen::Quaterniond& orientation() const;
  // Xce, mm; zero before the first IMU sample.
  const Eigen::Vector2d& contactEstimate() const;
  // The time of the latest IMU sample taken in (integrated or not).
  double lastTS() const { return lastTS_; }

 private:
  double R_;
  std::optional<model::DeadReckoner> reckoner_;
  double lastTS_ = 0.0;
};

}  // namespace ballcloth::device

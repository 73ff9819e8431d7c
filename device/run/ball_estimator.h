// The one estimate of the ball's orientation Q and of its contact point from the hand's samples
// (docs/model.md sections 5.4 and 5.7). The run's rows and summary (RunEvaluator) and the views
// (the GUI's LiveModel, in runs, in manual mode and in replays) all take them from this class, with
// one rule. Three estimates of the contact point come out of it:
//
//   Xce  the gyro's dead reckoning through the rolling constraint (model::DeadReckoner, no tilt
//        gain: exact gyro integration); it reads the ball's slip as motion it did not make;
//   Xck  the kinematic contact: the equilibrium at the measured fingertip heights
//        (kinematic_contact.h); blind to slip, only as good as the model and the servos' reading;
//   Xcf  the fused one: Xck's position, the gyro's fast motion (fused_contact.h).
//
//   first IMU sample  Q from the IMU's own roll, pitch, yaw (the ball has usually rolled before the
//                     stream or the run starts, and the IMU's fusion knows where it is); Xce =
//                     Xce0, the model's contact point there, which the caller knows; Xck the
//                     equilibrium at the heights (Xce0 when there is none); Xcf = Xck
//   later samples     the sample's gyro held over the time since the previous sample (the IMU
//                     integrates up to its time stamp): Q <- Q exp(omega dt), Xce += R dt
//                     (omega_y, -omega_x) with omega in the base frame; Xck at the new heights; Xcf
//                     moves by Xce's step and is pulled towards Xck
//   a gap             a step longer than kMaxStepS, or one that does not go forward in time, is not
//                     integrated: Q and Xce hold (a pause in the stream, not 0.5 s of the last
//                     rate); Xck still follows the heights and Xcf, after a pause, goes to it
//
// Two estimators fed the same samples agree to the bit, which is what lets a replay of a recording
// show what the live run showed and summarised.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "device/recording/sample.h"
#include "device/recording/contact_estimate.h"
#include "device/run/cycle_figures.h"
#include "device/run/fused_contact.h"
#include "device/run/kinematic_contact.h"
#include "model/dead_reckoning.h"
#include "model/params.h"

namespace ballcloth::device {

class BallEstimator {
 public:
  static constexpr double kMaxStepS = 0.5;

  // p: the planner's geometry (R for the rolling constraint, the whole of it for the kinematic
  // contact). Throws std::invalid_argument for invalid params or a bad time constant.
  explicit BallEstimator(const model::Params& p,
                         double fusionTimeConstantS = FusedContact::kDefaultTimeConstantS);

  // One sample. A sample without IMU data changes nothing. The first IMU sample starts the estimate
  // (Xce0Mm is used there only); a later one integrates the gyro per the rule above. Returns
  // whether the estimate started or the gyro moved it.
  bool add(const Sample& s, const Eigen::Vector2d& Xce0Mm);
  // Forget everything: the next IMU sample starts again.
  void reset();

  bool started() const { return reckoner_.has_value(); }
  // Body -> base; identity before the first IMU sample.
  const Eigen::Quaterniond& orientation() const;
  // Xce, mm; zero before the first IMU sample.
  const Eigen::Vector2d& contactEstimate() const;
  // Xck and Xcf, mm; zero before the first IMU sample.
  const Eigen::Vector2d& kinematicContact() const { return kinematic_.contact(); }
  const Eigen::Vector2d& fusedContact() const { return fused_.contact(); }
  const Eigen::Vector2d& contact(ContactEstimate e) const;
  // Whether the last sample's heights had an equilibrium (kinematic_contact.h).
  bool kinematicMeasured() const { return kinematic_.measured(); }
  long kinematicMisses() const { return kinematic_.misses(); }
  // How far the last sample moved the gyro's and the kinematic path (the slip indicator's steps),
  // mm: both 0 unless the kinematic contact was measured at that sample and at the one before and
  // the gyro was integrated between them.
  const ContactSteps& lastSteps() const { return steps_; }
  // The time of the latest IMU sample taken in (integrated or not).
  double lastTS() const { return lastTS_; }

 private:
  double R_;
  std::optional<model::DeadReckoner> reckoner_;
  KinematicContact kinematic_;
  FusedContact fused_;
  ContactSteps steps_;
  double lastTS_ = 0.0;
};

}  // namespace ballcloth::device

// The figures of a run cycle by cycle (docs/model.md section 12.1): for each completed cycle of
// the reference, the net rotation of the ball about the vertical between the cycle's boundaries
// (the estimator's orientation there, slerped between the two samples that bracket a boundary,
// signed positive counter-clockwise as in section 7.4), the spin rate it makes over the cycle's
// length, the mean tracking error of the samples in it (|Xcr - Xc^|, Xc^ the estimate the run
// tracks by), and the lengths of the gyro's and of the kinematic contact path over it, whose ratio
// is the slip indicator (docs/model.md section 5.7): the gyro path over the kinematic path, the
// roll efficiency of the ball on the cloth as the two estimates see it.
//
// The boundaries come from the caller with every sample (CyclePosition): a fixed period for an
// open-loop run and a replay, the feedback loop's own schedule when it changes f. Memory stays
// the same however long the run: the figures of the last kFinalCycles cycles and running sums.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <optional>

namespace ballcloth::device {

// Where a sample falls: in cycle `index` (0, 1, ...), which began at plan time startS.
struct CyclePosition {
  long index = 0;
  double startS = 0.0;
};

// The cycle of a plan with a fixed period: floor(t / periodS). A period that is not finite and
// positive (a Lissajous orbit that never repeats) puts every sample in cycle 0.
CyclePosition fixedCyclePosition(double tS, double periodS);

// How far a change that a feedback loop makes over one cycle has gone at phase s in [0, 1]: the
// smoothstep 3 s^2 - 2 s^3, 0 at the start, 1 at the end, with no slope at either.
inline double cycleBlend(double s) { return s * s * (3.0 - 2.0 * s); }

// How far one sample moved the gyro's and the kinematic contact path, mm (ball_estimator.h).
struct ContactSteps {
  double gyroMm = 0.0;
  double kinematicMm = 0.0;
};

// The gyro path over the kinematic path; empty when the kinematic path is 0 (nothing to compare).
std::optional<double> slipIndicator(double gyroPathMm, double kinematicPathMm);

struct CycleFigure {
  long index = 0;
  double startS = 0.0;
  double durationS = 0.0;
  double rotationDeg = 0.0;  // signed net rotation about the vertical over the cycle
  double spinDegPerS = 0.0;  // rotationDeg / durationS
  double trackingErrorMm = 0.0;  // mean |Xcr - Xc^| over the cycle's samples
  double gyroPathMm = 0.0;       // length of the gyro's contact path over the cycle
  double kinematicPathMm = 0.0;  // length of the kinematic contact path over the cycle

  std::optional<double> slip() const { return slipIndicator(gyroPathMm, kinematicPathMm); }
};

class CycleFigures {
 public:
  static constexpr int kFinalCycles = 5;

  // One sample at plan time tS with the estimator's orientation Q, its tracking error and the
  // steps it made the two paths take. Returns true when the sample completed a cycle (then last()
  // is that cycle's figures). Samples that go back in time or into an earlier cycle are ignored.
  bool add(double tS, const CyclePosition& at, const Eigen::Quaterniond& Q, double errorMm,
           const ContactSteps& steps = {});

  long completed() const { return completed_; }
  const CycleFigure& last() const { return recent_.back(); }
  // Means over the last kFinalCycles completed cycles, or over all of them when fewer; with none,
  // the spin and error of everything so far (the rotation since the first sample over its time).
  double finalSpinDegPerS() const;
  double finalTrackingErrorMm() const;
  // The slip indicator over the last kFinalCycles completed cycles (their paths summed), or over
  // everything so far when none has completed; empty without a kinematic path.
  std::optional<double> finalSlip() const;
  // Over everything so far.
  std::optional<double> overallSlip() const { return slipIndicator(allGyroMm_, allKinematicMm_); }

 private:
  bool started_ = false;
  CyclePosition current_;
  double lastTS_ = 0.0;
  Eigen::Quaterniond lastQ_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond cycleStartQ_ = Eigen::Quaterniond::Identity();
  double firstTS_ = 0.0;
  Eigen::Quaterniond firstQ_ = Eigen::Quaterniond::Identity();
  double errorSumMm_ = 0.0;  // of the current cycle
  long errorSamples_ = 0;
  double allErrorSumMm_ = 0.0;
  long allSamples_ = 0;
  double gyroMm_ = 0.0;  // of the current cycle
  double kinematicMm_ = 0.0;
  double allGyroMm_ = 0.0;
  double allKinematicMm_ = 0.0;
  long completed_ = 0;
  std::deque<CycleFigure> recent_;
};

// The signed rotation about the vertical from Qa to Qb (body -> base), deg: the angle of the net
// rotation, positive when its axis points up.
double verticalRotationDeg(const Eigen::Quaterniond& Qa, const Eigen::Quaterniond& Qb);

}  // namespace ballcloth::device

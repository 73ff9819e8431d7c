// How well a run did (docs/model.md section 7): tracking error of the dead-reckoned contact point,
// net rotation of the ball over N cycles and the mean spin rate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/orientation.h"

namespace ballcloth::model {

// Sample times are rounded to the nanosecond, so t0 + N/f computed in floating point may land a
// hair past the last sample time of a run that covered it: that much past an end still counts.
inline constexpr double kSampleTimeSlackS = 1e-9;

// Mean over samples of |Xcr_i - Xce_i|, mm. Throws std::invalid_argument when the two series differ
// in length or are empty.
double trackingErrorMm(const std::vector<Eigen::Vector2d>& XcrMm,
                       const std::vector<Eigen::Vector2d>& XceMm);

// The rotation that takes orientation QStart to QEnd, in the base frame: QEnd QStart^-1, angle in
// [0, pi].
AxisAngle netRotation(const Eigen::Quaterniond& QStart, const Eigen::Quaterniond& QEnd);

// |omega| = dtheta f / N, rad/s. Throws std::invalid_argument for f <= 0 or cycles < 1.
double meanSpinRateRadPerS(double dthetaRad, double fHz, int cycles);

// A timestamped orientation series (body -> base), e.g. from an OrientationEstimator per IMU
// sample.
struct OrientationSeries {
  std::vector<double> tS;             // strictly increasing
  std::vector<Eigen::Quaterniond> Q;  // same length
  // Q at time t by slerp between the two bracketing samples. Throws std::out_of_range outside
  // [tS.front(), tS.back()].
  Eigen::Quaterniond at(double t) const;
};

// Spin over N cycles starting at t0. netAxis/netAngleRad is the rotation between the orientations
// at t0 and t0 + N/f, as docs/model.md defines it (angle in [0, pi], so it wraps once N dtheta
// passes 180 deg). accumulatedAngleRad adds the N per-cycle net rotations, each signed positive
// when it turns the ball counter-clockwise about the vertical (axis with z >= 0): it does not wrap
// as long as one cycle turns the ball by less than 180 deg, and meanSpinRateRadPerS = accumulated f
// / N.
struct SpinEvaluation {
  Eigen::Vector3d netAxis{0.0, 0.0, 1.0};
  double netAngleRad = 0.0;
  double accumulatedAngleRad = 0.0;
  // Axis of the accumulated rotation (mean of the per-cycle axes, each flipped to z >= 0, unit).
  Eigen::Vector3d accumulatedAxis{0.0, 0.0, 1.0};
  double meanSpinRateRadPerS = 0.0;
  // Largest |per-cycle angle|; near pi the accumulated figure is ambiguous.
  double maxCycleAngleRad = 0.0;
};

// Throws std::invalid_argument for f <= 0, cycles < 1, a malformed series, or a series that does
// not cover [t0, t0 + cycles / f].
SpinEvaluation evaluateSpin(const OrientationSeries& series, double fHz, int cycles,
                            double t0S = 0.0);

// The two steps of evaluateSpin that its streaming form (model/spin_accumulator.h) shares, so that
// both sum the same numbers in the same order. addSpinCycle adds the cycle from orientation start
// to end to e's accumulated angle and largest cycle angle and its axis (flipped to z >= 0) to
// axisSum; finishSpin sets e's accumulated axis and mean spin rate from those sums.
void addSpinCycle(SpinEvaluation& e, Eigen::Vector3d& axisSum, const Eigen::Quaterniond& start,
                  const Eigen::Quaterniond& end);
void finishSpin(SpinEvaluation& e, const Eigen::Vector3d& axisSum, double fHz, int cycles);

}  // namespace ballcloth::model

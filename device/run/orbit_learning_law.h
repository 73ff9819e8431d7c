// The orbit learning law (docs/model.md section 12.3), iterative learning control over the
// cycles of a reference orbit: from the correction c_k applied in cycle k and the error
// e_k = Xcr - Xce measured over it (both on the same bins of the period),
//
//   c_{k+1} = Q[c_k + L e_k],  |c_{k+1}(j)| <= limit,
//
// with the learning gain L in (0, 1] and Q a zero-phase low-pass over the period (a circular
// Gaussian of kQSigmaBins bins) that keeps what noise and the unmodelled high harmonics put into
// e_k from building up. The corrected input u = (1/k) B^-1 (Xcr + c) must stay within the travel
// and the speed limit (each with a margin) on every bin: when it would not, the correction is
// scaled down until it does (the plan without correction fits) and the decision says so. Pure.
#pragma once

#include <Eigen/Core>
#include <string>

#include "device/run/path_correction.h"

namespace ballcloth::device {

struct PathLimits {
  Eigen::Matrix2d inverse = Eigen::Matrix2d::Identity();  // (1/k) B^-1
  PathCorrection reference;  // Xcr at the bins' phases, mm
  double periodS = 2.0;
  double zLimitMm = 20.0;
  double maxSpeedMmPerS = 100.0;
};

struct LearningDecision {
  PathCorrection next;
  bool saturated = false;
  double scale = 1.0;   // how much of the learned correction fits (1: all)
  double peakMm = 0.0;  // largest |c| of next
  std::string message;
};

class OrbitLearningLaw {
 public:
  static constexpr double kQSigmaBins = 1.5;
  static constexpr double kTravelMargin = 0.98;
  static constexpr double kSpeedMargin = 0.95;

  // Throws std::invalid_argument for a gain outside (0, 1], a limit <= 0 or an empty reference.
  OrbitLearningLaw(double gain, double limitMm, PathLimits limits);

  LearningDecision update(const PathCorrection& applied, const PathCorrection& error);
  // Whether the input for correction c stays within the travel and the speed limit.
  bool feasible(const PathCorrection& c) const;

  double gain() const { return gain_; }
  int updates() const { return updates_; }

 private:
  double gain_;
  double limitMm_;
  PathLimits limits_;
  int updates_ = 0;
};

}  // namespace ballcloth::device

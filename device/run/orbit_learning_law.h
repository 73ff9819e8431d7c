// The orbit learning law (docs/model.md section 12.3), iterative learning control over the
// cycles of a reference orbit: from the correction c_k applied in cycle k and the error
// e_k = Xcr - Xc^ measured over it (both on the same bins of the period; Xc^ the estimate the
// loop learns from),
//
//   c_{k+1} = Q[c_k + L e_k],  |c_{k+1}(j)| <= limit,
//
//   L   the learning filter: the gain gamma in (0, 1] times a lead of the error by the servo lag
//       tau_L it assumes, less the lead a the input already has (the identified lag compensation):
//       L(m) = gamma exp(i m w0 (tau_L - a)) on harmonic m of the period, w0 = 2 pi / T;
//   Q   a zero-phase low-pass over the period (a circular Gaussian of kQSigmaBins bins) that keeps
//       what noise and the unmodelled high harmonics put into e_k from building up. Its handling
//       of the path's mean (harmonic 0) is a setting: passed whole when the estimate is absolute
//       (the kinematic and the fused contact: a constant offset is a real error the fingers can
//       take out), removed when it is the gyro's dead reckoning (whose mean is where it started
//       plus its drift, nothing the fingers can correct).
//
// It converges, harmonic by harmonic, when |Q(m) (1 - L(m) P(m))| < 1 for every m the bins hold,
// P the plant from the correction to the contact point. checkConvergence() evaluates that on the
// plant the planner believes: unit gain (the map the plan was made with) behind the servo lag
// tau_P it believes, with the input's lead a, P(m) = exp(i m w0 a) / (1 + i m w0 tau_P); the lead
// a cancels in L P, so what matters is how tau_L and the first-order phase of tau_P part at the
// harmonics Q lets through.
//
// The corrected input u = (1/k) B^-1 (Xcr + c) must stay within the travel and the speed limit
// (each with a margin) on every bin: when it would not, the correction is scaled down until it
// does (the plan without correction fits) and the decision says so. Pure.
#pragma once

#include <Eigen/Core>
#include <string>

#include "device/run/path_correction.h"

namespace ballcloth::device {

struct PathLimits {
  Eigen::Matrix2d inverse = Eigen::Matrix2d::Identity();  // (1/k) B^-1
  PathCorrection reference;                               // Xcr at the bins' phases, mm
  double periodS = 2.0;
  double zLimitMm = 20.0;
  double maxSpeedMmPerS = 100.0;
};

// The plant the planner believes, from the commanded correction to the contact point.
struct BelievedPlant {
  double lagS = 0.0;      // tau_P: first-order servo lag
  double advanceS = 0.0;  // a: how far the input runs ahead of the commanded path
};

struct LearningSettings {
  double gain = 0.5;        // gamma, (0, 1]
  double limitMm = 5.0;     // largest |c|
  double filterLagS = 0.0;  // tau_L: the servo lag the learning filter leads by, >= 0
  bool learnMean = true;    // Q passes the mean (true) or removes it (false)
  BelievedPlant plant;
};

struct LearningDecision {
  PathCorrection next;
  bool saturated = false;
  double scale = 1.0;   // how much of the learned correction fits (1: all)
  double peakMm = 0.0;  // largest |c| of next
  std::string message;
};

// max over m = 0..bins/2 of |Q(m) (1 - L(m) P(m))| for the settings with their gain replaced by
// `gain`, on the believed plant, over `bins` bins of periodS.
double convergenceBound(const LearningSettings& s, double gain, int bins, double periodS);

struct ConvergenceCheck {
  bool ok = false;      // a usable gain converges on the believed plant
  double gain = 0.0;    // the gain to run: the one asked for, or lowered until it converges
  double bound = 0.0;   // convergenceBound at that gain (< 1 when ok)
  std::string message;  // why the gain was lowered, or why the law is refused; empty otherwise
};

// Checks the asked gain against the believed plant; when it does not converge, lowers it to 90 %
// of the largest gain that does, and refuses (ok false) when that is below kMinGain.
ConvergenceCheck checkConvergence(const LearningSettings& s, int bins, double periodS);

class OrbitLearningLaw {
 public:
  static constexpr double kQSigmaBins = 1.5;
  static constexpr double kTravelMargin = 0.98;
  static constexpr double kSpeedMargin = 0.95;
  static constexpr double kMinGain = 0.05;

  // Throws std::invalid_argument for a gain outside (0, 1], a limit <= 0, a negative or
  // non-finite lag or advance, or fewer than 4 bins over a positive period. The gain is used as
  // given: checkConvergence() is the caller's.
  OrbitLearningLaw(const LearningSettings& settings, PathLimits limits);

  LearningDecision update(const PathCorrection& applied, const PathCorrection& error);
  // Whether the input for correction c stays within the travel and the speed limit.
  bool feasible(const PathCorrection& c) const;
  // Q of the law: the Gaussian low-pass, then the mean removed unless it is learned.
  PathCorrection lowPass(const PathCorrection& c) const;

  double gain() const { return settings_.gain; }
  // The lead L applies to the error, s: tau_L - a.
  double leadS() const { return settings_.filterLagS - settings_.plant.advanceS; }
  const LearningSettings& settings() const { return settings_; }
  int updates() const { return updates_; }

 private:
  LearningSettings settings_;
  PathLimits limits_;
  int updates_ = 0;
};

}  // namespace ballcloth::device

// Identification of the effective model from a recorded run (docs/model.md section 11): pure
// numerics on arrays of samples, no files. From the commanded and measured fingertip heights and
// the ball's gyro it estimates
//
//   gyro bias       the mean body-frame gyro over the rest segments (fingertips still for at least
//                   kMinRestS, less kRestMarginS at each end), which every later step subtracts;
//   linear map      Xce(t) = k B z(t) + c + d t by Gauss-Newton over (k, the angles of B's two unit
//                   columns, c, d), where Xce is the contact point dead-reckoned again from the
//                   bias-corrected gyro (section 5.4) and d takes up what drift is left;
//   spin efficiency eta in psi(t) = eta psi_r(t) + c: psi is the twist about the vertical of the
//                   ball's measured rotation since the start, psi_r that of the rotation the
//                   rolling constraint makes of the measured rolling alone (the base-frame rate
//                   with its vertical part removed, section 5.1);
//   servo lag       the time constant tau of z' = (zCmd - z) / tau (both fingers, the command
//                   linear between samples), by a bracketed one-dimensional least-squares search;
//
// each with a standard error. The residuals of a time series are correlated (a dead-reckoned
// error is a random walk), so every standard error is the least-squares one scaled by
// sqrt((1 + rho) / (1 - rho)), rho the lag-one autocorrelation of its residuals: the AR(1)
// correction for the smaller number of independent samples.
//
// The IMU alone cannot tell the roll efficiency from a wrong geometry (both scale Xce), so k is the
// effective gain; the caller compares it with the planner's.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "model/linear_map.h"

namespace ballcloth::model {

struct IdentificationInput {
  double R = 30.0;  // ball radius the dead reckoning uses, mm
  std::vector<double> tS;
  std::vector<Eigen::Vector2d> zCmdMm;
  std::vector<Eigen::Vector2d> zMm;
  std::vector<Eigen::Vector3d> gyroDps;  // body frame
  Eigen::Quaterniond Q0 = Eigen::Quaterniond::Identity();  // body -> base at the first sample
};

// Why a quantity could not be identified, with the figure that fell short.
enum class IdentificationRefusal {
  kTooFewSamples,     // value: the number of IMU samples
  kTooShort,          // value: the data's duration, s
  kZ1Still,           // value: the standard deviation of z1, mm
  kZ2Still,           // value: the standard deviation of z2, mm
  kFingersTogether,   // value: the correlation of z1 and z2
  kNoSpin,            // value: the spread of psi_r, deg
  kCommandStill,      // value: the standard deviation of the command's change per sample, mm
  kBadSamples,        // value: the index of the first non-finite or out-of-order sample
};

// English for the CLI, naming what cannot be identified and why.
std::string describe(IdentificationRefusal code, double value);

inline constexpr double kMinIdentificationS = 10.0;
inline constexpr int kMinIdentificationSamples = 200;
inline constexpr double kMinExcitationMm = 1.0;  // std of each z
inline constexpr double kMaxFingerCorrelation = 0.98;
inline constexpr double kMinSpinSpreadDeg = 1.0;
inline constexpr double kMinRestS = 1.0;
inline constexpr double kRestToleranceMm = 0.02;  // how still the fingertips are at rest
inline constexpr double kRestMarginS = 0.25;      // left out at each end of a rest
inline constexpr double kMaxLagS = 0.5;           // the lag search's bracket, [0, kMaxLagS]

struct Estimate {
  double value = 0.0;
  double stdError = 0.0;
};

struct Identification {
  bool ok = false;
  IdentificationRefusal refusal = IdentificationRefusal::kTooFewSamples;
  double refusalValue = 0.0;
  std::string error;  // describe(refusal, refusalValue) when !ok

  LinearMap map;  // effective k and B
  Estimate k;
  Estimate column1Deg;  // angle of B's first column from the x axis
  Estimate column2Deg;
  Eigen::Vector2d offsetMm{0, 0};       // c
  Eigen::Vector2d driftMmPerS{0, 0};    // d
  Estimate spinEfficiency;
  Estimate lagS;
  // Empty when the run has no rest segment of kMinRestS: the bias is then taken as zero.
  std::optional<Eigen::Vector3d> gyroBiasDps;
  Eigen::Vector3d gyroBiasStdErrorDps{0, 0, 0};
  double restS = 0.0;  // total time at rest the bias came from
  double residualMm = 0.0;  // rms of Xce - (k B z + c + d t)
  double lagResidualMm = 0.0;  // rms of z - the lagged command
  int samples = 0;
  double durationS = 0.0;
};

// Never throws; refuses (ok = false, error) data too short or too poor in excitation.
Identification identify(const IdentificationInput& in);

// The pieces, for tests and for callers that need one of them.

// Rest segments: maximal runs of samples over which neither finger's command nor measurement
// leaves a band of kRestToleranceMm, lasting at least kMinRestS. Returns [first, last] index pairs.
std::vector<std::pair<int, int>> restSegments(const IdentificationInput& in);

// The twist about the base vertical of a rotation, in (-pi, pi] (swing-twist decomposition).
double twistAboutVertical(const Eigen::Quaterniond& Q);

// The servo lag fit alone: tau and its standard error, and the rms residual, mm.
Estimate fitServoLag(const std::vector<double>& tS, const std::vector<Eigen::Vector2d>& zCmdMm,
                     const std::vector<Eigen::Vector2d>& zMm, double* residualMm = nullptr);

// The lagged command z(t) of z' = (zCmd - z) / tau from z(t0) = zMm[0], the command linear between
// samples (exact for that input).
std::vector<Eigen::Vector2d> lagResponse(const std::vector<double>& tS,
                                         const std::vector<Eigen::Vector2d>& zCmdMm,
                                         const Eigen::Vector2d& z0Mm, double tauS);

// sqrt((1 + rho) / (1 - rho)) for the lag-one autocorrelation rho of the series (clamped to
// [0, 0.999]).
double autocorrelationInflation(const std::vector<double>& residuals);

}  // namespace ballcloth::model

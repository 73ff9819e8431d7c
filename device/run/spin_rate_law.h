// The spin-rate feedback law (docs/model.md section 12.2): from the net rotation each completed
// cycle made about the vertical, estimate the spin efficiency eta (measured rotation / the
// rotation 2 pi w(C) the model gives for the circle that was commanded), then choose the circle
// radius C and the frequency f for the next cycles so that eta 2 pi w(C) = omega / f:
//
//   w = omega / (2 pi f eta),  C = R sqrt(w^2 + 2 w)                (section 6.2)
//
// at the lowest f in [f0, fMax] (0.01 Hz steps) where that C fits: the finger amplitude
// P = C max_i |(B^-1)_i:| / k within the travel and its peak speed 2 pi f P within the speed limit
// (each with a margin). When no f up to fMax fits, it holds the feasible circle that gives the
// most spin and says so (saturated).
//
// A cycle counts only when it says something about eta: it ran at a steady circle (not the ramp
// of a change) and its rotation stands clear of the gyro's noise, above kNoiseSigmas times the
// standard deviation sigma_rot the noise integrates to over the cycle (gyro_noise_meter.h). A
// ramp, a cycle inside the noise band and one that turned the ball the wrong way leave eta and C
// as they were. When even the target's own rotation per cycle, omega / f, lies inside that band,
// the sensor cannot tell the target from noise in a cycle: the law holds the circle it has and
// says so (below the noise floor) instead of chasing noise. eta is filtered (the first counted
// cycle taken whole, then half of each new one) and kept in [0.05, 10]; an update moves C by at
// most the factor kMaxStepRatio (and at least kMinStepMm), so small circles move as carefully as
// large ones. Pure: no clock, no hand, so the tests feed it synthetic cycles.
#pragma once

#include <Eigen/Core>
#include <string>

#include "device/run/gyro_noise_meter.h"

namespace ballcloth::device {

// Revolutions of spin per contact revolution of a circle of radius C on a ball of radius R:
// w = sqrt(1 + C^2 / R^2) - 1; and its inverse C = R sqrt(w^2 + 2 w).
double spinTurnsOfCircle(double CMm, double R);
double circleForSpinTurns(double w, double R);

struct CircleLimits {
  double R = 30.0;  // ball radius, mm
  double k = 1.0;   // the fitted map's gain
  Eigen::Matrix2d B = Eigen::Matrix2d::Identity();
  double zLimitMm = 20.0;
  double maxSpeedMmPerS = 100.0;
  double f0Hz = 0.5;    // the operator's f: never lower
  double fMaxHz = 1.5;  // never higher
  // The spin efficiency to start from: 1 (the model), or an identified model's.
  double initialEfficiency = 1.0;
};

struct CircleCommand {
  double CMm = 0.0;
  double fHz = 0.5;
};

// What one completed cycle gives the law.
struct SpinCycle {
  long index = 0;
  double rotationDeg = 0.0;  // signed net rotation about the vertical (cycle_figures.h)
  double durationS = 0.0;
  double meanTurns = 0.0;  // the model's mean w over the cycle for the circle that was commanded
  bool steady = true;      // false: the circle changed over the cycle (a ramp)
};

// What the law made of the last cycle.
enum class SpinCycleUse {
  kNone,      // no cycle yet
  kCounted,   // it updated eta
  kRamp,      // the circle changed over it
  kNoise,     // its rotation lies inside the noise band
  kReversed,  // it turned the ball clockwise, beyond the noise band
  kHeld,      // it stood clear of the noise, but the target lies below the noise floor
};

struct SpinRateDecision {
  CircleCommand command;
  bool saturated = false;
  double predictedDegPerS = 0.0;  // what the command should give at the estimated efficiency
  // The spin rate a cycle at the command's f must exceed to count, kNoiseSigmas sigma_rot f;
  // 0 while the noise is not known.
  double noiseFloorDegPerS = 0.0;
  bool belowNoiseFloor = false;  // the target lies inside the noise band: the circle is held
  SpinCycleUse lastCycle = SpinCycleUse::kNone;
  std::string message;  // plain words for the operator
};

class SpinRateLaw {
 public:
  static constexpr double kNoiseSigmas = 3.0;
  static constexpr double kMaxStepRatio = 1.5;
  static constexpr double kMinStepMm = 0.25;
  static constexpr double kTravelMargin = 0.98;
  static constexpr double kSpeedMargin = 0.95;

  // Throws std::invalid_argument for a negative or non-finite omega or bad limits.
  SpinRateLaw(double omegaDegPerS, const CircleLimits& limits);

  // The command before any measurement: the model's at the initial efficiency, made feasible.
  SpinRateDecision initial() const;
  // One completed cycle, the gyro's noise as measured so far, and the command that runs now (the
  // step limit counts from it, and it is what an uncounted cycle keeps).
  SpinRateDecision update(const SpinCycle& cycle, const GyroNoise& noise,
                          const CircleCommand& current);

  double efficiency() const { return efficiency_; }
  int updates() const { return updates_; }
  int skipped() const { return skipped_; }
  // The largest C that fits the travel and the speed limit at fHz.
  double maxCircleMm(double fHz) const;
  // The finger amplitude P (mm) of a circle of radius C.
  double amplitudeMm(double CMm) const;
  // The band a cycle of durationS must clear, kNoiseSigmas sigma_rot, deg.
  static double noiseBandDeg(const GyroNoise& noise, double durationS);

 private:
  SpinRateDecision decide(const CircleCommand* current) const;
  std::string cycleText(const SpinCycle& cycle, SpinCycleUse use, double bandDeg) const;

  double omegaDegPerS_;
  CircleLimits limits_;
  double rowNorm_;  // max_i |(B^-1)_i:|
  double efficiency_ = 1.0;
  int updates_ = 0;
  int skipped_ = 0;
  SpinRateDecision last_;  // the last command decided, without what became of a cycle
};

}  // namespace ballcloth::device

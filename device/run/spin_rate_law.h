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
// most spin and says so (saturated). eta is filtered (the first measurement taken whole, then half
// of each new one) and kept in [0.05, 2]; C moves at most kMaxStepMm per update. Pure: no clock,
// no hand, so the tests feed it synthetic cycles.
#pragma once

#include <Eigen/Core>
#include <string>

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
};

struct CircleCommand {
  double CMm = 0.0;
  double fHz = 0.5;
};

struct SpinRateDecision {
  CircleCommand command;
  bool saturated = false;
  double predictedDegPerS = 0.0;  // what the command should give at the estimated efficiency
  std::string message;            // plain words for the operator
};

class SpinRateLaw {
 public:
  static constexpr double kMaxStepMm = 4.0;
  static constexpr double kTravelMargin = 0.98;
  static constexpr double kSpeedMargin = 0.95;

  // Throws std::invalid_argument for a negative or non-finite omega or bad limits.
  SpinRateLaw(double omegaDegPerS, const CircleLimits& limits);

  // The command before any measurement: the model's (eta = 1), made feasible.
  SpinRateDecision initial() const;
  // One completed cycle turned the ball by rotationDeg about the vertical while the command's mean
  // w over the cycle was meanTurns; current is what runs now (the step limit counts from it).
  SpinRateDecision update(double rotationDeg, double meanTurns, const CircleCommand& current);

  double efficiency() const { return efficiency_; }
  int updates() const { return updates_; }
  // The largest C that fits the travel and the speed limit at fHz.
  double maxCircleMm(double fHz) const;
  // The finger amplitude P (mm) of a circle of radius C.
  double amplitudeMm(double CMm) const;

 private:
  SpinRateDecision decide(const CircleCommand* current) const;

  double omegaDegPerS_;
  CircleLimits limits_;
  double rowNorm_;  // max_i |(B^-1)_i:|
  double efficiency_ = 1.0;
  int updates_ = 0;
};

}  // namespace ballcloth::device

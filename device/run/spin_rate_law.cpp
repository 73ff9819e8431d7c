#include "device/run/spin_rate_law.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/number_text.h"

namespace ballcloth::device {

namespace {

constexpr double kStepHz = 0.01;
constexpr double kMinEfficiency = 0.05;
constexpr double kMaxEfficiency = 2.0;
constexpr double kMinTurns = 1e-5;  // below this a cycle says nothing about the efficiency

}  // namespace

double spinTurnsOfCircle(double CMm, double R) {
  const double c = CMm / R;
  return std::sqrt(1.0 + c * c) - 1.0;
}

double circleForSpinTurns(double w, double R) { return R * std::sqrt(std::max(0.0, w * w + 2.0 * w)); }

SpinRateLaw::SpinRateLaw(double omegaDegPerS, const CircleLimits& limits)
    : omegaDegPerS_(omegaDegPerS), limits_(limits) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!std::isfinite(omegaDegPerS) || omegaDegPerS < 0.0) {
    throw std::invalid_argument("spin-rate loop: the target spin must be >= 0 deg/s, got " +
                                model::numberText(omegaDegPerS));
  }
  if (!positive(limits.R) || !positive(limits.k) || !positive(limits.zLimitMm) ||
      !positive(limits.maxSpeedMmPerS) || !positive(limits.f0Hz) ||
      !(limits.fMaxHz >= limits.f0Hz) || !std::isfinite(limits.fMaxHz) ||
      std::abs(limits.B.determinant()) < 1e-9) {
    throw std::invalid_argument(
        "spin-rate loop: R, k, the travel, the speed limit and f must be positive, f max >= f and "
        "B invertible");
  }
  const Eigen::Matrix2d M = limits.B.inverse();
  rowNorm_ = std::max(M.row(0).norm(), M.row(1).norm());
}

double SpinRateLaw::amplitudeMm(double CMm) const { return CMm * rowNorm_ / limits_.k; }

double SpinRateLaw::maxCircleMm(double fHz) const {
  const double byTravel = kTravelMargin * limits_.zLimitMm;
  const double bySpeed = kSpeedMargin * limits_.maxSpeedMmPerS / (2.0 * std::numbers::pi * fHz);
  return std::min(byTravel, bySpeed) * limits_.k / rowNorm_;
}

SpinRateDecision SpinRateLaw::initial() const { return decide(nullptr); }

SpinRateDecision SpinRateLaw::update(double rotationDeg, double meanTurns,
                                     const CircleCommand& current) {
  if (std::isfinite(rotationDeg) && std::isfinite(meanTurns) && meanTurns > kMinTurns) {
    const double measured =
        std::clamp(rotationDeg / (360.0 * meanTurns), kMinEfficiency, kMaxEfficiency);
    efficiency_ = updates_ == 0 ? measured : efficiency_ + 0.5 * (measured - efficiency_);
    ++updates_;
  }
  return decide(&current);
}

SpinRateDecision SpinRateLaw::decide(const CircleCommand* current) const {
  using model::mmText;
  using model::numberText;
  SpinRateDecision d;
  const double eta = efficiency_;
  const auto rateOf = [&](double CMm, double fHz) {
    return eta * 360.0 * spinTurnsOfCircle(CMm, limits_.R) * fHz;
  };
  const auto limitStep = [&](double CMm) {
    if (!current) return CMm;
    return std::clamp(CMm, current->CMm - kMaxStepMm, current->CMm + kMaxStepMm);
  };
  const int steps = static_cast<int>(std::floor((limits_.fMaxHz - limits_.f0Hz) / kStepHz + 1e-9));
  double bestRate = -1.0;
  CircleCommand best;
  for (int i = 0; i <= steps + 1; ++i) {
    const double f = i <= steps ? limits_.f0Hz + i * kStepHz : limits_.fMaxHz;
    const double w = omegaDegPerS_ / (360.0 * f * eta);
    const double C = circleForSpinTurns(w, limits_.R);
    const double Cmax = maxCircleMm(f);
    if (C <= Cmax) {
      d.command = {std::min(limitStep(C), Cmax), f};
      d.predictedDegPerS = rateOf(d.command.CMm, f);
      d.message = "on target: C = " + mmText(d.command.CMm) + " mm at f = " + numberText(f) +
                  " Hz for " + numberText(omegaDegPerS_) + " deg/s (estimated spin efficiency " +
                  numberText(eta) + ")";
      if (f > limits_.f0Hz + 1e-9) {
        d.message += "; f raised from " + numberText(limits_.f0Hz) +
                     " Hz because the circle needed there is beyond the travel or speed limit";
      }
      return d;
    }
    if (const double rate = rateOf(Cmax, f); rate > bestRate) {
      bestRate = rate;
      best = {Cmax, f};
    }
  }
  d.saturated = true;
  d.command = {std::min(limitStep(best.CMm), best.CMm), best.fHz};
  d.predictedDegPerS = rateOf(d.command.CMm, d.command.fHz);
  d.message = "saturated: " + numberText(omegaDegPerS_) +
              " deg/s needs a larger circle than the travel of " + mmText(limits_.zLimitMm) +
              " mm and the finger speed of " + numberText(limits_.maxSpeedMmPerS) +
              " mm/s allow at any f up to " + numberText(limits_.fMaxHz) +
              " Hz; holding the best feasible circle, C = " + mmText(d.command.CMm) +
              " mm at f = " + numberText(d.command.fHz) + " Hz, for about " +
              numberText(d.predictedDegPerS) + " deg/s (estimated spin efficiency " +
              numberText(eta) + ")";
  return d;
}

}  // namespace ballcloth::device

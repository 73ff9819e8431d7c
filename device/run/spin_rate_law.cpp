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
// A plant may turn the ball several times what the model's circle gives at small circles: the
// physics bench pivots it at the contact (docs/model.md section 15.4), which no circle law
// describes, and at 3 deg/s its efficiency settles near 3.6. A bound of 2 held such a loop far
// above its target while it planned for it.
constexpr double kMaxEfficiency = 10.0;
constexpr double kMinTurns = 1e-5;  // below this a cycle says nothing about the efficiency

}  // namespace

double spinTurnsOfCircle(double CMm, double R) {
  const double c = CMm / R;
  return std::sqrt(1.0 + c * c) - 1.0;
}

double circleForSpinTurns(double w, double R) {
  return R * std::sqrt(std::max(0.0, w * w + 2.0 * w));
}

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
  if (!(limits.initialEfficiency >= kMinEfficiency && limits.initialEfficiency <= kMaxEfficiency)) {
    throw std::invalid_argument("spin-rate loop: the initial spin efficiency must be in [" +
                                model::numberText(kMinEfficiency) + ", " +
                                model::numberText(kMaxEfficiency) + "], got " +
                                model::numberText(limits.initialEfficiency));
  }
  const Eigen::Matrix2d M = limits.B.inverse();
  rowNorm_ = std::max(M.row(0).norm(), M.row(1).norm());
  efficiency_ = limits.initialEfficiency;
  last_ = decide(nullptr);
}

double SpinRateLaw::amplitudeMm(double CMm) const { return CMm * rowNorm_ / limits_.k; }

double SpinRateLaw::maxCircleMm(double fHz) const {
  const double byTravel = kTravelMargin * limits_.zLimitMm;
  const double bySpeed = kSpeedMargin * limits_.maxSpeedMmPerS / (2.0 * std::numbers::pi * fHz);
  return std::min(byTravel, bySpeed) * limits_.k / rowNorm_;
}

double SpinRateLaw::noiseBandDeg(const GyroNoise& noise, double durationS) {
  return kNoiseSigmas * noise.rotationSigmaDeg(durationS);
}

SpinRateDecision SpinRateLaw::initial() const { return decide(nullptr); }

SpinRateDecision SpinRateLaw::update(const SpinCycle& cycle, const GyroNoise& noise,
                                     const CircleCommand& current) {
  using model::numberText;
  const double bandDeg = noiseBandDeg(noise, cycle.durationS);
  // The floor at the f that runs now: the band over one cycle there, as a rate.
  const auto floorAt = [&](double fHz) { return noiseBandDeg(noise, 1.0 / fHz) * fHz; };
  const bool below = noise.known() && omegaDegPerS_ <= floorAt(current.fHz);
  SpinCycleUse use = SpinCycleUse::kCounted;
  if (!cycle.steady) {
    use = SpinCycleUse::kRamp;
  } else if (!noise.known() || !std::isfinite(cycle.rotationDeg) ||
             std::abs(cycle.rotationDeg) <= bandDeg) {
    use = SpinCycleUse::kNoise;
  } else if (cycle.rotationDeg < 0.0) {
    use = SpinCycleUse::kReversed;
  } else if (below || !std::isfinite(cycle.meanTurns) || cycle.meanTurns <= kMinTurns) {
    use = SpinCycleUse::kHeld;
  }
  SpinRateDecision d;
  if (use == SpinCycleUse::kCounted) {
    const double measured =
        std::clamp(cycle.rotationDeg / (360.0 * cycle.meanTurns), kMinEfficiency, kMaxEfficiency);
    efficiency_ = updates_ == 0 ? measured : efficiency_ + 0.5 * (measured - efficiency_);
    ++updates_;
    last_ = decide(&current);
    // The plan aims at the target; whether the ball got there is the counted cycle's to say. One
    // further than a tenth of the target (or the noise floor) from it keeps the plan from calling
    // itself on target.
    const double rate = cycle.rotationDeg / cycle.durationS;
    const double tolerance = std::max(0.1 * omegaDegPerS_, floorAt(current.fHz));
    const std::string onTarget = "on target: ";
    if (std::abs(rate - omegaDegPerS_) > tolerance && last_.message.rfind(onTarget, 0) == 0) {
      last_.message = "approaching the target (the last counted cycle spun at " + numberText(rate) +
                      " deg/s): " + last_.message.substr(onTarget.size());
    }
    d = last_;
  } else {
    // An uncounted cycle moves nothing: the command that runs stays.
    ++skipped_;
    d = last_;
    d.command = current;
  }
  d.lastCycle = use;
  d.noiseFloorDegPerS = noise.known() ? floorAt(d.command.fHz) : 0.0;
  d.belowNoiseFloor = noise.known() && omegaDegPerS_ <= d.noiseFloorDegPerS;
  if (d.belowNoiseFloor) {
    const double perCycleDeg = omegaDegPerS_ / d.command.fHz;
    d.message = "below the noise floor: the target of " + numberText(omegaDegPerS_) +
                " deg/s turns the ball " + numberText(perCycleDeg) +
                " deg per cycle at f = " + numberText(d.command.fHz) + " Hz, inside the " +
                numberText(noiseBandDeg(noise, 1.0 / d.command.fHz)) + " deg (" +
                numberText(kNoiseSigmas) + " sigma) that the gyro's noise of " +
                numberText(noise.sigmaDps) +
                " deg/s integrates to over a cycle; the sensor "
                "resolves a spin from " +
                numberText(d.noiseFloorDegPerS) +
                " deg/s in a cycle. Holding C = " + model::mmText(d.command.CMm) +
                " mm (estimated spin efficiency " + numberText(efficiency_) + ")";
  } else {
    d.message += "; " + cycleText(cycle, use, bandDeg);
  }
  return d;
}

std::string SpinRateLaw::cycleText(const SpinCycle& cycle, SpinCycleUse use, double bandDeg) const {
  using model::numberText;
  const std::string which = "cycle " + std::to_string(cycle.index + 1);
  const std::string rotation = numberText(cycle.rotationDeg) + " deg";
  switch (use) {
    case SpinCycleUse::kCounted:
      return which + " turned the ball " + rotation + " and counted";
    case SpinCycleUse::kRamp:
      return which + " ramped the circle and does not count";
    case SpinCycleUse::kNoise:
      if (bandDeg <= 0.0) return which + " does not count: the gyro's noise is not measured yet";
      return which + " turned the ball " + rotation + ", inside the " + numberText(bandDeg) +
             " deg band of the gyro's noise, and does not count";
    case SpinCycleUse::kReversed:
      return which + " turned the ball the wrong way (" + rotation + ") and does not count";
    case SpinCycleUse::kHeld:
    case SpinCycleUse::kNone:
      break;
  }
  return which + " does not count: its circle gives no spin to measure";
}

SpinRateDecision SpinRateLaw::decide(const CircleCommand* current) const {
  using model::mmText;
  using model::numberText;
  SpinRateDecision d;
  const double eta = efficiency_;
  const auto rateOf = [&](double CMm, double fHz) {
    return eta * 360.0 * spinTurnsOfCircle(CMm, limits_.R) * fHz;
  };
  // Relative steps: a factor kMaxStepRatio either way, never less than kMinStepMm.
  const auto limitStep = [&](double CMm) {
    if (!current) return CMm;
    const double c = current->CMm;
    const double up = std::max(c * kMaxStepRatio, c + kMinStepMm);
    const double down = std::max(0.0, std::min(c / kMaxStepRatio, c - kMinStepMm));
    return std::clamp(CMm, down, up);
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

#include "model/excitation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/number_text.h"

namespace ballcloth::model {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kScanRateHz = 1000.0;

// The fade w(s) and its derivative, s = t - restS.
double fade(const Excitation& e, double s) {
  if (s <= 0.0) return 0.0;
  if (s >= e.fadeS) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * s / e.fadeS));
}

double fadeRate(const Excitation& e, double s) {
  if (s <= 0.0 || s >= e.fadeS) return 0.0;
  return 0.5 * std::numbers::pi / e.fadeS * std::sin(std::numbers::pi * s / e.fadeS);
}

template <typename F>
Eigen::Vector2d scanPeak(const Excitation& e, F f) {
  Eigen::Vector2d peak(0.0, 0.0);
  const double end = e.restS + e.fadeS + e.periodS();
  const int n = static_cast<int>(std::ceil(end * kScanRateHz));
  for (int i = 0; i <= n; ++i) {
    peak = peak.cwiseMax(f(static_cast<double>(i) / kScanRateHz).cwiseAbs());
  }
  return peak;
}

}  // namespace

Eigen::Vector2d Excitation::inputAt(double tS) const {
  const double s = tS - restS;
  const double w = fade(*this, s);
  Eigen::Vector2d u(0.0, 0.0);
  if (w == 0.0) return u;
  for (int i = 0; i < 2; ++i) {
    for (const ExcitationTone& t : tones[i]) {
      u[i] += t.amplitudeMm * std::sin(kTwoPi * t.fHz * s + t.phaseRad);
    }
  }
  return w * u;
}

Eigen::Vector2d Excitation::velocityAt(double tS) const {
  const double s = tS - restS;
  const double w = fade(*this, s);
  const double dw = fadeRate(*this, s);
  Eigen::Vector2d v(0.0, 0.0);
  if (w == 0.0) return v;
  for (int i = 0; i < 2; ++i) {
    for (const ExcitationTone& t : tones[i]) {
      const double arg = kTwoPi * t.fHz * s + t.phaseRad;
      v[i] += t.amplitudeMm * (w * kTwoPi * t.fHz * std::cos(arg) + dw * std::sin(arg));
    }
  }
  return v;
}

Eigen::Vector2d Excitation::peakMm() const {
  return scanPeak(*this, [this](double t) { return inputAt(t); });
}

Eigen::Vector2d Excitation::peakSpeedMmPerS() const {
  return scanPeak(*this, [this](double t) { return velocityAt(t); });
}

Excitation defaultExcitation(double zLimitMm, double maxSpeedMmPerS, double fraction) {
  Excitation e;
  // The shared 0.5 Hz tone has the phases of the spin plan for the ideal B (5 pi/6, 7 pi/6): the
  // contact point circles clockwise and the ball spins counter-clockwise.
  const double pi = std::numbers::pi;
  e.tones[0] = {{0.2, 5.0, 0.0}, {0.5, 6.0, 5.0 * pi / 6.0}, {1.1, 2.5, 0.0}};
  e.tones[1] = {{0.3, 5.0, 0.0}, {0.5, 6.0, 7.0 * pi / 6.0}, {0.8, 3.0, 0.0}};
  const double scale = fraction * zLimitMm / e.peakMm().maxCoeff();
  for (auto& finger : e.tones) {
    for (ExcitationTone& t : finger) t.amplitudeMm *= scale;
  }
  if (maxSpeedMmPerS > 0.0) {
    const double speed = e.peakSpeedMmPerS().maxCoeff();
    if (speed > maxSpeedMmPerS) {
      const double slow = maxSpeedMmPerS / speed;
      for (auto& finger : e.tones) {
        for (ExcitationTone& t : finger) t.amplitudeMm *= slow;
      }
    }
  }
  return e;
}

std::optional<std::string> validate(const Excitation& e) {
  if (!std::isfinite(e.restS) || e.restS < 0.0) {
    return "excitation: the rest must be >= 0 s, got " + numberText(e.restS);
  }
  if (!std::isfinite(e.fadeS) || e.fadeS < 0.0) {
    return "excitation: the fade must be >= 0 s, got " + numberText(e.fadeS);
  }
  for (int i = 0; i < 2; ++i) {
    const std::string finger = "excitation: finger " + std::to_string(i + 1);
    if (e.tones[i].empty()) return finger + " has no tone";
    for (const ExcitationTone& t : e.tones[i]) {
      if (!std::isfinite(t.fHz) || t.fHz <= 0.0 || t.fHz > 10.0) {
        return finger + ": tone frequency must be in (0, 10] Hz, got " + numberText(t.fHz);
      }
      if (!std::isfinite(t.amplitudeMm) || t.amplitudeMm < 0.0) {
        return finger + ": tone amplitude must be >= 0 mm, got " + numberText(t.amplitudeMm);
      }
      if (!std::isfinite(t.phaseRad)) return finger + ": tone phase must be finite";
    }
  }
  return std::nullopt;
}

}  // namespace ballcloth::model

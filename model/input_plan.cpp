#include "model/input_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace ballcloth::model {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxSamples = 1e7;

// Largest |m . Xcr(t)| for a Lissajous orbit with kappa = q'/q: the orbit repeats after q turns of
// the Y component, so scan that range finely and polish the best point by golden section.
double lissajousPeak(const Orbit& o, const Eigen::RowVector2d& m) {
  const double A = o.amplitudeMm;
  const double periodS = o.periodS();
  // kappa with no small denominator: the curve fills the torus, so the supremum is reached in the
  // limit where both sines line up.
  if (!std::isfinite(periodS)) {
    return A * (std::abs(m(0)) + std::abs(m(1)));
  }
  const auto value = [&](double th) {
    return std::abs(m(0) * A * std::sin(o.param * th - std::numbers::pi / 2) +
                    m(1) * A * std::sin(th));
  };
  const double span = kTwoPi * o.fHz * periodS;
  const int n = static_cast<int>(std::ceil(512.0 * std::max(1.0, o.param) * span / kTwoPi));
  const double h = span / n;
  double best = 0.0;
  double bestTh = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = value(i * h);
    if (v > best) {
      best = v;
      bestTh = i * h;
    }
  }
  double lo = bestTh - h;
  double hi = bestTh + h;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 80; ++i) {
    const double a = hi - g * (hi - lo);
    const double b = lo + g * (hi - lo);
    if (value(a) > value(b)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  return std::max(best, value(0.5 * (lo + hi)));
}

Eigen::Vector2d peakInput(const Orbit& o, const Eigen::Matrix2d& inverse) {
  const double A = o.amplitudeMm;
  // The single-frequency orbits are Xcr = a sin th + b cos th, so z_i = (M a)_i sin + (M b)_i cos.
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  switch (o.type) {
    case OrbitType::kLine:
      a = A * Eigen::Vector2d(std::cos(o.param), std::sin(o.param));
      break;
    case OrbitType::kEllipse:
      a = Eigen::Vector2d(0.0, A * o.param);
      b = Eigen::Vector2d(-A, 0.0);
      break;
    case OrbitType::kCircle:
      a = Eigen::Vector2d(0.0, -A);
      b = Eigen::Vector2d(A, 0.0);
      break;
    case OrbitType::kLissajous:
      return {lissajousPeak(o, inverse.row(0)), lissajousPeak(o, inverse.row(1))};
  }
  const Eigen::Vector2d Ma = inverse * a;
  const Eigen::Vector2d Mb = inverse * b;
  return {std::hypot(Ma(0), Mb(0)), std::hypot(Ma(1), Mb(1))};
}

}  // namespace

InputPlan::InputPlan(const Orbit& orbit, const LinearMap& map, double zLimitMm)
    : orbit_(orbit), map_(map), zLimitMm_(zLimitMm) {
  if (auto error = validate(orbit)) {
    throw std::invalid_argument(*error);
  }
  if (!std::isfinite(map.k) || map.k <= 0.0) {
    std::ostringstream m;
    m << "linear-map gain k must be positive and finite, got " << map.k;
    throw std::invalid_argument(m.str());
  }
  if (!map.B.allFinite() || std::abs(map.B.determinant()) < 1e-9) {
    std::ostringstream m;
    m << "linear-map matrix B must be finite and invertible, got det(B) = " << map.B.determinant();
    throw std::invalid_argument(m.str());
  }
  if (!std::isfinite(zLimitMm) || zLimitMm <= 0.0) {
    std::ostringstream m;
    m << "travel limit must be positive and finite, got " << zLimitMm << " mm";
    throw std::invalid_argument(m.str());
  }
  inverse_ = map.B.inverse() / map.k;
  peakMm_ = peakInput(orbit_, inverse_);
  checkTravel();
}

InputPlan InputPlan::interpolating(const Orbit& orbit, const LinearMap& map,
                                   std::shared_ptr<const PeriodicSpline> input, double zLimitMm) {
  InputPlan plan(orbit, map, zLimitMm);
  if (!input) throw std::invalid_argument("no input spline to interpolate");
  const double periodS = orbit.periodS();
  if (!std::isfinite(periodS) ||
      std::abs(input->periodS() - periodS) > 1e-12 * std::max(1.0, periodS)) {
    std::ostringstream m;
    m << "the input spline's period " << input->periodS() << " s is not the orbit's period "
      << periodS << " s";
    throw std::invalid_argument(m.str());
  }
  // A cubic between samples overshoots them by O(h^2 |u''|): scan 16 points per interval.
  const int n = input->size() * 16;
  Eigen::Vector2d peak = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) peak = peak.cwiseMax(input->at(periodS * i / n).cwiseAbs());
  plan.spline_ = std::move(input);
  plan.peakMm_ = peak;
  plan.travelMessage_.clear();
  plan.checkTravel();
  return plan;
}

void InputPlan::checkTravel() {
  fits_ = peakMm_.maxCoeff() <= zLimitMm_;
  if (!fits_) {
    std::ostringstream m;
    m.precision(4);
    const int finger = peakMm_(0) >= peakMm_(1) ? 1 : 2;
    m << "z" << finger << " would reach " << peakMm_.maxCoeff()
      << " mm, beyond the travel limit of " << zLimitMm_ << " mm: reduce the amplitude to at most "
      << orbit_.amplitudeMm * zLimitMm_ / peakMm_.maxCoeff() << " mm";
    travelMessage_ = m.str();
  }
}

Eigen::Vector2d InputPlan::inputAt(double tS) const {
  return spline_ ? spline_->at(tS) : Eigen::Vector2d(inverse_ * orbit_.at(tS));
}

InputSample InputPlan::sampleAt(double tS) const {
  InputSample s;
  s.tS = tS;
  s.XcrMm = orbit_.at(tS);
  s.uMm = spline_ ? spline_->at(tS) : Eigen::Vector2d(inverse_ * s.XcrMm);
  return s;
}

std::vector<InputSample> InputPlan::sample(double seconds, double rateHz) const {
  if (!std::isfinite(seconds) || seconds < 0.0) {
    throw std::invalid_argument("duration must be >= 0 and finite, got " + std::to_string(seconds) +
                                " s");
  }
  if (!std::isfinite(rateHz) || rateHz <= 0.0) {
    throw std::invalid_argument("sample rate must be positive and finite, got " +
                                std::to_string(rateHz) + " Hz");
  }
  // The small slack keeps the last sample of e.g. 2 s at 50 Hz despite 2 * 50 rounding down.
  const double count = std::floor(seconds * rateHz + 1e-9) + 1.0;
  if (count > kMaxSamples) {
    throw std::invalid_argument(
        "that is " + std::to_string(static_cast<long long>(count)) +
        " samples, more than the limit of 10^7; lower the rate or duration");
  }
  std::vector<InputSample> out;
  out.reserve(static_cast<std::size_t>(count));
  for (long long i = 0; i < static_cast<long long>(count); ++i) {
    out.push_back(sampleAt(static_cast<double>(i) / rateHz));
  }
  return out;
}

}  // namespace ballcloth::model

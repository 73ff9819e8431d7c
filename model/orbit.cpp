#include "model/orbit.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace ballcloth::model {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Name {
  OrbitType type;
  std::string_view name;
};
constexpr std::array<Name, 4> kNames{{{OrbitType::kLine, "line"},
                                      {OrbitType::kEllipse, "ellipse"},
                                      {OrbitType::kLissajous, "lissajous"},
                                      {OrbitType::kCircle, "circle"}}};

// Smallest q <= maxDenominator with |kappa q - round(kappa q)| tiny, by continued fractions; 0 if
// none. Lissajous kappas are typed as decimals (0.6666666667), hence the tolerance.
long lissajousDenominator(double kappa) {
  constexpr long kMaxDenominator = 1000;
  constexpr double kTolerance = 1e-9;
  double x = kappa;
  // Convergents h/q: the last two of each.
  long h0 = 1;
  long h1 = 0;
  long q0 = 0;
  long q1 = 1;
  for (int i = 0; i < 64; ++i) {
    const double a = std::floor(x);
    const long ai = static_cast<long>(a);
    const long h = ai * h0 + h1;
    const long q = ai * q0 + q1;
    if (q > kMaxDenominator) {
      return 0;
    }
    if (std::abs(kappa - static_cast<double>(h) / static_cast<double>(q)) <=
        kTolerance * std::max(1.0, kappa)) {
      return q;
    }
    h1 = h0;
    h0 = h;
    q1 = q0;
    q0 = q;
    const double frac = x - a;
    if (frac < 1e-15) {
      return 0;
    }
    x = 1.0 / frac;
  }
  return 0;
}

}  // namespace

std::string_view toString(OrbitType t) {
  for (const auto& n : kNames) {
    if (n.type == t) {
      return n.name;
    }
  }
  return "unknown";
}

std::optional<OrbitType> orbitTypeFromString(std::string_view s) {
  for (const auto& n : kNames) {
    if (n.name == s) {
      return n.type;
    }
  }
  return std::nullopt;
}

Eigen::Vector2d Orbit::at(double tS) const {
  const double th = kTwoPi * fHz * tS;
  const double A = amplitudeMm;
  switch (type) {
    case OrbitType::kLine:
      return A * std::sin(th) * Eigen::Vector2d(std::cos(param), std::sin(param));
    case OrbitType::kEllipse:
      return {A * std::sin(th - std::numbers::pi / 2), A * param * std::sin(th)};
    case OrbitType::kLissajous:
      return {A * std::sin(param * th - std::numbers::pi / 2), A * std::sin(th)};
    case OrbitType::kCircle:
      return {A * std::cos(th), -A * std::sin(th)};
  }
  return Eigen::Vector2d::Zero();
}

Eigen::Vector2d Orbit::velocityAt(double tS) const {
  const double w = kTwoPi * fHz;
  const double th = w * tS;
  const double A = amplitudeMm;
  switch (type) {
    case OrbitType::kLine:
      return A * w * std::cos(th) * Eigen::Vector2d(std::cos(param), std::sin(param));
    case OrbitType::kEllipse:
      return {A * w * std::cos(th - std::numbers::pi / 2), A * param * w * std::cos(th)};
    case OrbitType::kLissajous:
      return {A * param * w * std::cos(param * th - std::numbers::pi / 2), A * w * std::cos(th)};
    case OrbitType::kCircle:
      return {-A * w * std::sin(th), -A * w * std::cos(th)};
  }
  return Eigen::Vector2d::Zero();
}

double Orbit::periodS() const {
  if (type != OrbitType::kLissajous) {
    return 1.0 / fHz;
  }
  const long q = lissajousDenominator(param);
  if (q == 0) {
    return std::numeric_limits<double>::infinity();
  }
  return static_cast<double>(q) / fHz;
}

std::optional<std::string> validate(const Orbit& o) {
  std::ostringstream m;
  if (!std::isfinite(o.fHz) || o.fHz <= 0.0) {
    m << "orbit frequency f must be positive and finite, got " << o.fHz << " Hz";
  } else if (!std::isfinite(o.amplitudeMm) || o.amplitudeMm < 0.0) {
    m << "orbit amplitude must be >= 0 and finite, got " << o.amplitudeMm << " mm";
  } else if (!std::isfinite(o.param)) {
    m << "orbit parameter must be finite, got " << o.param;
  } else if (o.type == OrbitType::kLissajous && o.param <= 0.0) {
    m << "Lissajous kappa must be positive, got " << o.param;
  } else {
    return std::nullopt;
  }
  return m.str();
}

}  // namespace ballcloth::model

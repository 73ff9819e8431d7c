// Target orbits for tracking and spinning (docs/model.md sections 6 and 7): reference Xcr(t).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

namespace ballcloth::model {

enum class OrbitType { kLine, kEllipse, kLissajous, kCircle };

std::string_view toString(OrbitType t);
std::optional<OrbitType> orbitTypeFromString(std::string_view s);

struct Orbit {
  OrbitType type = OrbitType::kCircle;
  // line: phi (rad); ellipse: eta; Lissajous: kappa; circle: unused (radius is amplitudeMm).
  double param = 0.0;
  double amplitudeMm = 10.0;
  double fHz = 0.5;

  friend bool operator==(const Orbit&, const Orbit&) = default;

  // Reference contact point Xcr(t) in cloth coordinates, mm. The circle runs clockwise
  // (C cos 2 pi f t, -C sin 2 pi f t).
  Eigen::Vector2d at(double tS) const;
  // Its time derivative, mm/s (closed form).
  Eigen::Vector2d velocityAt(double tS) const;
  // Time after which the reference repeats, s: 1/f, or for Lissajous with kappa = p/q in lowest
  // terms (q <= 1000) q/f. A kappa with no such fraction never repeats: +infinity.
  double periodS() const;
};

// A message naming the offending field, or nothing: f > 0, amplitude >= 0 and everything finite;
// Lissajous needs kappa > 0.
std::optional<std::string> validate(const Orbit& o);

}  // namespace ballcloth::model

// The anchor input for a reference orbit, quasi-statically through the linear inverse of
// docs/model.md section 4: u(t) = (1/k) B^-1 Xcr(t), with the hand's travel limit checked. An
// input plan can instead interpolate exact-inverse samples of one period (model/exact_input_plan.h
// makes those): u(t) is then a periodic cubic spline through them.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/linear_map.h"
#include "model/orbit.h"
#include "model/periodic_spline.h"

namespace ballcloth::model {

struct InputSample {
  double tS = 0.0;
  Eigen::Vector2d XcrMm{0.0, 0.0};  // reference contact point
  Eigen::Vector2d uMm{0.0, 0.0};    // planned (z1, z2)
};

// Planned input for one orbit and one fitted map. Cheap to copy; evaluate at any t.
class InputPlan {
 public:
  // Throws std::invalid_argument when the orbit is invalid (validate(Orbit)), k <= 0 or B singular.
  InputPlan(const Orbit& orbit, const LinearMap& map, double zLimitMm = 20.0);
  // u(t) = input(t mod T) for a spline over the orbit's period T (the same checks, plus: the
  // spline's period must be the orbit's). The travel check scans the spline densely.
  static InputPlan interpolating(const Orbit& orbit, const LinearMap& map,
                                 std::shared_ptr<const PeriodicSpline> input,
                                 double zLimitMm = 20.0);

  Eigen::Vector2d inputAt(double tS) const;  // (z1, z2), mm
  InputSample sampleAt(double tS) const;
  // Samples at t = i / rateHz for i = 0 .. floor(seconds * rateHz). Throws std::invalid_argument
  // for seconds < 0, rateHz <= 0 or more than 10^7 samples.
  std::vector<InputSample> sample(double seconds, double rateHz) const;

  // Largest |z_i| over one period of the orbit, per finger, mm (closed form for the
  // single-frequency orbits, a dense scan for Lissajous and for an interpolated input), and
  // whether both stay within the travel limit.
  const Eigen::Vector2d& peakMm() const { return peakMm_; }
  bool fits() const { return fits_; }
  // Empty when it fits, else which finger exceeds the limit and by how much.
  const std::string& travelMessage() const { return travelMessage_; }

  const Orbit& orbit() const { return orbit_; }
  const LinearMap& map() const { return map_; }
  double zLimitMm() const { return zLimitMm_; }
  // The interpolated exact-inverse input, or null for the linear inverse.
  const std::shared_ptr<const PeriodicSpline>& spline() const { return spline_; }

 private:
  void checkTravel();

  Orbit orbit_;
  LinearMap map_;
  Eigen::Matrix2d inverse_;  // (1/k) B^-1
  std::shared_ptr<const PeriodicSpline> spline_;  // immutable, shared by copies
  double zLimitMm_;
  Eigen::Vector2d peakMm_{0.0, 0.0};
  bool fits_ = true;
  std::string travelMessage_;
};

}  // namespace ballcloth::model

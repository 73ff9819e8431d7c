// The anchor input for a reference orbit, quasi-statically through the linear inverse of
// docs/model.md section 4: u(t) = (1/k) B^-1 Xcr(t), with the hand's travel limit checked.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "model/linear_map.h"
#include "model/orbit.h"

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

  Eigen::Vector2d inputAt(double tS) const;  // (z1, z2), mm
  InputSample sampleAt(double tS) const;
  // Samples at t = i / rateHz for i = 0 .. floor(seconds * rateHz). Throws std::invalid_argument
  // for seconds < 0, rateHz <= 0 or more than 10^7 samples.
  std::vector<InputSample> sample(double seconds, double rateHz) const;

  // Largest |z_i| over one period of the orbit, per finger, mm (closed form for the
  // single-frequency orbits, a dense scan for Lissajous), and whether both stay within the travel
  // limit.
  const Eigen::Vector2d& peakMm() const { return peakMm_; }
  bool fits() const { return fits_; }
  // Empty when it fits, else which finger exceeds the limit and by how much.
  const std::string& travelMessage() const { return travelMessage_; }

  const Orbit& orbit() const { return orbit_; }
  const LinearMap& map() const { return map_; }
  double zLimitMm() const { return zLimitMm_; }

 private:
  Orbit orbit_;
  LinearMap map_;
  Eigen::Matrix2d inverse_;  // (1/k) B^-1
  double zLimitMm_;
  Eigen::Vector2d peakMm_{0.0, 0.0};
  bool fits_ = true;
  std::string travelMessage_;
};

}  // namespace ballcloth::model

// The fused estimate of the contact point, Xcf (docs/model.md section 5.7): a complementary filter
// that takes its position from the kinematic contact Xck and its fast motion from the gyro's dead
// reckoning Xce,
//
//   dXcf/dt = dXce/dt + (Xck - Xcf) / tau,   i.e.   Xcf = tau s / (1 + tau s) Xce + 1 / (1 + tau s)
//   Xck,
//
// so Xce's slip (a scale error) and drift pass only above the corner 1 / (2 pi tau), and what the
// servos' reading gets wrong quickly (a step of its resolution, the backlash at a reversal) only
// below it. Per sample, with the gyro's step dXce over the time dt since the previous one:
//
//   predicted = Xcf + dXce,   Xcf <- predicted + (1 - exp(-dt / tau)) (Xck - predicted)
//
// When Xce and Xck agree, Xcf is both of them exactly. A sample whose kinematic contact was not
// measured takes the gyro's step alone; a dt that is not positive and finite moves nothing but the
// gyro's step (which the caller gives as 0 for a gap, as it holds Xce there).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace ballcloth::device {

class FusedContact {
 public:
  // tau = 0.05 s: the corner at 3.2 Hz keeps 85 % of a 10 % slip out of a 0.5 Hz orbit's estimate
  // and averages a servo reading over about five 50 Hz samples (docs/model.md section 5.7).
  static constexpr double kDefaultTimeConstantS = 0.05;

  // Throws std::invalid_argument unless tau is positive and finite.
  explicit FusedContact(double timeConstantS = kDefaultTimeConstantS);

  void start(const Eigen::Vector2d& Xcf0Mm) { Xcf_ = Xcf0Mm; }
  // One sample: the gyro's step of Xce over dtS, and the kinematic contact when it was measured.
  void add(double dtS, const Eigen::Vector2d& gyroStepMm,
           const std::optional<Eigen::Vector2d>& kinematicMm);

  const Eigen::Vector2d& contact() const { return Xcf_; }  // Xcf, mm
  double timeConstantS() const { return tauS_; }

 private:
  double tauS_;
  Eigen::Vector2d Xcf_{0, 0};
};

}  // namespace ballcloth::device

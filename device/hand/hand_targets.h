// What a hand drives its fingertips toward (hand.h): a fixed target (z1, z2) in mm, or a
// TargetFunction of hand time, whichever was set last. The simulated and the serial hand each hold
// one under their own lock and evaluate it once per control tick, before SafetyLimits.
//
// A function that throws yields NaN targets: no command this tick, so SafetyLimits holds the last
// command and its watchdog turns the torque off if the function keeps failing (safety_limits.h).
// Not thread-safe; the owner guards it. Copyable, so a hand can copy it out of its lock and
// evaluate the caller's function without holding the lock.
#pragma once

#include <Eigen/Core>
#include <string>

#include "device/hand/hand.h"

namespace ballcloth::device {

class HandTargets {
 public:
  // A fixed target; replaces any function.
  void setFixed(const Eigen::Vector2d& zMm);
  // A trajectory; replaces the fixed target until setFixed(). An empty function means the fixed
  // target again.
  void setFunction(TargetFunction f);

  bool hasFunction() const { return static_cast<bool>(function_); }
  const Eigen::Vector2d& fixedMm() const { return fixedMm_; }

  // The desired target at hand time tS. When the function throws: NaN in both components, and
  // *error (when given) says why.
  Eigen::Vector2d desiredAt(double tS, std::string* error = nullptr) const;

 private:
  Eigen::Vector2d fixedMm_{0, 0};
  TargetFunction function_;
};

}  // namespace ballcloth::device

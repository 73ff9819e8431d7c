#include "device/hand/hand_targets.h"

#include <exception>
#include <limits>

namespace ballcloth::device {

void HandTargets::setFixed(const Eigen::Vector2d& zMm) {
  function_ = nullptr;
  fixedMm_ = zMm;
}

void HandTargets::setFunction(TargetFunction f) { function_ = std::move(f); }

Eigen::Vector2d HandTargets::desiredAt(double tS, std::string* error) const {
  if (!function_) return fixedMm_;
  try {
    return function_(tS);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = std::string("target function failed: ") + e.what();
  } catch (...) {
    if (error != nullptr) *error = "target function failed with an unknown exception";
  }
  return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace ballcloth::device

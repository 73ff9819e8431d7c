#include "device/run/fused_contact.h"

#include <cmath>
#include <stdexcept>

#include "model/number_text.h"

namespace ballcloth::device {

FusedContact::FusedContact(double timeConstantS) : tauS_(timeConstantS) {
  if (!std::isfinite(timeConstantS) || timeConstantS <= 0.0) {
    throw std::invalid_argument("fused contact: the time constant must be positive, got " +
                                model::numberText(timeConstantS) + " s");
  }
}

void FusedContact::add(double dtS, const Eigen::Vector2d& gyroStepMm,
                       const std::optional<Eigen::Vector2d>& kinematicMm) {
  if (gyroStepMm.allFinite()) Xcf_ += gyroStepMm;
  if (!kinematicMm || !kinematicMm->allFinite() || !std::isfinite(dtS) || dtS <= 0.0) return;
  const double blend = -std::expm1(-dtS / tauS_);  // 1 - exp(-dt / tau), exact for small dt
  Xcf_ += blend * (*kinematicMm - Xcf_);
}

}  // namespace ballcloth::device

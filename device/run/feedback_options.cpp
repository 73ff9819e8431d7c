#include "device/run/feedback_options.h"

#include <cmath>

#include "model/number_text.h"

namespace ballcloth::device {

std::optional<std::string> validate(const FeedbackOptions& o, const RunPlan& plan) {
  using model::numberText;
  if (o.closedLoop && o.learn) {
    return "--closed-loop is for a spin and --learn for an orbit: choose one";
  }
  if (o.closedLoop) {
    if (plan.kind != PlanKind::kSpin)
      return "--closed-loop needs a spin plan (--spin-deg-s), not an orbit";
    if (plan.inverse != InverseKind::kLinear) {
      return "--closed-loop plans its circles through the linear map: leave out --exact";
    }
    if (!std::isfinite(o.fMaxHz) || o.fMaxHz <= 0.0 || o.fMaxHz > 10.0) {
      return "--f-max-hz must be in (0, 10] Hz, got " + numberText(o.fMaxHz);
    }
    if (o.fMaxHz < plan.fHz) {
      return "--f-max-hz (" + numberText(o.fMaxHz) + " Hz) must not be below --f (" +
             numberText(plan.fHz) + " Hz)";
    }
  }
  if (o.learn) {
    if (plan.kind != PlanKind::kOrbit) return "--learn needs an orbit plan (--orbit), not a spin";
    if (plan.inverse != InverseKind::kLinear) {
      return "--learn corrects the path through the linear map: leave out --exact";
    }
    if (!std::isfinite(o.learnGain) || o.learnGain <= 0.0 || o.learnGain > 1.0) {
      return "--learn-gain must be in (0, 1], got " + numberText(o.learnGain);
    }
    if (!std::isfinite(o.learnLimitMm) || o.learnLimitMm <= 0.0 || o.learnLimitMm > 20.0) {
      return "--learn-limit-mm must be in (0, 20] mm, got " + numberText(o.learnLimitMm);
    }
    if (o.learnLagS && (!std::isfinite(*o.learnLagS) || *o.learnLagS < 0.0 || *o.learnLagS > 1.0)) {
      return "--learn-lag-s must be in [0, 1] s, got " + numberText(*o.learnLagS);
    }
  }
  if (o.any() && (!std::isfinite(o.maxSpeedMmPerS) || o.maxSpeedMmPerS <= 0.0)) {
    return "feedback: the finger speed limit must be positive, got " +
           numberText(o.maxSpeedMmPerS) + " mm/s";
  }
  return std::nullopt;
}

}  // namespace ballcloth::device

// What the operator asks of the feedback loops of a run (device/run/feedback_loop.h,
// docs/model.md section 12): the spin-rate loop for a spin plan, the orbit learning for an orbit
// plan. Both are off by default: a run is open loop unless asked.
#pragma once

#include <optional>
#include <string>

#include "device/recording/contact_estimate.h"
#include "device/recording/session_plan.h"

namespace ballcloth::device {

inline constexpr double kDefaultFMaxHz = 1.5;
inline constexpr double kDefaultLearnGain = 0.5;
inline constexpr double kDefaultLearnLimitMm = 5.0;

struct FeedbackOptions {
  // Spin-rate feedback: adapt the circle radius C, then f, so that each cycle turns the ball by
  // omega / f about the vertical.
  bool closedLoop = false;
  double fMaxHz = kDefaultFMaxHz;  // the loop raises f up to this (slip grows with f)
  // Orbit learning: correct the commanded contact path cycle by cycle from the tracking error.
  bool learn = false;
  double learnGain = kDefaultLearnGain;        // (0, 1]
  double learnLimitMm = kDefaultLearnLimitMm;  // largest |correction| of the commanded path
  // The estimate the learning takes its error from (--learn-from); the fused one by default.
  ContactEstimate learnFrom = ContactEstimate::kFused;
  // The servo lag the learning filter leads by (--learn-lag-s), s; empty: the identified model's,
  // else 0.
  std::optional<double> learnLagS;
  // The hand's command speed limit (SafetyConfig::maxSpeedMmPerS); the travel is the run's
  // zLimitMm.
  double maxSpeedMmPerS = 100.0;

  bool any() const { return closedLoop || learn; }
};

// A message naming the option (--closed-loop, --f-max-hz, --learn, --learn-gain, ...) when the
// options are out of range or do not suit the plan, or nothing.
std::optional<std::string> validate(const FeedbackOptions& o, const RunPlan& plan);

}  // namespace ballcloth::device

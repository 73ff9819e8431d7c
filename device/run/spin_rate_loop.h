// The spin-rate feedback loop (docs/model.md section 12.2): the law of spin_rate_law.h on the
// circles of circle_schedule.h. Each completed cycle's rotation about the vertical updates the
// efficiency estimate and the next circle.
#pragma once

#include <memory>

#include "device/run/circle_schedule.h"
#include "device/run/feedback_loop.h"
#include "device/run/spin_rate_law.h"

namespace ballcloth::device {

class SpinRateLoop final : public FeedbackLoop {
 public:
  SpinRateLoop(double omegaDegPerS, const CircleLimits& limits, const model::LinearMap& map);

  PlanInput input() const override;
  Eigen::Vector2d referenceAt(double tS) const override { return schedule_->referenceAt(tS); }
  Eigen::Vector2d commandAt(double tS) const override { return schedule_->referenceAt(tS); }
  CyclePosition positionAt(double tS) const override { return schedule_->positionAt(tS); }
  void add(const BenchRow&) override {}
  void cycleCompleted(const CycleFigure& cycle) override;
  SessionController status() const override;

 private:
  SpinRateLaw law_;
  SpinRateDecision decision_;
  std::shared_ptr<CircleSchedule> schedule_;
};

}  // namespace ballcloth::device

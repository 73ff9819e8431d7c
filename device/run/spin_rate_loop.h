// The spin-rate feedback loop (docs/model.md section 12.2): the law of spin_rate_law.h on the
// circles of circle_schedule.h. Every row's gyro goes to the noise meter (gyro_noise_meter.h);
// each completed cycle, with whether it was a ramp and the noise measured so far, goes to the law,
// which may change the efficiency estimate and the next circle.
#pragma once

#include <memory>

#include "device/run/circle_schedule.h"
#include "device/run/feedback_loop.h"
#include "device/run/gyro_noise_meter.h"
#include "device/run/spin_rate_law.h"

namespace ballcloth::device {

class SpinRateLoop final : public FeedbackLoop {
 public:
  SpinRateLoop(double omegaDegPerS, const CircleLimits& limits, const model::LinearMap& map);

  PlanInput input() const override;
  Eigen::Vector2d referenceAt(double tS) const override { return schedule_->referenceAt(tS); }
  Eigen::Vector2d commandAt(double tS) const override { return schedule_->referenceAt(tS); }
  CyclePosition positionAt(double tS) const override { return schedule_->positionAt(tS); }
  void add(const BenchRow& row) override;
  void cycleCompleted(const CycleFigure& cycle) override;
  SessionController status() const override;

 private:
  SpinRateLaw law_;
  SpinRateDecision decision_;
  std::shared_ptr<CircleSchedule> schedule_;
  GyroNoiseMeter meter_;
  GyroNoise noise_;  // as measured at the last completed cycle
};

}  // namespace ballcloth::device

#include "device/run/spin_rate_loop.h"

namespace ballcloth::device {

SpinRateLoop::SpinRateLoop(double omegaDegPerS, const CircleLimits& limits,
                           const model::LinearMap& map)
    : law_(omegaDegPerS, limits),
      decision_(law_.initial()),
      schedule_(std::make_shared<CircleSchedule>(map, limits.R, decision_.command)) {}

PlanInput SpinRateLoop::input() const {
  return [schedule = schedule_](double tS) { return schedule->inputAt(tS); };
}

void SpinRateLoop::cycleCompleted(const CycleFigure& cycle) {
  const double meanTurns = schedule_->meanTurnsOfCycle(cycle.index);
  decision_ = law_.update(cycle.rotationDeg, meanTurns, schedule_->latest());
  schedule_->request(decision_.command);
}

SessionController SpinRateLoop::status() const {
  SessionController c;
  c.kind = "spin_rate";
  c.CMm = decision_.command.CMm;
  c.fHz = decision_.command.fHz;
  c.efficiency = law_.efficiency();
  c.updates = law_.updates();
  c.saturated = decision_.saturated;
  c.message = decision_.message;
  return c;
}

}  // namespace ballcloth::device

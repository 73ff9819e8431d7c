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

void SpinRateLoop::add(const BenchRow& row) {
  if (row.sample.hasImu) meter_.add(row.sample.tS, row.sample.gyroDps);
}

void SpinRateLoop::cycleCompleted(const CycleFigure& cycle) {
  SpinCycle c;
  c.index = cycle.index;
  c.rotationDeg = cycle.rotationDeg;
  c.durationS = cycle.durationS;
  c.meanTurns = schedule_->meanTurnsOfCycle(cycle.index);
  c.steady = !schedule_->isRampCycle(cycle.index);
  noise_ = meter_.noise();
  const CircleCommand running = schedule_->latest();
  decision_ = law_.update(c, noise_, running);
  if (decision_.command.CMm != running.CMm || decision_.command.fHz != running.fHz) {
    schedule_->request(decision_.command);
  }
}

SessionController SpinRateLoop::status() const {
  SessionController c;
  c.kind = "spin_rate";
  c.CMm = decision_.command.CMm;
  c.fHz = decision_.command.fHz;
  c.efficiency = law_.efficiency();
  c.updates = law_.updates();
  c.skipped = law_.skipped();
  c.saturated = decision_.saturated;
  c.noiseFloorDegPerS = decision_.noiseFloorDegPerS;
  c.gyroNoiseDps = noise_.sigmaDps;
  c.belowNoiseFloor = decision_.belowNoiseFloor;
  c.message = decision_.message;
  return c;
}

}  // namespace ballcloth::device

#include "device/run/sweep_session.h"

#include "device/run/hand_record.h"
#include "device/run/run_controller.h"

namespace ballcloth::device {

SweepMeasurement runSweepSession(const SweepJob& job, const HandOptions& handOptions,
                                 const std::filesystem::path& recordParent,
                                 const std::function<bool()>& cancelled) {
  SweepMeasurement m;
  if (job.closedLoop) {
    m.error = "the closed loop is not part of this build's run control";
    return m;
  }
  HandCreation created = createHand(handOptions);
  if (!created.hand) {
    m.error = created.failure.message;
    return m;
  }
  Hand& hand = *created.hand;
  if (const ConnectFailure f = hand.connect(); !f.ok()) {
    m.error = "cannot connect the hand: " + f.message;
    return m;
  }
  RunOptions options;
  options.params = handOptions.params;
  options.plan.kind = PlanKind::kSpin;
  options.plan.spinDegPerS = job.target.targetDegPerS;
  options.plan.fHz = job.target.fHz;
  options.durationS = job.target.seconds;
  options.recordParent = recordParent;
  options.hand = handRecord(handOptions, hand.describe());
  RunController controller(hand, options);
  bool stopped = false;
  controller.runFor([&] { return stopped = cancelled && cancelled(); });
  hand.disconnect();
  if (stopped) {
    m.error = "cancelled";
    return m;
  }
  if (controller.state() != RunState::kFinished) {
    m.error = "the run failed: " + controller.error();
    return m;
  }
  return measureSweepRun(readSession(controller.sessionDir()), job);
}

}  // namespace ballcloth::device

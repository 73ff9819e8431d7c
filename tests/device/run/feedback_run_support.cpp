#include "tests/device/run/feedback_run_support.h"

#include <gtest/gtest.h>

#include <cmath>

#include "device/hand/simulated_hand.h"
#include "device/simulation/bench_model.h"
#include "model/linear_map.h"

namespace ballcloth::device {

SimulatedHandOptions fastHand(double spinEfficiency, double noiseDps) {
  SimulatedHandOptions o;
  o.timeScale = 0.0;
  o.imu.rollingEfficiency = spinEfficiency;
  o.imu.gyroNoiseDps = noiseDps;
  return o;
}

SimulatedHandOptions paperHand() {
  SimulatedHandOptions o;
  o.timeScale = 0.0;
  applyBenchModel(*benchPreset("paper"), o);
  return o;
}

FeedbackRun runWithFeedback(const SimulatedHandOptions& handOptions, const RunPlan& plan,
                            double seconds, const FeedbackOptions& feedback,
                            const std::filesystem::path& recordParent,
                            const std::function<void(RunOptions&)>& adjust) {
  static const model::LinearMap map = model::fitLinearMap(model::Params{}).map;
  SimulatedHand hand(handOptions);
  EXPECT_EQ(hand.connect().message, "");
  RunOptions r;
  r.plan = plan;
  r.durationS = seconds;
  r.map = map;
  r.feedback = feedback;
  r.recordParent = recordParent;
  if (adjust) adjust(r);
  RunController controller(hand, r);
  FeedbackRun out;
  out.error = controller.start();
  long seen = 0;
  while (!controller.done()) {
    const std::vector<SessionRow> rows = controller.poll();
    for (const SessionRow& row : rows) {
      if (!out.rows.empty()) {
        out.maxCommandStepMm = std::max(out.maxCommandStepMm,
                                        (row.sample.zCmdMm - out.rows.back().sample.zCmdMm).norm());
      }
      out.maxCommandMm = std::max(out.maxCommandMm, row.sample.zCmdMm.cwiseAbs().maxCoeff());
      out.rows.push_back(row);
    }
    const CycleFigures* cycles = controller.cycles();
    if (cycles && cycles->completed() > seen) {
      seen = cycles->completed();
      out.cycles.push_back(cycles->last());
      if (controller.feedback()) out.statuses.push_back(controller.feedback()->status());
    }
  }
  out.state = controller.state();
  if (out.error.empty()) out.error = controller.error();
  out.summary = controller.summary();
  out.session = controller.sessionDir();
  hand.disconnect();
  return out;
}

double trueFinalErrorMm(const FeedbackRun& run) {
  EXPECT_TRUE(run.summary.truth.has_value()) << "the run has no plant truth";
  return run.summary.truth ? run.summary.truth->trackingErrorFinalMm : std::nan("");
}

RunPlan spinPlan(double degPerS, double fHz) {
  RunPlan p;
  p.kind = PlanKind::kSpin;
  p.spinDegPerS = degPerS;
  p.fHz = fHz;
  return p;
}

RunPlan orbitPlan(model::OrbitType type, double param, double amplitudeMm, double fHz) {
  RunPlan p;
  p.kind = PlanKind::kOrbit;
  p.fHz = fHz;
  p.orbit.type = type;
  p.orbit.param = param;
  p.orbit.amplitudeMm = amplitudeMm;
  p.orbit.fHz = fHz;
  return p;
}

long settledFrom(const std::vector<CycleFigure>& cycles, double targetDegPerS, double fraction) {
  long from = -1;
  for (const CycleFigure& c : cycles) {
    const bool within = std::abs(c.spinDegPerS - targetDegPerS) <= fraction * targetDegPerS;
    if (!within) {
      from = -1;
    } else if (from < 0) {
      from = c.index;
    }
  }
  return from;
}

}  // namespace ballcloth::device

#include "tests/app/gui/recorded_session_support.h"

#include <gtest/gtest.h>

#include "device/hand/simulated_hand.h"
#include "device/run/hand_record.h"
#include "device/run/run_controller.h"

namespace ballcloth::gui {
namespace {

std::filesystem::path record(const device::RunPlan& plan, double seconds,
                             const device::BenchModel& bench, const std::filesystem::path& parent) {
  device::HandOptions options;
  options.kind = device::HandKind::kSimulated;
  device::applyBenchModel(bench, options.simulated);
  options.simulated.timeScale = 0.0;
  device::SimulatedHand hand(options.simulated);
  EXPECT_EQ(hand.connect().message, "");
  device::RunOptions run;
  run.plan = plan;
  run.durationS = seconds;
  run.recordParent = parent;
  run.hand = device::handRecord(options, hand.describe());
  device::RunController controller(hand, run);
  controller.runFor();
  EXPECT_EQ(controller.error(), "");
  return controller.sessionDir();
}

}  // namespace

std::filesystem::path recordOrbitSession(const std::filesystem::path& parent) {
  device::RunPlan plan;
  plan.kind = device::PlanKind::kOrbit;
  plan.orbit.type = model::OrbitType::kCircle;
  plan.orbit.amplitudeMm = 4.0;
  plan.fHz = 0.5;
  return record(plan, 4.0, device::BenchModel{}, parent);
}

std::filesystem::path recordExcitationSession(const std::filesystem::path& parent, double seconds,
                                              const device::BenchModel& bench) {
  device::RunPlan plan;
  plan.kind = device::PlanKind::kExcite;
  return record(plan, seconds, bench, parent);
}

}  // namespace ballcloth::gui

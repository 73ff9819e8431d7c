#include "tests/app/gui/recorded_session_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "device/hand/simulated_hand.h"
#include "device/run/hand_record.h"
#include "device/run/run_controller.h"

namespace ballcloth::gui {
namespace {

std::filesystem::path record(const device::RunPlan& plan, double seconds,
                             const device::BenchModel& bench, const std::filesystem::path& parent,
                             const device::FeedbackOptions& feedback = {},
                             std::vector<device::SessionRow>* liveRows = nullptr) {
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
  run.feedback = feedback;
  device::RunController controller(hand, run);
  if (liveRows == nullptr) {
    controller.runFor();
  } else {
    // runFor() as it polls, keeping the rows (the hand at time scale 0 never stalls for long).
    EXPECT_EQ(controller.start(), "");
    while (!controller.done()) {
      const std::vector<device::SessionRow> rows = controller.poll();
      liveRows->insert(liveRows->end(), rows.begin(), rows.end());
      if (rows.empty()) std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  }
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

std::filesystem::path recordLearningOrbitSession(const std::filesystem::path& parent,
                                                 std::vector<device::SessionRow>* liveRows) {
  device::RunPlan plan;
  plan.kind = device::PlanKind::kOrbit;
  plan.orbit.type = model::OrbitType::kEllipse;
  plan.orbit.param = 1.0;
  plan.orbit.amplitudeMm = 10.0;
  plan.orbit.fHz = 0.5;
  plan.fHz = 0.5;
  device::FeedbackOptions learn;
  learn.learn = true;
  return record(plan, 8.0, device::BenchModel{}, parent, learn, liveRows);
}

std::filesystem::path recordExcitationSession(const std::filesystem::path& parent, double seconds,
                                              const device::BenchModel& bench) {
  device::RunPlan plan;
  plan.kind = device::PlanKind::kExcite;
  return record(plan, seconds, bench, parent);
}

}  // namespace ballcloth::gui

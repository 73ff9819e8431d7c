#include "tests/app/gui/recorded_session_support.h"

#include <gtest/gtest.h>

#include "device/hand/simulated_hand.h"
#include "device/run/run_controller.h"

namespace ballcloth::gui {

std::filesystem::path recordOrbitSession(const std::filesystem::path& parent) {
  device::SimulatedHandOptions sim;
  sim.timeScale = 0.0;
  device::SimulatedHand hand(sim);
  EXPECT_EQ(hand.connect().message, "");
  device::RunOptions run;
  run.plan.kind = device::PlanKind::kOrbit;
  run.plan.orbit.type = model::OrbitType::kCircle;
  run.plan.orbit.amplitudeMm = 4.0;
  run.plan.fHz = 0.5;
  run.durationS = 4.0;
  run.recordParent = parent;
  device::RunController controller(hand, run);
  controller.runFor();
  EXPECT_EQ(controller.error(), "");
  return controller.sessionDir();
}

}  // namespace ballcloth::gui
